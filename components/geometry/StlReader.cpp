// STL (the StereoLithography format of 3D Systems, 1987), ASCII and binary. Binary: 80-byte header,
// uint32 n, then n records of 50 bytes (float32 normal[3], float32 vertex[3][3], uint16 attribute),
// little-endian.
// A file is binary exactly when its size is 84 + 50*n: many binary files start their header with
// "solid", so the leading word alone cannot tell.
#include "geometry/MeshReaderDetail.h"

#include <Eigen/Geometry>

#include <sstream>

namespace kneesim::geometry::detail {

namespace {

// Counts facets whose stored normal points clearly against the winding's normal (cosine < -0.5). Zero
// normals are skipped, and so are normals at right angles to the facet, which some exporters write
// (Meshmixer's files here): they say nothing about the orientation.
struct NormalCheck {
  std::size_t checked = 0;
  std::size_t opposite = 0;
  void add(const Vec3& stored, const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 n = (b - a).cross(c - a);
    if (stored.squaredNorm() == 0.0 || n.squaredNorm() == 0.0) return;
    ++checked;
    if (stored.dot(n) < -0.5 * stored.norm() * n.norm()) ++opposite;
  }
  void note(MeshFileData& data) const {
    if (opposite == 0) return;
    std::ostringstream os;
    os << "the stored STL facet normals point against the vertex winding on " << opposite << " of " << checked
       << " facets; KneeSim uses the winding (right-hand rule), so if the stored normals are right the mesh is "
       << (2 * opposite > checked ? "inside out (flip its triangles)" : "partly flipped (set fixOrientation)");
    data.notes.push_back(os.str());
  }
};

MeshFileData readBinaryStl(const std::string& bytes, std::uint32_t n) {
  // Welds while reading: a closed STL surface has about n/2 distinct vertices.
  MeshFileData data;
  data.format = "binary STL";
  TriangleMesh& mesh = data.mesh;
  mesh.triangles.resize(n);
  ExactVertexWelder welder(n / 2 + 16);
  NormalCheck normals;
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data()) + 84;
  for (std::uint32_t i = 0; i < n; ++i, p += 50) {
    float f[12];
    for (int k = 0; k < 12; ++k) f[k] = loadScalar<float>(p + 4 * k, true);
    Vec3 v[3];
    for (int k = 0; k < 3; ++k) {
      v[k] = Vec3(f[3 + 3 * k], f[4 + 3 * k], f[5 + 3 * k]);
      mesh.triangles[i][k] = welder.insert(v[k]);
    }
    normals.add(Vec3(f[0], f[1], f[2]), v[0], v[1], v[2]);
  }
  mesh.vertices_B = welder.take();
  normals.note(data);
  return data;
}

MeshFileData readAsciiStl(const std::string& path, const std::string& bytes) {
  MeshFileData data;
  data.format = "ASCII STL";
  TriangleMesh& mesh = data.mesh;
  TextCursor cur(bytes.data(), bytes.data() + bytes.size());
  std::string_view tok;
  std::vector<std::int32_t> polygon;
  Vec3 stored = Vec3::Zero();
  NormalCheck normals;
  bool inFacet = false;
  auto readVec = [&](const char* what) {
    Vec3 v;
    for (int k = 0; k < 3; ++k) {
      std::string_view t;
      if (!cur.next(t) || !parseDouble(t, v[k])) {
        fail(path, cur.line(), std::string("expected 3 numbers after '") + what + "', got '" + std::string(t) + "'");
      }
    }
    return v;
  };
  while (cur.next(tok)) {
    if (tok == "solid" || tok == "endsolid") {
      cur.skipLine();  // the solid's name
    } else if (tok == "facet") {
      if (inFacet) fail(path, cur.line(), "'facet' inside a facet (missing 'endfacet')");
      inFacet = true;
      polygon.clear();
      stored = Vec3::Zero();
      std::string_view t;
      if (cur.nextOnLine(t)) {
        if (t != "normal") fail(path, cur.line(), "expected 'normal' after 'facet', got '" + std::string(t) + "'");
        stored = readVec("facet normal");
      }
    } else if (tok == "outer") {
      std::string_view t;
      if (!cur.next(t) || t != "loop") fail(path, cur.line(), "expected 'loop' after 'outer'");
    } else if (tok == "vertex") {
      if (!inFacet) fail(path, cur.line(), "'vertex' outside a facet");
      polygon.push_back(static_cast<std::int32_t>(mesh.vertices_B.size()));
      mesh.vertices_B.push_back(readVec("vertex"));
    } else if (tok == "endloop") {
    } else if (tok == "endfacet") {
      if (!inFacet) fail(path, cur.line(), "'endfacet' without 'facet'");
      if (polygon.size() < 3) {
        std::ostringstream os;
        os << "facet with " << polygon.size() << " vertices (a triangle needs 3)";
        fail(path, cur.line(), os.str());
      }
      const std::size_t first = mesh.triangles.size();
      appendFan(polygon.data(), polygon.size(), mesh.triangles);
      for (std::size_t t = first; t < mesh.triangles.size(); ++t) {
        const Tri& tri = mesh.triangles[t];
        normals.add(stored, mesh.vertices_B[std::size_t(tri[0])], mesh.vertices_B[std::size_t(tri[1])],
                    mesh.vertices_B[std::size_t(tri[2])]);
      }
      inFacet = false;
    } else {
      fail(path, cur.line(), "unexpected '" + std::string(tok.substr(0, 40)) + "' in ASCII STL (expected facet, " +
                                 "outer loop, vertex, endloop, endfacet or endsolid)");
    }
  }
  if (inFacet) fail(path, cur.line(), "file ends inside a facet (missing 'endfacet')");
  if (mesh.triangles.empty()) fail(path, 0, "ASCII STL without facets");
  normals.note(data);
  return data;
}

}  // namespace

