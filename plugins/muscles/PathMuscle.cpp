#include "PathMuscle.h"

#include "model/ActuatorForceElement.h"
#include "model/Model.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace kneesim::muscles {

namespace {

constexpr const char* kActivationName = "activation";     // OpenSim's state names
constexpr const char* kFiberLengthName = "fiber_length";

// The Simbody element of a muscle: its path and its law as built, the indices of its Z variables
// and of its cache entry (set once at topology time; Simbody's realizeTopology is const).
class MuscleForceElement : public ActuatorForceElement, public ModelElement, public AuxiliaryStateElement {
 public:
  MuscleForceElement(const PathMuscle& muscle, ActuatorControl control, std::unique_ptr<paths::BuiltPath> path,
                     std::unique_ptr<MuscleLaw> law, const SimTK::GeneralForceSubsystem& forces)
      : ActuatorForceElement(control), muscle_(muscle), path_(std::move(path)), law_(std::move(law)), forces_(forces),
        activationSlot_(law_->hasActivationState() ? 0 : -1),
        fiberLengthSlot_(law_->hasFiberLengthState() ? (law_->hasActivationState() ? 1 : 0) : -1) {}

  const paths::BuiltPath& path() const { return *path_; }
  paths::BuiltPath& updPath() { return *path_; }
  const MuscleLaw& law() const { return *law_; }

  // Topology: the path's cache, the Z variables (activation, then fibre length, those the law has)
  // at their defaults, and the cache entry of MuscleDynamics.
  void realizeTopology(SimTK::State& s) const override {
    path_->allocateCache(s);
    const int n = numAuxiliaryStates();
    if (n > 0) {
      SimTK::Vector z(n);
      if (activationSlot_ >= 0) z[activationSlot_] = muscle_.defaultActivation();
      if (fiberLengthSlot_ >= 0) z[fiberLengthSlot_] = muscle_.defaultFiberLength();
      firstZ_ = forces_.allocateZ(s, z);
    }
    // Valid from Velocity (the path's length and speed) and invalidated by any change of q, u, t or z: a
    // z change invalidates only Dynamics, so z is named as a prerequisite (Simbody's way for such entries).
    cacheIndex_ = s.allocateCacheEntryWithPrerequisites(forces_.getMySubsystemIndex(), SimTK::Stage::Velocity, SimTK::Stage::Infinity,
                                                        false, false, true, {}, {}, new SimTK::Value<MuscleDynamics>());
  }

  MuscleInputs inputs(const SimTK::State& s) const {
    MuscleInputs in;
    in.excitation = control_(s);
    in.muscleTendonLength = path_->length(s);
    in.muscleTendonSpeed = path_->lengtheningSpeed(s);
    in.activation = activationSlot_ >= 0 ? z(s, activationSlot_) : in.excitation;
    in.fiberLength = fiberLengthSlot_ >= 0 ? z(s, fiberLengthSlot_) : std::numeric_limits<double>::quiet_NaN();
    return in;
  }

  // Everything at this state, once per state (the state realized to Velocity at least).
  const MuscleDynamics& dynamics(const SimTK::State& s) const {
    const SimTK::SubsystemIndex sub = forces_.getMySubsystemIndex();
    if (s.isCacheValueRealized(sub, cacheIndex_))
      return SimTK::Value<MuscleDynamics>::downcast(s.getCacheEntry(sub, cacheIndex_)).get();
    MuscleDynamics& d = SimTK::Value<MuscleDynamics>::updDowncast(s.updCacheEntry(sub, cacheIndex_)).upd();
    law_->evaluate(inputs(s), d);
    s.markCacheValueRealized(sub, cacheIndex_);
    return d;
  }

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector& mobilityForces) const override {
    const double t = dynamics(s).tendonForce;
    if (t > 0) path_->applyTension(s, t, bodyForces, mobilityForces);
  }

  // Stored elastic energy (OpenSim Muscle::computePotentialEnergy: fibre + tendon).
  SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override {
    const MuscleDynamics& d = dynamics(s);
    return d.fiberPotentialEnergy + d.tendonPotentialEnergy;
  }

  // The state derivatives: da/dt, dl_M/dt.
  void realizeAcceleration(const SimTK::State& s) const override {
    if (numAuxiliaryStates() == 0) return;
    SimTK::Vector& zdot = forces_.updZDot(s);
    for (int i = 0; i < numAuxiliaryStates(); ++i) zdot[firstZ_ + i] = auxiliaryStateRate(s, i);
  }

