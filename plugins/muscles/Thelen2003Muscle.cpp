#include "Thelen2003Muscle.h"

#include "BracketedRoot.h"

#include <algorithm>
#include <cmath>

namespace kneesim::muscles {

namespace {

// OpenSim Thelen2003Muscle: the fibre is never shorter than 1 % of its optimal length.
constexpr double kMinimumFiberLengthFraction = 0.01;
// Equilibrium solve: residual below 1e-10 F_max (the tests ask 1e-6 F_max), or a bracket of 1e-15 m.
constexpr double kEquilibriumForceTolerance = 1e-10;
constexpr double kEquilibriumLengthTolerance = 1e-15;

}  // namespace

Thelen2003CurveParameters Thelen2003Muscle::curveParameters() const {
  return {FmaxTendonStrain(), FmaxMuscleStrain(), KshapeActive(), KshapePassive(), Af(), Flen(), fvLinearExtrapThreshold()};
}
FirstOrderActivationParameters Thelen2003Muscle::activationParameters() const {
  return {activationTimeConstant(), deactivationTimeConstant(), minimumActivation()};
}
FixedWidthPennationParameters Thelen2003Muscle::pennationParameters() const {
  return {optimalFiberLength(), pennationAngleAtOptimal(), maximumPennationAngle(), kMinimumFiberLengthFraction * optimalFiberLength()};
}

void Thelen2003Muscle::validate(DiagnosticList& out) const {
  PathMuscle::validate(out);
  const auto positive = [&](const Property<double>& p, const char* fix) { requirePositive(p, fix, out); };
  positive(activationTimeConstant, "give it in seconds; OpenSim's default is 0.015");
  positive(deactivationTimeConstant, "give it in seconds; OpenSim's default is 0.050");
  positive(FmaxTendonStrain, "the tendon strain at max isometric force; OpenSim's default is 0.04 (Thelen 2003: 0.033)");
  positive(FmaxMuscleStrain, "the passive fibre strain at max isometric force; OpenSim's default is 0.6");
  positive(KshapeActive, "OpenSim's default is 0.45");
  positive(KshapePassive, "OpenSim's default is 5");
  positive(Af, "OpenSim's default is 0.25");
  if (!(Flen() > 1) || !std::isfinite(Flen()))
    out.error(locationOf(Flen), describe() + ": Flen must be > 1, got " + Flen.text(),
              "the lengthening force limit is above the isometric force; OpenSim's default is 1.4 (Thelen 2003: 1.8)");
  if (!(fvLinearExtrapThreshold() < 1 && fvLinearExtrapThreshold() * Flen() > 1))
    out.error(locationOf(fvLinearExtrapThreshold),
              describe() + ": fv_linear_extrap_threshold must be in (1/Flen, 1), got " + fvLinearExtrapThreshold.text(),
              "OpenSim's default is 0.95");
  validateActivationFloorAndPennationLimit(minimumActivation, maximumPennationAngle, out);
}

std::unique_ptr<MuscleLaw> Thelen2003Muscle::makeLaw() const {
  return std::make_unique<Thelen2003Law>(parameters(), curveParameters(), activationParameters(), pennationParameters(),
                                         ignoreTendonCompliance(), !ignoreActivationDynamics());
}

Thelen2003Law::Thelen2003Law(const MuscleParameters& muscle, const Thelen2003CurveParameters& curves,
                             const FirstOrderActivationParameters& activation, const FixedWidthPennationParameters& pennation,
                             bool rigidTendon, bool activationDynamics)
    : p_(muscle), curves_(curves), activation_(activation), pennation_(pennation), rigidTendon_(rigidTendon),
      activationDynamics_(activationDynamics) {
  validateActivation(activation_);
}

double Thelen2003Law::activationRate(double excitation, double activation) const {
  return activationDynamics_ ? muscles::activationRate(activation_, excitation, activation) : 0.0;
}

void Thelen2003Law::evaluate(const MuscleInputs& in, MuscleDynamics& d) const {
  const double Fmax = p_.maxIsometricForce, lM0 = p_.optimalFiberLength, lTs = p_.tendonSlackLength;
  const double vMax = p_.maxContractionVelocity * lM0;  // [m/s]
  const double aMin = activation_.minimum_activation;

  // Activation: the state (its rate from Eq. 1), or the excitation itself.
  d.excitation = in.excitation;
  d.activation = activationDynamics_ ? in.activation : std::clamp(in.excitation, aMin, 1.0);
  d.activationRate = activationRate(in.excitation, in.activation);
  const double a = std::clamp(d.activation, aMin, 1.0);

  // Fibre geometry.
  const double lMin = pennation_.minimumFiberLength();
  const double lM = rigidTendon_ ? pennation_.fiberLengthRigidTendon(in.muscleTendonLength, lTs) : std::max(in.fiberLength, lMin);
  const double cosA = pennation_.cosPennation(lM);
  const double lN = lM / lM0;
  const double fL = curves_.activeForceLength(lN);
  d.fiberLength = lM;
  d.normalizedFiberLength = lN;
  d.pennationAngle = pennation_.pennationAngle(lM);
  d.cosPennation = cosA;
  d.passiveFiberForce = Fmax * curves_.passiveForceLength(lN);

  if (rigidTendon_) {
    // The fibre takes all of the path's speed; its force follows from the force-velocity curve.
    d.tendonLength = lTs;
    d.fiberVelocity = pennation_.fiberVelocity(lM, in.muscleTendonSpeed);
    d.normalizedFiberVelocity = d.fiberVelocity / vMax;
    d.activeFiberForce = a * fL * curves_.forceVelocity(a, d.normalizedFiberVelocity) * Fmax;
    d.fiberForce = d.activeFiberForce + d.passiveFiberForce;
    d.tendonForce = d.fiberForce * cosA;
  } else {
    // The tendon's force sets the fibre's; the fibre velocity is what the force-velocity curve asks for it.
    d.tendonLength = in.muscleTendonLength - lM * cosA;
    d.tendonForce = Fmax * curves_.tendonForceLength(d.tendonLength / lTs);
    d.fiberForce = d.tendonForce / cosA;
    d.activeFiberForce = d.fiberForce - d.passiveFiberForce;
    const double isometric = a * fL * Fmax;  // 0 only for F_max = 0: no force, and the fibre at rest
    const double fV = isometric > 0 ? d.activeFiberForce / isometric : 1.0;
    d.normalizedFiberVelocity = curves_.fiberVelocity(a, fV);
    if (in.fiberLength <= lMin && d.normalizedFiberVelocity < 0) d.normalizedFiberVelocity = 0;  // held at l_min
    d.fiberVelocity = d.normalizedFiberVelocity * vMax;
  }
  d.tendonStrain = (d.tendonLength - lTs) / lTs;
  d.fiberPotentialEnergy = Fmax * lM0 * curves_.passiveEnergy(lN);
  d.tendonPotentialEnergy = rigidTendon_ ? 0.0 : Fmax * lTs * curves_.tendonEnergy(d.tendonLength / lTs);
}

double Thelen2003Law::equilibriumResidual(const MuscleInputs& in, double lM) const {
  const double Fmax = p_.maxIsometricForce, lM0 = p_.optimalFiberLength, lTs = p_.tendonSlackLength;
  const double a = std::clamp(activationDynamics_ ? in.activation : in.excitation, activation_.minimum_activation, 1.0);
  const double cosA = pennation_.cosPennation(lM);
  const double lN = lM / lM0, lTN = (in.muscleTendonLength - lM * cosA) / lTs;
  const double fL = curves_.activeForceLength(lN), fPE = curves_.passiveForceLength(lN);
  // OpenSim's split of the path speed between tendon and fibre, springs in series.
  const double kT = Fmax / lTs * curves_.tendonForceLengthDerivative(lTN);
  const double kM = Fmax / lM0 * (a * curves_.activeForceLengthDerivative(lN) + curves_.passiveForceLengthDerivative(lN)) * cosA * cosA;
  const double alongTendon = (kT + kM > 0) ? in.muscleTendonSpeed * kT / (kT + kM) : in.muscleTendonSpeed;
  const double vN = pennation_.fiberVelocity(lM, alongTendon) / (p_.maxContractionVelocity * lM0);
  const double fV = curves_.forceVelocity(a, vN);
  return Fmax * curves_.tendonForceLength(lTN) - (a * fL * fV + fPE) * Fmax * cosA;
}

double Thelen2003Law::equilibriumFiberLength(const MuscleInputs& in) const {
  // Residual > 0 at the shortest fibre (tendon stretched), <= 0 where the tendon is just slack.
  const double lo = pennation_.minimumFiberLength();
  const double hi = std::max(lo, pennation_.fiberLength(in.muscleTendonLength, p_.tendonSlackLength));
  const auto r = [&](double l) { return equilibriumResidual(in, l); };
  if (!(hi > lo) || r(lo) <= 0) return lo;  // the tendon is slack even with the shortest fibre: no tension possible
  return bracketedRoot(r, lo, hi, kEquilibriumForceTolerance * p_.maxIsometricForce, kEquilibriumLengthTolerance).x;
}

}  // namespace kneesim::muscles
