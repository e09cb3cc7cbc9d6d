#include "muscles/Millard2012Equilibrium.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace kneesim::muscles {
namespace {

// Newton stops at |residual| below this, in units of F_max: 1e-12 leaves the 1e-6 F_max of the equilibrium
// requirement (issue 15) six orders of margin. 60 iterations: bisection alone halves a bracket 60 times, more
// than a double's 53 bits.
constexpr double kNormalizedForceTolerance = 1e-12;
constexpr int kMaxIterations = 60;

FixedWidthPennationParameters pennationOf(const Millard2012EquilibriumParameters& p,
                                          const ActiveForceLengthCurveParameters& fL) {
  // Millard's floor: the active curve is zero below min_norm_active_fiber_length (OpenSim
  // Millard2012EquilibriumMuscle::getMinimumFiberLength).
  return {p.optimal_fiber_length, p.pennation_angle_at_optimal, p.maximum_pennation_angle,
          fL.min_norm_active_fiber_length * p.optimal_fiber_length};
}

void check(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

std::optional<ForceVelocityInverseCurve> inverseIfNeeded(const Millard2012EquilibriumParameters& p,
                                                         const ActiveForceLengthCurveParameters& fL,
                                                         const ForceVelocityCurveParameters& fV) {
  if (p.fiber_damping > 0.0 || p.ignore_tendon_compliance) return std::nullopt;
  // Without damping f_V = (f_T / cos - f_PE) / (a f_L) must be finite and invertible for every state.
  check(p.minimum_activation > 0.0, "fiber_damping = 0 with an elastic tendon needs minimum_activation > 0, got " +
                                        std::to_string(p.minimum_activation));
  check(fL.minimum_value > 0.0,
        "fiber_damping = 0 with an elastic tendon needs ActiveForceLengthCurve minimum_value > 0, got " +
            std::to_string(fL.minimum_value));
  check(fV.concentric_slope_at_vmax > 0.0 && fV.eccentric_slope_at_vmax > 0.0,
        "fiber_damping = 0 with an elastic tendon needs ForceVelocityCurve concentric_slope_at_vmax and "
        "eccentric_slope_at_vmax > 0 (the curve is inverted)");
  return ForceVelocityInverseCurve({fV.concentric_slope_at_vmax, fV.concentric_slope_near_vmax, fV.isometric_slope,
                                    fV.eccentric_slope_at_vmax, fV.eccentric_slope_near_vmax,
                                    fV.max_eccentric_velocity_force_multiplier, fV.concentric_curviness,
                                    fV.eccentric_curviness});
}

const Millard2012EquilibriumParameters& checked(const Millard2012EquilibriumParameters& p) {
  check(p.max_isometric_force >= 0.0, "max_isometric_force must be >= 0 N, got " + std::to_string(p.max_isometric_force));
  check(p.tendon_slack_length > 0.0, "tendon_slack_length must be > 0 m, got " + std::to_string(p.tendon_slack_length));
  check(p.max_contraction_velocity > 0.0,
        "max_contraction_velocity must be > 0 optimal fibre lengths/s, got " + std::to_string(p.max_contraction_velocity));
  check(p.fiber_damping >= 0.0, "fiber_damping must be >= 0, got " + std::to_string(p.fiber_damping));
  check(p.minimum_activation >= 0.0 && p.minimum_activation < 1.0,
        "minimum_activation must be in [0, 1), got " + std::to_string(p.minimum_activation));
  return p;
}

}  // namespace

Millard2012Equilibrium::Millard2012Equilibrium(const Millard2012EquilibriumParameters& parameters,
                                               const ActiveForceLengthCurveParameters& activeForceLength,
                                               const ForceVelocityCurveParameters& forceVelocity,
                                               const FiberForceLengthCurveParameters& fiberForceLength,
                                               const TendonForceLengthCurveParameters& tendonForceLength)
    : p_(checked(parameters)),
      fL_(activeForceLength),
      fV_(forceVelocity),
      fPE_(fiberForceLength),
      fT_(tendonForceLength),
      fVInverse_(inverseIfNeeded(parameters, activeForceLength, forceVelocity)),
      pennation_(pennationOf(parameters, activeForceLength)),
      tendonIntegralAtSlack_(fT_.integral(1.0)) {}

double Millard2012Equilibrium::clampActivation(double a) const { return std::clamp(a, p_.minimum_activation, 1.0); }

void Millard2012Equilibrium::lengths(MillardEvaluation& e, double fiberLength, double pathLength) const {
  e.fiberLength = std::max(fiberLength, pennation_.minimumFiberLength());
  e.normFiberLength = e.fiberLength / p_.optimal_fiber_length;
  e.pennationAngle = pennation_.pennationAngle(e.fiberLength);
  e.cosPennation = pennation_.cosPennation(e.fiberLength);
  e.tendonLength = pennation_.tendonLength(pathLength, e.fiberLength);
  e.normTendonLength = e.tendonLength / p_.tendon_slack_length;
  e.activeForceLengthMultiplier = fL_.value(e.normFiberLength);
}

void Millard2012Equilibrium::forces(MillardEvaluation& e, double forceVelocity, double passive) const {
  const double fMax = p_.max_isometric_force;
  e.forceVelocityMultiplier = forceVelocity;
  e.activeFiberForce = fMax * e.activation * e.activeForceLengthMultiplier * e.forceVelocityMultiplier;
  e.passiveFiberForce = fMax * passive;
  e.dampingForce = fMax * p_.fiber_damping * e.normFiberVelocity;
  e.fiberForce = e.activeFiberForce + e.passiveFiberForce + e.dampingForce;
}

MillardEvaluation Millard2012Equilibrium::evaluate(double activation, double fiberLength, double pathLength,
                                                   double pathSpeed) const {
  MillardEvaluation e;
  e.activation = clampActivation(activation);
  lengths(e, fiberLength, pathLength);
  const double fT = fT_.value(e.normTendonLength);
  const double fPE = fPE_.value(e.normFiberLength);
  const double aFL = e.activation * e.activeForceLengthMultiplier;
  // The force the fibre must carry, along the fibre: f_T / cos(alpha) (cos >= 0.1 by the l_min guard).
  const double target = fT / e.cosPennation;
  double v = 0.0;
  double fVAtV = 1.0;  // f_V(v), kept from the solve's last evaluation
  if (fVInverse_) {
    fVAtV = (target - fPE) / aFL;  // the inverse is built from fV_'s own parameters: the same curve
    v = fVInverse_->velocity(fVAtV);
  } else {
    // g(v) = a f_L f_V(v) + f_PE + beta v - target, increasing (g' >= beta > 0): Newton from the root of g's tangent
    // at rest (f_V(0) = 1, f_V'(0) = isometric_slope), kept inside [-1, 1] there and inside the bracket that the
    // signs of g have shown; bisection when a step leaves it.
    const double beta = p_.fiber_damping;
    v = std::clamp((target - aFL - fPE) / (aFL * fV_.parameters().isometric_slope + beta), -1.0, 1.0);
    double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
    for (int k = 0; k < kMaxIterations; ++k) {
      const CurvePoint fV = fV_.curve().evaluate(v);
      fVAtV = fV.value;
      const double g = aFL * fV.value + fPE + beta * v - target;
      e.iterations = k + 1;
      if (std::abs(g) <= kNormalizedForceTolerance) break;
      (g < 0.0 ? lo : hi) = v;
      double next = v - g / (aFL * fV.first + beta);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      if (next == v) break;
      v = next;
    }
  }
  // At l_min a shortening fibre is held (OpenSim's clamped fibre state).
  e.clamped = e.fiberLength <= pennation_.minimumFiberLength() && v < 0.0;
  if (e.clamped) v = 0.0, fVAtV = 1.0;  // f_V(0) = 1: the curve passes (0, 1)
  e.normFiberVelocity = v;
  e.fiberVelocity = v * p_.max_contraction_velocity * p_.optimal_fiber_length;
  e.tendonVelocity = pathSpeed - e.fiberVelocity / e.cosPennation;
  forces(e, fVAtV, fPE);
  e.tendonForce = p_.max_isometric_force * fT;
  return e;
}

MillardEvaluation Millard2012Equilibrium::evaluateRigidTendon(double activation, double pathLength,
                                                              double pathSpeed) const {
  MillardEvaluation e;
  e.activation = clampActivation(activation);
  lengths(e, pennation_.fiberLengthRigidTendon(pathLength, p_.tendon_slack_length), pathLength);
  e.tendonLength = p_.tendon_slack_length;  // rigid: l_M cos(alpha) takes all of the path's change
  e.normTendonLength = 1.0;
  double vM = pennation_.fiberVelocity(e.fiberLength, pathSpeed);
  e.clamped = e.fiberLength <= pennation_.minimumFiberLength() && vM < 0.0;
  if (e.clamped) vM = 0.0;
  e.fiberVelocity = vM;
  e.normFiberVelocity = vM / (p_.max_contraction_velocity * p_.optimal_fiber_length);
  forces(e, fV_.value(e.normFiberVelocity), fPE_.value(e.normFiberLength));
  e.tendonForce = e.fiberForce * e.cosPennation;
  return e;
}

double Millard2012Equilibrium::equilibriumFiberLength(double activation, double pathLength, double pathSpeed,
                                                      double* residual) const {
  const double a = clampActivation(activation);
  const double lM0 = p_.optimal_fiber_length, lTs = p_.tendon_slack_length, beta = p_.fiber_damping;
  const double h = pennation_.height();
  const double vScale = 1.0 / (p_.max_contraction_velocity * lM0);
  // r(l_M) in units of F_max, and dr/dl_M (the velocity estimate held fixed).
  auto r = [&](double lM, double* slope) {
    MillardEvaluation e;
    e.activation = a;
    lengths(e, lM, pathLength);
    const CurvePoint fL = fL_.curve().evaluate(e.normFiberLength);
    const CurvePoint fPE = fPE_.curve().evaluate(e.normFiberLength);
    const CurvePoint fT = fT_.curve().evaluate(e.normTendonLength);
    double v = 0.0;
    if (pathSpeed != 0.0) {
      // The series springs' split of the path speed, stiffnesses per F_max: the fibre's at rest (f_V = 1).
      const double c = e.cosPennation;
      const double kT = fT.first / lTs;
      const double kM = std::max(0.0, (a * fL.first + fPE.first) / lM0) * c * c;
      const double share = kT + kM > 0.0 ? kT / (kT + kM) : 1.0;
      v = c * pathSpeed * share * vScale;
    }
    const CurvePoint fV = fV_.curve().evaluate(v);
    const double fibre = a * fL.value * fV.value + fPE.value + beta * v;
    if (slope) {
      const double c = e.cosPennation, l = e.fiberLength;
      const double dFibre = (a * fL.first * fV.value + fPE.first) / lM0;
      const double dCos = c > 0.0 ? h * h / (l * l * l * c) : 0.0;
      *slope = dFibre * c + fibre * dCos + fT.first / (c * lTs);
    }
    return fibre * e.cosPennation - fT.value;
  };
  const double lMin = pennation_.minimumFiberLength();
  // The longest fibre: the tendon at its slack length (any longer and the tendon carries nothing).
  const double alongAtSlack = pathLength - lTs;
  double lo = lMin, hi = alongAtSlack > 0.0 ? std::max(lMin, std::hypot(h, alongAtSlack)) : lMin;
  double x = lo;
  double value = r(lo, nullptr);
  if (hi > lo && value < 0.0) {
    const double atHi = r(hi, nullptr);
    if (atHi <= 0.0) {
      x = hi;  // the fibre pulls less than a slack tendon: only with a shortening damping estimate
      value = atHi;
    } else {
      // Bracket [lo, hi] with r(lo) < 0 < r(hi). Start at the optimal length when inside, else mid-bracket.
      x = (lM0 > lo && lM0 < hi) ? lM0 : 0.5 * (lo + hi);
      for (int k = 0; k < kMaxIterations; ++k) {
        double slope = 0.0;
        value = r(x, &slope);
        if (std::abs(value) <= kNormalizedForceTolerance) break;
        (value < 0.0 ? lo : hi) = x;
        double next = slope > 0.0 ? x - value / slope : 0.5 * (lo + hi);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        if (next == x) break;
        x = next;
      }
    }
  }
  if (residual) *residual = value * p_.max_isometric_force;
  return x;
}

double Millard2012Equilibrium::tendonPotentialEnergy(double tendonLength) const {
  if (p_.ignore_tendon_compliance) return 0.0;
  const double x = tendonLength / p_.tendon_slack_length;
  if (x <= 1.0) return 0.0;
  return p_.max_isometric_force * p_.tendon_slack_length * (fT_.integral(x) - tendonIntegralAtSlack_);
}

double Millard2012Equilibrium::fiberPotentialEnergy(double fiberLength) const {
  const double x = fiberLength / p_.optimal_fiber_length;
  const double x0 = fPE_.curve().domainStart();
  if (x <= x0) return 0.0;
  return p_.max_isometric_force * p_.optimal_fiber_length * fPE_.integral(x);  // int from x0: 0 at x0
}

}  // namespace kneesim::muscles