  // AuxiliaryStateElement
  int numAuxiliaryStates() const override { return (activationSlot_ >= 0) + (fiberLengthSlot_ >= 0); }
  std::string auxiliaryStateName(int i) const override { return i == activationSlot_ ? kActivationName : kFiberLengthName; }
  double auxiliaryStateValue(const SimTK::State& s, int i) const override { return z(s, i); }
  void setAuxiliaryStateValue(SimTK::State& s, int i, double value) const override { forces_.updZ(s)[firstZ_ + i] = value; }
  SimTK::SystemZIndex auxiliaryStateZIndex(const SimTK::State& s, int i) const override {
    return SimTK::SystemZIndex(s.getZStart(forces_.getMySubsystemIndex()) + firstZ_ + i);
  }
  double auxiliaryStateRate(const SimTK::State& s, int i) const override {
    const MuscleDynamics& d = dynamics(s);
    return i == activationSlot_ ? d.activationRate : d.fiberVelocity;
  }
  void equilibrate(SimTK::State& s) const override {
    if (fiberLengthSlot_ < 0) return;  // rigid tendon: the fibre length follows the path
    const double l = law_->equilibriumFiberLength(inputs(s));
    setAuxiliaryStateValue(s, fiberLengthSlot_, l);
  }

  // The coordinates of moment_arm_coordinates, resolved at build.
  std::vector<const Coordinate*> momentArmCoordinates;

  int activationSlot() const { return activationSlot_; }
  int fiberLengthSlot() const { return fiberLengthSlot_; }

 private:
  double z(const SimTK::State& s, int slot) const { return forces_.getZ(s)[firstZ_ + slot]; }

  const PathMuscle& muscle_;  // its declared parameters (defaults of the states)
  const std::unique_ptr<paths::BuiltPath> path_;
  const std::unique_ptr<MuscleLaw> law_;
  const SimTK::GeneralForceSubsystem& forces_;
  const int activationSlot_, fiberLengthSlot_;  // position among this element's Z variables; -1: none
  mutable SimTK::ZIndex firstZ_;                // set at topology
  mutable SimTK::CacheEntryIndex cacheIndex_;   // set at topology
};

const MuscleForceElement& elementOfMuscle(const PathMuscle& m) { return elementOf<MuscleForceElement>(m); }

}  // namespace

PathMuscle::PathMuscle() {
  // OpenSim Muscle: excitations are in [0, 1].
  minControl.setDefault(0.0);
  maxControl.setDefault(1.0);
}

MuscleParameters PathMuscle::parameters() const {
  return {maxIsometricForce(), optimalFiberLength(), tendonSlackLength(), pennationAngleAtOptimal(), maxContractionVelocity()};
}

void PathMuscle::requirePositive(const Property<double>& p, const char* fix, DiagnosticList& out) const {
  if (!(p() > 0) || !std::isfinite(p())) out.error(locationOf(p), describe() + ": " + p.name() + " must be > 0, got " + p.text(), fix);
}

void PathMuscle::validateActivationFloorAndPennationLimit(const Property<double>& minimumActivation,
                                                          const Property<double>& maximumPennationAngle,
                                                          DiagnosticList& out) const {
  if (!(minimumActivation() >= 0 && minimumActivation() < 1))
    out.error(locationOf(minimumActivation), describe() + ": minimum_activation must be in [0, 1), got " + minimumActivation.text(),
              "OpenSim's default is 0.01");
  if (!(maximumPennationAngle() > 0 && maximumPennationAngle() <= SimTK::Pi / 2))
    out.error(locationOf(maximumPennationAngle),
              describe() + ": maximum_pennation_angle must be in (0, pi/2] rad, got " + maximumPennationAngle.text(),
              "OpenSim's default is acos(0.1) = 1.4706 rad");
  else if (pennationAngleAtOptimal() >= maximumPennationAngle() && pennationAngleAtOptimal() < SimTK::Pi / 2)
    out.error(locationOf(pennationAngleAtOptimal),
              describe() + ": pennation_angle_at_optimal " + pennationAngleAtOptimal.text() +
                  " rad is not below maximum_pennation_angle " + maximumPennationAngle.text() + " rad",
              "lower pennation_angle_at_optimal or raise maximum_pennation_angle (at most pi/2)");
}

