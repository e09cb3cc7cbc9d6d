// Millard 2012 curves pass through the corners that OpenSim's documentation gives for their parameters.
#include <catch2/catch.hpp>

#include <cmath>

#include "MuscleTestUtils.h"
#include "muscles/ActiveForceLengthCurve.h"
#include "muscles/FiberForceLengthCurve.h"
#include "muscles/ForceVelocityCurve.h"
#include "muscles/ForceVelocityInverseCurve.h"
#include "muscles/TendonForceLengthCurve.h"

using namespace kneesim::muscles;
using kneesim::muscles::test::simpson;
using Catch::Matchers::Contains;

TEST_CASE("ActiveForceLengthPeakIsOneAtTheOptimalLength") {
  const ActiveForceLengthCurve curve;
  CHECK(curve.value(1.0) == Approx(1.0).margin(1e-12));
  CHECK(curve.derivative(1.0) == Approx(0.0).margin(1e-12));
  for (int i = 0; i <= 400; ++i) {
    const double l = 0.2 + 1.8 * i / 400.0;
    CHECK(curve.value(l) <= 1.0 + 1e-12);
  }
}

TEST_CASE("ActiveForceLengthReachesItsMinimumValueAtTheDocumentedLimbEnds") {
  const ActiveForceLengthCurveParameters p;  // documented defaults
  const ActiveForceLengthCurve curve(p);
  CHECK(curve.value(p.min_norm_active_fiber_length) == Approx(p.minimum_value).margin(1e-12));
  CHECK(curve.value(p.max_norm_active_fiber_length) == Approx(p.minimum_value).margin(1e-12));
  CHECK(curve.derivative(p.min_norm_active_fiber_length) == Approx(0.0).margin(1e-12));
  CHECK(curve.derivative(p.max_norm_active_fiber_length) == Approx(0.0).margin(1e-12));
  CHECK(curve.value(0.1) == Approx(p.minimum_value).margin(1e-12));
  CHECK(curve.value(2.5) == Approx(p.minimum_value).margin(1e-12));
  // The shallow ascending limb has its documented slope half-way along it.
  const double xs = 0.95, x1s = p.transition_norm_fiber_length + 0.5 * (xs - p.transition_norm_fiber_length);
  CHECK(curve.derivative(x1s) == Approx(p.shallow_ascending_slope).epsilon(1e-9));
}

TEST_CASE("ForceVelocityIsZeroAtMinusVmaxOneAtRestAndTheEccentricMultiplierAtVmax") {
  const ForceVelocityCurveParameters p;
  const ForceVelocityCurve curve(p);
  CHECK(curve.value(-1.0) == Approx(0.0).margin(1e-12));
  CHECK(curve.derivative(-1.0) == Approx(p.concentric_slope_at_vmax).margin(1e-12));
  CHECK(curve.value(0.0) == Approx(1.0).margin(1e-12));
  CHECK(curve.derivative(0.0) == Approx(p.isometric_slope).epsilon(1e-12));
  CHECK(curve.value(1.0) == Approx(p.max_eccentric_velocity_force_multiplier).epsilon(1e-12));
  CHECK(curve.derivative(1.0) == Approx(p.eccentric_slope_at_vmax).margin(1e-12));
  // The near-vmax corners lie on the average of their two slopes.
  CHECK(curve.value(-0.9) == Approx(0.5 * (0.25 + 0.0) * 0.1).epsilon(1e-12));
  CHECK(curve.derivative(-0.9) == Approx(p.concentric_slope_near_vmax).epsilon(1e-12));
  CHECK(curve.value(0.9) == Approx(1.4 - 0.5 * 0.15 * 0.1).epsilon(1e-12));
  CHECK(curve.derivative(0.9) == Approx(p.eccentric_slope_near_vmax).epsilon(1e-12));
  // Beyond vmax: flat at the documented defaults (slopes 0).
  CHECK(curve.value(-1.5) == Approx(0.0).margin(1e-12));
  CHECK(curve.value(2.0) == Approx(1.4).epsilon(1e-12));
}

TEST_CASE("ForceVelocityInverseGivesTheVelocityOfEachMultiplier") {
  const ForceVelocityInverseCurve inverse;
  CHECK(inverse.velocity(0.0) == Approx(-1.0).epsilon(1e-12));
  CHECK(inverse.velocity(1.0) == Approx(0.0).margin(1e-12));
  CHECK(inverse.velocity(1.4) == Approx(1.0).epsilon(1e-12));
  CHECK(inverse.derivative(1.0) == Approx(1.0 / 5.0).epsilon(1e-10));
  // Beyond the corners along the (non-zero) end slopes 0.1.
  CHECK(inverse.velocity(-0.05) == Approx(-1.5).epsilon(1e-12));
  CHECK(inverse.velocity(1.45) == Approx(1.5).epsilon(1e-12));
  for (double f = 0.02; f < 1.4; f += 0.02)
    CHECK(inverse.forwardCurve().value(inverse.velocity(f)) == Approx(f).epsilon(1e-11));
  ForceVelocityInverseCurveParameters flat;
  flat.eccentric_slope_at_vmax = 0.0;
  CHECK_THROWS_WITH(ForceVelocityInverseCurve(flat), Contains("eccentric_slope_at_vmax"));
}

