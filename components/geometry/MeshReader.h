#pragma once
// Reads a triangle surface from a file, choosing the format by the extension (case-insensitive):
//   .stl  ASCII or binary. Binary is recognised by its size, 84 + 50*n bytes, even when the 80-byte
//         header starts with "solid". STL stores every triangle with its own three vertices; the reader
//         merges exactly coincident vertices so that triangles share vertices (neighbours need this).
//   .obj  v and f lines; polygons are fan-triangulated; indices may be negative (relative) and may
//         carry texture/normal parts (1/2/3, 1//3). Everything else (vn, vt, g, usemtl, l ...) is skipped.
//   .vtp  VTK XML PolyData: DataArray format ascii, binary (inline base64) or appended (raw or base64),
//         header_type UInt32 or UInt64, byte_order Little/BigEndian, compressor vtkZLibDataCompressor when
//         KneeSim was built with zlib (see meshReaderHasZlib()). Polys (connectivity + offsets) are
//         fan-triangulated, Strips are triangulated keeping the strip's orientation; Verts and Lines are
//         ignored. Several Pieces are concatenated. Single-component PointData arrays are kept.
//   .ply  ascii, binary_little_endian (and binary_big_endian): vertex x/y/z of any numeric type, face list
//         (count uchar/int..., indices int/uint...) named vertex_indices or vertex_index; other elements and
//         properties are skipped.
// Vertex order: OBJ, PLY and VTP keep the file's vertex order (so per-vertex data files line up);
// STL vertices are numbered in order of first appearance. Triangle order is the file's order.
// The winding is the file's: the normal is (v1-v0)x(v2-v0) (right-hand rule), stored STL normals are
// not used (a disagreement is reported in MeshFileData::notes).
// Errors throw MeshError naming the file, and the line (text formats) or byte offset (binary).
#include "geometry/TriangleMesh.h"

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace kneesim::geometry {

struct MeshReadOptions {
  double scale = 1.0;         // multiplies every coordinate [-], e.g. 0.001 turns a file in mm into metres; must be > 0
  bool weldVertices = false;  // also merge exactly coincident vertices of OBJ/PLY/VTP (STL always merges); renumbers vertices
};

// A mesh that cannot be read or used. what() is the full message; problems() lists the individual errors.
class MeshError : public std::runtime_error {
 public:
  explicit MeshError(const std::string& message, std::vector<std::string> problems = {});
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

// Everything a reader found in a file.
struct MeshFileData {
  TriangleMesh mesh;                                      // vertices_B (scaled) and triangles; finalize fields empty
  std::string format;                                     // e.g. "binary STL", "VTP (appended raw, zlib)"
  std::vector<std::string> notes;                         // observations worth a warning (ignored cells, normals)
  std::map<std::string, std::vector<double>> pointData;   // VTP one-component PointData arrays by Name, unscaled
  std::map<std::string, std::vector<double>> cellData;    // VTP one-component CellData arrays by Name, one value per triangle
};

// Reads the file at path (which may contain spaces). Throws MeshError.
MeshFileData readMeshFile(const std::string& path, const MeshReadOptions& opts = {});

// Reads a mesh file's content held in memory: the extension of `name` picks the format, and `name` is the
// source in messages and in mesh.sourceFile (e.g. "femur.stl"). Throws MeshError, as readMeshFile does.
MeshFileData readMeshBytes(const std::string& name, const std::string& bytes, const MeshReadOptions& opts = {});

// The mesh only. Throws MeshError.
TriangleMesh readMesh(const std::string& path, const MeshReadOptions& opts = {});

// True when VTP files compressed with vtkZLibDataCompressor can be read (KneeSim was built with zlib).
bool meshReaderHasZlib();

}  // namespace kneesim::geometry
