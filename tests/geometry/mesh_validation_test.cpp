// Load-time mesh checks: each broken mesh gets a message naming the file, the element and the fix;
// repairs do what they say; finalizeMesh's per-triangle quantities match analytic references.
#include "TempDir.h"

#include "geometry/MeshGenerators.h"
#include "geometry/MeshLoader.h"
#include "geometry/MeshTopology.h"
#include "geometry/MeshValidation.h"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

using namespace kneesim::geometry;
namespace fs = std::filesystem;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A fresh directory for the test's files, removed at the end.
struct TempDir : kneesim::test::TempDir {
  TempDir() : kneesim::test::TempDir("mesh validation") {}
};

void writeObj(const std::string& path, const TriangleMesh& m) {
  std::ofstream out(path);
  out.precision(17);
  for (const Vec3& v : m.vertices_B) out << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (const Tri& t : m.triangles) out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
}

bool anyContains(const std::vector<std::string>& messages, const std::string& needle) {
  for (const std::string& m : messages) {
    if (m.find(needle) != std::string::npos) return true;
  }
  return false;
}

// A patch in metres with a name, as if read from a file.
TriangleMesh namedGrid(int n = 4) {
  TriangleMesh m = makeGridPatch(n, n, 0.02, 0.02);
  m.sourceFile = "tibia cartilage.stl";
  return m;
}

// A Moebius band: n quads around a circle, the cross-section turning by pi.
TriangleMesh moebius(int n) {
  TriangleMesh m;
  m.sourceFile = "moebius.obj";
  for (int i = 0; i < n; ++i) {
    const double theta = 2 * kPi * i / n, phi = theta / 2;
    const Vec3 radial(std::cos(theta), std::sin(theta), 0), c = 0.05 * radial;
    const Vec3 w = 0.01 * (std::cos(phi) * radial + std::sin(phi) * Vec3::UnitZ());
    m.vertices_B.push_back(c - w);  // bottom 2i
    m.vertices_B.push_back(c + w);  // top 2i+1
  }
  for (int i = 0; i < n; ++i) {
    const int b = 2 * i, t = 2 * i + 1;
    // After the last quad the band closes with its rows swapped.
    const int nb = i + 1 < n ? 2 * (i + 1) : 1, nt = i + 1 < n ? 2 * (i + 1) + 1 : 0;
    m.triangles.emplace_back(b, nb, nt);
    m.triangles.emplace_back(b, nt, t);
  }
  return m;
}

}  // namespace

TEST_CASE("CleanGridPatchPassesWithItsOpenBoundaryReportedAsInfo") {
  const MeshReport r = validateMesh(namedGrid(10));
  CHECK(r.ok());
  CHECK(r.warnings.empty());
  CHECK(r.boundaryEdges == 40);
  CHECK(r.boundaryLoops == 1);
  CHECK(r.parts == 1);
  CHECK(anyContains(r.info, "tibia cartilage.stl: open surface: 40 boundary edges in 1 loop"));
}

TEST_CASE("ClosedIcosphereHasNoBoundaryAndEulerCharacteristicTwo") {
  const TriangleMesh m = makeIcosphere(0.02, 3);
  const MeshReport r = validateMesh(m);
  CHECK(r.ok());
  CHECK(r.boundaryEdges == 0);
  const EdgeTopology topo = buildEdgeTopology(m);
  CHECK(static_cast<long>(m.vertices_B.size()) - static_cast<long>(topo.edges.size()) +
            static_cast<long>(m.triangles.size()) == 2);
}

