// Format dispatch, scaling and welding shared by every reader, plus the small helpers of MeshReaderDetail.h.
#include "geometry/MeshReader.h"

#include "geometry/MeshReaderDetail.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace kneesim::geometry {

MeshError::MeshError(const std::string& message, std::vector<std::string> problems)
    : std::runtime_error(message), problems_(std::move(problems)) {}

bool meshReaderHasZlib() {
#ifdef KNEESIM_HAVE_ZLIB
  return true;
#else
  return false;
#endif
}

namespace detail {

std::string readWholeFile(const std::string& path) {
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored)) {
    throw MeshError(path + " is a directory, not a file: give the path of the mesh file inside it");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MeshError(path + ": cannot open the mesh file (check the path and that the file exists)");
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  std::string bytes(static_cast<std::size_t>(std::max<std::streamoff>(size, 0)), '\0');
  if (size > 0 && !in.read(bytes.data(), size)) throw MeshError(path + ": cannot read the mesh file");
  return bytes;
}

void fail(const std::string& path, int line, const std::string& message) {
  std::ostringstream os;
  os << path;  // "path:12: message", as every other reader, so that editors and terminals jump to the line
  if (line > 0) os << ":" << line;
  os << ": " << message;
  throw MeshError(os.str());
}

bool parseDouble(std::string_view token, double& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty()) return false;
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, value);
  return result.ec == std::errc() && result.ptr == end;
}

bool parseInt(std::string_view token, std::int64_t& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty()) return false;
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, value);
  return result.ec == std::errc() && result.ptr == end;
}

namespace {
inline bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }
}  // namespace

bool TextCursor::next(std::string_view& token) {
  while (p_ < end_ && (isSpace(*p_) || *p_ == '\n')) {
    if (*p_ == '\n') ++line_;
    ++p_;
  }
  if (p_ >= end_) return false;
  const char* start = p_;
  while (p_ < end_ && !isSpace(*p_) && *p_ != '\n') ++p_;
  token = std::string_view(start, static_cast<std::size_t>(p_ - start));
  return true;
}

bool TextCursor::nextOnLine(std::string_view& token) {
  while (p_ < end_ && isSpace(*p_)) ++p_;
  if (p_ >= end_ || *p_ == '\n') return false;
  const char* start = p_;
  while (p_ < end_ && !isSpace(*p_) && *p_ != '\n') ++p_;
  token = std::string_view(start, static_cast<std::size_t>(p_ - start));
  return true;
}

void TextCursor::skipLine() {
  while (p_ < end_ && *p_ != '\n') ++p_;
  if (p_ < end_) {
    ++p_;
    ++line_;
  }
}

namespace {
inline std::uint64_t positionBits(double x) {
  if (x == 0.0) x = 0.0;  // -0 and +0 are the same position
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}
// murmur3's 64-bit finalizer. Floats widened to double have 29 zero low bits, so mix fully before masking.
inline std::uint64_t mix(std::uint64_t x) {
  x ^= x >> 33;
  x *= 0xFF51AFD7ED558CCDull;
  x ^= x >> 33;
  x *= 0xC4CEB9FE1A85EC53ull;
  x ^= x >> 33;
  return x;
}
inline std::uint64_t positionHash(const Vec3& p) {
  return mix(positionBits(p.x()) ^ mix(positionBits(p.y()) ^ mix(positionBits(p.z()))));
}
}  // namespace

ExactVertexWelder::ExactVertexWelder(std::size_t expectedUnique) {
  std::size_t capacity = 16;
  while (capacity < 2 * expectedUnique) capacity *= 2;
  table_.assign(capacity, -1);
  kept_.reserve(expectedUnique);
}

std::int32_t ExactVertexWelder::insert(const Vec3& p) {
  const std::size_t mask = table_.size() - 1;
  const std::uint64_t bx = positionBits(p.x()), by = positionBits(p.y()), bz = positionBits(p.z());
  std::size_t slot = static_cast<std::size_t>(positionHash(p)) & mask;
  for (;;) {
    const std::int32_t k = table_[slot];
    if (k < 0) break;
    const Vec3& q = kept_[static_cast<std::size_t>(k)];
    if (positionBits(q.x()) == bx && positionBits(q.y()) == by && positionBits(q.z()) == bz) return k;
    slot = (slot + 1) & mask;
  }
  const auto index = static_cast<std::int32_t>(kept_.size());
  table_[slot] = index;
  kept_.push_back(p);
  if (2 * kept_.size() > table_.size()) grow();  // keep the load at most 1/2
  return index;
}

