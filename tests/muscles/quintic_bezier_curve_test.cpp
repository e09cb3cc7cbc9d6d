// Properties of the segmented quintic Bézier construction (Millard 2013) on every Millard curve: C2 at the
// joints, derivatives and integral consistent with the value, inverses that invert.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "MuscleTestUtils.h"
#include "muscles/ActiveForceLengthCurve.h"
#include "muscles/FiberForceLengthCurve.h"
#include "muscles/ForceVelocityCurve.h"
#include "muscles/ForceVelocityInverseCurve.h"
#include "muscles/QuinticBezierCurve.h"
#include "muscles/TendonForceLengthCurve.h"

using namespace kneesim::muscles;
using kneesim::muscles::test::centralDifference;
using kneesim::muscles::test::near;
using kneesim::muscles::test::simpson;

namespace {

struct NamedCurve {
  std::string name;
  QuinticBezierCurve curve;
};

std::vector<NamedCurve> millardCurves() {
  FiberForceLengthCurveParameters stiffPassive;
  stiffPassive.strain_at_one_norm_force = 0.5;
  stiffPassive.stiffness_at_low_force = 0.3;
  stiffPassive.stiffness_at_one_norm_force = 8.0;
  stiffPassive.curviness = 0.3;
  TendonForceLengthCurveParameters stiffTendon;
  stiffTendon.strain_at_one_norm_force = 0.033;
  stiffTendon.stiffness_at_one_norm_force = 60.0;
  stiffTendon.norm_force_at_toe_end = 0.4;
  stiffTendon.curviness = 0.8;
  return {{"ActiveForceLengthCurve", ActiveForceLengthCurve().curve()},
          {"ForceVelocityCurve", ForceVelocityCurve().curve()},
          {"ForceVelocityInverseCurve", ForceVelocityInverseCurve().forwardCurve()},
          {"FiberForceLengthCurve", FiberForceLengthCurve().curve()},
          {"FiberForceLengthCurve (custom)", FiberForceLengthCurve(stiffPassive).curve()},
          {"TendonForceLengthCurve", TendonForceLengthCurve().curve()},
          {"TendonForceLengthCurve (custom)", TendonForceLengthCurve(stiffTendon).curve()}};
}

}  // namespace

TEST_CASE("EachMillardCurveIsC2AtEverySegmentJoint") {
  for (const NamedCurve& c : millardCurves()) {
    INFO(c.name);
    const QuinticBezierCurve& curve = c.curve;
    REQUIRE(curve.segmentCount() >= 2);
    for (std::size_t k = 1; k < curve.segmentCount(); ++k) {
      const CurvePoint left = curve.evaluateSegment(k - 1, 1.0);
      const CurvePoint right = curve.evaluateSegment(k, 0.0);
      INFO("joint " << k);
      CHECK(near(left.value, right.value, 1e-9, 1e-12));
      CHECK(near(left.first, right.first, 1e-9, 1e-12));
      // Second derivatives: both sides are zero by construction; relative to the curve's own curvature scale.
      const double scale = std::abs(curve.evaluateSegment(k, 0.5).second) + 1.0;
      CHECK(std::abs(left.second - right.second) <= 1e-9 * scale);
    }
    // The straight extrapolations join C2 too.
    CHECK(std::abs(curve.evaluateSegment(0, 0.0).second) <=
          1e-9 * (1.0 + std::abs(curve.evaluateSegment(0, 0.5).second)));
    const std::size_t last = curve.segmentCount() - 1;
    CHECK(std::abs(curve.evaluateSegment(last, 1.0).second) <=
          1e-9 * (1.0 + std::abs(curve.evaluateSegment(last, 0.5).second)));
    const double x0 = curve.domainStart(), x1 = curve.domainEnd();
    CHECK(near(curve.value(x0 - 1e-3), curve.value(x0) - 1e-3 * curve.derivative(x0), 1e-12, 1e-14));
    CHECK(near(curve.value(x1 + 1e-3), curve.value(x1) + 1e-3 * curve.derivative(x1), 1e-12, 1e-14));
  }
}

