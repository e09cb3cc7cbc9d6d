// VTK XML PolyData (.vtp), the XML file format of the Visualization Toolkit (Kitware; "VTK File Formats",
// VTK User's Guide). Written from that description; no VTK code is used. The XML is scanned by a small
// tag parser up to <AppendedData>, whose raw bytes may contain anything. A DataArray is stored in one of three ways:
//   format="ascii"     numbers in the element's text;
//   format="binary"    base64 text of [header][data] (VTK encodes the header and the data separately,
//                      each with its own '=' padding; the decoder below accepts either layout);
//   format="appended"  at byte `offset` after the '_' that opens <AppendedData>, raw or base64.
// Header (each word UInt32, or UInt64 when header_type="UInt64"):
//   uncompressed: [nbytes]
//   vtkZLibDataCompressor: [nblocks][blockSize][lastBlockSize (0: full)][compressedSize_0 .. _{nblocks-1}]
//                           followed by the zlib streams of the blocks.
#include "geometry/MeshReaderDetail.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <type_traits>

#ifdef KNEESIM_HAVE_ZLIB
#include <zlib.h>
#endif

namespace kneesim::geometry::detail {

namespace {

// ----- A minimal XML element tree (enough for VTK files: no DTDs, no entities beyond the five basic ones).
struct XmlElement {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;
  std::size_t textBegin = 0, textEnd = 0;  // byte range of the content (DataArray data)
  std::vector<std::size_t> children;
  int line = 0;

  const std::string* attribute(const std::string& key) const {
    for (const auto& [k, v] : attributes) {
      if (k == key) return &v;
    }
    return nullptr;
  }
  std::string attributeOr(const std::string& key, const std::string& fallback) const {
    const std::string* v = attribute(key);
    return v ? *v : fallback;
  }
};

std::string decodeEntities(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '&') {
      out += s[i];
      continue;
    }
    const std::size_t semi = s.find(';', i);
    const std::string_view ent = semi == std::string_view::npos ? std::string_view() : s.substr(i + 1, semi - i - 1);
    if (ent == "lt") out += '<';
    else if (ent == "gt") out += '>';
    else if (ent == "amp") out += '&';
    else if (ent == "quot") out += '"';
    else if (ent == "apos") out += '\'';
    else {
      out += '&';
      continue;
    }
    i = semi;
  }
  return out;
}

struct XmlDocument {
  std::vector<XmlElement> elements;  // elements[0] is the root
  std::size_t appendedStart = std::string::npos;  // first byte after '_' in <AppendedData>
  std::size_t appendedEnd = std::string::npos;
  std::string appendedEncoding;
};

