// Mesh readers given hostile but realistic input (issue 14): each case is a reproducer of a crash, undefined
// behaviour or silent acceptance found by fuzzing (tests/fuzz). Every one must end in a MeshError that names
// the file and, for text formats, the line; none may crash or read a mesh that is not in the file.
#include "geometry/MeshReader.h"

#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

using namespace kneesim::geometry;
using Catch::Contains;

namespace {

// The MeshError message of reading `bytes` as the file `name`, or "" when it reads.
std::string readError(const std::string& name, const std::string& bytes, bool weld = false) {
  MeshReadOptions options;
  options.weldVertices = weld;
  try {
    readMeshBytes(name, bytes, options);
  } catch (const MeshError& e) {
    return e.what();
  }
  return "";
}

const std::string kTriangleVertices = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

template <class T>
void put(std::string& out, T value) {
  char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));  // the test machine is little-endian
  out.append(b, sizeof(T));
}

const std::string kPlyHeader =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n";

}  // namespace

TEST_CASE("ObjFaceIndexAbove2To31IsAnErrorNamingTheLine") {
  // 2^32 + 1 wrapped to 1 when indices were 32-bit: a valid index, silently.
  const std::string e = readError("wrap.obj", kTriangleVertices + "f 1 2 4294967297\n");
  CHECK_THAT(e, Contains("wrap.obj:4:") && Contains("4294967297"));
}

TEST_CASE("ObjFaceIndexWrappingNegativeIsAnErrorAlsoWhenWelding") {
  // 2^31 + 1 became -2^31 after the 1-based shift, passed the upper range check and was read out of
  // bounds by the vertex welding.
  for (const bool weld : {false, true}) {
    const std::string e = readError("negative.obj", kTriangleVertices + "f 1 2 2147483649\n", weld);
    CHECK_THAT(e, Contains("negative.obj:4:") && Contains("2147483649"));
  }
}

TEST_CASE("ObjIndexBeyondTheVerticesIsStillNamedWithItsLine") {
  CHECK_THAT(readError("short.obj", kTriangleVertices + "f 1 2 3\nf 1 2 7\n"),
             Contains("short.obj:5:") && Contains("face vertex 7 does not exist"));
}

TEST_CASE("PlyAsciiIndexOf2To31IsAnError") {
  std::string text = kPlyHeader + "3 0 1 2147483648\n";
  CHECK_THAT(readError("big.ply", text), Contains("big.ply:13:") && Contains("2147483648"));
  text = kPlyHeader + "3 0 1 -1\n";
  CHECK_THAT(readError("neg.ply", text), Contains("neg.ply:13:") && Contains("negative"));
}

TEST_CASE("PlyBinaryUint32IndexOf2To31IsAnError") {
  // A uint32 index of 2^31 was cast float->int (undefined behaviour).
  std::string bytes =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar uint vertex_indices\nend_header\n";
  for (float c : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) put(bytes, c);
  put<std::uint8_t>(bytes, 3);
  for (std::uint32_t i : {0u, 1u, 2147483648u}) put(bytes, i);
  CHECK_THAT(readError("big.ply", bytes), Contains("big.ply:") && Contains("2147483648"));
}

TEST_CASE("PlyAsciiListCountOf1e30IsAnError") {
  // The count was cast float->int (undefined behaviour).
  CHECK_THAT(readError("count.ply", kPlyHeader + "1e30 0 1 2\n"), Contains("count.ply:13:") && Contains("1e30"));
}

TEST_CASE("PlyFloatingPointListCountOrIndexTypeIsAnErrorInTheHeader") {
  std::string text = kPlyHeader;
  text.replace(text.find("list uchar int"), 14, "list float int");
  CHECK_THAT(readError("count.ply", text), Contains("count.ply:8:") && Contains("integer type"));
  text = kPlyHeader;
  text.replace(text.find("list uchar int"), 14, "list uchar float");
  CHECK_THAT(readError("index.ply", text), Contains("index.ply:") && Contains("integer type"));
}

