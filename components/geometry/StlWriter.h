#pragma once
// Writes a triangle mesh as binary STL: an 80-byte header, the triangle count, then per triangle the unit
// normal (v1-v0)x(v2-v0), the three vertices (float32, little-endian, the mesh's units) and a zero attribute.
// The vertices are those of mesh.vertices_B, so the file is in the mesh's own frame; STL keeps no shared
// vertices, and MeshReader merges coincident ones on reading back.
#include "geometry/TriangleMesh.h"

#include <string>

namespace kneesim::geometry {

// `header` is cut to 80 bytes and padded with zero bytes. Written whole (a temporary
// name, then renamed); throws io::FileAccessError (a std::runtime_error) naming the path and reason if it cannot be.
void writeBinaryStl(const std::string& path, const TriangleMesh& mesh, const std::string& header);

}  // namespace kneesim::geometry