XmlDocument parseXml(const std::string& path, const std::string& text) {
  XmlDocument doc;
  std::vector<std::size_t> stack;
  std::size_t pos = 0;
  int line = 1;
  auto advanceTo = [&](std::size_t to) {
    line += static_cast<int>(std::count(text.begin() + static_cast<std::ptrdiff_t>(pos),
                                        text.begin() + static_cast<std::ptrdiff_t>(to), '\n'));
    pos = to;
  };
  for (;;) {
    const std::size_t lt = text.find('<', pos);
    if (lt == std::string::npos) break;
    advanceTo(lt);
    if (text.compare(lt, 4, "<!--") == 0) {
      const std::size_t close = text.find("-->", lt);
      if (close == std::string::npos) fail(path, line, "unterminated XML comment");
      advanceTo(close + 3);
      continue;
    }
    if (text.compare(lt, 2, "<?") == 0 || text.compare(lt, 2, "<!") == 0) {
      const std::size_t close = text.find('>', lt);
      if (close == std::string::npos) fail(path, line, "unterminated XML declaration");
      advanceTo(close + 1);
      continue;
    }
    const std::size_t gt = text.find('>', lt);
    if (gt == std::string::npos) fail(path, line, "unterminated XML tag");
    if (text[lt + 1] == '/') {  // closing tag
      std::string name = text.substr(lt + 2, gt - lt - 2);
      name.erase(name.find_last_not_of(" \t\r\n") + 1);
      if (stack.empty() || doc.elements[stack.back()].name != name) {
        fail(path, line, "closing tag </" + name + "> does not match the open element" +
                             (stack.empty() ? std::string() : " <" + doc.elements[stack.back()].name + ">"));
      }
      doc.elements[stack.back()].textEnd = lt;
      stack.pop_back();
      advanceTo(gt + 1);
      continue;
    }
    // Opening tag: name, then attributes key="value".
    XmlElement e;
    e.line = line;
    std::size_t i = lt + 1;
    while (i < gt && !std::isspace(static_cast<unsigned char>(text[i])) && text[i] != '/') e.name += text[i++];
    for (;;) {
      while (i < gt && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
      if (i >= gt || text[i] == '/') break;
      const std::size_t eq = text.find('=', i);
      if (eq == std::string::npos || eq > gt) fail(path, line, "malformed attribute in <" + e.name + ">");
      std::string key = text.substr(i, eq - i);
      key.erase(key.find_last_not_of(" \t\r\n") + 1);
      std::size_t q = eq + 1;
      while (q < gt && std::isspace(static_cast<unsigned char>(text[q]))) ++q;
      const char quote = text[q];
      if (quote != '"' && quote != '\'') fail(path, line, "attribute " + key + " of <" + e.name + "> is not quoted");
      const std::size_t qend = text.find(quote, q + 1);
      if (qend == std::string::npos || qend > gt) fail(path, line, "unterminated attribute " + key);
      e.attributes.emplace_back(key, decodeEntities(std::string_view(text).substr(q + 1, qend - q - 1)));
      i = qend + 1;
    }
    const bool selfClosing = text[gt - 1] == '/';
    e.textBegin = e.textEnd = gt + 1;
    const std::size_t index = doc.elements.size();
    if (!stack.empty()) doc.elements[stack.back()].children.push_back(index);
    else if (index != 0) fail(path, line, "more than one root element");
    doc.elements.push_back(std::move(e));
    advanceTo(gt + 1);
    if (doc.elements[index].name == "AppendedData") {
      // Raw data follows: stop parsing XML here.
      doc.appendedEncoding = doc.elements[index].attributeOr("encoding", "base64");
      const std::size_t underscore = text.find('_', gt + 1);
      if (underscore == std::string::npos) fail(path, line, "<AppendedData> without the '_' that starts its data");
      doc.appendedStart = underscore + 1;
      const std::size_t close = text.rfind("</AppendedData>");
      doc.appendedEnd = (close == std::string::npos || close < doc.appendedStart) ? text.size() : close;
      break;
    }
    if (!selfClosing) stack.push_back(index);
  }
  if (doc.elements.empty()) fail(path, 0, "no XML elements: not a VTK XML file");
  return doc;
}

// ----- Byte sources for binary DataArrays.
class ByteSource {
 public:
  virtual ~ByteSource() = default;
  // Appends n bytes to out; false if the data ends first.
  virtual bool read(std::size_t n, std::vector<unsigned char>& out) = 0;
};

class RawSource : public ByteSource {
 public:
  RawSource(const unsigned char* p, const unsigned char* end) : p_(p), end_(end) {}
  bool read(std::size_t n, std::vector<unsigned char>& out) override {
    if (static_cast<std::size_t>(end_ - p_) < n) return false;
    out.insert(out.end(), p_, p_ + n);
    p_ += n;
    return true;
  }

 private:
  const unsigned char* p_;
  const unsigned char* end_;
};

// Base64 decoded group by group: '=' ends a group early, and decoding resumes with the next group, so a
// header and data encoded as separate base64 runs decode to the same bytes as one run.
class Base64Source : public ByteSource {
 public:
  Base64Source(const char* p, const char* end) : p_(p), end_(end) {}
  bool read(std::size_t n, std::vector<unsigned char>& out) override {
    while (pending_.size() - used_ < n) {
      if (!decodeGroup()) return false;
    }
    out.insert(out.end(), pending_.begin() + static_cast<std::ptrdiff_t>(used_),
               pending_.begin() + static_cast<std::ptrdiff_t>(used_ + n));
    used_ += n;
    if (used_ > 4096) {
      pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(used_));
      used_ = 0;
    }
    return true;
  }

 private:
  static int value(char c) {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    if (c == '=') return -2;
    return -1;
  }
  bool decodeGroup() {
    int v[4];
    int k = 0;
    while (k < 4 && p_ < end_) {
      const int x = value(*p_++);
      if (x == -1) continue;  // whitespace and line breaks
      v[k++] = x;
    }
    if (k < 4) return false;
    if (v[0] < 0 || v[1] < 0) return false;
    pending_.push_back(static_cast<unsigned char>((v[0] << 2) | (v[1] >> 4)));
    if (v[2] >= 0) {
      pending_.push_back(static_cast<unsigned char>(((v[1] & 15) << 4) | (v[2] >> 2)));
      if (v[3] >= 0) pending_.push_back(static_cast<unsigned char>(((v[2] & 3) << 6) | v[3]));
    }
    return true;
  }
  const char* p_;
  const char* end_;
  std::vector<unsigned char> pending_;
  std::size_t used_ = 0;
};