TEST_CASE("PlyFloatListOfAnotherPropertyIsSkipped") {
  std::string text = kPlyHeader;
  text.insert(text.find("end_header"), "property list uchar float texcoord\n");
  text += "3 0 1 2 2 0.5 0.25\n";
  CHECK(readError("tex.ply", text).empty());
}

TEST_CASE("PlyElementWithoutPropertiesAndAHugeCountReadsAtOnce") {
  // Nothing to read per item: 10^15 items must not loop 10^15 times.
  std::string text = kPlyHeader;
  text.insert(text.find("end_header"), "element nothing 1000000000000000\n");
  CHECK(readError("empty.ply", text + "3 0 1 2\n").empty());
}

TEST_CASE("VtpAsciiConnectivity1e30IsAnErrorNamingTheLine") {
  // 1e30 was read as a double and cast to an integer (undefined behaviour).
  const std::string text =
      "<VTKFile type=\"PolyData\">\n<PolyData>\n<Piece NumberOfPoints=\"3\" NumberOfPolys=\"1\">\n"
      "<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 0 1 0</DataArray>"
      "</Points>\n<Polys>\n<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n0 1\n1e30\n</DataArray>\n"
      "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">3</DataArray>\n</Polys>\n</Piece>\n</PolyData>\n"
      "</VTKFile>\n";
  CHECK_THAT(readError("big.vtp", text), Contains("big.vtp:8:") && Contains("'1e30' is not a whole number"));
}

TEST_CASE("VtpFloatingPointConnectivityIsAnError") {
  const std::string text =
      "<VTKFile type=\"PolyData\"><PolyData><Piece NumberOfPoints=\"3\" NumberOfPolys=\"1\">\n"
      "<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 0 1 0</DataArray>"
      "</Points>\n<Polys>\n<DataArray type=\"Float32\" Name=\"connectivity\" format=\"binary\">DAAAAAAAAAAAAIA/AAAAQA==</DataArray>\n"
      "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">3</DataArray>\n</Polys></Piece></PolyData></VTKFile>\n";
  CHECK_THAT(readError("float.vtp", text), Contains("float.vtp:4:") && Contains("integer type"));
}

TEST_CASE("VtpZlibHeaderWhoseSizesOverflowIsAnError") {
  // Two blocks of 2^63 bytes: the total wrapped to 0, and inflating wrote into an empty buffer.
  if (!meshReaderHasZlib()) return;
  std::string appended;
  for (std::uint64_t w : {std::uint64_t(2), std::uint64_t(1) << 63, std::uint64_t(1) << 63, std::uint64_t(11),
                          std::uint64_t(11)}) {
    put(appended, w);
  }
  const unsigned char block[] = {120, 156, 99, 96, 64, 0, 0, 0, 12, 0, 1};  // zlib of 12 zero bytes
  for (int k = 0; k < 2; ++k) appended.append(reinterpret_cast<const char*>(block), sizeof block);
  const std::string text =
      "<VTKFile type=\"PolyData\" header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\">\n<PolyData>"
      "<Piece NumberOfPoints=\"1\">\n<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"appended\" "
      "offset=\"0\"/></Points>\n</Piece></PolyData>\n<AppendedData encoding=\"raw\">_" + appended +
      "</AppendedData></VTKFile>\n";
  CHECK_THAT(readError("zlib.vtp", text), Contains("zlib.vtp:3:") && Contains("corrupt"));
}

TEST_CASE("MeshPathThatIsADirectoryIsNamedSo") {
  const std::string dir = (std::filesystem::temp_directory_path() / "kneesim_mesh_dir.stl").string();
  std::filesystem::create_directories(dir);
  try {
    readMeshFile(dir);
    FAIL("a directory was read as a mesh");
  } catch (const MeshError& e) {
    CHECK_THAT(e.what(), Contains(dir + " is a directory, not a file"));
  }
  std::filesystem::remove(dir);
}

TEST_CASE("ReadingFromMemoryGivesTheSameMeshAsTheFileReader") {
  const MeshFileData data = readMeshBytes("tri.obj", kTriangleVertices + "f 1 2 3\n");
  CHECK(data.mesh.vertices_B.size() == 3);
  CHECK(data.mesh.triangles.size() == 1);
  CHECK(data.mesh.sourceFile == "tri.obj");
}
