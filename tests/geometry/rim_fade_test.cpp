// The elastic-foundation contact's rim fade (ContactOptions::rimFade, BoundaryDistance.h): a casting triangle's load
// goes to 0 as its hit reaches the target's open boundary, so the contact force is continuous where hits leave the
// target instead of jumping by one triangle's p A.
#include "geometry/BoundaryDistance.h"
#include "geometry/ContactEvaluator.h"
#include "geometry/ContactSurface.h"
#include "geometry/ContactTestSurfaces.h"
#include "geometry/MeshGenerators.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace kneesim::geometry;

namespace {

const ElasticMaterial kCartilage{5e6, 0.45};  // thesis ch. 6

// The largest change of the casting force's z component over a sweep of the target along x in steps of dx.
struct Sweep {
  double largestStep = 0, first = 0;
};
Sweep sweep(const ContactSurface& layer, const ContactSurface& punch, bool fade, double dx, int steps) {
  ContactOptions o;
  o.law = PressureLaw::Linear;
  o.rimFade = fade;
  ContactEvaluator eval(layer, punch, o);
  Sweep s;
  double previous = 0;
  for (int k = 0; k <= steps; ++k) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = Vec3(k * dx, 0, -2e-4);  // 0.2 mm overlap
    const double f = eval.evaluate(Eigen::Isometry3d::Identity(), X).onCasting.force_G.z();
    if (k == 0) s.first = f;
    else s.largestStep = std::max(s.largestStep, std::fabs(f - previous));
    previous = f;
  }
  return s;
}

}  // namespace

TEST_CASE("DistanceToOpenBoundaryOfASquareIsTheDistanceToItsNearestSide", "[contact][rim_fade]") {
  const TriangleMesh square = makeGridPatch(20, 20, 0.01, 0.01);  // [-5, 5] mm square, 0.5 mm cells
  const double cap = 0.002;
  const std::vector<double> d = distanceToOpenBoundary(square, cap);
  REQUIRE(d.size() == square.vertices_B.size());
  for (std::size_t v = 0; v < d.size(); ++v) {
    const Vec3& p = square.vertices_B[v];
    const double expected = std::min(cap, 0.005 - std::max(std::fabs(p.x()), std::fabs(p.y())));
    CHECK(d[v] == Approx(expected).margin(1e-12));
  }
}

TEST_CASE("RimFadeMakesTheContactForceContinuousWhereHitsLeaveTheTarget", "[contact][rim_fade]") {
  // A casting layer of 0.125 mm^2 triangles under a smaller flat target punch (12.95 mm wide: its two ends cross the
  // centroids at different steps), 0.2 mm overlap, the punch swept along x over 0.3-0.6 mm: without the fade the
  // force jumps by a whole triangle's p A each time a centroid's hit crosses the punch's rim, however small the step;
  // with it the largest change per step shrinks with the step (0.1 and 1 um), and the force lost is at most the
  // strip of one triangle width along the punch's rim.
  const ContactSurface layer(makeGridPatch(40, 40, 0.02, 0.02), 0.002, kCartilage);  // normal +z
  const ContactSurface punch(makeHeightField(13, 11, -0.0064, 0.00655, -0.0055, 0.0055, [](double, double) { return 0.0; }, false), 0.003,
                             kCartilage);
  const double p = layerPressure(PressureLaw::Linear, confinedModulus(kCartilage), 0.005, 2e-4);
  const double triangleLoad = p * 0.5e-3 * 0.5e-3 / 2;
  const Sweep sharp = sweep(layer, punch, false, 1e-7, 3000);
  const Sweep faded = sweep(layer, punch, true, 1e-6, 600), fine = sweep(layer, punch, true, 1e-7, 3000);
  CHECK(sharp.largestStep > 0.9 * triangleLoad);  // the jumps the fade removes, whatever the step
  CHECK(faded.largestStep < 0.1 * triangleLoad);
  CHECK(fine.largestStep < 0.15 * faded.largestStep);  // a tenth of the step, about a tenth of the change: continuous
  const double width = std::sqrt(0.5e-3 * 0.5e-3 / 2), perimeter = 2 * (0.01295 + 0.011);
  CHECK(std::fabs(faded.first) < std::fabs(sharp.first));
  CHECK(std::fabs(faded.first) > std::fabs(sharp.first) - p * perimeter * width);
}