// ----- Array decoding.
enum class VtkType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Int64, UInt64, Float32, Float64 };

bool parseVtkType(const std::string& s, VtkType& t) {
  static const std::pair<const char*, VtkType> kTypes[] = {
      {"Int8", VtkType::Int8},     {"UInt8", VtkType::UInt8},     {"Int16", VtkType::Int16},
      {"UInt16", VtkType::UInt16}, {"Int32", VtkType::Int32},     {"UInt32", VtkType::UInt32},
      {"Int64", VtkType::Int64},   {"UInt64", VtkType::UInt64},   {"Float32", VtkType::Float32},
      {"Float64", VtkType::Float64}, {"Float", VtkType::Float32}, {"Double", VtkType::Float64}};
  for (const auto& [name, type] : kTypes) {
    if (s == name) {
      t = type;
      return true;
    }
  }
  return false;
}

std::size_t vtkSize(VtkType t) {
  switch (t) {
    case VtkType::Int8: case VtkType::UInt8: return 1;
    case VtkType::Int16: case VtkType::UInt16: return 2;
    case VtkType::Int32: case VtkType::UInt32: case VtkType::Float32: return 4;
    case VtkType::Int64: case VtkType::UInt64: case VtkType::Float64: return 8;
  }
  return 1;
}

template <class T>
T loadVtk(VtkType t, const unsigned char* p, bool le) {
  switch (t) {
    case VtkType::Int8: return static_cast<T>(static_cast<std::int8_t>(*p));
    case VtkType::UInt8: return static_cast<T>(*p);
    case VtkType::Int16: return static_cast<T>(loadScalar<std::int16_t>(p, le));
    case VtkType::UInt16: return static_cast<T>(loadScalar<std::uint16_t>(p, le));
    case VtkType::Int32: return static_cast<T>(loadScalar<std::int32_t>(p, le));
    case VtkType::UInt32: return static_cast<T>(loadScalar<std::uint32_t>(p, le));
    case VtkType::Int64: return static_cast<T>(loadScalar<std::int64_t>(p, le));
    case VtkType::UInt64: return static_cast<T>(loadScalar<std::uint64_t>(p, le));
    case VtkType::Float32: return static_cast<T>(loadScalar<float>(p, le));
    case VtkType::Float64: return static_cast<T>(loadScalar<double>(p, le));
  }
  return T{};
}

struct VtpContext {
  VtpContext(const std::string& p, const std::string& t, const XmlDocument& d) : path(p), text(t), doc(d) {}
  const std::string& path;
  const std::string& text;
  const XmlDocument& doc;
  bool littleEndian = true;
  std::size_t headerSize = 4;  // UInt32 or UInt64 words
  std::string compressor;      // "" or vtkZLibDataCompressor
  std::vector<std::string> encodings;  // what was seen, for MeshFileData::format
};