TEST_CASE("MillimetreMeshInAMetreModelGetsTheUnitWarningNamingTheFile") {
  TempDir dir;
  TriangleMesh mm = makeGridPatch(6, 6, 100.0, 100.0);  // a 100 mm patch written in mm
  const std::string path = dir.file("Tibial Insert mm.obj");
  writeObj(path, mm);
  MeshReport r;
  loadMesh(path, {}, &r);
  REQUIRE(r.warnings.size() == 1);
  CHECK_THAT(r.warnings[0], Catch::Contains(path + " is 141 units across") && Catch::Contains("millimetres") &&
                                Catch::Contains("set scale 0.001"));
  // Scaled to metres, it is fine.
  MeshLoadOptions opts;
  opts.read.scale = 0.001;
  loadMesh(path, opts, &r);
  CHECK(r.warnings.empty());
  CHECK(r.boundingBoxDiagonal == Approx(0.1 * std::sqrt(2.0)));
}

TEST_CASE("SubMillimetreMeshGetsTheScaledTwiceWarning") {
  TriangleMesh m = makeGridPatch(2, 2, 1e-4, 1e-4);
  m.sourceFile = "tiny.stl";
  const MeshReport r = validateMesh(m);
  REQUIRE(r.warnings.size() == 1);
  CHECK_THAT(r.warnings[0], Catch::Contains("tiny.stl is 0.000141 units across") && Catch::Contains("under 1 mm"));
}

TEST_CASE("NanVertexIsAnErrorNamingTheFileAndTheVertex") {
  TempDir dir;
  const std::string path = dir.file("broken export.obj");
  std::ofstream(path) << "v 0 0 0\nv nan 0.01 0\nv 0 0.01 0\nv 0.01 0.01 0\nf 1 2 3\nf 2 4 3\n";
  try {
    loadMesh(path);
    FAIL("no error");
  } catch (const MeshError& e) {
    CHECK_THAT(e.what(), Catch::Contains(path + ": vertex 1 has a non-finite coordinate") && Catch::Contains("fix:"));
    CHECK(e.problems().size() == 1);
  }
}

TEST_CASE("NonManifoldEdgeIsAnErrorNamingItsVertices") {
  TriangleMesh m;
  m.sourceFile = "fin.stl";
  m.vertices_B = {Vec3(0, 0, 0), Vec3(0.01, 0, 0), Vec3(0.005, 0.01, 0), Vec3(0.005, -0.01, 0), Vec3(0.005, 0, 0.01)};
  m.triangles = {Tri(0, 1, 2), Tri(1, 0, 3), Tri(0, 1, 4)};  // three triangles on edge 0-1
  const MeshReport r = validateMesh(m);
  CHECK(r.nonManifoldEdges == 1);
  CHECK(anyContains(r.errors, "fin.stl: edge (vertex 0, vertex 1) is shared by 3 triangles (0, 1, 2): non-manifold"));
}

TEST_CASE("FlippedTriangleIsAnErrorNamingTheTrianglePairs") {
  TriangleMesh m = namedGrid();
  std::swap(m.triangles[11][1], m.triangles[11][2]);  // an interior triangle
  const MeshReport r = validateMesh(m);
  CHECK_FALSE(r.ok());
  CHECK(r.inconsistentEdges == 3);  // an interior triangle disagrees with all three neighbours
  CHECK(r.flippedTriangles == 1);
  CHECK(anyContains(r.errors, "tibia cartilage.stl: triangles 10 and 11 both traverse their shared edge (vertex 12 -> "
                              "vertex 6) the same way: inconsistent orientation"));
  CHECK(anyContains(r.errors, "and 11 both traverse"));
  CHECK(anyContains(r.errors, "1 triangle is flipped against the majority of their part: 11"));
}

TEST_CASE("FixOrientationFlipsTheMinorityBackWithAWarning") {
  const TriangleMesh good = namedGrid();
  TriangleMesh m = good;
  // Flip all but two triangles: the two are the minority and get flipped, the others stay.
  for (std::size_t t = 2; t < m.triangles.size(); ++t) std::swap(m.triangles[t][1], m.triangles[t][2]);
  const TriangleMesh flippedMajority = m;
  MeshValidationOptions opts;
  opts.fixOrientation = true;
  const MeshReport r = repairMesh(m, opts);
  CHECK(r.ok());
  CHECK(anyContains(r.warnings, "reoriented 2 triangles to agree with the majority of their part (fixOrientation): 0, 1"));
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    CHECK(m.triangles[t] == (t < 2 ? Tri(good.triangles[t][0], good.triangles[t][2], good.triangles[t][1])
                                   : flippedMajority.triangles[t]));
  }
  CHECK(validateMesh(m).ok());
}