TEST_CASE("FiberForceLengthPassesThroughItsDocumentedCorners") {
  const FiberForceLengthCurve curve;
  CHECK(curve.stiffnessAtLowForceInUse() == 0.2);
  CHECK(curve.stiffnessAtOneNormForceInUse() == Approx(2.0 / 0.7));
  CHECK(curve.curvinessInUse() == 0.75);
  CHECK(curve.value(1.0) == Approx(0.0).margin(1e-14));
  CHECK(curve.derivative(1.0) == Approx(0.0).margin(1e-14));
  CHECK(curve.value(0.8) == 0.0);
  CHECK(curve.value(1.7) == Approx(1.0).epsilon(1e-12));
  CHECK(curve.derivative(1.7) == Approx(2.0 / 0.7).epsilon(1e-12));
  CHECK(curve.value(1.8) == Approx(1.0 + 0.1 * 2.0 / 0.7).epsilon(1e-12));  // linear beyond
  CHECK(curve.inverse(1.0) == Approx(1.7).epsilon(1e-12));
}

TEST_CASE("TendonForceIsOneAtItsStrainAtOneNormForce") {
  const TendonForceLengthCurve curve;
  const double e0 = 0.049;
  CHECK(curve.stiffnessAtOneNormForceInUse() == Approx(1.375 / e0));
  CHECK(curve.normForceAtToeEndInUse() == Approx(2.0 / 3.0));
  CHECK(curve.curvinessInUse() == 0.5);
  CHECK(curve.value(1.0 + e0) == Approx(1.0).epsilon(1e-12));
  CHECK(curve.derivative(1.0 + e0) == Approx(1.375 / e0).epsilon(1e-12));
  CHECK(curve.inverse(1.0) == Approx(1.0 + e0).epsilon(1e-12));
  // Slack: no force, no stiffness.
  CHECK(curve.value(1.0) == Approx(0.0).margin(1e-14));
  CHECK(curve.derivative(1.0) == Approx(0.0).margin(1e-14));
  CHECK(curve.value(0.97) == 0.0);
  // The toe ends at the documented force on the linear stretch's line.
  const double xToe = (2.0 / 3.0 - 1.0) / (1.375 / e0) + 1.0 + e0;
  CHECK(curve.curve().domainEnd() == Approx(xToe).epsilon(1e-14));
  CHECK(curve.value(xToe) == Approx(2.0 / 3.0).epsilon(1e-12));
}

TEST_CASE("TendonStoredEnergyEqualsTheIntegralOfItsForce") {
  const TendonForceLengthCurve tendon;
  const FiberForceLengthCurve fiber;
  for (double l : {1.01, 1.03, 1.049, 1.08}) {
    INFO("tendon length " << l);
    CHECK(tendon.integral(l) == Approx(simpson([&](double s) { return tendon.value(s); }, 1.0, l)).epsilon(1e-10));
  }
  CHECK(tendon.integral(0.99) == 0.0);
  for (double l : {1.1, 1.5, 1.7, 2.0}) {
    INFO("fibre length " << l);
    CHECK(fiber.integral(l) == Approx(simpson([&](double s) { return fiber.value(s); }, 1.0, l)).epsilon(1e-10));
  }
}

TEST_CASE("MillardCurveParametersOutsideTheirRangeAreRejectedByName") {
  ActiveForceLengthCurveParameters a;
  a.min_norm_active_fiber_length = 0.8;
  CHECK_THROWS_WITH(ActiveForceLengthCurve(a), Contains("min_norm_active_fiber_length"));
  ForceVelocityCurveParameters v;
  v.max_eccentric_velocity_force_multiplier = 0.9;
  CHECK_THROWS_WITH(ForceVelocityCurve(v), Contains("max_eccentric_velocity_force_multiplier"));
  FiberForceLengthCurveParameters f;
  f.stiffness_at_low_force = 0.1;  // one optional without the others
  CHECK_THROWS_WITH(FiberForceLengthCurve(f), Contains("together"));
  TendonForceLengthCurveParameters t;
  t.strain_at_one_norm_force = 0.0;
  CHECK_THROWS_WITH(TendonForceLengthCurve(t), Contains("strain_at_one_norm_force"));
}
