// Mesh readers: every format round-trips a generated mesh through a tiny test-only writer; STL format
// detection; error messages; and the real contact meshes of the DM (TKA) and Lenhart 2015 models and the
// gait2354 VTP bone meshes load with the expected triangle counts.
#include "TempDir.h"

#include "geometry/MeshGenerators.h"
#include "geometry/MeshLoader.h"
#include "geometry/MeshReader.h"
#include "RealData.h"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace kneesim::geometry;
namespace fs = std::filesystem;

namespace {

// A fresh directory for the test's files, removed at the end.
struct TempDir : kneesim::test::TempDir {
  TempDir() : kneesim::test::TempDir("mesh io") {}
};

void writeText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

void writeBytes(const std::string& path, const std::vector<unsigned char>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

template <class T>
void put(std::vector<unsigned char>& out, T value) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));  // the test machine is little-endian
  out.insert(out.end(), b, b + sizeof(T));
}

Vec3 vertex(const TriangleMesh& m, const Tri& t, int k) { return m.vertices_B[static_cast<std::size_t>(t[k])]; }

// --- Test-only writers.

std::vector<unsigned char> binaryStl(const TriangleMesh& m, const std::string& header) {
  std::vector<unsigned char> out(80, ' ');
  std::memcpy(out.data(), header.data(), std::min<std::size_t>(header.size(), 80));
  put<std::uint32_t>(out, static_cast<std::uint32_t>(m.triangles.size()));
  for (const Tri& t : m.triangles) {
    const Vec3 n = (vertex(m, t, 1) - vertex(m, t, 0)).cross(vertex(m, t, 2) - vertex(m, t, 0)).normalized();
    for (int k = 0; k < 3; ++k) put<float>(out, static_cast<float>(n[k]));
    for (int v = 0; v < 3; ++v) {
      for (int k = 0; k < 3; ++k) put<float>(out, static_cast<float>(vertex(m, t, v)[k]));
    }
    put<std::uint16_t>(out, 0);
  }
  return out;
}

std::string asciiStl(const TriangleMesh& m) {
  std::ostringstream os;
  os.precision(17);
  os << "solid test\n";
  for (const Tri& t : m.triangles) {
    const Vec3 n = (vertex(m, t, 1) - vertex(m, t, 0)).cross(vertex(m, t, 2) - vertex(m, t, 0)).normalized();
    os << "  facet normal " << n.x() << " " << n.y() << " " << n.z() << "\r\n    outer loop\n";
    for (int v = 0; v < 3; ++v) os << "      vertex " << vertex(m, t, v).x() << " " << vertex(m, t, v).y() << " " << vertex(m, t, v).z() << "\n";
    os << "    endloop\n  endfacet\n";
  }
  os << "endsolid test\n";
  return os.str();
}

// style 0: "f a b c"; 1: negative indices; 2: "a//a" with normals.
std::string obj(const TriangleMesh& m, int style) {
  std::ostringstream os;
  os.precision(17);
  os << "# test mesh\no patch\n";
  for (const Vec3& v : m.vertices_B) os << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
  if (style == 2) os << "vn 0 0 1\n";
  const auto nv = static_cast<long>(m.vertices_B.size());
  for (const Tri& t : m.triangles) {
    os << "f";
    for (int k = 0; k < 3; ++k) {
      if (style == 0) os << " " << t[k] + 1;
      if (style == 1) os << " " << (t[k] - nv);
      if (style == 2) os << " " << t[k] + 1 << "//1";
    }
    os << "\n";
  }
  return os.str();
}

