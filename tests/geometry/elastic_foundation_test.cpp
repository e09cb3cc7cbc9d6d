// Elastic-foundation pressure laws (PressureLaw.h): linear and logarithmic, lumped and two layers in series, and the
// energy they store.
#include "geometry/ElasticFoundation.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

using namespace kneesim::geometry;

namespace {
const double K = confinedModulus(ElasticMaterial{});  // 5 MPa, 0.45
}

TEST_CASE("ConfinedModulusIsTheOneDimensionalStrainModulus", "[foundation]") {
  // K = (1-ν)E/((1+ν)(1-2ν)): 5 MPa, ν = 0.45 gives 18.9655 MPa (1e-14 rel).
  CHECK(K == Approx(0.55 * 5e6 / (1.45 * 0.1)).epsilon(1e-14));
  CHECK(confinedModulus({5e6, 0.0}) == Approx(5e6).epsilon(1e-15));
  CHECK_THROWS_AS(confinedModulus({5e6, 0.5}), std::invalid_argument);
  CHECK_THROWS_AS(confinedModulus({0.0, 0.3}), std::invalid_argument);
  CHECK_THROWS_AS(confinedModulus({5e6, -1.0}), std::invalid_argument);
}

TEST_CASE("NoOverlapMeansNoPressure", "[foundation]") {
  for (PressureLaw law : {PressureLaw::Linear, PressureLaw::Logarithmic}) {
    CHECK(layerPressure(law, K, 0.006, 0.0) == 0.0);
    CHECK(layerPressure(law, K, 0.006, -1e-4) == 0.0);
    CHECK(seriesPressure(law, K, 0.003, 2 * K, 0.002, -1e-4) == 0.0);
  }
}

TEST_CASE("LogLawApproachesLinearForSmallDepth", "[foundation]") {
  // p_log / p_lin = -ln(1-x)/x = 1 + x/2 + x^2/3 + ...: the ratio minus (1 + x/2) is below 0.4 x^2 for x <= 0.1.
  const double h = 0.006;
  for (double x : {1e-1, 3e-2, 1e-2, 1e-3, 1e-4, 1e-6}) {
    const double ratio = layerPressure(PressureLaw::Logarithmic, K, h, x * h) / layerPressure(PressureLaw::Linear, K, h, x * h);
    CHECK(std::fabs(ratio - 1 - x / 2) <= 0.4 * x * x + 1e-15);
  }
}

TEST_CASE("LogLawIsCappedByItsTangentBeyondKappa", "[foundation]") {
  // Continuous (1e-12 rel) and C^1 (slope K/(h(1-κ)), 1e-6 rel by differences) at κ = 0.99, finite and increasing
  // beyond d = h.
  const double h = 0.006, kappa = kLogLawLinearStrain;
  const double below = layerPressure(PressureLaw::Logarithmic, K, h, kappa * h * (1 - 1e-15));
  const double at = -K * std::log1p(-kappa);
  CHECK(below == Approx(at).epsilon(1e-12));
  const double e = 1e-9 * h;
  const double slope = (layerPressure(PressureLaw::Logarithmic, K, h, kappa * h + e) -
                        layerPressure(PressureLaw::Logarithmic, K, h, kappa * h)) / e;
  CHECK(slope == Approx(K / (h * (1 - kappa))).epsilon(1e-6));
  double last = 0;
  for (double x : {0.5, 0.98, 0.995, 1.0, 1.5, 3.0}) {
    const double p = layerPressure(PressureLaw::Logarithmic, K, h, x * h);
    CHECK(std::isfinite(p));
    CHECK(p > last);
    last = p;
    CHECK(layerDepth(PressureLaw::Logarithmic, K, h, p) == Approx(x * h).epsilon(1e-12));  // inverse
  }
}

TEST_CASE("VariableThicknessLayersInSeriesMatchLumpedWhenEqual", "[foundation]") {
  // Same material in both layers: the series solution is the lumped law with h = h1 + h2 (1e-12 rel), for both
  // laws, from tiny strains to beyond the cap.
  const double h1 = 0.0021, h2 = 0.0037;
  for (PressureLaw law : {PressureLaw::Linear, PressureLaw::Logarithmic}) {
    for (double x : {1e-6, 1e-3, 0.05, 0.2, 0.5, 0.8, 0.95, 0.989, 0.991, 1.2, 2.0}) {
      const double d = x * (h1 + h2);
      double d1 = 0;
      const double series = seriesPressure(law, K, h1, K, h2, d, &d1);
      const double lumped = layerPressure(law, K, h1 + h2, d);
      CHECK(series == Approx(lumped).epsilon(1e-12));
      CHECK(d1 == Approx(d * h1 / (h1 + h2)).epsilon(1e-12));  // equal strain in equal materials
      CHECK(contactPressure(law, ContactFormulation::VariableThickness, K, h1, K, h2, d) ==
            Approx(contactPressure(law, ContactFormulation::Lumped, K, h1, K, h2, d)).epsilon(1e-12));
    }
  }
}

