// Cartilage grown on a subchondral-bone patch: the distance to the patch's border, the tapered thickness
// map, the offset along the vertex normals (against a sphere's exact radii), and the method on Lenhart
// 2015's real tibial cartilage, whose subchondral bone is given too.
#include "geometry/CartilageFromBone.h"
#include "geometry/CartilageThickness.h"
#include "geometry/MeshGenerators.h"
#include "geometry/MeshLoader.h"
#include "geometry/MeshTopology.h"
#include "RealData.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace kneesim::geometry;

TEST_CASE("DistanceFromTheBorderOfAGridIsTheDistanceToItsNearestSide") {
  // 20 x 10 cells of 1 mm: along grid lines the shortest edge path to a side is straight, so exact.
  const TriangleMesh grid = makeGridPatch(20, 10, 0.020, 0.010);
  const std::vector<double> d = distanceFromBorder(grid);
  REQUIRE(d.size() == grid.vertices_B.size());
  for (std::size_t v = 0; v < d.size(); ++v) {
    const Vec3& p = grid.vertices_B[v];
    const double toSide = std::min({p.x() + 0.010, 0.010 - p.x(), p.y() + 0.005, 0.005 - p.y()});
    CHECK(d[v] == Approx(toSide).margin(1e-12));
  }
}

TEST_CASE("AClosedSurfaceHasNoBorder") {
  const std::vector<double> d = distanceFromBorder(makeIcosphere(0.01, 2));
  CHECK(std::all_of(d.begin(), d.end(), [](double x) { return std::isinf(x); }));
}

TEST_CASE("TheTaperRunsSmoothlyFromTheEdgeThicknessToTheInteriorThickness") {
  const TaperedThickness taper{3e-3, 1e-3, 4e-3};
  const std::vector<double> d{0, 1e-3, 2e-3, 3e-3, 4e-3, 9e-3, std::numeric_limits<double>::infinity()};
  const std::vector<double> h = taperedThickness(d, taper);
  CHECK(h[0] == Approx(1e-3));
  CHECK(h[2] == Approx(2e-3));  // s(1/2) = 1/2: half-way
  CHECK(h[1] == Approx(1e-3 + 2e-3 * (3 * 0.0625 - 2 * 0.015625)));
  CHECK(h[4] == Approx(3e-3));
  CHECK(h[5] == Approx(3e-3));
  CHECK(h[6] == Approx(3e-3));
  CHECK(std::is_sorted(h.begin(), h.end()));
  CHECK_THROWS_AS(taperedThickness(d, {1e-3, 2e-3, 1e-3}), std::invalid_argument);  // edge thicker than interior
  CHECK_THROWS_AS(taperedThickness(d, {3e-3, 0.0, 1e-3}), std::invalid_argument);
  CHECK_THROWS_AS(taperedThickness(d, {3e-3, 1e-3, -1.0}), std::invalid_argument);
}

TEST_CASE("CartilageGrownOnASphericalCapLiesOnTheSphereOfRadiusPlusThickness") {
  // Bone: a cap of a 20 mm sphere; 3 mm of cartilage puts every vertex at 23 mm from the centre. The vertex
  // normal of a fine sphere mesh is radial to O(edge^2); at the rim, where it averages one side only, it tilts
  // by about half a ring (0.02 rad), which moves the point by R h theta^2 / 2(R -+ h): up to 1.1 um here.
  const double radius = 0.020, h = 0.003;
  const TriangleMesh cap = makeSphericalCap(radius, 1.0, 24, 64);
  const TriangleMesh grown = grownCartilage(cap, std::vector<double>(cap.vertices_B.size(), h));
  REQUIRE(grown.triangles.size() == cap.triangles.size());
  double worst = 0;
  for (const Vec3& p : grown.vertices_B) worst = std::max(worst, std::abs(p.norm() - (radius + h)));
  CHECK(worst < 2e-6);
  // Its normals point away from the bone, as the bone's do.
  for (std::size_t t = 0; t < grown.triangles.size(); ++t) CHECK(grown.normals_B[t].dot(cap.normals_B[t]) > 0.99);
  // Flipped (a patch whose winding points into the bone): the cartilage goes the other way, still facing out.
  const TriangleMesh inward = grownCartilage(cap, std::vector<double>(cap.vertices_B.size(), h), true);
  for (const Vec3& p : inward.vertices_B) CHECK(p.norm() == Approx(radius - h).margin(2e-6));
  CHECK(inward.normals_B[0].dot(cap.normals_B[0]) < -0.99);
  CHECK_THROWS_AS(grownCartilage(cap, std::vector<double>(3, h)), std::invalid_argument);
  std::vector<double> withZero(cap.vertices_B.size(), h);
  withZero[5] = 0;
  CHECK_THROWS_WITH(grownCartilage(cap, withZero), Catch::Contains("vertex 5"));
}

