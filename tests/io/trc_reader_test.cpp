#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "IoTestSupport.h"
#include "io/FileErrors.h"
#include "io/TrcReader.h"

using kneesim::io::FileAccessError;
using kneesim::io::FileFormatError;
using kneesim::io::readTrc;
using kneesim::io::TrcTable;
using kneesim::io::test::ScratchFolder;

namespace {

const std::string kTrcHeader =
    "PathFileType\t4\t(X/Y/Z)\tknee.trc\n"
    "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n"
    "100.00\t100.00\t3\t2\tmm\t100.00\t1\t3\n"
    "Frame#\tTime\tR.Knee\t\t\tL.Knee\t\t\t\n"
    "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\t\n"
    "\n";

void expectFormatError(const std::string& content, std::size_t line, const std::string& words) {
  ScratchFolder folder("trc_error");
  const std::string path = folder.write("bad.trc", content);
  try {
    readTrc(path);
    FAIL("no FileFormatError for:\n" << content);
  } catch (const FileFormatError& error) {
    INFO(error.what());
    CHECK(error.line() == line);
    CHECK_THAT(error.what(), Catch::StartsWith(path + ":" + std::to_string(line) + ": "));
    CHECK_THAT(error.what(), Catch::Contains(words));
  }
}

}  // namespace

TEST_CASE("TrcMarkersAreReadInFileUnits") {
  ScratchFolder folder("trc_units");
  const std::string path = folder.write("knee.trc", kTrcHeader +
                                                        "1\t0.00\t617.25\t1055.5\t170.75\t-1.5\t2.5\t-3.5\t\n"
                                                        "2\t0.01\t618.00\t1053.2\t168.5\t-1.0\t2.0\t-3.0\t\n"
                                                        "3\t0.02\t620.30\t1051.8\t165.9\t-0.5\t1.5\t-2.5\t\n");
  const TrcTable table = readTrc(path);
  CHECK(table.units == "mm");
  CHECK(table.dataRate == 100.0);
  CHECK(table.cameraRate == 100.0);
  CHECK(table.markerNames == std::vector<std::string>{"R.Knee", "L.Knee"});
  CHECK(table.frameNumbers == std::vector<int>{1, 2, 3});
  CHECK(table.times == std::vector<double>{0.0, 0.01, 0.02});
  // Millimetres stay millimetres: no conversion to metres.
  CHECK(table.marker("R.Knee")[0] == kneesim::io::Vec3{617.25, 1055.5, 170.75});
  CHECK(table.marker("L.Knee")[2] == kneesim::io::Vec3{-0.5, 1.5, -2.5});
  CHECK(table.markerIndex("L.Knee") == 1);
  CHECK(table.markerIndex("Pelvis") == -1);
  CHECK_THROWS_AS(table.marker("Pelvis"), std::out_of_range);
  REQUIRE(table.header.size() == 8);
  CHECK(table.header[7] == std::make_pair(std::string("OrigNumFrames"), std::string("3")));
  CHECK(table.warnings.empty());
}

TEST_CASE("BlankTrcCellsBecomeNan") {
  ScratchFolder folder("trc_blank");
  const std::string path = folder.write("gaps.trc", kTrcHeader +
                                                        "1\t0.00\t1\t2\t3\t4\t5\t6\n"
                                                        "2\t0.01\t\t\t\t4\t5\t6\n"
                                                        "3\t0.02\t1\t2\t3\t\t\t\t\n");
  const TrcTable table = readTrc(path);
  REQUIRE(table.frameCount() == 3);
  const auto& right = table.marker("R.Knee");
  const auto& left = table.marker("L.Knee");
  CHECK(right[0] == kneesim::io::Vec3{1, 2, 3});
  CHECK(std::isnan(right[1][0]));
  CHECK(std::isnan(right[1][2]));
  CHECK(left[1] == kneesim::io::Vec3{4, 5, 6});
  CHECK(std::isnan(left[2][1]));
  CHECK(right[2] == kneesim::io::Vec3{1, 2, 3});
  CHECK(table.warnings.empty());
}