void PathMuscle::validate(DiagnosticList& out) const {
  if (!path)
    out.error(location(), describe() + " has no <GeometryPath>", "add the path of the muscle: <GeometryPath> with a <PathPointSet> of two or more points");
  if (!(maxIsometricForce() >= 0) || !std::isfinite(maxIsometricForce()))
    out.error(locationOf(maxIsometricForce), describe() + ": max_isometric_force must be >= 0 N, got " + maxIsometricForce.text(),
              "give the force of the fibres at optimal length in newtons (e.g. 1000)");
  if (!(optimalFiberLength() > 0) || !std::isfinite(optimalFiberLength()))
    out.error(locationOf(optimalFiberLength), describe() + ": optimal_fiber_length must be > 0 m, got " + optimalFiberLength.text(),
              "give the fibre length of peak active force in metres (e.g. 0.1); every normalized length divides by it");
  if (!(tendonSlackLength() > 0) || !std::isfinite(tendonSlackLength()))
    out.error(locationOf(tendonSlackLength), describe() + ": tendon_slack_length must be > 0 m, got " + tendonSlackLength.text(),
              "give the tendon's slack length in metres (e.g. 0.2); the tendon strain divides by it");
  const double halfPi = SimTK::Pi / 2;
  if (!(pennationAngleAtOptimal() >= 0 && pennationAngleAtOptimal() < halfPi))
    out.error(locationOf(pennationAngleAtOptimal),
              describe() + ": pennation_angle_at_optimal must be in [0, 90 deg), got " + pennationAngleAtOptimal.text() + " rad",
              "give the angle in radians (OpenSim's unit), below pi/2 = 1.5708; at 90 deg the fibres pull across the tendon");
  if (!(maxContractionVelocity() > 0) || !std::isfinite(maxContractionVelocity()))
    out.error(locationOf(maxContractionVelocity), describe() + ": max_contraction_velocity must be > 0, got " + maxContractionVelocity.text(),
              "give it in optimal fibre lengths per second (OpenSim's default 10)");
  if (!(defaultActivation() >= 0 && defaultActivation() <= 1))
    out.error(locationOf(defaultActivation), describe() + ": default_activation must be in [0, 1], got " + defaultActivation.text(),
              "e.g. 0.05 (OpenSim's default)");
  if (const auto* model = dynamic_cast<const Model*>(&root()))
    for (const std::string& name : momentArmCoordinates())
      if (!model->findCoordinate(name))
        out.error(locationOf(momentArmCoordinates), describe() + ": moment_arm_coordinates names '" + name + "', which is not a coordinate of the model",
                  "give coordinate names as in the model's <Coordinate name=...>");
  if (!(defaultFiberLength() > 0) || !std::isfinite(defaultFiberLength()))
    out.error(locationOf(defaultFiberLength), describe() + ": default_fiber_length must be > 0 m, got " + defaultFiberLength.text(),
              "e.g. the optimal fibre length; equilibration replaces it");
}

void PathMuscle::addToSystem(ModelBuildContext& ctx) const {
  std::unique_ptr<MuscleLaw> law;
  try {
    law = makeLaw();
  } catch (const std::invalid_argument& e) {  // the curve libraries' own checks
    throw InputError(location().str() + ": " + describe() + ": " + e.what());
  }
  auto* element = new MuscleForceElement(*this, controlReader(ctx), path.get()->build(ctx), std::move(law), ctx.forces);
  for (const std::string& name : momentArmCoordinates()) {
    const Coordinate* c = ctx.model.findCoordinate(name);
    if (!c) throw InputError(locationOf(momentArmCoordinates).str() + ": " + describe() + ": moment_arm_coordinates names '" + name +
                             "', which is not a coordinate of the model");
    element->momentArmCoordinates.push_back(c);
  }
  ctx.addElement(*this, *element);
  ctx.addElement(*path.get(), element->updPath());
  const SimTK::Force::Custom force(ctx.forces, element);  // Simbody owns the element
  ctx.addAheadWork(element->path(), force.getForceIndex());  // its path, computed ahead on the model's threads
}

std::vector<std::string> PathMuscle::outputNames() const {
  std::vector<std::string> names{"excitation",         "activation",          "fiber_length",        "fiber_velocity",
                                 "pennation_angle",    "tendon_length",       "tendon_force",        "active_fiber_force",
                                 "passive_fiber_force", "normalized_fiber_length", "normalized_fiber_velocity"};
  for (const std::string& c : momentArmCoordinates()) names.push_back("moment_arm_" + c);
  return names;
}