TEST_CASE("Lenhart2015TibialCartilageIsRecoveredFromItsSubchondralBoneBetterWithTheTaperThanWithout") {
  // The one cartilage of the model with both surfaces given. Its real thickness at each bone vertex: along the
  // bone's normal to the real cartilage surface. Against it, the map the femur's cartilage gets: the interior's
  // mean thickness tapered as measuredTaper() says (whose rim fraction and width come from these same
  // vertices, so this checks the method and its code, not an independent prediction). It must err less than
  // the uniform map and less than the real spread; a bone normal on the wrong side finds no cartilage.
  const std::string geometry = kneesim::test::realData("lenhart2015/Geometry");
  if (geometry.empty()) return;
  const TriangleMesh bone = loadMesh(geometry + "/lenhart2015-R-tibia-subchondral-bone.stl");
  const TriangleMesh cartilage = loadMesh(geometry + "/lenhart2015-R-tibia-cartilage.stl");
  const RayHitDistance toCartilage = makeBruteForceRayHitDistance(cartilage);
  const std::vector<Vec3> n = vertexNormals(bone);
  const std::vector<double> border = distanceFromBorder(bone);
  std::vector<double> real(bone.vertices_B.size(), -1);
  int hits = 0, behind = 0, interiorCount = 0;
  double sum = 0, sumSquares = 0, interiorSum = 0;
  for (std::size_t v = 0; v < bone.vertices_B.size(); ++v) {
    if (n[v].norm() == 0) continue;
    if (const auto d = toCartilage(bone.vertices_B[v], n[v]); d && *d < 0.01) {
      real[v] = *d, ++hits, sum += *d, sumSquares += *d * *d;
      if (border[v] >= kTaperWidth) interiorSum += *d, ++interiorCount;
    }
    if (toCartilage(bone.vertices_B[v], -n[v]).value_or(1.0) < 0.002) ++behind;
  }
  REQUIRE(interiorCount > 0);
  const double mean = sum / hits, spread = std::sqrt(std::max(0.0, sumSquares / hits - mean * mean));
  const double interior = interiorSum / interiorCount;
  const TriangleMesh grown = grownCartilage(bone, taperedThickness(border, measuredTaper(interior)));
  double taperedError = 0, uniformError = 0;
  for (std::size_t v = 0; v < real.size(); ++v)
    if (real[v] >= 0) {
      taperedError += std::abs((grown.vertices_B[v] - bone.vertices_B[v]).norm() - real[v]) / hits;
      uniformError += std::abs(interior - real[v]) / hits;
    }
  INFO("real thickness " << mean * 1e3 << " +- " << spread * 1e3 << " mm (interior " << interior * 1e3 << " mm) over " << hits << " of "
                         << bone.vertices_B.size() << " bone vertices; mean error tapered " << taperedError * 1e3 << " mm, uniform "
                         << uniformError * 1e3 << " mm; " << behind << " with cartilage behind");
  CHECK(hits > 0.8 * static_cast<double>(bone.vertices_B.size()));  // the bone's winding points to the cartilage
  CHECK(behind < hits / 10);  // 104 of 2087: where the rim folds over the bone's edge
  CHECK(taperedError < uniformError);
  CHECK(taperedError < spread);
}