std::vector<unsigned char> ply(const TriangleMesh& m, bool binary) {
  std::ostringstream head;
  head << "ply\nformat " << (binary ? "binary_little_endian" : "ascii") << " 1.0\ncomment test\n"
       << "element vertex " << m.vertices_B.size() << "\nproperty double x\nproperty double y\nproperty double z\n"
       << "property uchar red\n"  // an extra property to skip
       << "element face " << m.triangles.size() << "\nproperty list uchar int vertex_indices\n"
       << "property float quality\n"
       << "element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n";
  std::string h = head.str();
  std::vector<unsigned char> out(h.begin(), h.end());
  if (binary) {
    for (const Vec3& v : m.vertices_B) {
      for (int k = 0; k < 3; ++k) put<double>(out, v[k]);
      put<std::uint8_t>(out, 200);
    }
    for (const Tri& t : m.triangles) {
      put<std::uint8_t>(out, 3);
      for (int k = 0; k < 3; ++k) put<std::int32_t>(out, t[k]);
      put<float>(out, 0.5f);
    }
    put<std::int32_t>(out, 0);
    put<std::int32_t>(out, 1);
  } else {
    std::ostringstream body;
    body.precision(17);
    for (const Vec3& v : m.vertices_B) body << v.x() << " " << v.y() << " " << v.z() << " 200\n";
    for (const Tri& t : m.triangles) body << "3 " << t[0] << " " << t[1] << " " << t[2] << " 0.5\n";
    body << "0 1\n";
    const std::string b = body.str();
    out.insert(out.end(), b.begin(), b.end());
  }
  return out;
}

std::string base64(const std::vector<unsigned char>& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < in.size(); i += 3) {
    const unsigned v = (unsigned(in[i]) << 16) | (i + 1 < in.size() ? unsigned(in[i + 1]) << 8 : 0u) |
                       (i + 2 < in.size() ? unsigned(in[i + 2]) : 0u);
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += i + 1 < in.size() ? k[(v >> 6) & 63] : '=';
    out += i + 2 < in.size() ? k[v & 63] : '=';
  }
  return out;
}

// A zlib stream of stored (uncompressed) deflate blocks: valid input for zlib's uncompress(), written
// without zlib so this test does not need it.
std::vector<unsigned char> zlibStored(const std::vector<unsigned char>& data) {
  std::vector<unsigned char> out{0x78, 0x01};
  std::size_t i = 0;
  do {
    const std::size_t len = std::min<std::size_t>(data.size() - i, 65535);
    out.push_back(i + len == data.size() ? 1 : 0);
    out.push_back(static_cast<unsigned char>(len & 255));
    out.push_back(static_cast<unsigned char>(len >> 8));
    out.push_back(static_cast<unsigned char>(~len & 255));
    out.push_back(static_cast<unsigned char>((~len >> 8) & 255));
    out.insert(out.end(), data.begin() + static_cast<std::ptrdiff_t>(i), data.begin() + static_cast<std::ptrdiff_t>(i + len));
    i += len;
  } while (i < data.size());
  std::uint32_t a = 1, b = 0;
  for (unsigned char c : data) {
    a = (a + c) % 65521;
    b = (b + a) % 65521;
  }
  const std::uint32_t adler = (b << 16) | a;
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<unsigned char>((adler >> s) & 255));
  return out;
}

enum class VtpMode { Ascii, Binary, AppendedRaw, AppendedBase64 };
struct VtpStyle {
  VtpMode mode = VtpMode::Ascii;
  bool header64 = false;        // header_type UInt64
  bool zlib = false;            // vtkZLibDataCompressor (stored blocks of 64 bytes)
  bool float32Points = false;
  bool jointBase64 = false;     // inline binary: header and data in one base64 run (VTK writes two)
};

