#include "tools/InverseKinematicsSolver.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace kneesim {

namespace {

// The marker's station in the body (or ground) its frame is fixed to.
SimTK::Vec3 stationInBase(const Marker& marker) {
  const PhysicalFrame& frame = marker.parentFrame.get();
  return frame.X_BF() * toVec3(marker.locationInFrame());
}

// Gauss-Newton: stop when no coordinate moves more than this in an iteration (rad or m), a hundredth of the
// setup's accuracy (1e-5 in OpenSim's setups: 1e-7 rad, 6e-6 deg), or after this many iterations.
constexpr double kStepFractionOfAccuracy = 1e-2;
constexpr int kMaxIterations = 100;
// Levenberg-Marquardt damping: start, and the factor it changes by on a rejected or accepted step.
constexpr double kInitialDamping = 1e-6, kDampingFactor = 10, kMaxDamping = 1e12;

// Whether q' = u in every mobilizer (pins, sliders, OpenSim's CustomJoints), so that d p / d q is the station
// Jacobian: N = I at a pose away from zero (Euler-angle balls and free joints have N = I at q = 0 only).
bool qDotIsU(const Model& model) {
  SimTK::State s = model.initialState();
  if (s.getNQ() != s.getNU()) return false;
  for (int i = 0; i < s.getNQ(); ++i) s.updQ()[SimTK::QIndex(i)] = 0.3 + 0.01 * i;
  model.system().realize(s, SimTK::Stage::Position);
  SimTK::Vector e(s.getNU(), 0.0), q;
  for (int j = 0; j < s.getNU(); ++j) {
    e[j] = 1;
    model.matter().multiplyByN(s, false, e, q);
    e[j] = 0;
    for (int i = 0; i < s.getNQ(); ++i)
      if (std::abs(q[i] - (i == j ? 1.0 : 0.0)) > 1e-12) return false;
  }
  return true;
}

}  // namespace

SimTK::Vec3 markerLocationInGround(const Model& model, const SimTK::State& s, const Marker& marker) {
  const SimTK::MobilizedBody& body = model.buildContext().mobilizedBody(marker.parentFrame.get());
  return body.findStationLocationInGround(s, stationInBase(marker));
}

