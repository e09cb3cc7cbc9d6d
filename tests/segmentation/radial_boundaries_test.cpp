#include "SyntheticImages.h"
#include "segmentation/RadialBoundaries.h"
#include "segmentation/SliceContour.h"
#include "segmentation/SliceFilters.h"
#include "segmentation/SlicePipeline.h"

#include <catch2/catch.hpp>


#include <cmath>

using namespace kneesim::segmentation;
using Catch::Matchers::WithinAbs;

TEST_CASE("RaysOnAnAnnulusRecoverItsThicknessTo005mm", "[segmentation][rays]") {
  // Membership of an annulus, inner radius 15 mm, thickness 2.5 mm, on 0.3125 mm pixels (a DESS slice), centre
  // off the pixel grid; its Canny edges.
  const Eigen::Vector2d c(30.07, 29.81);
  const double r0 = 15.0, t = 2.5;
  SliceImage m(192, 192, 0.3125, 0.3125);
  for (int v = 0; v < m.height; ++v)
    for (int u = 0; u < m.width; ++u)
      m.at(u, v) = static_cast<float>(synthetic::pixelCoverage(m, u, v, [&](const Eigen::Vector2d& q) {
        const double r = (q - c).norm();
        return r >= r0 && r <= r0 + t;
      }, 32));  // 32 x 32 sub-samples: the drawn boundary itself is exact to 1/64 pixel
  const SliceMask edges = cannyEdges(m, CannyParameters{});
  // P1 and P3 on the layer, 250 degrees apart the long way round.
  const auto at = [&](double deg) { return Eigen::Vector2d(c + (r0 + t / 2) * Eigen::Vector2d(std::cos(deg * M_PI / 180), std::sin(deg * M_PI / 180))); };
  RayParameters p;
  p.arc = SweepArc::Long;
  const RadialResult r = castRadialRays(m, edges, at(200), c, at(-50), p);
  REQUIRE(r.rays.size() == 90);
  CHECK(r.hits == 90);
  double worst = 0;
  for (const RayBoundary& b : r.rays) {
    REQUIRE(b.found);
    worst = std::max({worst, std::abs(b.tInner - r0), std::abs(b.tOuter - (r0 + t)), std::abs(b.tOuter - b.tInner - t)});
  }
  CHECK(worst < 0.05);
  // The closed contour encloses the sector's area: (250/360) pi ((r0+t)^2 - r0^2), less the chords' sagitta.
  const std::vector<Polygon2> contours = cartilageContours(r);
  REQUIRE(contours.size() == 1);
  SliceImage coverage(m.width, m.height, m.spacingU, m.spacingV);
  fillCoverage(contours, coverage);
  double area = 0;
  for (float f : coverage.pixels) area += f * m.spacingU * m.spacingV;
  const double exact = 250.0 / 360.0 * M_PI * ((r0 + t) * (r0 + t) - r0 * r0);
  CHECK_THAT(area, WithinAbs(exact, 0.01 * exact));
}

TEST_CASE("AutoSweepTakesTheArcWhereTheCartilageIs", "[segmentation][rays]") {
  const Eigen::Vector2d c(20, 20);
  SliceImage m(128, 128, 0.3125, 0.3125);
  for (int v = 0; v < m.height; ++v)
    for (int u = 0; u < m.width; ++u)
      m.at(u, v) = static_cast<float>(synthetic::pixelCoverage(m, u, v, [&](const Eigen::Vector2d& q) {
        const double r = (q - c).norm(), a = std::atan2(q[1] - c[1], q[0] - c[0]);
        return r >= 10 && r <= 12 && a > 0.2 && a < 2.9;  // the layer over the short arc only
      }));
  RayParameters p;
  const RadialResult r = castRadialRays(m, SliceMask{}, c + Eigen::Vector2d(11, 2.5), c, c + Eigen::Vector2d(-11, 2.5), p);
  CHECK(r.hits > 80);
  CHECK(r.rays[45].angle > 0);  // the short arc, through +v
}

