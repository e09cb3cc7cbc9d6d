// PLY (the Stanford polygon file format of Greg Turk, 1994): a text header ("ply", "format ...",
// "element name count", "property type name", "property list countType indexType name", "end_header") followed by the
// elements in header order, as text (ascii) or packed binary records. Only vertex x/y/z and the face
// index list are kept; every other element and property is read past.
#include "geometry/MeshReaderDetail.h"

#include <cmath>
#include <limits>
#include <sstream>

namespace kneesim::geometry::detail {

namespace {

enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

bool parsePlyType(std::string_view s, PlyType& t) {
  if (s == "char" || s == "int8") t = PlyType::Int8;
  else if (s == "uchar" || s == "uint8") t = PlyType::UInt8;
  else if (s == "short" || s == "int16") t = PlyType::Int16;
  else if (s == "ushort" || s == "uint16") t = PlyType::UInt16;
  else if (s == "int" || s == "int32") t = PlyType::Int32;
  else if (s == "uint" || s == "uint32") t = PlyType::UInt32;
  else if (s == "float" || s == "float32") t = PlyType::Float32;
  else if (s == "double" || s == "float64") t = PlyType::Float64;
  else return false;
  return true;
}

std::size_t plySize(PlyType t) {
  switch (t) {
    case PlyType::Int8: case PlyType::UInt8: return 1;
    case PlyType::Int16: case PlyType::UInt16: return 2;
    case PlyType::Int32: case PlyType::UInt32: case PlyType::Float32: return 4;
    case PlyType::Float64: return 8;
  }
  return 0;
}

double loadPly(PlyType t, const unsigned char* p, bool le) {
  switch (t) {
    case PlyType::Int8: return static_cast<double>(static_cast<std::int8_t>(*p));
    case PlyType::UInt8: return static_cast<double>(*p);
    case PlyType::Int16: return loadScalar<std::int16_t>(p, le);
    case PlyType::UInt16: return loadScalar<std::uint16_t>(p, le);
    case PlyType::Int32: return loadScalar<std::int32_t>(p, le);
    case PlyType::UInt32: return loadScalar<std::uint32_t>(p, le);
    case PlyType::Float32: return loadScalar<float>(p, le);
    case PlyType::Float64: return loadScalar<double>(p, le);
  }
  return 0.0;
}

// A PLY number (any type, loaded as a double: exact for every integer type up to 32 bits) as an integer.
// False when it is not a whole number in int64 range (NaN, 1e30, 2.5), so no float->int cast is undefined.
bool wholeNumber(double value, std::int64_t& out) {
  if (!(value >= -9.0e18 && value <= 9.0e18) || value != std::floor(value)) return false;
  out = static_cast<std::int64_t>(value);
  return true;
}

// Vertex indices are stored as int32 (Tri).
constexpr std::int64_t kMaxVertexIndex = std::numeric_limits<std::int32_t>::max();

bool isIntegerType(PlyType t) { return t != PlyType::Float32 && t != PlyType::Float64; }

struct PlyProperty {
  std::string name;
  bool isList = false;
  PlyType countType = PlyType::UInt8;  // lists only
  PlyType type = PlyType::Float32;     // value type, or the list's item type
};

struct PlyElement {
  std::string name;
  std::size_t count = 0;
  std::vector<PlyProperty> properties;
};

}  // namespace

MeshFileData readPly(const std::string& path, const std::string& bytes) {
  MeshFileData data;
  TriangleMesh& mesh = data.mesh;
  const char* begin = bytes.data();
  const char* end = begin + bytes.size();
  TextCursor cur(begin, end);
  std::string_view tok;
  if (!cur.next(tok) || tok != "ply") fail(path, 1, "not a PLY file (it must start with 'ply')");
  cur.skipLine();

  // Header.
  enum class Encoding { Ascii, BinaryLE, BinaryBE } encoding = Encoding::Ascii;
  bool sawFormat = false, sawEnd = false;
  std::vector<PlyElement> elements;
  while (!sawEnd && cur.next(tok)) {
    const int line = cur.line();
    if (tok == "format") {
      std::string_view f;
      cur.nextOnLine(f);
      if (f == "ascii") encoding = Encoding::Ascii;
      else if (f == "binary_little_endian") encoding = Encoding::BinaryLE;
      else if (f == "binary_big_endian") encoding = Encoding::BinaryBE;
      else fail(path, line, "unknown PLY format '" + std::string(f) + "'");
      sawFormat = true;
      cur.skipLine();
    } else if (tok == "element") {
      PlyElement e;
      std::string_view name, count;
      std::int64_t n = 0;
      if (!cur.nextOnLine(name) || !cur.nextOnLine(count) || !parseInt(count, n) || n < 0) {
        fail(path, line, "an 'element' line needs a name and a count");
      }
      e.name = std::string(name);
      e.count = static_cast<std::size_t>(n);
      elements.push_back(e);
      cur.skipLine();
    } else if (tok == "property") {
      if (elements.empty()) fail(path, line, "'property' before any 'element'");
      PlyProperty p;
      std::string_view t1, t2, t3, name;
      if (!cur.nextOnLine(t1)) fail(path, line, "empty 'property' line");
      if (t1 == "list") {
        p.isList = true;
        if (!cur.nextOnLine(t2) || !cur.nextOnLine(t3) || !cur.nextOnLine(name) || !parsePlyType(t2, p.countType) ||
            !parsePlyType(t3, p.type)) {
          fail(path, line, "a list property needs 'property list <count type> <index type> <name>'");
        }
        if (!isIntegerType(p.countType)) {
          fail(path, line, "the count type of list property '" + std::string(name) + "' is '" + std::string(t2) +
                               "'; a count must have an integer type (uchar, int ...)");
        }
      } else if (!parsePlyType(t1, p.type) || !cur.nextOnLine(name)) {
        fail(path, line, "unknown property type '" + std::string(t1) + "'");
      }
      p.name = std::string(name);
      elements.back().properties.push_back(p);
      cur.skipLine();
    } else if (tok == "end_header") {
      sawEnd = true;
      cur.skipLine();
    } else {  // comment, obj_info
      cur.skipLine();
    }
  }
  if (!sawFormat || !sawEnd) fail(path, cur.line(), "PLY header without 'format' or 'end_header'");
  data.format = encoding == Encoding::Ascii ? "PLY (ascii)"
                : encoding == Encoding::BinaryLE ? "PLY (binary_little_endian)" : "PLY (binary_big_endian)";

  // Which properties matter.
  bool haveVertex = false, haveFace = false;
  for (const PlyElement& e : elements) {
    if (e.name == "vertex") {
      int found = 0;
      for (const PlyProperty& p : e.properties) found += (p.name == "x" || p.name == "y" || p.name == "z") && !p.isList;
      if (found != 3) fail(path, 0, "the vertex element needs scalar properties x, y and z");
      haveVertex = true;
    }
    if (e.name == "face") {
      bool list = false;
      for (const PlyProperty& p : e.properties) {
        if (!p.isList || (p.name != "vertex_indices" && p.name != "vertex_index")) continue;
        if (!isIntegerType(p.type)) fail(path, 0, "the face list " + p.name + " has a floating-point index type; "
                                                  "vertex indices must have an integer type (int, uint ...)");
        list = true;
      }
      if (!list) fail(path, 0, "the face element needs a list property vertex_indices (or vertex_index)");
      haveFace = true;
    }
  }
  if (!haveVertex || !haveFace) fail(path, 0, "PLY without a vertex or a face element");

  // Body.
  std::vector<std::int32_t> polygon;
  const bool le = encoding != Encoding::BinaryBE;
  const auto* bp = reinterpret_cast<const unsigned char*>(cur.position());
  const auto* bend = reinterpret_cast<const unsigned char*>(end);
  auto need = [&](std::size_t n, const PlyElement& e, std::size_t i) {
    if (static_cast<std::size_t>(bend - bp) < n) {
      std::ostringstream os;
      os << "binary data ends inside " << e.name << " " << i << " (byte " << (bp - reinterpret_cast<const unsigned char*>(begin))
         << "): the file is truncated";
      fail(path, 0, os.str());
    }
  };
  // A face's vertex index, range-checked in 64 bits before it is narrowed (the count check comes at the end,
  // since the vertex element may follow the faces).
  auto addIndex = [&](std::int64_t idx, std::size_t face, int line) {
    if (idx < 0 || idx >= kMaxVertexIndex) {
      std::ostringstream os;
      os << "face " << face << " uses vertex " << idx << ", which is "
         << (idx < 0 ? "negative" : "beyond any mesh KneeSim can hold (at most 2147483647 vertices)");
      fail(path, line, os.str());
    }
    polygon.push_back(static_cast<std::int32_t>(idx));
  };
  for (const PlyElement& e : elements) {
    const bool isVertex = e.name == "vertex", isFace = e.name == "face";
    if (e.properties.empty()) continue;  // nothing stored per item (and a huge count must not spin)
    for (std::size_t i = 0; i < e.count; ++i) {
      Vec3 v = Vec3::Zero();
      polygon.clear();
      for (const PlyProperty& p : e.properties) {
        const bool wanted = (isVertex && (p.name == "x" || p.name == "y" || p.name == "z")) ||
                            (isFace && (p.name == "vertex_indices" || p.name == "vertex_index"));
        const int axis = p.name == "x" ? 0 : p.name == "y" ? 1 : 2;
        if (encoding == Encoding::Ascii) {
          std::string_view t;
          double value = 0.0;
          if (!cur.next(t) || !parseDouble(t, value)) {
            fail(path, cur.line(), "expected a number for " + e.name + " property " + p.name + ", got '" +
                                       std::string(t) + "'");
          }
          if (!p.isList) {
            if (wanted) v[axis] = value;
            continue;
          }
          std::int64_t count = 0;
          if (!wholeNumber(value, count) || count < 0) {
            fail(path, cur.line(), "bad list count '" + std::string(t) + "'");
          }
          for (std::int64_t k = 0; k < count; ++k) {
            if (!cur.next(t)) {
              fail(path, cur.line(), "the file ends inside a list of " + e.name + " " + std::to_string(i));
            }
            if (!wanted) {
              double item = 0.0;
              if (!parseDouble(t, item)) fail(path, cur.line(), "expected a list item, got '" + std::string(t) + "'");
              continue;
            }
            std::int64_t idx = 0;
            if (!parseInt(t, idx)) {
              fail(path, cur.line(),
                   "expected a vertex index (a whole number), got '" + std::string(t.substr(0, 40)) + "'");
            }
            addIndex(idx, i, cur.line());
          }
        } else {
          if (!p.isList) {
            need(plySize(p.type), e, i);
            if (wanted) v[axis] = loadPly(p.type, bp, le);
            bp += plySize(p.type);
            continue;
          }
          need(plySize(p.countType), e, i);
          std::int64_t countValue = 0;
          wholeNumber(loadPly(p.countType, bp, le), countValue);  // an integer type (checked in the header)
          bp += plySize(p.countType);
          if (countValue < 0) fail(path, 0, "negative list count in " + e.name);
          const auto count = static_cast<std::size_t>(countValue);
          need(count * plySize(p.type), e, i);
          for (std::size_t k = 0; k < count; ++k) {
            if (wanted) {
              std::int64_t idx = 0;
              wholeNumber(loadPly(p.type, bp, le), idx);  // an integer type (checked in the header)
              addIndex(idx, i, 0);
            }
            bp += plySize(p.type);
          }
        }
      }
      if (isVertex) mesh.vertices_B.push_back(v);
      if (isFace) {
        if (polygon.size() < 3) {
          std::ostringstream os;
          os << "face " << i << " has " << polygon.size() << " vertices (at least 3 needed)";
          fail(path, encoding == Encoding::Ascii ? cur.line() : 0, os.str());
        }
        appendFan(polygon.data(), polygon.size(), mesh.triangles);
      }
    }
  }
  const auto nv = static_cast<std::int64_t>(mesh.vertices_B.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      if (mesh.triangles[t][k] < 0 || mesh.triangles[t][k] >= nv) {
        std::ostringstream os;
        os << "triangle " << t << " uses vertex " << mesh.triangles[t][k] << ", but there are " << nv << " vertices";
        fail(path, 0, os.str());
      }
    }
  }
  return data;
}

}  // namespace kneesim::geometry::detail