TEST_CASE("DerivativesMatchCentralDifferencesOfTheValue") {
  for (const NamedCurve& c : millardCurves()) {
    INFO(c.name);
    const QuinticBezierCurve& curve = c.curve;
    const double x0 = curve.domainStart(), x1 = curve.domainEnd();
    for (int i = 1; i < 50; ++i) {
      const double x = x0 + (x1 - x0) * i / 50.0;
      // At a joint the second derivative is continuous but the third jumps: a central difference of the
      // first derivative there is off by O(h y'''), so joints are left to the C2 test above.
      bool atJoint = false;
      for (std::size_t k = 1; k < curve.segmentCount(); ++k)
        atJoint = atJoint || std::abs(x - curve.segmentStart(k)) < 1e-4;
      if (atJoint) continue;
      INFO("x = " << x);
      const double fd1 = centralDifference([&](double s) { return curve.value(s); }, x, 1e-6);
      const double fd2 = centralDifference([&](double s) { return curve.derivative(s); }, x, 1e-6);
      CHECK(near(curve.derivative(x), fd1, 1e-6, 1e-6));
      CHECK(near(curve.secondDerivative(x), fd2, 1e-5, 1e-4));
    }
  }
}

TEST_CASE("IntegralEqualsQuadratureOfTheValue") {
  for (const NamedCurve& c : millardCurves()) {
    INFO(c.name);
    const QuinticBezierCurve& curve = c.curve;
    const double x0 = curve.domainStart(), x1 = curve.domainEnd();
    // Across the segment joints and into the right extrapolation.
    for (double frac : {0.1, 0.37, 0.5, 0.83, 1.0, 1.2}) {
      const double x = x0 + frac * (x1 - x0);
      const double reference = simpson([&](double s) { return curve.value(s); }, x0, x);
      INFO("x = " << x);
      CHECK(near(curve.integral(x), reference, 1e-9, 1e-12));
    }
    // To the left the integral runs backwards along the left extrapolation.
    const double xl = x0 - 0.1 * (x1 - x0);
    CHECK(near(curve.integral(xl), -simpson([&](double s) { return curve.value(s); }, xl, x0), 1e-9, 1e-12));
  }
}

TEST_CASE("InverseInvertsTheMonotoneCurves") {
  for (const NamedCurve& c : millardCurves()) {
    if (c.name == "ActiveForceLengthCurve") {
      CHECK_FALSE(c.curve.isMonotone());
      CHECK_THROWS_AS(c.curve.inverse(0.5), std::logic_error);
      continue;
    }
    INFO(c.name);
    const QuinticBezierCurve& curve = c.curve;
    REQUIRE(curve.isMonotone());
    const double x0 = curve.domainStart(), x1 = curve.domainEnd();
    for (int i = 0; i <= 60; ++i) {
      const double x = x0 + (x1 - x0) * (i / 50.0);  // into the right extrapolation
      if (curve.derivative(x) < 1e-3) continue;       // flat: x is not determined by y
      INFO("x = " << x);
      CHECK(near(curve.inverse(curve.value(x)), x, 1e-10, 1e-12));
    }
  }
}

TEST_CASE("CurvinessMapsToTheControlPointFraction") {
  CHECK(scaleCurviness(0.0) == Approx(0.1));
  CHECK(scaleCurviness(1.0) == Approx(0.9));
  CHECK_THROWS_AS(scaleCurviness(1.5), std::invalid_argument);
  const BezierControlPoints p = cornerControlPoints(0.0, 0.0, 0.0, 1.0, 1.0, 2.0, 0.5);
  // Corner of y = 0 and y = 1 + 2 (x - 1): (0.5, 0).
  CHECK(p.x[1] == Approx(0.25));
  CHECK(p.x[1] == p.x[2]);
  CHECK(p.x[3] == Approx(0.75));
  CHECK(p.y[3] == Approx(0.5));
  // Slopes that would make an 'S' between the points are refused.
  CHECK_THROWS_AS(cornerControlPoints(0.0, 0.0, 5.0, 1.0, 1.0, 5.0, 0.5), std::invalid_argument);
}
