#include "tools/InverseKinematicsSolver.h"

#include <cmath>
#include <set>

namespace kneesim {

namespace {

// The marker's station in the body (or ground) its frame is fixed to.
SimTK::Vec3 stationInBase(const Marker& marker) {
  const PhysicalFrame& frame = marker.parentFrame.get();
  return frame.X_BF() * toVec3(marker.locationInFrame());
}

}  // namespace

SimTK::Vec3 markerLocationInGround(const Model& model, const SimTK::State& s, const Marker& marker) {
  const SimTK::MobilizedBody& body = model.buildContext().mobilizedBody(marker.parentFrame.get());
  return body.findStationLocationInGround(s, stationInBase(marker));
}

InverseKinematicsSolver::InverseKinematicsSolver(const Model& model, const std::vector<IKMarkerGoal>& markers,
                                                 const std::vector<IKCoordinateGoal>& coordinates,
                                                 const std::vector<const Coordinate*>& extraLocked, double constraintWeight,
                                                 double accuracy)
    : model_(model), assembler_(std::make_unique<SimTK::Assembler>(model.system())) {
  const ModelBuildContext& ctx = model.buildContext();
  assembler_->setAccuracy(accuracy);
  assembler_->setSystemConstraintsWeight(constraintWeight);

  // Held coordinates: the model's locked ones and the setup's; clamped ones within their range.
  std::set<const Coordinate*> held(extraLocked.begin(), extraLocked.end());
  for (const Coordinate* c : model.coordinates())
    if (c->locked()) held.insert(c);
  for (const Coordinate* c : held) {
    const CoordinateAddress a = ctx.address(*c);
    assembler_->lockQ(a.mobod, a.q);
  }
  for (const Coordinate* c : model.coordinates()) {
    if (!c->clamped() || held.count(c) || c->range().size() != 2) continue;
    const CoordinateAddress a = ctx.address(*c);
    assembler_->restrictQ(a.mobod, a.q, c->range()[0], c->range()[1]);
  }

  // The markers goal (weight 1: the marker weights are inside it, as OpenSim sets it up).
  markers_ = new SimTK::Markers();
  for (const IKMarkerGoal& g : markers)
    markers_->addMarker(g.marker->name(), ctx.mobilizedBody(g.marker->parentFrame.get()).getMobilizedBodyIndex(), stationInBase(*g.marker),
                        g.weight);
  markers_->defineObservationOrder(SimTK::Array_<SimTK::Markers::MarkerIx>());  // observation i is marker i
  observations_.resize(markers.size(), SimTK::Vec3(SimTK::NaN));
  assembler_->adoptAssemblyGoal(markers_, 1.0);

  for (const IKCoordinateGoal& g : coordinates) {
    if (held.count(g.coordinate))
      throw InputError(g.coordinate->describe() + " has a coordinate task but is locked; drop the task or unlock the coordinate");
    const CoordinateAddress a = ctx.address(*g.coordinate);
    auto* goal = new SimTK::QValue(a.mobod, a.q, g.coordinate->defaultValue());
    assembler_->adoptAssemblyGoal(goal, g.weight);
    qGoals_.push_back(goal);
  }
}

InverseKinematicsSolver::~InverseKinematicsSolver() = default;

void InverseKinematicsSolver::solve(SimTK::State& s, const std::vector<SimTK::Vec3>& observed_G, const std::vector<double>& targets) {
  for (std::size_t i = 0; i < observations_.size(); ++i) observations_[i] = observed_G[i];
  for (std::size_t j = 0; j < qGoals_.size(); ++j) qGoals_[j]->setValue(targets[j]);
  markers_->moveAllObservations(observations_);
  if (!started_) {
    // The first frame: the problem analysed at the starting pose, then solved from there.
    assembler_->initialize(s);
    assembler_->assemble();
    started_ = true;
  } else {
    assembler_->track(s.getTime());
  }
  assembler_->updateFromInternalState(s);
  model_.system().realize(s, SimTK::Stage::Position);
}

MarkerErrors markerErrors(const Model& model, const SimTK::State& s, const std::vector<const Marker*>& markers,
                          const std::vector<SimTK::Vec3>& observed_G) {
  MarkerErrors e;
  for (std::size_t i = 0; i < markers.size(); ++i) {
    if (!observed_G[i].isFinite()) continue;
    const double d2 = (markerLocationInGround(model, s, *markers[i]) - observed_G[i]).normSqr();
    e.totalSquared += d2;
    ++e.seen;
    if (std::sqrt(d2) > e.max || e.worst < 0) {
      e.max = std::sqrt(d2);
      e.worst = static_cast<int>(i);
    }
  }
  e.rms = e.seen > 0 ? std::sqrt(e.totalSquared / e.seen) : 0.0;
  return e;
}

}  // namespace kneesim
