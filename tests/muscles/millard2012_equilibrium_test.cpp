// Millard 2012's equilibrium muscle equations (components/muscles/Millard2012Equilibrium): the fibre velocity
// solve, damping, the rigid tendon, the minimum fibre length, stored energy, equilibrium at rest.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "MuscleTestUtils.h"
#include "muscles/Millard2012Equilibrium.h"

using namespace kneesim::muscles;
using kneesim::muscles::test::simpson;

namespace {

// A vastus-like muscle: DM.osim's vasint_r numbers (F_max 1294 N, l_M0 0.0993 m, l_Ts 0.1407 m, 3 deg pennation
// rounded up to 0.3 rad so that pennation matters), OpenSim's other defaults.
Millard2012EquilibriumParameters vastusLike() {
  Millard2012EquilibriumParameters p;
  p.max_isometric_force = 1294.0;
  p.optimal_fiber_length = 0.0993;
  p.tendon_slack_length = 0.1407;
  p.pennation_angle_at_optimal = 0.3;
  return p;
}

Millard2012Equilibrium muscle(const Millard2012EquilibriumParameters& p, double activeMinimum = 0.1) {
  ActiveForceLengthCurveParameters fL;
  fL.minimum_value = activeMinimum;
  ForceVelocityCurveParameters fV;
  if (p.fiber_damping == 0.0) fV.concentric_slope_at_vmax = fV.eccentric_slope_at_vmax = 0.1;  // invertible
  return Millard2012Equilibrium(p, fL, fV, {}, {});
}

// Path lengths [m] spanning a slack tendon to a tendon strained past e0 = 4.9 % with the fibre long.
std::vector<double> pathLengths(const Millard2012EquilibriumParameters& p) {
  std::vector<double> out;
  for (double s = 0.7; s <= 1.6; s += 0.05) out.push_back(p.tendon_slack_length + s * p.optimal_fiber_length);
  return out;
}

}  // namespace

TEST_CASE("TheDampedVelocitySolveBalancesFibreAndTendon") {
  // For any state with an unclamped fibre, the solved v~ makes f_M cos(alpha) = f_T: tolerance 1e-9 F_max
  // (the solve stops at 1e-12 F_max).
  const auto p = vastusLike();
  const auto m = muscle(p);
  int unclamped = 0;
  for (double a : {0.01, 0.2, 1.0})
    for (double lMT : pathLengths(p))
      for (double lM = 0.5 * p.optimal_fiber_length; lM < 1.6 * p.optimal_fiber_length; lM += 0.01) {
        const MillardEvaluation e = m.evaluate(a, lM, lMT, 0.0);
        if (e.clamped) continue;
        ++unclamped;
        CHECK(std::abs(e.fiberForce * e.cosPennation - e.tendonForce) <= 1e-9 * p.max_isometric_force);
        CHECK(e.iterations < 60);
      }
  CHECK(unclamped > 100);
}

TEST_CASE("FibreDampingDissipates") {
  // The damping force F_max beta v~ opposes the fibre's motion: its power -F_D v_M is never positive.
  const auto p = vastusLike();
  const auto m = muscle(p);
  int moving = 0;
  for (double a : {0.01, 0.5, 1.0})
    for (double lMT : pathLengths(p))
      for (double lM = 0.5 * p.optimal_fiber_length; lM < 1.6 * p.optimal_fiber_length; lM += 0.01) {
        const MillardEvaluation e = m.evaluate(a, lM, lMT, 0.0);
        CHECK(-e.dampingForce * e.fiberVelocity <= 0.0);
        if (std::abs(e.fiberVelocity) > 1e-6) ++moving;
      }
  CHECK(moving > 100);  // the check saw the fibre move both ways, not only at rest
}

TEST_CASE("WithoutDampingTheInverseForceVelocityCurveGivesTheEquilibriumVelocity") {
  // beta = 0: v~ = f_V^-1((f_T / cos - f_PE) / (a f_L)); f_M cos(alpha) = f_T to 1e-9 F_max (the inverse curve's
  // Newton on u converges to round-off).
  auto p = vastusLike();
  p.fiber_damping = 0.0;
  const auto m = muscle(p);
  for (double lMT : pathLengths(p))
    for (double lM = 0.6 * p.optimal_fiber_length; lM < 1.5 * p.optimal_fiber_length; lM += 0.02) {
      const MillardEvaluation e = m.evaluate(0.3, lM, lMT, 0.0);
      if (e.clamped) continue;
      CHECK(e.dampingForce == 0.0);
      CHECK(std::abs(e.fiberForce * e.cosPennation - e.tendonForce) <= 1e-9 * p.max_isometric_force);
    }
}

TEST_CASE("WithoutDampingTheActiveFloorAndMinimumActivationMustBePositive") {
  auto p = vastusLike();
  p.fiber_damping = 0.0;
  CHECK_THROWS_WITH(muscle(p, 0.0), Catch::Contains("minimum_value > 0"));
  p.minimum_activation = 0.0;
  CHECK_THROWS_WITH(muscle(p), Catch::Contains("minimum_activation > 0"));
}

TEST_CASE("ARigidTendonStaysAtItsSlackLengthAndTheFibreFollowsThePath") {
  auto p = vastusLike();
  p.ignore_tendon_compliance = true;
  const auto m = muscle(p);
  for (double lMT : pathLengths(p)) {
    const double vMT = -0.3;  // [m/s] shortening
    const MillardEvaluation e = m.evaluateRigidTendon(0.5, lMT, vMT);
    CHECK(e.tendonLength == p.tendon_slack_length);
    // l_M cos(alpha) = l_MT - l_Ts to round-off (1e-15 m relative), v_M = cos(alpha) v_MT.
    CHECK(e.fiberLength * e.cosPennation == Approx(lMT - p.tendon_slack_length).epsilon(1e-12));
    CHECK(e.fiberVelocity == Approx(e.cosPennation * vMT).epsilon(1e-12));
    CHECK(e.tendonForce == Approx(e.fiberForce * e.cosPennation).epsilon(1e-14));
  }
}

