// First-order activation dynamics and fixed-width pennation, shared by both muscles.
#include <catch2/catch.hpp>

#include <cmath>

#include "MuscleTestUtils.h"
#include "muscles/FirstOrderActivation.h"
#include "muscles/FixedWidthPennation.h"

using namespace kneesim::muscles;
using kneesim::muscles::test::centralDifference;
using Catch::Matchers::Contains;

namespace {
// Optimal fibre length [m] and pennation angle [rad], OpenSim's maximum angle, Thelen's floor 0.01 l_M0.
FixedWidthPennationParameters thelenLikePennation(double optimalFiberLength, double pennationAngle) {
  FixedWidthPennationParameters p;
  p.optimal_fiber_length = optimalFiberLength;
  p.pennation_angle_at_optimal = pennationAngle;
  p.minimum_fiber_length_floor = 0.01 * optimalFiberLength;
  return p;
}
}  // namespace

TEST_CASE("ActivationRisesWithTheActivationAndFallsWithTheDeactivationTimeConstant") {
  const FirstOrderActivationParameters p = thelen2003ActivationDefaults();
  // Thelen 2003 Eq. 1: tau_a (0.5 + 1.5 a) when rising, tau_d / (0.5 + 1.5 a) when falling.
  CHECK(activationRate(p, 1.0, 0.5) == Approx(0.5 / (0.015 * 1.25)).epsilon(1e-14));
  CHECK(activationRate(p, 0.0, 0.5) == Approx((0.01 - 0.5) / (0.050 / 1.25)).epsilon(1e-14));  // u floored
  CHECK(activationRate(p, 0.3, 0.3) == 0.0);
  CHECK(activationRate(p, 2.0, 1.0) == 0.0);  // both clamped to 1
  const FirstOrderActivationParameters m = millard2012ActivationDefaults();
  CHECK(m.activation_time_constant == 0.010);
  CHECK(m.deactivation_time_constant == 0.040);

  // A step of full excitation from the floor: activation rises monotonically and never passes 1.
  double a = p.minimum_activation;
  double previous = a;
  for (int i = 0; i < 50000; ++i) {  // 0.5 s: tau -> 0.03 s near a = 1
    a += 1e-5 * activationRate(p, 1.0, a);
    REQUIRE(a >= previous);
    REQUIRE(a <= 1.0 + 1e-12);
    previous = a;
  }
  CHECK(a == Approx(1.0).margin(1e-6));

  FirstOrderActivationParameters bad = p;
  bad.deactivation_time_constant = 0.0;
  CHECK_THROWS_WITH(validateActivation(bad), Contains("deactivation_time_constant"));
}

TEST_CASE("PennationKeepsTheFibreThicknessConstant") {
  const FixedWidthPennation pennation(thelenLikePennation(0.08, 0.3));
  const double h = 0.08 * std::sin(0.3);
  CHECK(pennation.height() == Approx(h).epsilon(1e-15));
  CHECK(pennation.pennationAngle(0.08) == Approx(0.3).epsilon(1e-14));
  for (double lM : {0.05, 0.08, 0.12}) {
    INFO("fibre length " << lM);
    CHECK(lM * std::sin(pennation.pennationAngle(lM)) == Approx(h).epsilon(1e-14));
    CHECK(pennation.fiberLengthAlongTendon(lM) == Approx(lM * pennation.cosPennation(lM)).epsilon(1e-14));
    // The fibre length from the muscle-tendon and tendon lengths reproduces it.
    const double lT = 0.25, lMT = lT + pennation.fiberLengthAlongTendon(lM);
    CHECK(pennation.fiberLength(lMT, lT) == Approx(lM).epsilon(1e-14));
    CHECK(pennation.tendonLength(lMT, lM) == Approx(lT).epsilon(1e-14));
    // Velocities: the projection and the pennation angle's rate against finite differences of the geometry.
    const double vAlong = 0.3;  // d(l_MT - l_T)/dt
    const auto lengthOf = [&](double t) { return pennation.fiberLength(lMT + vAlong * t, lT); };
    const double vM = pennation.fiberVelocity(lM, vAlong);
    CHECK(vM == Approx(centralDifference(lengthOf, 0.0, 1e-7)).epsilon(1e-7));
    CHECK(pennation.pennationAngularVelocity(lM, vM) ==
          Approx(centralDifference([&](double t) { return pennation.pennationAngle(lengthOf(t)); }, 0.0, 1e-7))
              .epsilon(1e-6));
  }
}

TEST_CASE("PennationStopsTheFibreAtTheMaximumPennationAngle") {
  const FixedWidthPennationParameters p = thelenLikePennation(0.05, 0.4);
  const FixedWidthPennation pennation(p);
  const double lMin = pennation.height() / std::sin(std::acos(0.1));
  CHECK(pennation.minimumFiberLength() == Approx(lMin).epsilon(1e-14));
  CHECK(pennation.cosPennation(lMin) == Approx(0.1).epsilon(1e-12));
  // A muscle-tendon unit shorter than tendon plus minimum fibre: the fibre is held at its minimum.
  CHECK(pennation.fiberLength(0.2, 0.2) == lMin);
  CHECK(pennation.fiberLength(0.2, 0.25) == lMin);
  CHECK(pennation.cosPennation(0.5 * lMin) == Approx(0.1).epsilon(1e-12));

  // A parallel-fibred muscle keeps alpha = 0 and the floor as its minimum length.
  FixedWidthPennationParameters parallel;
  parallel.optimal_fiber_length = 0.1;
  parallel.minimum_fiber_length_floor = 0.001;
  const FixedWidthPennation straight(parallel);
  CHECK(straight.pennationAngle(0.09) == 0.0);
  CHECK(straight.fiberLength(0.3, 0.2) == Approx(0.1).epsilon(1e-15));
  CHECK(straight.minimumFiberLength() == 0.001);

  FixedWidthPennationParameters bad = p;
  bad.pennation_angle_at_optimal = 2.0 * std::atan(1.0);  // 90 deg
  CHECK_THROWS_WITH(FixedWidthPennation(bad), Contains("pennation_angle"));
  bad = p;
  bad.optimal_fiber_length = 0.0;
  CHECK_THROWS_WITH(FixedWidthPennation(bad), Contains("optimal_fiber_length"));
}