void noteEncoding(VtpContext& ctx, const std::string& e) {
  if (std::find(ctx.encodings.begin(), ctx.encodings.end(), e) == ctx.encodings.end()) ctx.encodings.push_back(e);
}

// The decompressed (or plain) bytes of a binary or appended DataArray.
std::vector<unsigned char> readBinaryPayload(VtpContext& ctx, const XmlElement& e, ByteSource& src) {
  const std::string where = "<DataArray Name=\"" + e.attributeOr("Name", "") + "\">";
  auto failHere = [&](const std::string& msg) { fail(ctx.path, e.line, where + ": " + msg); };
  std::vector<unsigned char> buf;
  auto word = [&](std::size_t i) -> std::uint64_t {
    const unsigned char* p = buf.data() + i * ctx.headerSize;
    return ctx.headerSize == 8 ? loadScalar<std::uint64_t>(p, ctx.littleEndian)
                               : loadScalar<std::uint32_t>(p, ctx.littleEndian);
  };
  if (ctx.compressor.empty()) {
    if (!src.read(ctx.headerSize, buf)) failHere("binary data ends before its size header");
    const std::uint64_t nbytes = word(0);
    std::vector<unsigned char> out;
    if (nbytes > ctx.text.size() * 2 + 64) failHere("size header says " + std::to_string(nbytes) + " bytes: corrupt");
    if (!src.read(static_cast<std::size_t>(nbytes), out)) {
      failHere("binary data ends before the " + std::to_string(nbytes) + " bytes its header announces");
    }
    return out;
  }
  if (ctx.compressor != "vtkZLibDataCompressor") {
    failHere("compressor " + ctx.compressor + " is not supported (only vtkZLibDataCompressor); re-save the file "
             "uncompressed or zlib-compressed");
  }
#ifndef KNEESIM_HAVE_ZLIB
  failHere("the file is compressed with vtkZLibDataCompressor, but KneeSim was built without zlib: install the zlib "
           "development files (e.g. zlib1g-dev) and re-run CMake, or re-save the file uncompressed (ascii, or binary "
           "without compression)");
  return {};
#else
  if (!src.read(3 * ctx.headerSize, buf)) failHere("data ends inside the compression header");
  const std::uint64_t nblocks = word(0), blockSize = word(1), lastSize = word(2);
  if (nblocks > (ctx.text.size() + 64)) failHere("compression header says " + std::to_string(nblocks) + " blocks: corrupt");
  // Sizes bounded before any product: a block inflates at most ~1032-fold, so no block is larger than that
  // times the file.
  const std::uint64_t maxBlock = std::uint64_t(ctx.text.size()) * 1100 + 1024;
  if (blockSize > maxBlock || lastSize > maxBlock || (nblocks > 1 && blockSize > maxBlock / (nblocks - 1))) {
    failHere("compression header says blocks of " + std::to_string(blockSize) + " bytes, the last of " +
             std::to_string(lastSize) + ": corrupt");
  }
  if (!src.read(static_cast<std::size_t>(nblocks) * ctx.headerSize, buf)) failHere("data ends inside the block sizes");
  std::vector<unsigned char> out;
  if (nblocks == 0) return out;
  const std::uint64_t total = (nblocks - 1) * blockSize + (lastSize ? lastSize : blockSize);
  if (total > maxBlock) failHere("compression header announces " + std::to_string(total) + " bytes: corrupt");
  std::size_t at = 0;
  std::vector<unsigned char> block;
  for (std::uint64_t b = 0; b < nblocks; ++b) {
    const std::uint64_t csize = word(3 + static_cast<std::size_t>(b));
    const std::uint64_t usize = (b + 1 == nblocks && lastSize) ? lastSize : blockSize;
    block.clear();
    if (!src.read(static_cast<std::size_t>(csize), block)) failHere("data ends inside compressed block " + std::to_string(b));
    // Memory only for data that is there: zlib inflates at most ~1032-fold.
    if (usize > csize * 1100 + 1024) {
      failHere("compressed block " + std::to_string(b) + " cannot hold its announced size");
    }
    out.resize(at + static_cast<std::size_t>(usize));
    uLongf destLen = static_cast<uLongf>(usize);
    const int rc = uncompress(out.data() + at, &destLen, block.data(), static_cast<uLong>(csize));
    if (rc != Z_OK || destLen != usize) failHere("zlib cannot inflate block " + std::to_string(b) + " (corrupt data)");
    at += static_cast<std::size_t>(usize);
  }
  return out;
#endif
}