void ExactVertexWelder::grow() {
  table_.assign(2 * table_.size(), -1);
  const std::size_t mask = table_.size() - 1;
  for (std::size_t i = 0; i < kept_.size(); ++i) {
    std::size_t slot = static_cast<std::size_t>(positionHash(kept_[i])) & mask;
    while (table_[slot] >= 0) slot = (slot + 1) & mask;
    table_[slot] = static_cast<std::int32_t>(i);
  }
}

std::vector<std::int32_t> weldExactVertices(std::vector<Vec3>& vertices, std::vector<Tri>& triangles) {
  ExactVertexWelder welder(vertices.size() / 4 + 16);
  std::vector<std::int32_t> remap(vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) remap[i] = welder.insert(vertices[i]);
  for (Tri& t : triangles) {
    for (int k = 0; k < 3; ++k) t[k] = remap[static_cast<std::size_t>(t[k])];
  }
  vertices = welder.take();
  return remap;
}

void appendFan(const std::int32_t* polygon, std::size_t count, std::vector<Tri>& triangles) {
  for (std::size_t k = 1; k + 1 < count; ++k) triangles.emplace_back(polygon[0], polygon[k], polygon[k + 1]);
}

}  // namespace detail

namespace {

std::string lowerExtension(const std::string& path) {
  const std::size_t slash = path.find_last_of("/\\");
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

using Reader = MeshFileData (*)(const std::string&, const std::string&);

// Rejects a scale that would break later math: zero collapses the mesh, a negative one mirrors it
// (and turns every normal inward).
void checkScale(const std::string& path, const MeshReadOptions& opts) {
  if (!(opts.scale > 0.0) || !std::isfinite(opts.scale)) {
    std::ostringstream os;
    os << path << ": MeshReadOptions::scale is " << opts.scale << "; it must be a positive finite factor "
       << "(0.001 for a file in mm, 1 for metres)";
    throw MeshError(os.str());
  }
}

Reader readerFor(const std::string& path) {
  const std::string ext = lowerExtension(path);
  if (ext == "stl") return detail::readStl;
  if (ext == "obj") return detail::readObj;
  if (ext == "ply") return detail::readPly;
  if (ext == "vtp") return detail::readVtp;
  throw MeshError(path + ": unknown mesh extension '" + ext +
                  "'; supported are .stl (ASCII/binary), .obj, .vtp (VTK XML PolyData) and .ply");
}

}  // namespace

MeshFileData readMeshFile(const std::string& path, const MeshReadOptions& opts) {
  checkScale(path, opts);
  readerFor(path);  // an unknown extension is reported before the file is read
  return readMeshBytes(path, detail::readWholeFile(path), opts);
}

MeshFileData readMeshBytes(const std::string& path, const std::string& bytes, const MeshReadOptions& opts) {
  checkScale(path, opts);
  const Reader reader = readerFor(path);
  const std::string ext = lowerExtension(path);
  MeshFileData data = reader(path, bytes);
  data.mesh.sourceFile = path;

  // Welding (STL welds always, inside its reader).
  if (opts.weldVertices && ext != "stl") {
    const std::size_t before = data.mesh.vertices_B.size();
    const std::vector<std::int32_t> remap = detail::weldExactVertices(data.mesh.vertices_B, data.mesh.triangles);
    const std::size_t after = data.mesh.vertices_B.size();
    if (after != before) {
      // Keep point data aligned: a merged vertex takes the value of its first occurrence.
      for (auto& [name, values] : data.pointData) {
        if (values.size() != before) continue;
        std::vector<double> merged(after);
        for (std::size_t i = before; i-- > 0;) merged[static_cast<std::size_t>(remap[i])] = values[i];
        values.swap(merged);
      }
      std::ostringstream os;
      os << "welded " << (before - after) << " exactly coincident vertices (weldVertices); vertex numbers changed";
      data.notes.push_back(os.str());
    }
  }
  // Scaling.
  if (opts.scale != 1.0) {
    for (Vec3& v : data.mesh.vertices_B) v *= opts.scale;
  }
  return data;
}

TriangleMesh readMesh(const std::string& path, const MeshReadOptions& opts) {
  return readMeshFile(path, opts).mesh;
}

}  // namespace kneesim::geometry
