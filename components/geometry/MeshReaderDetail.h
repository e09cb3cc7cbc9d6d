#pragma once
// Internal to the mesh readers (MeshReader.cpp, StlReader.cpp, ObjReader.cpp, PlyReader.cpp, VtpReader.cpp):
// whole-file reading, a text tokenizer that counts lines, number parsing, little/big-endian loads and
// exact vertex welding. Not part of the public geometry API.
#include "geometry/MeshReader.h"

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace kneesim::geometry::detail {

// The whole file as bytes. Throws MeshError if it cannot be opened or read.
std::string readWholeFile(const std::string& path);

// "path:12: message" (line > 0) or "path: message".
[[noreturn]] void fail(const std::string& path, int line, const std::string& message);

// Parses a whole token as a double (accepts a leading '+', "nan", "inf"). False if it is not a number.
bool parseDouble(std::string_view token, double& value);
// Parses a whole token as a signed integer. False if it is not one.
bool parseInt(std::string_view token, std::int64_t& value);

// Whitespace-separated tokens of a text buffer, counting lines (1-based) for error messages.
class TextCursor {
 public:
  TextCursor(const char* begin, const char* end) : p_(begin), end_(end) {}
  // Next token on any line; false at the end of the buffer.
  bool next(std::string_view& token);
  // Next token on the current line only; false at the end of the line (the newline is not consumed).
  bool nextOnLine(std::string_view& token);
  // Skips the rest of the current line, including its newline.
  void skipLine();
  bool atEnd() const { return p_ >= end_; }
  int line() const { return line_; }
  const char* position() const { return p_; }

 private:
  const char* p_;
  const char* end_;
  int line_ = 1;
};

// Native byte order of this machine (GCC/Clang predefine __BYTE_ORDER__; others are assumed little-endian).
#if defined(__BYTE_ORDER__) && defined(__ORDER_BIG_ENDIAN__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
constexpr bool kHostIsLittleEndian = false;
#else
constexpr bool kHostIsLittleEndian = true;
#endif

// Loads a T stored with the given byte order at p (no alignment needed).
template <class T>
T loadScalar(const unsigned char* p, bool littleEndian) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, p, sizeof(T));
  if (littleEndian != kHostIsLittleEndian) {
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  }
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}

// Numbers positions, giving bit-identical ones (+0 and -0 alike) the same index: an open-addressing hash,
// O(1) per insert, no tolerance. Indices follow the order of first appearance.
class ExactVertexWelder {
 public:
  explicit ExactVertexWelder(std::size_t expectedUnique);
  std::int32_t insert(const Vec3& p);
  std::size_t size() const { return kept_.size(); }
  std::vector<Vec3> take() { return std::move(kept_); }

 private:
  void grow();
  std::vector<std::int32_t> table_;  // index into kept_, or -1
  std::vector<Vec3> kept_;
};

// Merges vertices with bit-identical coordinates (+0 and -0 are the same), renumbering triangles.
// Vertices keep their order of first appearance. Returns, for every old vertex, its new index.
std::vector<std::int32_t> weldExactVertices(std::vector<Vec3>& vertices, std::vector<Tri>& triangles);

// Appends the fan triangulation (p0, pk, pk+1) of a polygon to triangles.
void appendFan(const std::int32_t* polygon, std::size_t count, std::vector<Tri>& triangles);

// The format readers. Each fills vertices (unscaled), triangles, format and notes; path is for messages.
MeshFileData readStl(const std::string& path, const std::string& bytes);
MeshFileData readObj(const std::string& path, const std::string& bytes);
MeshFileData readPly(const std::string& path, const std::string& bytes);
MeshFileData readVtp(const std::string& path, const std::string& bytes);

}  // namespace kneesim::geometry::detail
