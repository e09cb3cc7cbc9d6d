// Wavefront OBJ (the text geometry format of Wavefront Technologies' Advanced Visualizer, as documented
// in its "Object Files (.obj)" appendix): "v x y z [w]" and "f i j k ..." lines. A face index is 1-based,
// or negative to count back from the last vertex defined so far; "i/t", "i/t/n" and "i//n" keep only i. Polygons are
// fan-triangulated. Other statements (vn, vt, g, o, s, usemtl, mtllib, l, p) are skipped.
#include "geometry/MeshReaderDetail.h"

#include <limits>
#include <sstream>

namespace kneesim::geometry::detail {

namespace {
// Vertex indices are stored as int32 (Tri): an index is usable only below this.
constexpr std::int64_t kMaxVertexIndex = std::numeric_limits<std::int32_t>::max();
}  // namespace

MeshFileData readObj(const std::string& path, const std::string& bytes) {
  MeshFileData data;
  data.format = "OBJ";
  TriangleMesh& mesh = data.mesh;
  TextCursor cur(bytes.data(), bytes.data() + bytes.size());
  std::string_view tok;
  std::vector<std::int32_t> polygon;
  std::vector<int> faceLines;  // line of each triangle's face, for the range check at the end
  std::size_t skippedLines = 0, skippedPoints = 0;
  while (cur.next(tok)) {
    const int line = cur.line();
    if (tok.front() == '#') {
      cur.skipLine();
    } else if (tok == "v") {
      Vec3 v;
      for (int k = 0; k < 3; ++k) {
        std::string_view t;
        if (!cur.nextOnLine(t) || !parseDouble(t, v[k])) {
          fail(path, line, "a 'v' line needs 3 coordinates, got '" + std::string(t) + "'");
        }
      }
      mesh.vertices_B.push_back(v);
      cur.skipLine();  // optional w
    } else if (tok == "f" || tok == "fo") {
      polygon.clear();
      std::string_view t;
      while (cur.nextOnLine(t)) {
        if (t.front() == '#') break;
        const std::string_view indexPart = t.substr(0, t.find('/'));
        std::int64_t idx = 0;
        if (!parseInt(indexPart, idx) || idx == 0) {
          fail(path, line, "bad face vertex '" + std::string(t) + "' (OBJ indices are 1-based or negative)");
        }
        const auto nv = static_cast<std::int64_t>(mesh.vertices_B.size());
        if (idx < 0) {
          idx = nv + idx;  // -1 is the last vertex defined so far
          if (idx < 0) {
            std::ostringstream os;
            os << "relative face index " << std::string(indexPart) << " reaches before the first vertex (only "
               << nv << " defined so far)";
            fail(path, line, os.str());
          }
        } else {
          idx -= 1;
        }
        // Checked in 64 bits before narrowing: an index above 2^31 must not wrap to a valid one.
        if (idx >= kMaxVertexIndex) {
          std::ostringstream os;
          os << "face vertex " << std::string(indexPart) << " is beyond any mesh KneeSim can hold (at most "
             << kMaxVertexIndex << " vertices); the file is corrupt or the index was written wrongly";
          fail(path, line, os.str());
        }
        polygon.push_back(static_cast<std::int32_t>(idx));
      }
      if (polygon.size() < 3) {
        std::ostringstream os;
        os << "a face needs at least 3 vertices, this one has " << polygon.size();
        fail(path, line, os.str());
      }
      appendFan(polygon.data(), polygon.size(), mesh.triangles);
      faceLines.resize(mesh.triangles.size(), line);
      cur.skipLine();
    } else {
      if (tok == "l") ++skippedLines;
      if (tok == "p") ++skippedPoints;
      cur.skipLine();
    }
  }
  // Forward references are legal OBJ, so the range is checked once all vertices are known.
  const auto nv = static_cast<std::int32_t>(mesh.vertices_B.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      if (mesh.triangles[t][k] < 0 || mesh.triangles[t][k] >= nv) {
        std::ostringstream os;
        os << "face vertex " << mesh.triangles[t][k] + 1 << " does not exist (the file has " << nv << " vertices)";
        fail(path, faceLines[t], os.str());
      }
    }
  }
  if (skippedLines + skippedPoints > 0) {
    std::ostringstream os;
    os << "ignored " << skippedLines << " line and " << skippedPoints << " point statements (only faces are used)";
    data.notes.push_back(os.str());
  }
  return data;
}

}  // namespace kneesim::geometry::detail