// A DataArray's values converted to T (double or int64).
template <class T>
std::vector<T> readDataArray(VtpContext& ctx, const XmlElement& e) {
  const std::string name = e.attributeOr("Name", "");
  const std::string where = "<DataArray Name=\"" + name + "\">";
  VtkType type;
  const std::string typeName = e.attributeOr("type", "");
  if (!parseVtkType(typeName, type)) fail(ctx.path, e.line, where + ": unsupported type '" + typeName + "'");
  const std::string format = e.attributeOr("format", "ascii");
  std::vector<T> values;
  if (format == "ascii") {
    noteEncoding(ctx, "ascii");
    TextCursor cur(ctx.text.data() + e.textBegin, ctx.text.data() + e.textEnd);
    std::string_view tok;
    while (cur.next(tok)) {
      if constexpr (std::is_integral_v<T>) {
        // Indices and offsets are read as integers: "1e30" or "2.5" is an error, never a float->int cast.
        std::int64_t v = 0;
        if (!parseInt(tok, v)) {
          fail(ctx.path, e.line + cur.line() - 1,
               where + ": '" + std::string(tok.substr(0, 40)) + "' is not a whole number in 64-bit range");
        }
        values.push_back(v);
      } else {
        double v = 0.0;
        if (!parseDouble(tok, v)) {
          fail(ctx.path, e.line + cur.line() - 1, where + ": '" + std::string(tok.substr(0, 40)) + "' is not a number");
        }
        values.push_back(v);
      }
    }
    return values;
  }
  std::vector<unsigned char> bytes;
  if (format == "binary") {
    noteEncoding(ctx, ctx.compressor.empty() ? "binary" : "binary, zlib");
    Base64Source src(ctx.text.data() + e.textBegin, ctx.text.data() + e.textEnd);
    bytes = readBinaryPayload(ctx, e, src);
  } else if (format == "appended") {
    if (ctx.doc.appendedStart == std::string::npos) fail(ctx.path, e.line, where + ": appended data but no <AppendedData>");
    std::int64_t offset = 0;
    if (!parseInt(e.attributeOr("offset", ""), offset) || offset < 0) {
      fail(ctx.path, e.line, where + ": appended data needs a non-negative offset attribute");
    }
    const std::size_t start = ctx.doc.appendedStart + static_cast<std::size_t>(offset);
    if (start > ctx.doc.appendedEnd) fail(ctx.path, e.line, where + ": offset lies beyond the appended data");
    const bool raw = ctx.doc.appendedEncoding == "raw";
    noteEncoding(ctx, std::string("appended ") + (raw ? "raw" : "base64") + (ctx.compressor.empty() ? "" : ", zlib"));
    if (raw) {
      const auto* base = reinterpret_cast<const unsigned char*>(ctx.text.data());
      RawSource src(base + start, base + ctx.doc.appendedEnd);
      bytes = readBinaryPayload(ctx, e, src);
    } else {
      Base64Source src(ctx.text.data() + start, ctx.text.data() + ctx.doc.appendedEnd);
      bytes = readBinaryPayload(ctx, e, src);
    }
  } else {
    fail(ctx.path, e.line, where + ": unknown format '" + format + "' (expected ascii, binary or appended)");
  }
  const std::size_t size = vtkSize(type);
  if (bytes.size() % size != 0) fail(ctx.path, e.line, where + ": byte count is not a multiple of the type size");
  values.resize(bytes.size() / size);
  if constexpr (std::is_integral_v<T>) {
    if (type == VtkType::Float32 || type == VtkType::Float64) {
      fail(ctx.path, e.line,
           where + ": type " + typeName + " holds indices, which need an integer type (Int32, Int64 ...)");
    }
    for (std::size_t i = 0; i < values.size(); ++i) {
      const unsigned char* at = bytes.data() + i * size;
      if (type == VtkType::UInt64 && loadScalar<std::uint64_t>(at, ctx.littleEndian) > std::uint64_t(INT64_MAX)) {
        fail(ctx.path, e.line, where + ": value " + std::to_string(i) + " is above 2^63");
      }
      values[i] = loadVtk<T>(type, at, ctx.littleEndian);
    }
  } else {
    for (std::size_t i = 0; i < values.size(); ++i) {
      values[i] = loadVtk<T>(type, bytes.data() + i * size, ctx.littleEndian);
    }
  }
  return values;
}