std::string vtp(const TriangleMesh& m, const VtpStyle& s, const std::vector<double>& thickness = {}) {
  struct Array {
    std::string attrs;
    std::vector<unsigned char> bytes;
    std::string ascii;
  };
  auto header = [&](std::vector<unsigned char>& out, std::uint64_t v) {
    if (s.header64) put<std::uint64_t>(out, v);
    else put<std::uint32_t>(out, static_cast<std::uint32_t>(v));
  };
  std::vector<Array> arrays;
  {
    Array a;
    a.attrs = std::string("type=\"") + (s.float32Points ? "Float32" : "Float64") + "\" Name=\"Points\" NumberOfComponents=\"3\"";
    std::ostringstream txt;
    txt.precision(17);
    for (const Vec3& v : m.vertices_B) {
      for (int k = 0; k < 3; ++k) {
        if (s.float32Points) put<float>(a.bytes, static_cast<float>(v[k]));
        else put<double>(a.bytes, v[k]);
        txt << v[k] << " ";
      }
    }
    a.ascii = txt.str();
    arrays.push_back(a);
  }
  {
    Array c, o;
    c.attrs = "type=\"Int64\" Name=\"connectivity\"";
    o.attrs = "type=\"Int32\" Name=\"offsets\"";
    std::ostringstream ct, ot;
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
      for (int k = 0; k < 3; ++k) {
        put<std::int64_t>(c.bytes, m.triangles[t][k]);
        ct << m.triangles[t][k] << " ";
      }
      put<std::int32_t>(o.bytes, static_cast<std::int32_t>(3 * (t + 1)));
      ot << 3 * (t + 1) << " ";
    }
    c.ascii = ct.str();
    o.ascii = ot.str();
    arrays.push_back(c);
    arrays.push_back(o);
  }
  if (!thickness.empty()) {
    Array a;
    a.attrs = "type=\"Float64\" Name=\"thickness\" NumberOfComponents=\"1\"";
    std::ostringstream txt;
    txt.precision(17);
    for (double h : thickness) {
      put<double>(a.bytes, h);
      txt << h << " ";
    }
    a.ascii = txt.str();
    arrays.push_back(a);
  }
  // Encodes one array's payload as header + data (each as VTK writes it).
  auto encode = [&](const std::vector<unsigned char>& data, std::vector<unsigned char>& head, std::vector<unsigned char>& body) {
    head.clear();
    body.clear();
    if (!s.zlib) {
      header(head, data.size());
      body = data;
      return;
    }
    const std::size_t blockSize = 64;
    const std::size_t nblocks = (data.size() + blockSize - 1) / blockSize;
    std::vector<std::vector<unsigned char>> blocks;
    for (std::size_t b = 0; b < nblocks; ++b) {
      const std::size_t begin = b * blockSize, end = std::min(data.size(), begin + blockSize);
      blocks.push_back(zlibStored(std::vector<unsigned char>(data.begin() + static_cast<std::ptrdiff_t>(begin),
                                                             data.begin() + static_cast<std::ptrdiff_t>(end))));
    }
    header(head, nblocks);
    header(head, blockSize);
    header(head, data.size() % blockSize);
    for (const auto& b : blocks) header(head, b.size());
    for (const auto& b : blocks) body.insert(body.end(), b.begin(), b.end());
  };

  std::ostringstream os;
  os << "<?xml version=\"1.0\"?>\n<!-- written by the KneeSim mesh I/O test -->\n"
     << "<VTKFile type=\"PolyData\" version=\"" << (s.header64 ? "1.0" : "0.1") << "\" byte_order=\"LittleEndian\""
     << (s.header64 ? " header_type=\"UInt64\"" : "") << (s.zlib ? " compressor=\"vtkZLibDataCompressor\"" : "") << ">\n"
     << "  <PolyData>\n    <Piece NumberOfPoints=\"" << m.vertices_B.size() << "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" "
     << "NumberOfStrips=\"0\" NumberOfPolys=\"" << m.triangles.size() << "\">\n";
  std::string appended;
  std::vector<unsigned char> appendedRaw;
  auto element = [&](const Array& a) {
    std::vector<unsigned char> head, body;
    encode(a.bytes, head, body);
    if (s.mode == VtpMode::Ascii) {
      os << "        <DataArray " << a.attrs << " format=\"ascii\">\n          " << a.ascii << "\n        </DataArray>\n";
    } else if (s.mode == VtpMode::Binary) {
      std::string text;
      if (s.jointBase64) {
        std::vector<unsigned char> all = head;
        all.insert(all.end(), body.begin(), body.end());
        text = base64(all);
      } else {
        text = base64(head) + base64(body);
      }
      os << "        <DataArray " << a.attrs << " format=\"binary\">\n          " << text << "\n        </DataArray>\n";
    } else if (s.mode == VtpMode::AppendedRaw) {
      os << "        <DataArray " << a.attrs << " format=\"appended\" offset=\"" << appendedRaw.size() << "\"/>\n";
      appendedRaw.insert(appendedRaw.end(), head.begin(), head.end());
      appendedRaw.insert(appendedRaw.end(), body.begin(), body.end());
    } else {
      os << "        <DataArray " << a.attrs << " format=\"appended\" offset=\"" << appended.size() << "\"/>\n";
      appended += base64(head) + base64(body);
    }
  };
  if (arrays.size() > 3) {
    os << "      <PointData Scalars=\"thickness\">\n";
    element(arrays[3]);
    os << "      </PointData>\n";
  }
  os << "      <Points>\n";
  element(arrays[0]);
  os << "      </Points>\n      <Polys>\n";
  element(arrays[1]);
  element(arrays[2]);
  os << "      </Polys>\n    </Piece>\n  </PolyData>\n";
  if (s.mode == VtpMode::AppendedRaw) {
    os << "  <AppendedData encoding=\"raw\">\n   _";
    os.write(reinterpret_cast<const char*>(appendedRaw.data()), static_cast<std::streamsize>(appendedRaw.size()));
    os << "\n  </AppendedData>\n";
  } else if (s.mode == VtpMode::AppendedBase64) {
    os << "  <AppendedData encoding=\"base64\">\n   _" << appended << "\n  </AppendedData>\n";
  }
  os << "</VTKFile>\n";
  return os.str();
}

