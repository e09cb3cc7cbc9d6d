// Cartilage thickness per triangle: uniform, from a per-vertex map, and from rays into the bone, with the
// fallback for rays that miss, the clamp, and a check for normals that point into the bone.
#include "TempDir.h"

#include "geometry/CartilageThickness.h"
#include "geometry/MeshGenerators.h"
#include "geometry/MeshLoader.h"
#include "RealData.h"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

using namespace kneesim::geometry;
namespace fs = std::filesystem;

namespace {

// A fresh directory for the test's files, removed at the end.
struct TempDir : kneesim::test::TempDir {
  TempDir() : kneesim::test::TempDir("thickness") {}
};

// Cartilage: a 20 x 20 mm patch at z = 0, normal +z, 10 x 10 cells (200 triangles).
TriangleMesh cartilagePatch() {
  TriangleMesh m = makeGridPatch(10, 10, 0.02, 0.02, 0.0);
  m.sourceFile = "patch cartilage.stl";
  return m;
}

// Bone: a plane parallel to the patch at z = -depth, on a different grid so rays hit anywhere in its triangles.
TriangleMesh bonePlane(double depth, double sizeX = 0.03, double centreX = 0.0) {
  TriangleMesh b = makeGridPatch(13, 7, sizeX, 0.03, -depth);
  transformMesh(b, Eigen::Matrix3d::Identity(), Vec3(centreX, 0, 0));
  b.sourceFile = "bone.stl";
  return b;
}

bool anyContains(const std::vector<std::string>& messages, const std::string& needle) {
  for (const std::string& m : messages) {
    if (m.find(needle) != std::string::npos) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("FlatPatchOverAParallelBonePlaneAt3mmIs3mmThick") {
  ThicknessReport r;
  const std::vector<double> h = thicknessFromBone(cartilagePatch(), bonePlane(0.003), {}, &r);
  REQUIRE(h.size() == 200);
  for (double x : h) CHECK(x == Approx(0.003).margin(1e-9));
  CHECK(r.hits == 200);
  CHECK(r.misses == 0);
  CHECK(r.warnings.empty());
  CHECK(r.minHit == Approx(0.003).margin(1e-9));
  CHECK(r.maxHit == Approx(0.003).margin(1e-9));
}

TEST_CASE("ThicknessDoesNotDependOnThePoseOfBothMeshes") {
  // The same pair moved rigidly together: still 3 mm everywhere.
  TriangleMesh c = cartilagePatch(), b = bonePlane(0.003);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(1.1, Vec3(0.3, -1, 0.5).normalized()).toRotationMatrix();
  transformMesh(c, R, Vec3(0.1, 0.2, -0.3));
  transformMesh(b, R, Vec3(0.1, 0.2, -0.3));
  for (double x : thicknessFromBone(c, b)) CHECK(x == Approx(0.003).margin(1e-9));
}

TEST_CASE("PatchPartlyOverNothingUsesTheNeighbourFallbackAndReportsTheMisses") {
  // The bone covers x in [-15, 0] mm only: the 5 columns of cells with x > 0 (100 triangles) miss.
  const TriangleMesh c = cartilagePatch();
  ThicknessReport r;
  const std::vector<double> h = thicknessFromBone(c, bonePlane(0.003, 0.015, -0.0075), {}, &r);
  CHECK(r.hits == 100);
  CHECK(r.misses == 100);
  CHECK(r.filledFromNeighbours == 100);
  CHECK(r.filledFromNearestVertex == 0);
  for (std::int32_t t : r.missedTriangles) CHECK(c.centroids_B[static_cast<std::size_t>(t)].x() > 0);
  for (double x : h) CHECK(x == Approx(0.003).margin(1e-9));  // the mean of 3 mm neighbours
  CHECK(anyContains(r.warnings, "patch cartilage.stl: 100 of 200 triangles (50%) found no bone (bone.stl) along "
                                "-normal; filled 100 from hit neighbours"));
}

TEST_CASE("NearestBoneVertexFallbackGivesTheDistanceToTheBoneEdge") {
  const TriangleMesh c = cartilagePatch();
  const TriangleMesh bone = bonePlane(0.003, 0.015, -0.0075);
  BoneThicknessOptions opts;
  opts.fallback = ThicknessMissFallback::NearestBoneVertex;
  opts.maxThickness = 0.05;
  ThicknessReport r;
  const std::vector<double> h = thicknessFromBone(c, bone, opts, &r);
  CHECK(r.filledFromNearestVertex == 100);
  for (std::int32_t t : r.missedTriangles) {
    const Vec3& p = c.centroids_B[static_cast<std::size_t>(t)];
    double nearest = 1e9;
    for (const Vec3& v : bone.vertices_B) nearest = std::min(nearest, (v - p).norm());
    CHECK(h[static_cast<std::size_t>(t)] == Approx(nearest).epsilon(1e-12));
    CHECK(h[static_cast<std::size_t>(t)] > 0.003);
  }
}

TEST_CASE("ThicknessIsClampedToMinAndMaxAndTheClampsAreCounted") {
  ThicknessReport r;
  for (double x : thicknessFromBone(cartilagePatch(), bonePlane(0.02), {}, &r)) CHECK(x == 0.010);
  CHECK(r.clampedToMax == 200);
  CHECK(anyContains(r.warnings, "clamped 0 thicknesses up to minThickness 0.0005 m and 200 down to maxThickness 0.01 m"));
  BoneThicknessOptions opts;
  opts.minThickness = 0.001;
  for (double x : thicknessFromBone(cartilagePatch(), bonePlane(0.0002), opts, &r)) CHECK(x == 0.001);
  CHECK(r.clampedToMin == 200);
  opts.maxThickness = 0.0005;
  CHECK_THROWS_AS(thicknessFromBone(cartilagePatch(), bonePlane(0.003), opts), std::invalid_argument);
}

TEST_CASE("CartilageWhoseNormalsPointIntoTheBoneIsReported") {
  TriangleMesh c = cartilagePatch();
  flipOrientation(c);  // normals -z: the ray along -normal goes up, away from the bone
  ThicknessReport r;
  thicknessFromBone(c, bonePlane(0.003), {}, &r);
  CHECK(r.hits == 0);
  CHECK(r.missesHittingAlongNormal == 200);
  CHECK(r.filledFromNearestVertex == 200);  // no hit to grow from
  CHECK(anyContains(r.warnings, "the cartilage normals seem to point into the bone"));
}

TEST_CASE("AnInjectedRayCastReplacesTheBruteForceQuery") {
  const TriangleMesh c = cartilagePatch();
  std::size_t calls = 0;
  const RayHitDistance fake = [&](const Vec3& origin, const Vec3& dir) -> std::optional<double> {
    ++calls;
    CHECK(dir.z() == Approx(-1.0));  // along -normal
    CHECK(std::abs(origin.z()) < 1e-15);
    return 0.0025;
  };
  for (double x : thicknessFromBone(c, bonePlane(0.003), {}, nullptr, fake)) CHECK(x == 0.0025);
  CHECK(calls == 200);
}

TEST_CASE("BruteForceRayCastFindsTheNearestHitFromEitherSide") {
  const RayHitDistance cast = makeBruteForceRayHitDistance(makeIcosphere(0.01, 2));
  const std::optional<double> inside = cast(Vec3::Zero(), Vec3::UnitX());
  REQUIRE(inside);
  CHECK(*inside == Approx(0.01).epsilon(0.05));  // the inscribed mesh is a little inside the sphere
  const std::optional<double> outside = cast(Vec3(-0.05, 0, 0), Vec3::UnitX());
  REQUIRE(outside);
  CHECK(*outside == Approx(0.04).epsilon(0.02));
  CHECK_FALSE(cast(Vec3(-0.05, 0, 0), -Vec3::UnitX()));
}

TEST_CASE("UniformThicknessIsPositiveAndFinite") {
  const TriangleMesh c = cartilagePatch();
  CHECK(uniformThickness(c, 0.003) == std::vector<double>(200, 0.003));
  for (double bad : {0.0, -0.003, std::nan(""), std::numeric_limits<double>::infinity()}) {
    CHECK_THROWS_WITH(uniformThickness(c, bad), Catch::Contains("patch cartilage.stl: uniform thickness") &&
                                                    Catch::Contains("must be finite and > 0"));
  }
}

TEST_CASE("VertexThicknessTextFileIsAveragedToTriangles") {
  TempDir dir;
  const TriangleMesh c = cartilagePatch();
  // h(x, y) = 2 mm + 0.05 x + 0.02 y (linear), written in mm: the triangle mean is h at the centroid.
  auto hAt = [](const Vec3& p) { return 0.002 + 0.05 * p.x() + 0.02 * p.y(); };
  const std::string path = dir.file("thickness map mm.txt");
  {
    std::ofstream out(path);
    out.precision(17);
    out << "# thickness per vertex [mm]\n\n";
    for (const Vec3& v : c.vertices_B) out << 1000.0 * hAt(v) << "\n";
  }
  const std::vector<double> perVertex = readVertexThickness(path, 0.001);
  REQUIRE(perVertex.size() == c.vertices_B.size());
  const std::vector<double> h = thicknessFromVertexValues(c, perVertex);
  for (std::size_t t = 0; t < h.size(); ++t) CHECK(h[t] == Approx(hAt(c.centroids_B[t])).epsilon(1e-12));
  // Read without the mm scale, the values are not plausible metres.
  CHECK_THROWS_WITH(readVertexThickness(path), Catch::Contains(path + ":3:") && Catch::Contains("valueScale 0.001"));
  // One value too few.
  std::vector<double> shortMap(perVertex.begin(), perVertex.end() - 1);
  CHECK_THROWS_WITH(thicknessFromVertexValues(c, shortMap), Catch::Contains("120 values but the mesh has 121 vertices"));
  // A bad line.
  std::ofstream(dir.file("bad.txt")) << "0.002\n0.002 0.003\n";
  CHECK_THROWS_WITH(readVertexThickness(dir.file("bad.txt")), Catch::Contains("bad.txt:2: one value per line"));
  // A non-positive vertex value.
  std::vector<double> withZero = perVertex;
  withZero[7] = 0.0;
  CHECK_THROWS_WITH(thicknessFromVertexValues(c, withZero), Catch::Contains("thickness of vertex 7"));
}

TEST_CASE("VertexThicknessFromAVtpPointDataArrayNamedThickness") {
  TempDir dir;
  const std::string path = dir.file("tri with thickness.vtp");
  std::ofstream(path) << "<?xml version=\"1.0\"?>\n"
                         "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\"><PolyData>\n"
                         "<Piece NumberOfPoints=\"3\" NumberOfPolys=\"1\">\n"
                         "<PointData Scalars=\"thickness\">\n"
                         "<DataArray type=\"Float32\" Name=\"thickness\" format=\"ascii\">0.002 0.003 0.004</DataArray>\n"
                         "<DataArray type=\"Float32\" Name=\"Normals\" NumberOfComponents=\"3\" format=\"ascii\">"
                         "0 0 1 0 0 1 0 0 1</DataArray>\n"
                         "</PointData>\n"
                         "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">"
                         "0 0 0 0.01 0 0 0 0.01 0</DataArray></Points>\n"
                         "<Polys><DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1 2</DataArray>\n"
                         "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">3</DataArray></Polys>\n"
                         "</Piece></PolyData></VTKFile>\n";
  const std::vector<double> v = readVertexThickness(path);
  REQUIRE(v.size() == 3);
  CHECK(v[1] == Approx(0.003));
  const TriangleMesh m = loadMesh(path);
  CHECK(thicknessFromVertexValues(m, v)[0] == Approx(0.003));
  CHECK_THROWS_WITH(readVertexThickness(path, 1.0, "h"), Catch::Contains("no one-component PointData array named \"h\" "
                                                                          "(found: thickness)"));
}

TEST_CASE("Lenhart2015TibialCartilageOverItsSubchondralBoneIsAboutOneAndAHalfMillimetresThick") {
  // Real data: the tibial cartilage surface cast into the tibia's subchondral bone (both in metres, same
  // frame). Measured: median 1.4 mm, 95th percentile 3.4 mm, 81% of the rays hit; the misses are at the
  // cartilage rim, past the bone's edge, and are filled from their neighbours. (The model itself uses a
  // uniform 3 mm.)
  const std::string geometry = kneesim::test::realData("lenhart2015/Geometry");
  if (geometry.empty()) return;
  const std::string dir = geometry + "/";
  const TriangleMesh cart = loadMesh(dir + "lenhart2015-R-tibia-cartilage.stl");
  const TriangleMesh bone = loadMesh(dir + "lenhart2015-R-tibia-subchondral-bone.stl");
  ThicknessReport r;
  std::vector<double> h = thicknessFromBone(cart, bone, {}, &r);
  CHECK(r.hits > 0.75 * static_cast<double>(r.triangles));
  CHECK(r.filledFromNearestVertex == 0);
  CHECK_FALSE(anyContains(r.warnings, "into the bone"));
  std::sort(h.begin(), h.end());
  CHECK(h[h.size() / 2] > 0.001);
  CHECK(h[h.size() / 2] < 0.002);
  CHECK(h[h.size() * 19 / 20] < 0.005);
}