TEST_CASE("ARigidUndampedMuscleHeldIsometricMakesNoPower") {
  // Rigid tendon, beta = 0, path held (v_MT = 0): no fibre velocity, so no fibre, damping or path power. Moving,
  // the power at the path (tension x lengthening speed) is exactly the fibre's (F_M v_M): pennation makes none.
  auto p = vastusLike();
  p.ignore_tendon_compliance = true;
  p.fiber_damping = 0.0;
  const auto m = muscle(p);
  for (double lMT : pathLengths(p)) {
    const MillardEvaluation held = m.evaluateRigidTendon(1.0, lMT, 0.0);
    CHECK(held.fiberVelocity == 0.0);
    CHECK(held.fiberForce * held.fiberVelocity == 0.0);
    CHECK(held.tendonForce * 0.0 == 0.0);
    CHECK(held.tendonForce > 0.0);  // it pulls: the zero power is not a zero force
    const MillardEvaluation moving = m.evaluateRigidTendon(1.0, lMT, 0.2);
    CHECK(moving.tendonForce * 0.2 == Approx(moving.fiberForce * moving.fiberVelocity).epsilon(1e-12));
  }
}

TEST_CASE("MillardTendonAndFibreStoredEnergiesAreTheIntegralsOfTheirForces") {
  // E_T(l_T) = int_{l_Ts}^{l_T} F_T dl against composite Simpson of the tendon force (20000 intervals: error
  // ~1e-13 relative for this smooth integrand); tolerance 1e-9 relative. Likewise the parallel element.
  const auto p = vastusLike();
  const auto m = muscle(p);
  const auto tendonForce = [&](double lT) {
    return p.max_isometric_force * m.tendonForceLengthCurve().value(lT / p.tendon_slack_length);
  };
  for (double strain : {0.01, 0.03, 0.049, 0.08}) {
    const double lT = p.tendon_slack_length * (1 + strain);
    CHECK(m.tendonPotentialEnergy(lT) == Approx(simpson(tendonForce, p.tendon_slack_length, lT)).epsilon(1e-9));
  }
  CHECK(m.tendonPotentialEnergy(0.9 * p.tendon_slack_length) == 0.0);  // slack
  const auto fibreForce = [&](double lM) {
    return p.max_isometric_force * m.fiberForceLengthCurve().value(lM / p.optimal_fiber_length);
  };
  for (double stretch : {1.1, 1.4, 1.7, 2.0}) {
    const double lM = p.optimal_fiber_length * stretch;
    CHECK(m.fiberPotentialEnergy(lM) == Approx(simpson(fibreForce, p.optimal_fiber_length, lM)).epsilon(1e-9));
  }
}

TEST_CASE("EquilibriumAtRestBalancesFibreAndTendonWithoutFibreMotion") {
  // At rest (v_MT = 0) the equilibrium fibre length makes (a f_L + f_PE) cos(alpha) = f_T to 1e-6 F_max (issue 15),
  // so the damped solve from there finds the fibre still: |v~| beta <= 1e-6.
  const auto p = vastusLike();
  const auto m = muscle(p, 0.0);  // the real models' minimum_value 0
  for (double a : {0.01, 0.05, 0.5, 1.0})
    for (double lMT : pathLengths(p)) {
      double residual = 1.0;
      const double lM = m.equilibriumFiberLength(a, lMT, 0.0, &residual);
      const MillardEvaluation e = m.evaluate(a, lM, lMT, 0.0);
      if (lM > m.minimumFiberLength()) {
        CHECK(std::abs(residual) <= 1e-6 * p.max_isometric_force);
        CHECK(std::abs(e.normFiberVelocity) * p.fiber_damping <= 1e-6);
        CHECK(std::abs(e.fiberForce * e.cosPennation - e.tendonForce) <= 1e-6 * p.max_isometric_force);
      } else {
        CHECK(e.tendonForce <= e.fiberForce * e.cosPennation + 1e-6 * p.max_isometric_force);  // held at l_min
      }
    }
}

TEST_CASE("TheFibreIsNeverShorterThanTheActiveCurveOrMaximumPennationAllows") {
  // l_min = max(min_norm_active_fiber_length l_M0, h / sin(maximum_pennation_angle)).
  auto p = vastusLike();
  const auto m = muscle(p);
  CHECK(m.minimumFiberLength() == Approx(0.4441 * p.optimal_fiber_length).epsilon(1e-14));
  p.pennation_angle_at_optimal = 1.2;  // h = 0.932 l_M0 > 0.4441 l_M0 sin(84.3 deg)
  const auto pennate = muscle(p);
  const double h = p.optimal_fiber_length * std::sin(1.2);
  CHECK(pennate.minimumFiberLength() == Approx(h / std::sin(std::acos(0.1))).epsilon(1e-12));
  // Asked for less, and pulled short by a slack path: held at l_min, not moving shorter.
  const MillardEvaluation e = pennate.evaluate(1.0, 0.5 * h, p.tendon_slack_length + 0.05 * p.optimal_fiber_length, 0.0);
  CHECK(e.fiberLength == pennate.minimumFiberLength());
  CHECK(e.cosPennation >= 0.1 - 1e-15);
  CHECK(e.clamped);
  CHECK(e.fiberVelocity == 0.0);
}