// A small mesh with non-trivial coordinates: a 4 x 3 grid, tilted and shifted, every vertex distinct.
TriangleMesh sampleMesh() {
  TriangleMesh m = makeGridPatch(4, 3, 0.04, 0.03);
  Eigen::Matrix3d R = Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  transformMesh(m, R, Vec3(0.01, -0.02, 0.5));
  return m;
}

void requireSameMesh(const TriangleMesh& a, const TriangleMesh& b, double tol) {
  REQUIRE(a.triangles.size() == b.triangles.size());
  REQUIRE(a.vertices_B.size() == b.vertices_B.size());
  for (std::size_t t = 0; t < a.triangles.size(); ++t) REQUIRE(a.triangles[t] == b.triangles[t]);
  for (std::size_t v = 0; v < a.vertices_B.size(); ++v) REQUIRE((a.vertices_B[v] - b.vertices_B[v]).norm() <= tol);
}

// Same triangles with the same corner positions, whatever the vertex numbering (STL renumbers).
void requireSameGeometry(const TriangleMesh& a, const TriangleMesh& b, double tol) {
  REQUIRE(a.triangles.size() == b.triangles.size());
  REQUIRE(a.vertices_B.size() == b.vertices_B.size());
  for (std::size_t t = 0; t < a.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) REQUIRE((vertex(a, a.triangles[t], k) - vertex(b, b.triangles[t], k)).norm() <= tol);
  }
}


}  // namespace

TEST_CASE("BinaryStlRoundTripMergesTheRepeatedVerticesIntoSharedOnes") {
  TempDir dir;
  const TriangleMesh m = sampleMesh();
  writeBytes(dir.file("patch.stl"), binaryStl(m, "KneeSim test"));
  MeshFileData d = readMeshFile(dir.file("patch.stl"));
  CHECK(d.format == "binary STL");
  // As many vertices as the grid (each STL corner repeated up to 6 times is merged back), same corners.
  requireSameGeometry(d.mesh, m, 1e-7);
  CHECK(d.notes.empty());  // stored normals agree with the winding
}

TEST_CASE("BinaryStlWhoseHeaderStartsWithSolidIsReadAsBinary") {
  TempDir dir;
  const TriangleMesh m = sampleMesh();
  writeBytes(dir.file("solid header.stl"), binaryStl(m, "solid exported by a CAD tool"));
  const MeshFileData d = readMeshFile(dir.file("solid header.stl"));
  CHECK(d.format == "binary STL");
  requireSameGeometry(d.mesh, m, 1e-7);
}

TEST_CASE("AsciiStlRoundTripIsExactAndMergesVertices") {
  TempDir dir;
  const TriangleMesh m = sampleMesh();
  writeText(dir.file("patch.stl"), asciiStl(m));
  const MeshFileData d = readMeshFile(dir.file("patch.stl"));
  CHECK(d.format == "ASCII STL");
  requireSameGeometry(d.mesh, m, 0.0);
}

