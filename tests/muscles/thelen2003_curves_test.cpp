// Thelen 2003 curves against the paper's closed forms and OpenSim's documented variant.
#include <catch2/catch.hpp>

#include <cmath>

#include "MuscleTestUtils.h"
#include "muscles/Thelen2003Curves.h"

using namespace kneesim::muscles;
using kneesim::muscles::test::centralDifference;
using kneesim::muscles::test::simpson;
using Catch::Matchers::Contains;

TEST_CASE("ThelenTendonStrainAtOneMaxIsometricForceEqualsFmaxTendonStrain") {
  for (double e0 : {0.033, 0.04, 0.1}) {
    Thelen2003CurveParameters p;
    p.FmaxTendonStrain = e0;
    const Thelen2003Curves curves(p);
    INFO("FmaxTendonStrain " << e0);
    CHECK(curves.tendonForceLength(1.0 + e0) == Approx(1.0).epsilon(1e-13));
    // The exact toe constants round to the paper's 0.609 e0 and 1.712 / e0.
    CHECK(curves.toeStrain() / e0 == Approx(0.609).epsilon(1e-3));
    CHECK(curves.linearStiffness() * e0 == Approx(1.712).epsilon(1e-3));
    // C1 at the toe end: the exponential's slope equals k_lin there; the force there is F_toe = 0.33.
    const double eToe = curves.toeStrain();
    CHECK(curves.tendonForceLength(1.0 + eToe) == Approx(0.33).epsilon(1e-13));
    const double slopeBelow = centralDifference([&](double l) { return curves.tendonForceLength(l); },
                                                1.0 + eToe - 1e-4 * e0, 1e-7 * e0);
    CHECK(slopeBelow == Approx(curves.linearStiffness()).epsilon(1e-3));
    CHECK(curves.tendonForceLength(1.0) == 0.0);
    CHECK(curves.tendonForceLength(0.98) == 0.0);
  }
}

TEST_CASE("ThelenActiveForceLengthPeakIsOneAtTheOptimalLength") {
  const Thelen2003Curves curves;
  CHECK(curves.activeForceLength(1.0) == 1.0);
  CHECK(curves.activeForceLengthDerivative(1.0) == 0.0);
  // The Gaussian of Eq. 3 with KshapeActive = 0.45.
  CHECK(curves.activeForceLength(1.3) == Approx(std::exp(-0.09 / 0.45)).epsilon(1e-15));
  CHECK(curves.activeForceLength(0.7) == Approx(curves.activeForceLength(1.3)).epsilon(1e-15));
  CHECK(curves.activeForceLengthDerivative(1.2) ==
        Approx(centralDifference([&](double l) { return curves.activeForceLength(l); }, 1.2)).epsilon(1e-7));
}

TEST_CASE("ThelenPassiveForceIsOneAtFmaxMuscleStrainAndZeroBelowOptimalLength") {
  const Thelen2003Curves curves;
  CHECK(curves.passiveForceLength(1.6) == Approx(1.0).epsilon(1e-14));
  CHECK(curves.passiveForceLength(1.0) == 0.0);
  CHECK(curves.passiveForceLength(0.8) == 0.0);
  CHECK(curves.passiveForceLengthDerivative(1.3) ==
        Approx(centralDifference([&](double l) { return curves.passiveForceLength(l); }, 1.3)).epsilon(1e-7));
}

