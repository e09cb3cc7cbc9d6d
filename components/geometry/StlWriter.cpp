#include "geometry/StlWriter.h"

#include "io/WholeFile.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <stdexcept>

namespace kneesim::geometry {

void writeBinaryStl(const std::string& path, const TriangleMesh& mesh, const std::string& header) {
  std::string out;  // written whole at the end
  out.reserve(84 + 50 * mesh.triangles.size());
  char head[80] = {};
  std::memcpy(head, header.data(), std::min<std::size_t>(header.size(), sizeof head));
  out.append(head, sizeof head);
  const auto count = static_cast<std::uint32_t>(mesh.triangles.size());
  out.append(reinterpret_cast<const char*>(&count), sizeof count);
  for (const Tri& t : mesh.triangles) {
    const Vec3& v0 = mesh.vertices_B[static_cast<std::size_t>(t[0])];
    const Vec3& v1 = mesh.vertices_B[static_cast<std::size_t>(t[1])];
    const Vec3& v2 = mesh.vertices_B[static_cast<std::size_t>(t[2])];
    const Vec3 n = (v1 - v0).cross(v2 - v0);
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    float record[12];
    for (int k = 0; k < 3; ++k) record[k] = static_cast<float>(length > 0 ? n[k] / length : 0.0);
    for (int k = 0; k < 3; ++k) {
      record[3 + k] = static_cast<float>(v0[k]);
      record[6 + k] = static_cast<float>(v1[k]);
      record[9 + k] = static_cast<float>(v2[k]);
    }
    out.append(reinterpret_cast<const char*>(record), sizeof record);
    const std::uint16_t attribute = 0;
    out.append(reinterpret_cast<const char*>(&attribute), sizeof attribute);
  }
  io::writeWholeFile(path, out);
}

}  // namespace kneesim::geometry