TEST_CASE("MoebiusBandIsReportedAsNotOrientable") {
  const MeshReport r = validateMesh(moebius(24));
  CHECK(anyContains(r.errors, "moebius.obj: the part containing triangle 0 (48 triangles) is not orientable"));
}

TEST_CASE("DegenerateTrianglesAreErrorsUnlessDroppedThenAWarningWithTheCount") {
  TriangleMesh m = namedGrid();
  const std::size_t n = m.triangles.size();
  m.vertices_B.push_back(Vec3(0.05, 0.05, 0));
  m.vertices_B.push_back(Vec3(0.06, 0.05, 0));
  m.vertices_B.push_back(Vec3(0.07, 0.05, 0));  // collinear: zero area
  const auto v = static_cast<std::int32_t>(m.vertices_B.size());
  m.triangles.emplace_back(v - 3, v - 2, v - 1);
  m.triangles.emplace_back(0, 0, 1);  // repeated vertex
  MeshReport r = validateMesh(m);
  CHECK(r.degenerateTriangles == 2);
  CHECK(anyContains(r.errors, "tibia cartilage.stl: triangle " + std::to_string(n) + " (vertices 25, 26, 27) is "
                              "degenerate: area 0"));
  CHECK(anyContains(r.errors, "triangle " + std::to_string(n + 1) + " (vertices 0, 0, 1) is degenerate: it repeats a vertex"));
  MeshValidationOptions drop;
  drop.dropDegenerate = true;
  r = repairMesh(m, drop);
  CHECK(r.ok());
  CHECK(m.triangles.size() == n);
  CHECK(anyContains(r.warnings, "dropped 2 degenerate triangles (dropDegenerate)"));
}

TEST_CASE("DuplicateTrianglesWarnAndCanBeRemoved") {
  TriangleMesh m = namedGrid();
  const std::size_t n = m.triangles.size();
  m.triangles.emplace_back(m.triangles[3][1], m.triangles[3][2], m.triangles[3][0]);  // same set, rotated
  MeshReport r = validateMesh(m);
  CHECK(r.ok());  // a warning only: the topology checks leave the copy out
  CHECK(r.duplicateTriangles == 1);
  CHECK(anyContains(r.warnings, "triangle " + std::to_string(n) + " (vertices 7, 6, 1) duplicates triangle 3: its "
                                "contact force would count twice"));
  MeshValidationOptions remove;
  remove.removeDuplicates = true;
  r = repairMesh(m, remove);
  CHECK(m.triangles.size() == n);
  CHECK(anyContains(r.warnings, "removed 1 duplicate triangles"));
}

TEST_CASE("CoincidentVerticesWarnAndWeldingJoinsTheSurface") {
  TempDir dir;
  const std::string path = dir.file("split.obj");
  // Two triangles of a square, each with its own copy of the diagonal's vertices.
  std::ofstream(path) << "v 0 0 0\nv 0.01 0 0\nv 0.01 0.01 0\nv 0 0 0\nv 0.01 0.01 0\nv 0 0.01 0\nf 1 2 3\nf 4 5 6\n";
  MeshReport r;
  loadMesh(path, {}, &r);
  CHECK(r.coincidentVertices == 2);
  CHECK(r.boundaryEdges == 6);
  CHECK(anyContains(r.warnings, "2 vertices lie exactly on another vertex (e.g. vertex 3 = vertex 0)"));
  MeshLoadOptions weld;
  weld.read.weldVertices = true;
  const TriangleMesh m = loadMesh(path, weld, &r);
  CHECK(m.vertices_B.size() == 4);
  CHECK(r.boundaryEdges == 4);
  CHECK(r.coincidentVertices == 0);
  CHECK(m.neighbours.size() == 2);  // now they are neighbours
}