MeshFileData readStl(const std::string& path, const std::string& bytes) {
  const std::uint64_t size = bytes.size();
  std::uint32_t n = 0;
  if (size >= 84) n = loadScalar<std::uint32_t>(reinterpret_cast<const unsigned char*>(bytes.data()) + 80, true);
  const bool sizeMatches = size >= 84 && 84 + 50 * std::uint64_t(n) == size;

  std::size_t first = bytes.find_first_not_of(" \t\r\n");
  const bool startsWithSolid = first != std::string::npos && bytes.compare(first, 5, "solid") == 0;

  if (sizeMatches) return readBinaryStl(bytes, n);
  MeshFileData data;
  if (startsWithSolid) {
    try {
      data = readAsciiStl(path, bytes);
    } catch (const MeshError& e) {
      if (size >= 84 && bytes.find('\0') != std::string::npos) {
        std::ostringstream os;
        os << e.what() << " (the file starts with 'solid' but contains binary bytes: if it is a binary STL, it is "
           << "truncated or padded: its header says " << n << " triangles = " << 84 + 50 * std::uint64_t(n)
           << " bytes, the file has " << size << ")";
        throw MeshError(os.str());
      }
      throw;
    }
  } else if (size < 84) {
    std::ostringstream os;
    os << "only " << size << " bytes: too short for a binary STL (at least 84) and no 'solid' for an ASCII one";
    fail(path, 0, os.str());
  } else {
    std::ostringstream os;
    os << "binary STL whose header says " << n << " triangles (" << 84 + 50 * std::uint64_t(n)
       << " bytes) but the file has " << size << " bytes: truncated or not an STL file";
    fail(path, 0, os.str());
  }
  // STL repeats every vertex per triangle: merge them so that triangles share vertices.
  weldExactVertices(data.mesh.vertices_B, data.mesh.triangles);
  return data;
}

}  // namespace kneesim::geometry::detail