TEST_CASE("StlWithStoredNormalsAgainstTheWindingIsNoted") {
  TempDir dir;
  TriangleMesh m = sampleMesh();
  std::vector<unsigned char> bytes = binaryStl(m, "x");
  // Reverse every stored normal.
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      float f;
      std::memcpy(&f, bytes.data() + 84 + 50 * t + 4 * k, 4);
      f = -f;
      std::memcpy(bytes.data() + 84 + 50 * t + 4 * k, &f, 4);
    }
  }
  writeBytes(dir.file("inside out.stl"), bytes);
  const MeshFileData d = readMeshFile(dir.file("inside out.stl"));
  REQUIRE(d.notes.size() == 1);
  CHECK_THAT(d.notes[0], Catch::Contains("inside out"));
}

TEST_CASE("TruncatedBinaryStlIsAnErrorGivingBothSizes") {
  TempDir dir;
  std::vector<unsigned char> bytes = binaryStl(sampleMesh(), "MESHMIXER");
  bytes.resize(bytes.size() - 10);
  writeBytes(dir.file("cut.stl"), bytes);
  try {
    readMesh(dir.file("cut.stl"));
    FAIL("no error");
  } catch (const MeshError& e) {
    CHECK_THAT(e.what(), Catch::Contains("cut.stl") && Catch::Contains("truncated") &&
                             Catch::Contains(std::to_string(bytes.size()) + " bytes"));
  }
}

TEST_CASE("AsciiStlParseErrorNamesFileAndLine") {
  TempDir dir;
  writeText(dir.file("bad.stl"), "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 zero\n");
  try {
    readMesh(dir.file("bad.stl"));
    FAIL("no error");
  } catch (const MeshError& e) {
    CHECK_THAT(e.what(), Catch::Contains("bad.stl:5") && Catch::Contains("zero"));
  }
}

TEST_CASE("ObjRoundTripsWithPlainNegativeAndSlashIndices") {
  TempDir dir;
  const TriangleMesh m = sampleMesh();
  for (int style = 0; style < 3; ++style) {
    const std::string path = dir.file("patch " + std::to_string(style) + ".obj");
    writeText(path, obj(m, style));
    const MeshFileData d = readMeshFile(path);
    CHECK(d.format == "OBJ");
    requireSameMesh(d.mesh, m, 0.0);
  }
}

TEST_CASE("ObjPolygonsAreFanTriangulatedKeepingTheirWinding") {
  TempDir dir;
  writeText(dir.file("quad.obj"),
            "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 1.5 0\n"
            "vt 0 0\nvn 0 0 1\n"
            "f 1/1/1 2/1/1 3/1/1 4/1/1 # a quad\n"
            "f -2 -3 -1\n");  // relative: vertices 4, 3, 5
  const TriangleMesh m = readMesh(dir.file("quad.obj"));
  REQUIRE(m.triangles.size() == 3);
  CHECK(m.triangles[0] == Tri(0, 1, 2));
  CHECK(m.triangles[1] == Tri(0, 2, 3));
  CHECK(m.triangles[2] == Tri(3, 2, 4));
}