TEST_CASE("SlicePipelineFindsTheCartilageOfANoisyKneeSlice", "[segmentation][pipeline]") {
  // Bone marrow 100, soft tissue 200, cartilage 400, noise sd 10: GAC bone, FCM, Canny, rays.
  synthetic::KneeSliceShape shape;
  const SliceImage slice = synthetic::kneeSlice(shape, 192, 192, 0.3125, 3);
  SlicePoints points;
  const auto on = [&](double a) { return Eigen::Vector2d(shape.centre + (shape.boneRadius + 1.2) * Eigen::Vector2d(std::cos(a), std::sin(a))); };
  points.q = {on(shape.a0 + 0.05), shape.centre, on(shape.a1 - 0.05)};
  const SliceOutcome o = segmentSlice(slice, points, SliceParameters{});
  INFO(o.note);
  REQUIRE(o.found);
  CHECK(o.hits >= 85);
  double sum = 0;
  int n = 0;
  for (const RayBoundary& b : o.boundaries)
    if (b.found) {
      sum += b.tOuter - b.tInner, ++n;
    }
  CHECK_THAT(sum / n, WithinAbs(shape.thickness, 0.1));  // noise sd 10 on a contrast of 200-300
}

TEST_CASE("SliceWithoutCartilageIsReportedNotFound", "[segmentation][pipeline]") {
  synthetic::KneeSliceShape shape;
  shape.cartilage = shape.soft;  // no cartilage
  const SliceImage slice = synthetic::kneeSlice(shape, 192, 192, 0.3125, 4);
  SlicePoints points;
  points.slice = 17;
  points.q = {shape.centre + Eigen::Vector2d(16, 5), shape.centre, shape.centre + Eigen::Vector2d(-16, 5)};
  const SliceOutcome o = segmentSlice(slice, points, SliceParameters{});
  CHECK_FALSE(o.found);
  CHECK(o.slice == 17);
  CHECK_FALSE(o.note.empty());
}

TEST_CASE("RaysEndALayerAtTheValleyWhereItTouchesAnotherLayer", "[segmentation][rays]") {
  // Two cartilage layers, 2.5 and 2.4 mm, on either side of a 0.2 mm gap (tibial and femoral cartilage touching):
  // partial volume leaves the gap a shallow valley of the intensity (to 64-84 % of the cartilage's contrast), and the
  // membership, which saturates inside a class as fuzzy C-means' does (here 1.5 x the fraction, at most 1), stays
  // above 1/2 across it.
  const Eigen::Vector2d c(30.07, 29.81);
  const double r0 = 15.0, t1 = 2.5, gap = 0.2, t2 = 2.4;
  SliceImage intensity(192, 192, 0.3125, 0.3125), m(192, 192, 0.3125, 0.3125);
  for (int v = 0; v < m.height; ++v)
    for (int u = 0; u < m.width; ++u) {
      const double f = synthetic::pixelCoverage(m, u, v, [&](const Eigen::Vector2d& q) {
        const double r = (q - c).norm();
        return (r >= r0 && r <= r0 + t1) || (r >= r0 + t1 + gap && r <= r0 + t1 + gap + t2);
      }, 32);
      intensity.at(u, v) = static_cast<float>(100 + 300 * f);  // dark 100, cartilage 400
      m.at(u, v) = static_cast<float>(std::min(1.0, 1.5 * f));  // its membership
    }
  const auto at = [&](double deg) { return Eigen::Vector2d(c + (r0 + t1 / 2) * Eigen::Vector2d(std::cos(deg * M_PI / 180), std::sin(deg * M_PI / 180))); };
  RayParameters p;
  p.arc = SweepArc::Short;
  const double minContrast = 0.25 * 300;  // as SlicePipeline sets it: a quarter of the cartilage's contrast
  const RadialResult split = castRadialRays(m, SliceMask{}, at(20), c, at(160), p, &intensity, minContrast);
  p.splitTouchingLayers = false;
  const RadialResult whole = castRadialRays(m, SliceMask{}, at(20), c, at(160), p, &intensity, minContrast);
  int n = 0;
  double worst = 0, wholeMean = 0;
  for (std::size_t i = 0; i < split.rays.size(); ++i) {
    REQUIRE(split.rays[i].found);
    REQUIRE(whole.rays[i].found);
    worst = std::max(worst, std::abs(split.rays[i].tOuter - (r0 + t1 + gap / 2)));  // the valley's bottom: the gap's middle
    wholeMean += whole.rays[i].tOuter - whole.rays[i].tInner;
    ++n;
  }
  INFO("worst outer boundary error " << worst << " mm; without the split the layer is " << wholeMean / n << " mm");
  CHECK(worst < 0.1);
  CHECK(wholeMean / n > t1 + gap + t2 - 0.3);  // without it, both layers are one
}