const XmlElement* child(const XmlDocument& doc, const XmlElement& parent, const std::string& name) {
  for (std::size_t c : parent.children) {
    if (doc.elements[c].name == name) return &doc.elements[c];
  }
  return nullptr;
}

const XmlElement* namedArray(const XmlDocument& doc, const XmlElement& parent, const std::string& name) {
  for (std::size_t c : parent.children) {
    const XmlElement& e = doc.elements[c];
    if (e.name == "DataArray" && e.attributeOr("Name", "") == name) return &e;
  }
  return nullptr;
}

std::size_t countAttribute(const std::string& path, const XmlElement& e, const char* key) {
  std::int64_t n = 0;
  const std::string* s = e.attribute(key);
  if (!s) return 0;
  if (!parseInt(*s, n) || n < 0) fail(path, e.line, std::string("<Piece> attribute ") + key + "=\"" + *s + "\" is not a count");
  return static_cast<std::size_t>(n);
}

// Reads the connectivity/offsets pair of Polys or Strips into per-cell index lists.
// triangleCells gets, per appended triangle, its cell's index in the piece's CellData (cellBase + c).
void readCells(VtpContext& ctx, const XmlElement& cells, std::size_t cellCount, std::size_t pointCount,
               std::size_t vertexBase, bool strips, std::vector<Tri>& triangles, std::size_t cellBase,
               std::vector<std::size_t>& triangleCells) {
  const XmlElement* conn = namedArray(ctx.doc, cells, "connectivity");
  const XmlElement* offs = namedArray(ctx.doc, cells, "offsets");
  if (!conn || !offs) fail(ctx.path, cells.line, "<" + cells.name + "> needs DataArrays named connectivity and offsets");
  const std::vector<std::int64_t> connectivity = readDataArray<std::int64_t>(ctx, *conn);
  std::vector<std::int64_t> offsets = readDataArray<std::int64_t>(ctx, *offs);
  // Offsets are the cells' end positions; newer writers may prepend a 0.
  if (offsets.size() == cellCount + 1 && !offsets.empty() && offsets.front() == 0) offsets.erase(offsets.begin());
  if (offsets.size() != cellCount) {
    fail(ctx.path, offs->line, "<" + cells.name + "> has " + std::to_string(offsets.size()) + " offsets for " +
                                   std::to_string(cellCount) + " cells");
  }
  std::vector<std::int32_t> cell;
  std::int64_t begin = 0;
  for (std::size_t c = 0; c < cellCount; ++c) {
    const std::int64_t end = offsets[c];
    if (end < begin || end > static_cast<std::int64_t>(connectivity.size())) {
      fail(ctx.path, offs->line, "<" + cells.name + "> offset " + std::to_string(c) + " = " + std::to_string(end) +
                                     " is out of order or beyond the connectivity (" +
                                     std::to_string(connectivity.size()) + ")");
    }
    cell.clear();
    for (std::int64_t k = begin; k < end; ++k) {
      const std::int64_t idx = connectivity[static_cast<std::size_t>(k)];
      if (idx < 0 || idx >= static_cast<std::int64_t>(pointCount)) {
        fail(ctx.path, conn->line, "<" + cells.name + "> cell " + std::to_string(c) + " uses point " +
                                       std::to_string(idx) + ", but the piece has " + std::to_string(pointCount));
      }
      cell.push_back(static_cast<std::int32_t>(idx + static_cast<std::int64_t>(vertexBase)));
    }
    begin = end;
    if (cell.size() < 3) continue;  // a degenerate cell carries no area
    const std::size_t trianglesBefore = triangles.size();
    if (!strips) {
      appendFan(cell.data(), cell.size(), triangles);
    } else {
      // Strip (p0 p1 p2 p3 ...): triangle k is (pk, pk+1, pk+2), with odd k swapped to keep one orientation.
      for (std::size_t k = 0; k + 2 < cell.size(); ++k) {
        if (k % 2 == 0) triangles.emplace_back(cell[k], cell[k + 1], cell[k + 2]);
        else triangles.emplace_back(cell[k + 1], cell[k], cell[k + 2]);
      }
    }
    triangleCells.resize(triangleCells.size() + (triangles.size() - trianglesBefore), cellBase + c);
  }
}

}  // namespace