TEST_CASE("ThelenForceVelocityIsZeroAtMinusVmaxOneAtRestAndTendsToFlen") {
  const Thelen2003CurveParameters p;
  const Thelen2003Curves curves(p);
  CHECK(curves.forceVelocity(1.0, -1.0) == Approx(0.0).margin(1e-14));
  CHECK(curves.fiberVelocity(1.0, 0.0) == Approx(-1.0).epsilon(1e-14));
  CHECK(curves.forceVelocity(1.0, 0.0) == Approx(1.0).epsilon(1e-14));
  CHECK(curves.fiberVelocity(0.3, 1.0) == 0.0);
  // At lower activation the unloaded velocity is (0.25 + 0.75 a) vmax (Eq. 6).
  CHECK(curves.forceVelocity(0.2, -0.4) == Approx(0.0).margin(1e-14));

  // Inside the threshold the velocity is the paper's Eqs. 6-7 written out here.
  const auto paper = [&](double a, double f) {
    const double k = 0.25 + 0.75 * a;
    const double b = (f <= 1.0) ? 1.0 + f / p.Af : (2.0 + 2.0 / p.Af) * (p.Flen - f) / (p.Flen - 1.0);
    return k * (f - 1.0) / b;
  };
  for (double f : {0.05, 0.3, 0.7, 0.99, 1.01, 1.2, 1.3}) {
    INFO("f = " << f);
    CHECK(curves.fiberVelocity(1.0, f) == Approx(paper(1.0, f)).epsilon(1e-14));
    CHECK(curves.fiberVelocity(0.5, f) == Approx(paper(0.5, f)).epsilon(1e-14));
  }
  // The paper's eccentric branch reaches the limit Flen only as v -> infinity ...
  CHECK(paper(1.0, p.Flen * (1.0 - 1e-9)) > 1e6);
  // ... OpenSim's variant leaves it at 0.95 Flen along its tangent: finite, continuous and C1 there.
  const double fE = p.fv_linear_extrap_threshold * p.Flen;
  CHECK(curves.fiberVelocity(1.0, fE) == Approx(paper(1.0, fE)).epsilon(1e-14));
  CHECK(curves.fiberVelocity(1.0, fE + 1e-9) == Approx(paper(1.0, fE)).epsilon(1e-6));
  CHECK(curves.fiberVelocityDerivative(1.0, fE + 0.1) ==
        Approx(centralDifference([&](double f) { return paper(1.0, f); }, fE, 1e-7)).epsilon(1e-5));
  CHECK(curves.forceVelocity(1.0, 50.0) > fE);  // past the eccentric limit along the tangent
}

TEST_CASE("ThelenForceVelocityInvertsTheFiberVelocity") {
  const Thelen2003Curves curves;
  for (double a : {0.01, 0.4, 1.0}) {
    for (double f = 0.0; f <= 1.6; f += 0.01) {
      INFO("a = " << a << ", f = " << f);
      CHECK(curves.forceVelocity(a, curves.fiberVelocity(a, f)) == Approx(f).margin(1e-12));
      CHECK(curves.fiberVelocityDerivative(a, f + 0.003) ==
            Approx(centralDifference([&](double g) { return curves.fiberVelocity(a, g); }, f + 0.003, 1e-7))
                .epsilon(1e-5));
    }
  }
  // Below the concentric tangent the force is clamped at 0 (as OpenSim).
  CHECK(curves.forceVelocity(1.0, -1.5) == 0.0);
}

TEST_CASE("ThelenStoredEnergiesEqualTheIntegralsOfTheirForces") {
  const Thelen2003Curves curves;
  for (double l : {1.005, 1.02, 1.04, 1.06}) {  // through the toe, its end and the linear stretch
    INFO("tendon length " << l);
    CHECK(curves.tendonEnergy(l) ==
          Approx(simpson([&](double s) { return curves.tendonForceLength(s); }, 1.0, l)).epsilon(1e-10));
  }
  CHECK(curves.tendonEnergy(0.99) == 0.0);
  for (double l : {1.1, 1.4, 1.6, 1.8}) {
    INFO("fibre length " << l);
    CHECK(curves.passiveEnergy(l) ==
          Approx(simpson([&](double s) { return curves.passiveForceLength(s); }, 1.0, l)).epsilon(1e-10));
  }
}

TEST_CASE("ThelenParametersOutsideTheirRangeAreRejectedByName") {
  Thelen2003CurveParameters p;
  p.FmaxTendonStrain = 0.0;
  CHECK_THROWS_WITH(Thelen2003Curves(p), Contains("FmaxTendonStrain"));
  p = {};
  p.Flen = 1.0;
  CHECK_THROWS_WITH(Thelen2003Curves(p), Contains("Flen"));
  p = {};
  p.fv_linear_extrap_threshold = 0.5;
  CHECK_THROWS_WITH(Thelen2003Curves(p), Contains("fv_linear_extrap_threshold"));
}