TEST_CASE("ShortTrcRowsArePaddedWithNanAndWarned") {
  ScratchFolder folder("trc_short");
  // An editor stripped the trailing tabs of a row whose last marker was not seen.
  const std::string path = folder.write("short.trc", kTrcHeader +
                                                         "1\t0.00\t1\t2\t3\t4\t5\t6\n"
                                                         "2\t0.01\t1\t2\t3\n"
                                                         "3\t0.02\t1\t2\t3\t4\t5\t6\n");
  const TrcTable table = readTrc(path);
  CHECK(std::isnan(table.marker("L.Knee")[1][0]));
  CHECK(table.marker("L.Knee")[2] == kneesim::io::Vec3{4, 5, 6});
  REQUIRE(table.warnings.size() == 1);
  CHECK_THAT(table.warnings[0], Catch::StartsWith(path + ":8: ") && Catch::Contains("1 rows"));
}

TEST_CASE("TrcNumFramesDisagreeingIsAWarning") {
  ScratchFolder folder("trc_frames");
  const std::string path = folder.write("frames.trc", kTrcHeader + "1\t0.00\t1\t2\t3\t4\t5\t6\n");
  const TrcTable table = readTrc(path);
  CHECK(table.frameCount() == 1);
  REQUIRE(table.warnings.size() == 1);
  CHECK_THAT(table.warnings[0], Catch::StartsWith(path + ":3: ") && Catch::Contains("NumFrames=3"));
}

TEST_CASE("TrcWithWrongMarkerCountReportsLine") {
  std::string content = kTrcHeader;
  content.replace(content.find("\t3\t2\tmm"), 7, "\t3\t3\tmm");
  expectFormatError(content, 4, "names 2 markers but the header says NumMarkers=3");
}

TEST_CASE("NonTrcFileIsRejectedAtLineOne") {
  expectFormatError("Coordinates\nversion=1\nendheader\n", 1, "PathFileType");
  expectFormatError("PathFileType\t3\t(X/Y/Z)\tx.trc\n", 1, "only PathFileType 4");
}

TEST_CASE("TrcHeaderWithoutUnitsIsAnError") {
  expectFormatError("PathFileType\t4\t(X/Y/Z)\n"
                    "DataRate\tCameraRate\tNumFrames\tNumMarkers\n"
                    "60\t60\t1\t1\n",
                    2, "no Units entry");
  expectFormatError("PathFileType\t4\t(X/Y/Z)\n"
                    "DataRate\tNumFrames\tNumMarkers\tUnits\n"
                    "fast\t1\t1\tmm\n",
                    3, "DataRate='fast'");
}

TEST_CASE("TrcNonNumericCoordinateNamesMarkerAndLine") {
  expectFormatError(kTrcHeader + "1\t0.00\t1\t2\t3\t4\t5\t6\n2\t0.01\t1\t2\t3\t4\tfive\t6\n", 8,
                    "Y coordinate 'five' of marker 'L.Knee'");
  expectFormatError(kTrcHeader + "one\t0.00\t1\t2\t3\t4\t5\t6\n", 7, "frame number 'one'");
  expectFormatError(kTrcHeader + "1\t0.00\t1\t2\t3\t4\t5\t6\t7\n", 7, "values beyond the 2 markers");
}

TEST_CASE("MissingTrcFileNamesThePath") {
  ScratchFolder folder("trc_missing");
  const std::string path = folder.path("walk.trc");
  CHECK_THROWS_AS(readTrc(path), FileAccessError);
  CHECK_THROWS_WITH(readTrc(path), Catch::Contains(path));
}

TEST_CASE("TrcFrameNumberBeyondIntRangeIsAnError") {
  // Frame numbers are ints: 2^31 would have wrapped to a negative frame.
  expectFormatError(kTrcHeader + "2147483648\t0.00\t1\t2\t3\t4\t5\t6\n", 7, "frame number '2147483648'");
}
