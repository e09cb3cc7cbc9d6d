#include "SyntheticImages.h"
#include "segmentation/IsoSurface.h"
#include "segmentation/LayerSides.h"
#include "segmentation/RadialBoundaries.h"
#include "segmentation/SlicedVolume.h"
#include "segmentation/MeshDecimation.h"
#include "segmentation/MeshSmoothing.h"
#include "segmentation/ThicknessMap.h"

#include <catch2/catch.hpp>


#include <map>

using namespace kneesim::segmentation;
using Catch::Matchers::WithinRel;

namespace {

// Every edge is used by exactly two triangles, once in each direction: closed, manifold, consistently wound.
bool closedAndConsistent(const kneesim::geometry::TriangleMesh& m) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : m.triangles)
    for (int e = 0; e < 3; ++e) ++directed[{t[e], t[(e + 1) % 3]}];
  for (const auto& [e, n] : directed) {
    if (n != 1) return false;
    const auto back = directed.find({e.second, e.first});
    if (back == directed.end() || back->second != 1) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("MeshOfAVoxelisedSphereHasItsAreaAndVolumeWithin1Percent", "[segmentation][surface]") {
  // Radius 10 mm on 0.5 mm voxels (partial volume), surface at 1/2, smoothed and decimated to 8000 triangles.
  const double R = 10, h = 0.5;
  const Eigen::Vector3d c(12.3, 12.1, 11.9);
  const ScalarGrid g = synthetic::coverageGrid({50, 50, 50}, h, [&](const Eigen::Vector3d& p) { return (p - c).norm() <= R; });
  kneesim::geometry::TriangleMesh mesh = extractIsoSurface(g);
  REQUIRE(closedAndConsistent(mesh));
  const double area = 4 * M_PI * R * R, volume = 4.0 / 3.0 * M_PI * R * R * R;
  CHECK_THAT(enclosedVolume(mesh), WithinRel(volume, 0.01));  // its area is ~6 % over before smoothing: facets
  smoothTaubin(mesh, SmoothingParameters{});
  const std::size_t kept = decimateMesh(mesh, 8000);
  CHECK(kept <= 8000);
  CHECK(kept > 7000);
  REQUIRE(closedAndConsistent(mesh));
  CHECK_THAT(surfaceArea(mesh), WithinRel(area, 0.01));
  CHECK_THAT(enclosedVolume(mesh), WithinRel(volume, 0.01));
}

TEST_CASE("ThicknessOfTwoConcentricSpheresIsTheirRadiusDifference", "[segmentation][thickness]") {
  // The shell 20 mm <= r <= 23 mm on 0.75 mm voxels: outer vertices are those facing away from the centre.
  const double r0 = 20, r1 = 23, h = 0.75;
  const Eigen::Vector3d c(26.2, 25.9, 26.1);
  const ScalarGrid g = synthetic::coverageGrid({70, 70, 70}, h, [&](const Eigen::Vector3d& p) {
    const double r = (p - c).norm();
    return r >= r0 && r <= r1;
  });
  kneesim::geometry::TriangleMesh mesh = extractIsoSurface(g);
  smoothTaubin(mesh, SmoothingParameters{});
  decimateMesh(mesh, 20000);
  const ThicknessMap m = computeThickness(mesh, radialSides([&](const kneesim::geometry::Vec3&) { return c; }));
  REQUIRE(m.articular.vertices_B.size() > 1000);
  double nearest = 0, normal = 0, worst = 0;
  for (std::size_t i = 0; i < m.nearest.size(); ++i) {
    nearest += m.nearest[i];
    normal += m.alongNormal[i];
    worst = std::max(worst, std::abs(m.nearest[i] - (r1 - r0)));
  }
  nearest /= static_cast<double>(m.nearest.size());
  normal /= static_cast<double>(m.nearest.size());
  CHECK(m.normalMisses == 0);
  CHECK_THAT(nearest, WithinRel(r1 - r0, 0.01));  // 0.03 mm
  // Along the normal a little longer: the decimated surface's normals are a few degrees off radial (3/cos 8 deg).
  CHECK_THAT(normal, WithinRel(r1 - r0, 0.02));
  CHECK(worst < 0.25);  // [mm], a third of a voxel, at the smoothed and decimated facets
}

TEST_CASE("ThicknessOfAFlatPlateFarFromTheBoneCentreIsItsThickness", "[segmentation][thickness]") {
  // A plate 2 mm thick (20 <= v <= 22 mm), 40 mm long (5 <= u <= 45 mm) over slices x 3..12 mm, on 0.5 mm voxels,
  // seen from a bone centre 6 mm under its middle: its ends lie 73 degrees off the vertical, where the bone side's
  // normal is far outside a 60 degree cone about the radial direction. The rays' labelled contours (LayerSides)
  // still tell its sides apart; the radial cone counts only its middle as articular.
  const double h = 0.5, t = 2.0;
  const auto inside = [&](const Eigen::Vector3d& p) { return p[0] >= 3 && p[0] <= 12 && p[1] >= 5 && p[1] <= 45 && p[2] >= 20 && p[2] <= 22; };
  const ScalarGrid g = synthetic::coverageGrid({32, 100, 60}, h, inside);
  // The same voxels as a sagittal volume (x the slice axis, identity direction, origin 0): slice k is x = k h.
  const SlicedVolume volume({32, 100, 60}, {h, h, h}, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), g.values, "plate");
  const Eigen::Vector2d p1(3, 21), centre(25, 14), p3(47, 21);
  LayerSides sides(volume);
  for (int k = 0; k < 32; ++k) sides.addSlice(k, castRadialRays(volume.slice(k), SliceMask{}, p1, centre, p3, RayParameters{}).rays);
  REQUIRE_FALSE(sides.empty());
  kneesim::geometry::TriangleMesh mesh = extractIsoSurface(g);
  smoothTaubin(mesh, SmoothingParameters{});

  // Away from the plate's edges (2 mm in), every vertex of the top is articular and its thickness is t.
  const auto interior = [&](const kneesim::geometry::Vec3& p) { return p[0] > 5 && p[0] < 10 && p[1] > 7 && p[1] < 43; };
  const ThicknessMap m = computeThickness(mesh, raySides(sides));
  double sum = 0, worst = 0, n = 0;
  for (std::size_t i = 0; i < m.nearest.size(); ++i) {
    const auto& p = m.articular.vertices_B[i];
    // Never the bone side (the bottom; the end faces' upper part is outer: the end rays leave the layer there).
    CHECK(p[2] > 20.25);
    if (!interior(p)) continue;
    sum += m.nearest[i], n += 1;
    worst = std::max(worst, std::abs(m.nearest[i] - t));
  }
  REQUIRE(n > 100);
  CHECK_THAT(sum / n, WithinRel(t, 0.02));
  CHECK(worst < 0.1);  // [mm], a fifth of a voxel
  const double top = 9.0 * 40.0;  // [mm^2]
  CHECK(surfaceArea(m.articular) > 0.85 * top);

  // The cone about the centre (the split before the labelled contours) sees the plate's ends edge-on: a third of
  // the top is lost, and the top vertices beyond the bone side's cone measure to its far end.
  const ThicknessMap cone = computeThickness(mesh, radialSides([&](const kneesim::geometry::Vec3& p) {
    return kneesim::geometry::Vec3(p[0], centre[0], centre[1]); }));
  CHECK(surfaceArea(cone.articular) < 0.75 * top);
  double coneWorst = 0;
  for (std::size_t i = 0; i < cone.nearest.size(); ++i)
    if (interior(cone.articular.vertices_B[i])) coneWorst = std::max(coneWorst, std::abs(cone.nearest[i] - t));
  CHECK(coneWorst > 1.0);
}