TEST_CASE("LoadMeshThrowsOneMeshErrorListingEveryError") {
  TempDir dir;
  const std::string path = dir.file("bad.obj");
  std::ofstream(path) << "v 0 0 0\nv 0.01 0 0\nv 0 0.01 0\nv 0.01 0.01 inf\nv 0 0 0.01\n"
                         "f 1 2 3\nf 2 1 5\nf 1 2 4\n";  // inf vertex, and three triangles on edge 1-2
  try {
    loadMesh(path);
    FAIL("no error");
  } catch (const MeshError& e) {
    CHECK(e.problems().size() == 2);
    CHECK_THAT(e.what(), Catch::Contains("bad.obj: cannot use this mesh for contact (2 errors)") &&
                             Catch::Contains("non-finite") && Catch::Contains("non-manifold"));
  }
}

TEST_CASE("MessagesOfOneKindAreCappedAndTheRestCounted") {
  TriangleMesh m = namedGrid(10);
  const std::size_t n = m.triangles.size();
  for (std::size_t t = 0; t < 30; ++t) m.triangles.push_back(m.triangles[t]);
  MeshValidationOptions opts;
  opts.maxListed = 5;
  const MeshReport r = validateMesh(m, opts);
  CHECK(r.duplicateTriangles == 30);
  CHECK(r.warnings.size() == 6);
  CHECK(anyContains(r.warnings, "... and 25 more duplicate triangles"));
  CHECK(n == 200);
}

TEST_CASE("EmptyMeshIsAnError") {
  TriangleMesh m;
  m.sourceFile = "empty.vtp";
  CHECK(anyContains(validateMesh(m).errors, "empty.vtp: the mesh has no triangles"));
}

TEST_CASE("FinalizeGivesUnitNormalsCentroidsAreasAndTheVertexSharingNeighbours") {
  for (const TriangleMesh& m : {makeGridPatch(7, 5, 0.07, 0.05), makeIcosphere(0.03, 2), makeCylinder(0.01, 0.02, 12, 3)}) {
    const std::size_t n = m.triangles.size();
    REQUIRE(m.neighbourStart.size() == n + 1);
    std::vector<std::set<std::int32_t>> touching(m.vertices_B.size());
    for (std::size_t t = 0; t < n; ++t) {
      for (int k = 0; k < 3; ++k) touching[static_cast<std::size_t>(m.triangles[t][k])].insert(static_cast<std::int32_t>(t));
    }
    for (std::size_t t = 0; t < n; ++t) {
      CHECK(m.normals_B[t].norm() == Approx(1.0));
      const Vec3 c = (m.vertices_B[static_cast<std::size_t>(m.triangles[t][0])] +
                      m.vertices_B[static_cast<std::size_t>(m.triangles[t][1])] +
                      m.vertices_B[static_cast<std::size_t>(m.triangles[t][2])]) / 3.0;
      CHECK((m.centroids_B[t] - c).norm() < 1e-15);
      // Brute force: every other triangle sharing a vertex, ascending.
      std::set<std::int32_t> expected;
      for (int k = 0; k < 3; ++k) {
        const auto& s = touching[static_cast<std::size_t>(m.triangles[t][k])];
        expected.insert(s.begin(), s.end());
      }
      expected.erase(static_cast<std::int32_t>(t));
      const std::vector<std::int32_t> row(m.neighbours.begin() + m.neighbourStart[t], m.neighbours.begin() + m.neighbourStart[t + 1]);
      CHECK(row == std::vector<std::int32_t>(expected.begin(), expected.end()));
    }
  }
  // A grid's areas sum to its size exactly; an interior grid triangle touches 12 others.
  const TriangleMesh g = makeGridPatch(7, 5, 0.07, 0.05);
  double area = 0;
  for (double a : g.areas) area += a;
  CHECK(area == Approx(0.07 * 0.05).epsilon(1e-12));
  CHECK(g.neighbourStart[2 * 8 + 1] - g.neighbourStart[2 * 8] == 12);
}