TEST_CASE("LayersInSeriesCarryEqualPressure", "[foundation]") {
  // Different materials and thicknesses: p1(d1) = p2(d - d1) = p (1e-10 rel), for both laws, also with one layer
  // deep in its capped range.
  const double K1 = confinedModulus({5e6, 0.45}), K2 = confinedModulus({15e6, 0.3});
  const double h1 = 0.003, h2 = 0.0015;
  for (PressureLaw law : {PressureLaw::Linear, PressureLaw::Logarithmic}) {
    for (double d : {1e-7, 1e-4, 1e-3, 2e-3, 3e-3, 4e-3, 6e-3}) {
      double d1 = 0;
      const double p = seriesPressure(law, K1, h1, K2, h2, d, &d1);
      REQUIRE(p > 0);
      CHECK(layerPressure(law, K1, h1, d1) == Approx(p).epsilon(1e-10));
      CHECK(layerPressure(law, K2, h2, d - d1) == Approx(p).epsilon(1e-10));
    }
  }
  // The softer layer takes more of the depth.
  double d1 = 0;
  seriesPressure(PressureLaw::Linear, K1, 0.002, K2, 0.002, 1e-3, &d1);
  CHECK(d1 > 0.5e-3);
}

TEST_CASE("RigidLayerTakesNoDepth", "[foundation]") {
  // h2 = 0: the other layer takes all of d (exact).
  for (PressureLaw law : {PressureLaw::Linear, PressureLaw::Logarithmic}) {
    double d1 = 0;
    const double p = seriesPressure(law, K, 0.003, K, 0.0, 1e-3, &d1);
    CHECK(p == layerPressure(law, K, 0.003, 1e-3));
    CHECK(d1 == 1e-3);
  }
}

namespace {
// Composite Simpson rule for the integral of f over [0, d], n (even) panels.
template <class F>
double simpson(F f, double d, int n) {
  double sum = f(0.0) + f(d);
  for (int k = 1; k < n; ++k) sum += (k % 2 ? 4 : 2) * f(d * k / n);
  return sum * d / (3.0 * n);
}
}  // namespace

TEST_CASE("LayerEnergyIsTheIntegralOfThePressure", "[foundation][energy]") {
  // The closed forms of layerEnergy against Simpson on layerPressure with 20,000 panels (1e-9 rel), from tiny
  // strains past the log-law cap (where the energy keeps growing along the tangent law).
  const double h = 0.004;
  for (PressureLaw law : {PressureLaw::Linear, PressureLaw::Logarithmic}) {
    CHECK(layerEnergy(law, K, h, 0.0) == 0.0);
    CHECK(layerEnergy(law, K, h, -1e-4) == 0.0);
    for (double x : {1e-4, 0.01, 0.1, 0.5, 0.9, 0.985, 0.995, 1.3}) {
      const double d = x * h;
      const double quadrature = simpson([&](double s) { return layerPressure(law, K, h, s); }, d, 20000);
      INFO("law " << int(law) << " strain " << x);
      CHECK(layerEnergy(law, K, h, d) == Approx(quadrature).epsilon(1e-9));
    }
  }
}

TEST_CASE("LayersInSeriesStoreTheIntegralOfTheirCommonPressure", "[foundation][energy]") {
  // seriesEnergy (the two layers' energies at the solved split) against Simpson on seriesPressure with 20,000
  // panels (1e-9 rel): different materials and thicknesses, one layer in its capped range, and rigid layers.
  const double K1 = confinedModulus({5e6, 0.45}), K2 = confinedModulus({15e6, 0.3});
  struct Pair {
    double h1, h2;
  };
  for (Pair l : {Pair{0.003, 0.0015}, Pair{0.0001, 0.005}, Pair{0.003, 0.0}, Pair{0.0, 0.002}})
    for (PressureLaw law : {PressureLaw::Linear, PressureLaw::Logarithmic})
      for (double x : {1e-4, 0.02, 0.2, 0.6, 0.95, 1.1}) {
        const double d = x * (l.h1 + l.h2);
        const double quadrature =
            simpson([&](double s) { return seriesPressure(law, K1, l.h1, K2, l.h2, s); }, d, 20000);
        INFO("law " << int(law) << " h1 " << l.h1 << " h2 " << l.h2 << " strain " << x);
        CHECK(seriesEnergy(law, K1, l.h1, K2, l.h2, d) == Approx(quadrature).epsilon(1e-9));
        CHECK(contactEnergy(law, ContactFormulation::VariableThickness, K1, l.h1, K2, l.h2, d) ==
              seriesEnergy(law, K1, l.h1, K2, l.h2, d));
        CHECK(contactEnergy(law, ContactFormulation::Lumped, K1, l.h1, K2, l.h2, d) ==
              layerEnergy(law, K1, l.h1 + l.h2, d));
      }
}

TEST_CASE("ContactPressureIsTheSlopeOfTheContactEnergy", "[foundation][energy]") {
  // dE/dd = p by central differences (1e-6 rel), both laws and formulations, below and above the cap.
  const double K1 = confinedModulus({5e6, 0.45}), K2 = confinedModulus({10e6, 0.4});
  const double h1 = 0.002, h2 = 0.0035;
  for (PressureLaw law : {PressureLaw::Linear, PressureLaw::Logarithmic})
    for (ContactFormulation f : {ContactFormulation::Lumped, ContactFormulation::VariableThickness})
      for (double x : {0.01, 0.3, 0.9, 1.05}) {
        const double d = x * (h1 + h2), e = 1e-7 * d;
        const double slope = (contactEnergy(law, f, K1, h1, K2, h2, d + e) - contactEnergy(law, f, K1, h1, K2, h2, d - e)) / (2 * e);
        INFO("law " << int(law) << " formulation " << int(f) << " strain " << x);
        CHECK(slope == Approx(contactPressure(law, f, K1, h1, K2, h2, d)).epsilon(1e-6));
      }
}
