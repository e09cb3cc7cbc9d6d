#pragma once
// The body of every mesh fuzzer: read the bytes as a file of one format (welding too, which follows the
// indices), accept a MeshError, and check what a successful read promises: every triangle names an
// existing vertex. Anything else (another exception, a sanitizer report, a trap) is a finding.
#include "geometry/MeshReader.h"

#include <cstddef>
#include <cstdint>
#include <string>

namespace kneesim::fuzz {

inline int fuzzMeshReader(const char* pseudoPath, const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  geometry::MeshReadOptions options;
  options.weldVertices = (size % 2) == 1;  // both paths, chosen by a bit the fuzzer controls
  try {
    const geometry::MeshFileData read = geometry::readMeshBytes(pseudoPath, bytes, options);
    const auto vertexCount = static_cast<std::int64_t>(read.mesh.vertices_B.size());
    for (const geometry::Tri& t : read.mesh.triangles) {
      for (int k = 0; k < 3; ++k) {
        if (t[k] < 0 || t[k] >= vertexCount) __builtin_trap();
      }
    }
    for (const auto& [name, values] : read.pointData) {
      if (values.size() != read.mesh.vertices_B.size()) __builtin_trap();
    }
  } catch (const geometry::MeshError&) {
  }
  return 0;
}

}  // namespace kneesim::fuzz
