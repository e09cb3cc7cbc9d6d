// writeBinaryStl: what it writes, MeshReader reads back as the same surface.
#include "geometry/MeshGenerators.h"
#include "geometry/MeshReader.h"
#include "geometry/StlWriter.h"

#include <Eigen/Geometry>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

using namespace kneesim::geometry;
namespace fs = std::filesystem;

namespace {

std::string scratchFile(const std::string& name) {
  std::random_device entropy;
  const fs::path dir = fs::temp_directory_path() / ("kneesim-stl-writer-" + std::to_string(entropy()));
  fs::create_directories(dir);
  return (dir / name).string();
}

}  // namespace

TEST_CASE("WrittenBinaryStlReadsBackAsTheSameSurfaceToFloatPrecision") {
  TriangleMesh m = makeSphericalCap(0.02, 1.0, 6, 12);
  transformMesh(m, Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()).toRotationMatrix(), Vec3(0.01, -0.02, 0.3));
  const std::string path = scratchFile("cap.stl");
  writeBinaryStl(path, m, "KneeSim test surface (metres)");
  CHECK(fs::file_size(path) == 84 + 50 * m.triangleCount());
  const MeshFileData d = readMeshFile(path);
  CHECK(d.format == "binary STL");
  CHECK(d.notes.empty());  // the stored normals agree with the winding
  REQUIRE(d.mesh.triangleCount() == m.triangleCount());
  REQUIRE(d.mesh.vertices_B.size() == m.vertices_B.size());  // STL's repeated corners merged back
  for (std::size_t t = 0; t < m.triangleCount(); ++t)
    for (int k = 0; k < 3; ++k) {
      const Vec3 written = m.vertices_B[static_cast<std::size_t>(m.triangles[t][k])];
      const Vec3 read = d.mesh.vertices_B[static_cast<std::size_t>(d.mesh.triangles[t][k])];
      CHECK((read - written).norm() <= 1e-7 * written.norm());  // float32: 6e-8 relative
    }
  fs::remove_all(fs::path(path).parent_path());
}

TEST_CASE("StlHeaderIsCutToEightyBytesAndZeroPadded") {
  const TriangleMesh m = makeGridPatch(1, 1, 0.01, 0.01);
  const std::string path = scratchFile("grid.stl");
  writeBinaryStl(path, m, std::string(100, 'h'));
  std::ifstream in(path, std::ios::binary);
  std::string head(80, '\0');
  in.read(head.data(), 80);
  CHECK(head == std::string(80, 'h'));
  writeBinaryStl(path, m, "short");
  std::ifstream again(path, std::ios::binary);
  again.read(head.data(), 80);
  CHECK(head == std::string("short") + std::string(75, '\0'));
  CHECK(fs::file_size(path) == 84 + 50 * 2);
  fs::remove_all(fs::path(path).parent_path());
}

TEST_CASE("WritingStlIntoAMissingFolderNamesThePath") {
  CHECK_THROWS_WITH(writeBinaryStl("/nonexistent-folder/x.stl", makeGridPatch(1, 1, 0.01, 0.01), "h"),
                    Catch::Contains("/nonexistent-folder/x.stl"));
}