InverseKinematicsSolver::InverseKinematicsSolver(const Model& model, const std::vector<IKMarkerGoal>& markers,
                                                 const std::vector<IKCoordinateGoal>& coordinates,
                                                 const std::vector<const Coordinate*>& extraLocked, double constraintWeight,
                                                 double accuracy, IKMethod method)
    : model_(model), method_(method), accuracy_(accuracy), markerGoals_(markers), coordinateGoals_(coordinates) {
  const ModelBuildContext& ctx = model.buildContext();
  const SimTK::State& s0 = model.system().getDefaultState();

  // Held coordinates: the model's locked ones and the setup's; clamped ones within their range.
  std::set<const Coordinate*> held(extraLocked.begin(), extraLocked.end());
  int lockedInModel = 0, prescribed = 0;
  for (const Coordinate* c : model.coordinates()) {
    if (c->locked()) {
      held.insert(c);
      ++lockedInModel;
    }
    if (c->prescribed() && c->prescribedFunction) ++prescribed;
  }
  for (const IKCoordinateGoal& g : coordinates)
    if (held.count(g.coordinate))
      throw InputError(g.coordinate->describe() + " has a coordinate task but is locked; drop the task or unlock the coordinate");

  // GaussNewton needs q = u and no constraints but the locked coordinates' (which it holds itself).
  const bool gaussNewtonApplies = model.matter().getNumConstraints() == lockedInModel && prescribed == 0 && qDotIsU(model);
  if (method_ == IKMethod::Auto) method_ = gaussNewtonApplies ? IKMethod::GaussNewton : IKMethod::Assembler;
  if (method_ == IKMethod::GaussNewton && !gaussNewtonApplies)
    throw InputError("ik_method GaussNewton: " + model.name() + " has constraints (or prescribed coordinates) other than its locked "
                     "coordinates, or joints whose q' is not u (ball, free); use ik_method Assembler (or Auto)");

  for (const IKMarkerGoal& g : markers) {
    markerBodies_.push_back(ctx.mobilizedBody(g.marker->parentFrame.get()).getMobilizedBodyIndex());
    markerStations_.push_back(stationInBase(*g.marker));
  }
  auto qIndex = [&](const Coordinate& c) {
    const CoordinateAddress a = ctx.address(c);
    return SimTK::QIndex(model.matter().getMobilizedBody(a.mobod).getFirstQIndex(s0) + a.q);
  };
  for (const IKCoordinateGoal& g : coordinates) goalQ_.push_back(qIndex(*g.coordinate));
  for (const Coordinate* c : model.coordinates()) {
    if (held.count(c)) continue;
    const CoordinateAddress a = ctx.address(*c);
    freeU_.push_back(SimTK::UIndex(model.matter().getMobilizedBody(a.mobod).getFirstUIndex(s0) + a.u));
    if (c->clamped() && c->range().size() == 2) bounds_.push_back({qIndex(*c), c->range()[0], c->range()[1]});
  }
  // The Assembler, set up as OpenSim's AssemblySolver does; GaussNewton uses it for the first frame, which
  // starts far from the data (the default pose), and tracks from there.
  assembler_ = std::make_unique<SimTK::Assembler>(model.system());
  assembler_->setAccuracy(accuracy);
  assembler_->setSystemConstraintsWeight(constraintWeight);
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
  for (std::size_t i = 0; i < markers.size(); ++i)
    markers_->addMarker(markers[i].marker->name(), markerBodies_[i], markerStations_[i], markers[i].weight);
  markers_->defineObservationOrder(SimTK::Array_<SimTK::Markers::MarkerIx>());  // observation i is marker i
  observations_.resize(markers.size(), SimTK::Vec3(SimTK::NaN));
  assembler_->adoptAssemblyGoal(markers_, 1.0);
  for (const IKCoordinateGoal& g : coordinates) {
    const CoordinateAddress a = ctx.address(*g.coordinate);
    auto* goal = new SimTK::QValue(a.mobod, a.q, g.coordinate->defaultValue());
    assembler_->adoptAssemblyGoal(goal, g.weight);
    qGoals_.push_back(goal);
  }
}

InverseKinematicsSolver::~InverseKinematicsSolver() = default;