TEST_CASE("SphereAreaAndNormalsSumTo4PiR2WithinTheDiscretisationError") {
  // Flat triangles inscribed in the sphere have less area than it. For the icosphere the relative
  // deficit is 0.48% at 1280 triangles and 0.12% at 5120, shrinking 4x per subdivision (error ~ h^2);
  // the tolerance is 0.2% at 5120 triangles. A closed surface's area-weighted normals sum to zero
  // (to round-off), and the projected area sum A_i n_i . c_i / |c_i| is within 0.2% of 4 pi r^2 too.
  const double r = 0.02, exact = 4 * kPi * r * r;
  auto deficit = [&](const TriangleMesh& m) {
    double area = 0;
    for (double a : m.areas) area += a;
    return (exact - area) / exact;
  };
  const TriangleMesh s4 = makeIcosphere(r, 4);
  REQUIRE(s4.triangles.size() == 5120);
  const double e3 = deficit(makeIcosphere(r, 3)), e4 = deficit(s4);
  CHECK(e4 > 0);
  CHECK(e4 < 0.002);
  CHECK(e3 / e4 == Approx(4.0).epsilon(0.05));  // second-order convergence
  Vec3 sumN = Vec3::Zero();
  double projected = 0;
  for (std::size_t t = 0; t < s4.triangles.size(); ++t) {
    sumN += s4.areas[t] * s4.normals_B[t];
    CHECK(s4.normals_B[t].dot(s4.centroids_B[t]) > 0);  // outward
    projected += s4.areas[t] * s4.normals_B[t].dot(s4.centroids_B[t].normalized());
  }
  CHECK(sumN.norm() < 1e-14 * exact);
  CHECK(std::abs(projected - exact) / exact < 0.002);
  // The UV sphere converges the same way; 40 x 80 (6240 triangles) is 0.13% short, within 0.2% too.
  const TriangleMesh uv = makeUvSphere(r, 40, 80);
  CHECK(uv.triangles.size() == 6240);
  CHECK(deficit(uv) > 0);
  CHECK(deficit(uv) < 0.002);
  CHECK(validateMesh(uv).ok());
}

TEST_CASE("GeneratedMeshesAreValidAndFaceOutward") {
  const TriangleMesh cap = makeSphericalCap(0.03, 0.6, 8, 24);
  CHECK(cap.triangles.size() == 24 * 15);
  MeshReport r = validateMesh(cap);
  CHECK(r.ok());
  CHECK(r.boundaryLoops == 1);
  for (std::size_t t = 0; t < cap.triangles.size(); ++t) CHECK(cap.normals_B[t].dot(cap.centroids_B[t]) > 0);
  const TriangleMesh cyl = makeCylinder(0.01, 0.04, 16, 4, true);
  r = validateMesh(cyl);
  CHECK(r.ok());
  CHECK(r.boundaryEdges == 0);
  for (std::size_t t = 0; t < cyl.triangles.size(); ++t) CHECK(cyl.normals_B[t].dot(cyl.centroids_B[t]) > 0);
  // A reflection keeps the normals outward.
  TriangleMesh mirrored = makeIcosphere(0.01, 1);
  transformMesh(mirrored, Eigen::Vector3d(-1, 1, 1).asDiagonal(), Vec3(0, 0, 0));
  for (std::size_t t = 0; t < mirrored.triangles.size(); ++t) CHECK(mirrored.normals_B[t].dot(mirrored.centroids_B[t]) > 0);
}