TEST_CASE("ObjFaceIndexBeyondTheVerticesNamesFileAndLine") {
  TempDir dir;
  writeText(dir.file("bad.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 3\nf 1 2 7\n");
  try {
    readMesh(dir.file("bad.obj"));
    FAIL("no error");
  } catch (const MeshError& e) {
    CHECK_THAT(e.what(), Catch::Contains("bad.obj:6") && Catch::Contains("7"));
  }
}

TEST_CASE("PlyAsciiAndBinaryRoundTripSkippingOtherProperties") {
  TempDir dir;
  const TriangleMesh m = sampleMesh();
  writeBytes(dir.file("patch ascii.ply"), ply(m, false));
  writeBytes(dir.file("patch binary.PLY"), ply(m, true));
  const MeshFileData a = readMeshFile(dir.file("patch ascii.ply"));
  const MeshFileData b = readMeshFile(dir.file("patch binary.PLY"));
  CHECK(a.format == "PLY (ascii)");
  CHECK(b.format == "PLY (binary_little_endian)");
  requireSameMesh(a.mesh, m, 0.0);
  requireSameMesh(b.mesh, m, 0.0);
}

TEST_CASE("PlyWithFloatVerticesAndUintIndicesReads") {
  TempDir dir;
  std::string head =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list int uint vertex_index\nend_header\n";
  std::vector<unsigned char> bytes(head.begin(), head.end());
  const float xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  for (float f : xyz) put<float>(bytes, f);
  put<std::int32_t>(bytes, 3);
  for (std::uint32_t i : {0u, 1u, 2u}) put<std::uint32_t>(bytes, i);
  writeBytes(dir.file("tri.ply"), bytes);
  const TriangleMesh m = readMesh(dir.file("tri.ply"));
  REQUIRE(m.triangles.size() == 1);
  CHECK(m.vertices_B[1] == Vec3(1, 0, 0));
}

TEST_CASE("VtpAsciiInlineBinaryAndAppendedEncodingsReadToIdenticalMeshes") {
  TempDir dir;
  const TriangleMesh m = sampleMesh();
  struct Case {
    const char* name;
    VtpStyle style;
    const char* format;
  };
  std::vector<Case> cases = {
      {"ascii.vtp", {VtpMode::Ascii}, "VTP (ascii)"},
      {"binary.vtp", {VtpMode::Binary}, "VTP (binary)"},
      {"binary joint.vtp", {VtpMode::Binary, false, false, false, true}, "VTP (binary)"},
      {"binary 64.vtp", {VtpMode::Binary, true}, "VTP (binary)"},
      {"appended raw.vtp", {VtpMode::AppendedRaw}, "VTP (appended raw)"},
      {"appended raw 64.vtp", {VtpMode::AppendedRaw, true}, "VTP (appended raw)"},
      {"appended base64.vtp", {VtpMode::AppendedBase64}, "VTP (appended base64)"},
      {"appended base64 64.vtp", {VtpMode::AppendedBase64, true}, "VTP (appended base64)"},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    writeText(dir.file(c.name), vtp(m, c.style));
    const MeshFileData d = readMeshFile(dir.file(c.name));
    CHECK(d.format == c.format);
    requireSameMesh(d.mesh, m, 0.0);
  }
}

TEST_CASE("VtpFloat32PointsReadToFloatPrecision") {
  TempDir dir;
  const TriangleMesh m = sampleMesh();
  VtpStyle s;
  s.mode = VtpMode::AppendedRaw;
  s.float32Points = true;
  writeText(dir.file("f32.vtp"), vtp(m, s));
  requireSameMesh(readMesh(dir.file("f32.vtp")), m, 1e-7);
}

TEST_CASE("VtpZlibCompressedDataReadsWhenZlibIsAvailableElseFailsNamingZlib") {
  TempDir dir;
  const TriangleMesh m = sampleMesh();
  for (VtpMode mode : {VtpMode::Binary, VtpMode::AppendedRaw, VtpMode::AppendedBase64}) {
    for (bool header64 : {false, true}) {
      VtpStyle s;
      s.mode = mode;
      s.header64 = header64;
      s.zlib = true;
      const std::string path = dir.file("zlib.vtp");
      writeText(path, vtp(m, s));
      if (meshReaderHasZlib()) {
        requireSameMesh(readMesh(path), m, 0.0);
      } else {
        CHECK_THROWS_WITH(readMesh(path), Catch::Contains("zlib"));
      }
    }
  }
}

TEST_CASE("VtpTriangleStripsKeepOneOrientation") {
  TempDir dir;
  // Strip zigzagging top, bottom, top, bottom, top; its first triangle faces +z, so all must.
  writeText(dir.file("strip.vtp"),
            "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\"><PolyData>"
            "<Piece NumberOfPoints=\"5\" NumberOfStrips=\"1\" NumberOfPolys=\"0\">"
            "<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">"
            "0 1 0  0 0 0  1 1 0  1 0 0  2 1 0</DataArray></Points>"
            "<Strips><DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1 2 3 4</DataArray>"
            "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">5</DataArray></Strips>"
            "</Piece></PolyData></VTKFile>");
  TriangleMesh m = readMesh(dir.file("strip.vtp"));
  REQUIRE(m.triangles.size() == 3);
  finalizeMesh(m);
  for (const Vec3& n : m.normals_B) CHECK(n.z() == Approx(1.0));
}

TEST_CASE("VtpPiecesAreConcatenatedAndPolygonsFanTriangulated") {
  TempDir dir;
  const std::string piece =
      "<Piece NumberOfPoints=\"4\" NumberOfPolys=\"1\" NumberOfLines=\"1\">"
      "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">"
      "0 0 0  1 0 0  1 1 0  0 1 0</DataArray></Points>"
      "<Lines><DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1</DataArray>"
      "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">2</DataArray></Lines>"
      "<Polys><DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1 2 3</DataArray>"
      "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">4</DataArray></Polys></Piece>";
  writeText(dir.file("two pieces.vtp"), "<VTKFile type=\"PolyData\" version=\"0.1\"><PolyData>" + piece + piece +
                                            "</PolyData></VTKFile>");
  const MeshFileData d = readMeshFile(dir.file("two pieces.vtp"));
  REQUIRE(d.mesh.triangles.size() == 4);
  CHECK(d.mesh.vertices_B.size() == 8);
  CHECK(d.mesh.triangles[1] == Tri(0, 2, 3));
  CHECK(d.mesh.triangles[3] == Tri(4, 6, 7));  // second piece's indices are offset
  REQUIRE(d.notes.size() == 1);
  CHECK_THAT(d.notes[0], Catch::Contains("ignored 0 vertex and 2 line cells"));
}

TEST_CASE("VtpPointDataArraysAreKeptByName") {
  TempDir dir;
  const TriangleMesh m = sampleMesh();
  std::vector<double> h(m.vertices_B.size());
  for (std::size_t i = 0; i < h.size(); ++i) h[i] = 0.001 + 1e-5 * static_cast<double>(i);
  VtpStyle s;
  s.mode = VtpMode::AppendedBase64;
  writeText(dir.file("with thickness.vtp"), vtp(m, s, h));
  const MeshFileData d = readMeshFile(dir.file("with thickness.vtp"));
  REQUIRE(d.pointData.count("thickness") == 1);
  CHECK(d.pointData.at("thickness") == h);
}

TEST_CASE("ExtensionIsCaseInsensitiveAndUnknownOnesNameTheSupportedFormats") {
  TempDir dir;
  writeText(dir.file("UPPER CASE.OBJ"), obj(sampleMesh(), 0));
  CHECK(readMesh(dir.file("UPPER CASE.OBJ")).triangles.size() == 24);
  writeText(dir.file("mesh.off"), "OFF\n");
  CHECK_THROWS_WITH(readMesh(dir.file("mesh.off")), Catch::Contains("mesh.off") && Catch::Contains(".stl") &&
                                                         Catch::Contains(".vtp"));
  CHECK_THROWS_WITH(readMesh(dir.file("missing.stl")), Catch::Contains("missing.stl") && Catch::Contains("cannot open"));
}

TEST_CASE("ScaleMultipliesCoordinatesAndMustBePositive") {
  TempDir dir;
  const TriangleMesh m = sampleMesh();
  writeText(dir.file("patch.obj"), obj(m, 0));
  MeshReadOptions mm;
  mm.scale = 1000.0;
  const TriangleMesh scaled = readMesh(dir.file("patch.obj"), mm);
  CHECK((scaled.vertices_B[5] - 1000.0 * m.vertices_B[5]).norm() < 1e-9);
  MeshReadOptions mirror;
  mirror.scale = -1.0;
  CHECK_THROWS_WITH(readMesh(dir.file("patch.obj"), mirror), Catch::Contains("scale"));
}

TEST_CASE("DmImplantContactMeshesLoadWithExpectedCountsConsistentOrientationAndOpenBoundary") {
  // Binary STL (Meshmixer), in metres, open surfaces.
  const std::pair<const char*, std::size_t> meshes[] = {
      {"tka-grand-challenge-DM/Geometry/Femoral Component contact.stl", 24960},
      {"tka-grand-challenge-DM/Geometry/Tibial Insert contact.stl", 15042},
      {"tka-grand-challenge-DM/Geometry/Patellar Button contact.stl", 16791},
  };
  for (const auto& [file, triangles] : meshes) {
    INFO(file);
    const std::string path = kneesim::test::realData(file);
    if (path.empty()) return;
    MeshReport report;
    const TriangleMesh m = loadMesh(path, {}, &report);
    CHECK(m.triangleCount() == triangles);
    CHECK(report.ok());
    CHECK(report.inconsistentEdges == 0);
    CHECK(report.flippedTriangles == 0);
    CHECK(report.nonManifoldEdges == 0);
    CHECK(report.boundaryEdges > 0);
    CHECK(report.boundaryLoops == 1);
    CHECK(report.warnings.empty());  // in particular no unit warning: the files are in metres
    CHECK(report.boundingBoxDiagonal > 0.03);
    CHECK(report.boundingBoxDiagonal < 0.2);
    CHECK(m.neighbourStart.size() == triangles + 1);
  }
}

TEST_CASE("Lenhart2015CartilageMeshesLoadWithExpectedCountsConsistentOrientationAndOpenBoundary") {
  // ASCII STL, in metres, open; the tibial cartilage is two parts (medial and lateral plateau).
  const std::tuple<const char*, std::size_t, std::size_t> meshes[] = {
      {"lenhart2015/Geometry/lenhart2015-R-tibia-cartilage.stl", 8602, 2},
      {"lenhart2015/Geometry/lenhart2015-R-patella-cartilage.stl", 6052, 1},
  };
  for (const auto& [file, triangles, parts] : meshes) {
    INFO(file);
    const std::string path = kneesim::test::realData(file);
    if (path.empty()) return;
    MeshReport report;
    const TriangleMesh m = loadMesh(path, {}, &report);
    CHECK(m.triangleCount() == triangles);
    CHECK(report.ok());
    CHECK(report.inconsistentEdges == 0);
    CHECK(report.nonManifoldEdges == 0);
    CHECK(report.parts == parts);
    CHECK(report.boundaryLoops == parts);
    CHECK(report.warnings.empty());
    CHECK_THAT(report.text(), Catch::Contains("open surface"));
  }
}

TEST_CASE("Gait2354VtpBoneMeshesReadAndTheKneeBonesPassValidation") {
  // Real VTK files, all format="ascii" (the files declare compressor="vtkZLibDataCompressor" but use no
  // binary arrays). Some display meshes (skull, jaw, spine) are not manifold: they read, but are not
  // usable as contact surfaces, and loadMesh says why.
  const std::pair<const char*, std::size_t> meshes[] = {
      {"femur_r.vtp", 908}, {"femur_l.vtp", 908}, {"tibia_r.vtp", 286}, {"tibia_l.vtp", 286},
      {"fibula.vtp", 240},  {"talus.vtp", 194},   {"sacrum.vtp", 380},
      {"bofoot.vtp", 1860},  // 1070 polygons, many of them quads
  };
  const std::string folder = kneesim::test::realData("gait2354/Geometry");
  if (folder.empty()) return;
  for (const auto& [file, triangles] : meshes) {
    INFO(file);
    MeshReport report;
    const TriangleMesh m = loadMesh(folder + "/" + file, {}, &report);
    CHECK(m.triangleCount() == triangles);
    CHECK(report.info[0].find("VTP (ascii)") != std::string::npos);
    CHECK(report.boundaryEdges == 0);
  }
  std::size_t read = 0;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.path().extension() != ".vtp") continue;
    CHECK_NOTHROW(readMesh(entry.path().string()));
    ++read;
  }
  CHECK(read == 19);
  CHECK_THROWS_WITH(loadMesh(folder + "/hat_jaw.vtp"), Catch::Contains("non-manifold"));
}

