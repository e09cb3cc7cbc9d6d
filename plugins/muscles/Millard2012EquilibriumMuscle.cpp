#include "Millard2012EquilibriumMuscle.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kneesim::muscles {
namespace {

// Each curve's parameters: its object's, or (absent) the documented defaults.
template <class Parameters, class Object>
Parameters curveParameters(const ObjectProperty<Object>& curve) {
  return curve ? curve.get()->parameters() : Parameters{};
}

}  // namespace

Millard2012EquilibriumParameters Millard2012EquilibriumMuscle::equilibriumParameters() const {
  Millard2012EquilibriumParameters p;
  p.max_isometric_force = maxIsometricForce();
  p.optimal_fiber_length = optimalFiberLength();
  p.tendon_slack_length = tendonSlackLength();
  p.pennation_angle_at_optimal = pennationAngleAtOptimal();
  p.max_contraction_velocity = maxContractionVelocity();
  p.fiber_damping = fiberDamping();
  p.maximum_pennation_angle = maximumPennationAngle();
  p.minimum_activation = minimumActivation();
  p.ignore_tendon_compliance = ignoreTendonCompliance();
  return p;
}

FirstOrderActivationParameters Millard2012EquilibriumMuscle::activationParameters() const {
  return {activationTimeConstant(), deactivationTimeConstant(), minimumActivation()};
}

ActiveForceLengthCurveParameters Millard2012EquilibriumMuscle::activeForceLengthParameters() const {
  return curveParameters<ActiveForceLengthCurveParameters>(activeForceLengthCurve);
}
ForceVelocityCurveParameters Millard2012EquilibriumMuscle::forceVelocityParameters() const {
  return curveParameters<ForceVelocityCurveParameters>(forceVelocityCurve);
}
FiberForceLengthCurveParameters Millard2012EquilibriumMuscle::fiberForceLengthParameters() const {
  return curveParameters<FiberForceLengthCurveParameters>(fiberForceLengthCurve);
}
TendonForceLengthCurveParameters Millard2012EquilibriumMuscle::tendonForceLengthParameters() const {
  return curveParameters<TendonForceLengthCurveParameters>(tendonForceLengthCurve);
}

void Millard2012EquilibriumMuscle::validate(DiagnosticList& out) const {
  const std::size_t before = out.count(Severity::Error);
  PathMuscle::validate(out);
  const auto positive = [&](const Property<double>& p, const char* fix) { requirePositive(p, fix, out); };
  positive(activationTimeConstant, "give it in seconds; OpenSim Millard's default is 0.010");
  positive(deactivationTimeConstant, "give it in seconds; OpenSim Millard's default is 0.040");
  if (!(fiberDamping() >= 0) || !std::isfinite(fiberDamping()))
    out.error(locationOf(fiberDamping), describe() + ": fiber_damping must be >= 0, got " + fiberDamping.text(),
              "OpenSim's default is 0.1; 0 turns damping off (then the force-velocity curve is inverted)");
  validateActivationFloorAndPennationLimit(minimumActivation, maximumPennationAngle, out);
  if (out.count(Severity::Error) > before) return;
  // The whole muscle once: what only the combination rules out (no damping needs an invertible force-velocity
  // curve, a positive active floor and minimum activation). The curves' own checks ran on their objects.
  try {
    makeLaw();
  } catch (const std::invalid_argument& e) {
    out.error(locationOf(fiberDamping), describe() + ": " + e.what(),
              "give fiber_damping > 0 (OpenSim's default 0.1), or the values it names");
  }
}

std::unique_ptr<MuscleLaw> Millard2012EquilibriumMuscle::makeLaw() const {
  return std::make_unique<Millard2012Law>(
      Millard2012Equilibrium(equilibriumParameters(), activeForceLengthParameters(), forceVelocityParameters(),
                             fiberForceLengthParameters(), tendonForceLengthParameters()),
      activationParameters(), !ignoreActivationDynamics());
}

Millard2012Law::Millard2012Law(Millard2012Equilibrium equations, const FirstOrderActivationParameters& activation,
                               bool activationDynamics)
    : equations_(std::move(equations)), activation_(activation), activationDynamics_(activationDynamics) {
  validateActivation(activation_);
}

MillardEvaluation Millard2012Law::evaluation(const MuscleInputs& in) const {
  const double a = activationDynamics_ ? in.activation : in.excitation;
  return equations_.evaluateAny(a, in.fiberLength, in.muscleTendonLength, in.muscleTendonSpeed);
}

double Millard2012Law::activationRate(double excitation, double activation) const {
  return activationDynamics_ ? muscles::activationRate(activation_, excitation, activation) : 0.0;
}

void Millard2012Law::evaluate(const MuscleInputs& in, MuscleDynamics& d) const {
  const MillardEvaluation e = evaluation(in);
  d.excitation = in.excitation;
  d.activation = activationDynamics_ ? in.activation : e.activation;  // without dynamics: max(u, a_min), at most 1
  d.activationRate = activationRate(in.excitation, in.activation);
  d.fiberLength = e.fiberLength;
  d.fiberVelocity = e.fiberVelocity;
  d.normalizedFiberLength = e.normFiberLength;
  d.normalizedFiberVelocity = e.normFiberVelocity;
  d.pennationAngle = e.pennationAngle;
  d.cosPennation = e.cosPennation;
  d.tendonLength = e.tendonLength;
  d.tendonStrain = e.normTendonLength - 1.0;
  d.activeFiberForce = e.activeFiberForce;
  d.passiveFiberForce = e.passiveFiberForce + e.dampingForce;  // PathMuscle: the damping is passive
  d.fiberForce = e.fiberForce;
  d.tendonForce = e.tendonForce;
  d.fiberPotentialEnergy = equations_.fiberPotentialEnergy(e.fiberLength);
  d.tendonPotentialEnergy = equations_.tendonPotentialEnergy(e.tendonLength);
}

double Millard2012Law::equilibriumFiberLength(const MuscleInputs& in) const {
  const double a = activationDynamics_ ? in.activation : in.excitation;
  return equations_.equilibriumFiberLength(a, in.muscleTendonLength, in.muscleTendonSpeed);
}

}  // namespace kneesim::muscles