void InverseKinematicsSolver::solve(SimTK::State& s, const std::vector<SimTK::Vec3>& observed_G, const std::vector<double>& targets) {
  if (method_ == IKMethod::GaussNewton && started_) {
    solveGaussNewton(s, observed_G, targets);
    return;
  }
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

// The residuals whose squares sum to the objective: sqrt(w_m / sum w) (p_m - o_m) over the markers seen (the
// Markers goal's normalisation), then sqrt(w_c) (q_c - v_c).
double InverseKinematicsSolver::residuals(const SimTK::State& s, const std::vector<SimTK::Vec3>& observed_G,
                                          const std::vector<double>& targets, SimTK::Vector& r, SimTK::Matrix* J) const {
  const SimTK::SimbodyMatterSubsystem& matter = model_.matter();
  double weightSeen = 0;
  int seen = 0;
  for (std::size_t i = 0; i < markerGoals_.size(); ++i)
    if (observed_G[i].isFinite()) {
      weightSeen += markerGoals_[i].weight;
      ++seen;
    }
  const int rows = 3 * seen + static_cast<int>(coordinateGoals_.size());
  const int n = static_cast<int>(freeU_.size());
  r.resize(rows);
  if (J) J->resize(rows, n);
  SimTK::Array_<SimTK::MobilizedBodyIndex> bodies;
  SimTK::Array_<SimTK::Vec3> stations;
  int row = 0;
  for (std::size_t i = 0; i < markerGoals_.size(); ++i) {
    if (!observed_G[i].isFinite()) continue;
    const double scale = std::sqrt(markerGoals_[i].weight / weightSeen);
    const SimTK::Vec3 p_G = matter.getMobilizedBody(markerBodies_[i]).findStationLocationInGround(s, markerStations_[i]);
    for (int k = 0; k < 3; ++k) r[row + k] = scale * (p_G[k] - observed_G[i][k]);
    row += 3;
    bodies.push_back(markerBodies_[i]);
    stations.push_back(markerStations_[i]);
  }
  if (J && seen > 0) {
    SimTK::Matrix JS;  // 3 seen x nu: d p_G / d u (= d q: q = u)
    matter.calcStationJacobian(s, bodies, stations, JS);
    int m = 0;
    for (std::size_t i = 0; i < markerGoals_.size(); ++i) {
      if (!observed_G[i].isFinite()) continue;
      const double scale = std::sqrt(markerGoals_[i].weight / weightSeen);
      for (int k = 0; k < 3; ++k)
        for (int j = 0; j < n; ++j) (*J)(3 * m + k, j) = scale * JS(3 * m + k, freeU_[j]);
      ++m;
    }
  }
  for (std::size_t c = 0; c < coordinateGoals_.size(); ++c, ++row) {
    const double scale = std::sqrt(coordinateGoals_[c].weight);
    r[row] = scale * (s.getQ()[goalQ_[c]] - targets[c]);
    if (J)
      for (int j = 0; j < n; ++j) (*J)(row, j) = freeU_[j] == SimTK::UIndex(goalQ_[c]) ? scale : 0.0;
  }
  return r.normSqr();
}

void InverseKinematicsSolver::solveGaussNewton(SimTK::State& s, const std::vector<SimTK::Vec3>& observed_G,
                                               const std::vector<double>& targets) const {
  const SimTK::MultibodySystem& system = model_.system();
  const int n = static_cast<int>(freeU_.size());
  const double stepTolerance = kStepFractionOfAccuracy * accuracy_;
  SimTK::Vector r, rTrial;
  SimTK::Matrix J;
  system.realize(s, SimTK::Stage::Position);
  double cost = residuals(s, observed_G, targets, r, &J);
  double damping = kInitialDamping;
  SimTK::State trial = s;
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    // Levenberg-Marquardt step: (J'J + damping diag(J'J)) dq = -J' r.
    const SimTK::Matrix JtJ = ~J * J;
    const SimTK::Vector g = ~J * r;
    double largestStep = 0;
    bool accepted = false;
    // Coordinates at a bound that the gradient pushes further out stay there this iteration.
    std::vector<bool> pinned(n, false);
    for (const Bound& b : bounds_)
      for (int j = 0; j < n; ++j)
        if (SimTK::QIndex(freeU_[j]) == b.q)
          pinned[j] = (s.getQ()[b.q] <= b.lower && g[j] > 0) || (s.getQ()[b.q] >= b.upper && g[j] < 0);
    while (!accepted && damping < kMaxDamping) {
      SimTK::Matrix A = JtJ;
      SimTK::Vector minusG = -g;
      for (int j = 0; j < n; ++j) {
        A(j, j) += damping * std::max(JtJ(j, j), 1e-12);
        if (!pinned[j]) continue;
        for (int k = 0; k < n; ++k) A(j, k) = A(k, j) = 0;
        A(j, j) = 1;
        minusG[j] = 0;
      }
      SimTK::Vector dq;
      SimTK::FactorLU(A).solve(minusG, dq);
      trial.updQ() = s.getQ();
      largestStep = 0;
      for (int j = 0; j < n; ++j) {
        trial.updQ()[SimTK::QIndex(freeU_[j])] += dq[j];
        largestStep = std::max(largestStep, std::abs(dq[j]));
      }
      for (const Bound& b : bounds_) trial.updQ()[b.q] = std::clamp(trial.getQ()[b.q], b.lower, b.upper);
      system.realize(trial, SimTK::Stage::Position);
      const double trialCost = residuals(trial, observed_G, targets, rTrial, nullptr);
      if (trialCost <= cost) {
        accepted = true;
        s.updQ() = trial.getQ();
        system.realize(s, SimTK::Stage::Position);
        cost = residuals(s, observed_G, targets, r, &J);
        damping = std::max(damping / kDampingFactor, 1e-12);
      } else {
        damping *= kDampingFactor;
      }
    }
    if (!accepted || largestStep < stepTolerance) break;
  }
  system.realize(s, SimTK::Stage::Position);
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