MeshFileData readVtp(const std::string& path, const std::string& bytes) {
  const XmlDocument doc = parseXml(path, bytes);
  const XmlElement& root = doc.elements[0];
  if (root.name != "VTKFile") fail(path, root.line, "root element is <" + root.name + ">, not <VTKFile>");
  if (root.attributeOr("type", "") != "PolyData") {
    fail(path, root.line, "VTKFile type is '" + root.attributeOr("type", "") + "'; only PolyData (.vtp) is supported");
  }
  VtpContext ctx(path, bytes, doc);
  const std::string order = root.attributeOr("byte_order", "LittleEndian");
  if (order != "LittleEndian" && order != "BigEndian") fail(path, root.line, "unknown byte_order '" + order + "'");
  ctx.littleEndian = order == "LittleEndian";
  const std::string header = root.attributeOr("header_type", "UInt32");
  if (header == "UInt64") ctx.headerSize = 8;
  else if (header != "UInt32") fail(path, root.line, "unsupported header_type '" + header + "' (UInt32 or UInt64)");
  ctx.compressor = root.attributeOr("compressor", "");

  const XmlElement* poly = child(doc, root, "PolyData");
  if (!poly) fail(path, root.line, "no <PolyData> element");

  MeshFileData data;
  TriangleMesh& mesh = data.mesh;
  std::size_t ignoredVerts = 0, ignoredLines = 0;
  for (std::size_t c : poly->children) {
    const XmlElement& piece = doc.elements[c];
    if (piece.name != "Piece") continue;
    const std::size_t nPoints = countAttribute(path, piece, "NumberOfPoints");
    const std::size_t nPolys = countAttribute(path, piece, "NumberOfPolys");
    const std::size_t nStrips = countAttribute(path, piece, "NumberOfStrips");
    const std::size_t nVertsHere = countAttribute(path, piece, "NumberOfVerts");
    const std::size_t nLinesHere = countAttribute(path, piece, "NumberOfLines");
    ignoredVerts += nVertsHere;
    ignoredLines += nLinesHere;
    const std::size_t cellCountHere = nVertsHere + nLinesHere + nPolys + nStrips;
    std::vector<std::size_t> triangleCells;  // per triangle of this piece, its cell
    const std::size_t triangleBase = mesh.triangles.size();
    const std::size_t vertexBase = mesh.vertices_B.size();
    if (nPoints > std::size_t(INT32_MAX) - vertexBase) {
      fail(path, piece.line,
           "NumberOfPoints=" + std::to_string(nPoints) + " is more than a mesh can hold (2^31 - 1 vertices)");
    }

    // Points.
    const XmlElement* points = child(doc, piece, "Points");
    const XmlElement* pointArray = nullptr;
    if (points) {
      for (std::size_t k : points->children) {
        if (doc.elements[k].name == "DataArray") pointArray = &doc.elements[k];
      }
    }
    if (nPoints > 0 && !pointArray) fail(path, piece.line, "<Piece> with points but no <Points><DataArray>");
    if (pointArray) {
      if (pointArray->attributeOr("NumberOfComponents", "1") != "3") {
        fail(path, pointArray->line, "<Points> DataArray must have NumberOfComponents=\"3\"");
      }
      const std::vector<double> xyz = readDataArray<double>(ctx, *pointArray);
      if (nPoints > xyz.size() || xyz.size() != 3 * nPoints) {
        fail(path, pointArray->line, "<Points> holds " + std::to_string(xyz.size()) + " values; NumberOfPoints=" +
                                         std::to_string(nPoints) + " needs " + std::to_string(3 * nPoints));
      }
      for (std::size_t i = 0; i < nPoints; ++i) mesh.vertices_B.emplace_back(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
    }
    // Cells.
    if (nPolys > 0) {
      const XmlElement* polys = child(doc, piece, "Polys");
      if (!polys) fail(path, piece.line, "NumberOfPolys > 0 but no <Polys>");
      readCells(ctx, *polys, nPolys, nPoints, vertexBase, false, mesh.triangles, nVertsHere + nLinesHere, triangleCells);
    }
    if (nStrips > 0) {
      const XmlElement* strips = child(doc, piece, "Strips");
      if (!strips) fail(path, piece.line, "NumberOfStrips > 0 but no <Strips>");
      readCells(ctx, *strips, nStrips, nPoints, vertexBase, true, mesh.triangles, nVertsHere + nLinesHere + nPolys,
                triangleCells);
    }
    // One-component point data (e.g. a "thickness" map).
    if (const XmlElement* pd = child(doc, piece, "PointData")) {
      for (std::size_t k : pd->children) {
        const XmlElement& a = doc.elements[k];
        if (a.name != "DataArray" || a.attributeOr("NumberOfComponents", "1") != "1") continue;
        const std::string name = a.attributeOr("Name", "");
        VtkType type;
        if (name.empty() || !parseVtkType(a.attributeOr("type", ""), type)) continue;  // e.g. String arrays
        std::vector<double> values = readDataArray<double>(ctx, a);
        if (values.size() != nPoints) continue;
        std::vector<double>& all = data.pointData[name];
        all.resize(vertexBase, std::nan(""));  // pieces without this array
        all.insert(all.end(), values.begin(), values.end());
      }
    }
    // One-component cell data (e.g. a "pressure_Pa" map), per triangle: a polygon's value on each of its triangles.
    if (const XmlElement* cd = child(doc, piece, "CellData")) {
      for (std::size_t k : cd->children) {
        const XmlElement& a = doc.elements[k];
        if (a.name != "DataArray" || a.attributeOr("NumberOfComponents", "1") != "1") continue;
        const std::string name = a.attributeOr("Name", "");
        VtkType type;
        if (name.empty() || !parseVtkType(a.attributeOr("type", ""), type)) continue;
        const std::vector<double> values = readDataArray<double>(ctx, a);
        if (values.size() != cellCountHere) continue;
        std::vector<double>& all = data.cellData[name];
        all.resize(triangleBase, std::nan(""));  // pieces without this array
        for (std::size_t cell : triangleCells) all.push_back(values[cell]);
      }
    }
  }
  for (auto& [name, values] : data.pointData) values.resize(mesh.vertices_B.size(), std::nan(""));
  for (auto& [name, values] : data.cellData) values.resize(mesh.triangles.size(), std::nan(""));
  if (ignoredVerts + ignoredLines > 0) {
    data.notes.push_back("ignored " + std::to_string(ignoredVerts) + " vertex and " + std::to_string(ignoredLines) +
                         " line cells (only polygons and strips make surface)");
  }
  data.format = "VTP (";
  for (std::size_t i = 0; i < ctx.encodings.size(); ++i) data.format += (i ? "; " : "") + ctx.encodings[i];
  data.format += ")";
  return data;
}

}  // namespace kneesim::geometry::detail