void PathMuscle::computeOutputs(const SimTK::State& s, double* values) const {
  const MuscleForceElement* element = findElementOf<MuscleForceElement>(*this);
  if (!element) {  // not applied: not part of the system
    for (std::size_t i = 0; i < outputNames().size(); ++i) values[i] = SimTK::NaN;
    return;
  }
  const MuscleDynamics& d = element->dynamics(s);
  const double out[] = {d.excitation,    d.activation,       d.fiberLength,       d.fiberVelocity,
                        d.pennationAngle, d.tendonLength,     d.tendonForce,       d.activeFiberForce,
                        d.passiveFiberForce, d.normalizedFiberLength, d.normalizedFiberVelocity};
  constexpr std::size_t n = sizeof(out) / sizeof(out[0]);
  for (std::size_t i = 0; i < n; ++i) values[i] = out[i];
  for (std::size_t i = 0; i < element->momentArmCoordinates.size(); ++i) values[n + i] = momentArm(s, *element->momentArmCoordinates[i]);
}

const MuscleDynamics& PathMuscle::dynamics(const SimTK::State& s) const { return elementOfMuscle(*this).dynamics(s); }
double PathMuscle::length(const SimTK::State& s) const { return elementOfMuscle(*this).path().length(s); }
double PathMuscle::lengtheningSpeed(const SimTK::State& s) const { return elementOfMuscle(*this).path().lengtheningSpeed(s); }

void PathMuscle::setActivation(SimTK::State& s, double activation) const {
  const MuscleForceElement& e = elementOfMuscle(*this);
  if (e.activationSlot() >= 0) e.setAuxiliaryStateValue(s, e.activationSlot(), activation);
}
void PathMuscle::setFiberLength(SimTK::State& s, double fiberLength) const {
  const MuscleForceElement& e = elementOfMuscle(*this);
  if (e.fiberLengthSlot() >= 0) e.setAuxiliaryStateValue(s, e.fiberLengthSlot(), fiberLength);
}
void PathMuscle::equilibrate(SimTK::State& s) const { elementOfMuscle(*this).equilibrate(s); }

void PathMuscle::addUnitGeneralizedForces(const SimTK::State& s, SimTK::Vector& tau) const {
  const MuscleForceElement& e = elementOfMuscle(*this);
  const SimTK::SimbodyMatterSubsystem& matter = dynamic_cast<const Model&>(root()).matter();
  SimTK::Vector_<SimTK::SpatialVec> bodyForces(matter.getNumBodies(), SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
  SimTK::Vector mobilityForces(s.getNU(), 0.0);
  e.path().applyTension(s, 1.0, bodyForces, mobilityForces);
  SimTK::Vector generalized;
  matter.multiplyBySystemJacobianTranspose(s, bodyForces, generalized);
  tau += generalized;
  tau += mobilityForces;
}

Actuator::ForceLine PathMuscle::forceLine(const SimTK::State& s) const {
  // Active fibre force a f_L(l_M) f_V(v_M) F_max is linear in a with l_M and v_M held; the law cannot be
  // asked at another activation instead, since an equilibrium law solves v_M so that the fibre force
  // always equals the tendon force.
  const MuscleDynamics& d = dynamics(s);
  const double perActivation = d.activation > 0 ? d.activeFiberForce / d.activation : 0.0;
  return {perActivation * d.cosPennation, d.passiveFiberForce * d.cosPennation, maxIsometricForce() * optimalFiberLength()};
}

bool PathMuscle::hasActivationDynamics() const { return elementOfMuscle(*this).law().hasActivationState(); }

double PathMuscle::activationRate(const SimTK::State&, double excitation, double activation) const {
  return elementOfMuscle(*this).law().activationRate(excitation, activation);
}

double PathMuscle::momentArm(const SimTK::State& s, const Coordinate& coordinate) const {
  const MuscleForceElement& e = elementOfMuscle(*this);
  const auto& model = dynamic_cast<const Model&>(root());
  const SimTK::SimbodyMatterSubsystem& matter = model.matter();
  // A unit tension along the path does power -dl_MT/dt = f . u, so its generalized force is -dl_MT/du.
  SimTK::Vector_<SimTK::SpatialVec> bodyForces(matter.getNumBodies(), SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
  SimTK::Vector mobilityForces(s.getNU(), 0.0);
  e.path().applyTension(s, 1.0, bodyForces, mobilityForces);
  SimTK::Vector generalized;
  matter.multiplyBySystemJacobianTranspose(s, bodyForces, generalized);
  generalized += mobilityForces;
  const CoordinateAddress a = model.buildContext().address(coordinate);
  const SimTK::UIndex u(matter.getMobilizedBody(a.mobod).getFirstUIndex(s) + a.u);
  return generalized[u];
}

}  // namespace kneesim::muscles
