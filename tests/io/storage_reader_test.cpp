#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <cmath>
#include <string>

#include "IoTestSupport.h"
#include "io/FileErrors.h"
#include "io/StorageReader.h"

using kneesim::io::FileAccessError;
using kneesim::io::FileFormatError;
using kneesim::io::readStorage;
using kneesim::io::StorageTable;
using kneesim::io::test::ScratchFolder;

namespace {

// Reads `content` as a storage file and expects a FileFormatError at `line` whose message names
// the file and line and contains `words`.
void expectFormatError(const std::string& content, std::size_t line, const std::string& words) {
  ScratchFolder folder("format_error");
  const std::string path = folder.write("bad.sto", content);
  try {
    readStorage(path);
    FAIL("no FileFormatError for:\n" << content);
  } catch (const FileFormatError& error) {
    INFO(error.what());
    CHECK(error.path() == path);
    CHECK(error.line() == line);
    CHECK_THAT(error.what(), Catch::StartsWith(path + ":" + std::to_string(line) + ": "));
    CHECK_THAT(error.what(), Catch::Contains(words));
  }
}

const std::string kVersion1Header =
    "Knee angles\n"
    "version=1\n"
    "nRows=2\n"
    "nColumns=3\n"
    "inDegrees=yes\n"
    "endheader\n"
    "time\tknee_flex_r\tknee_add_r\n";

}  // namespace

TEST_CASE("Version1HeaderIsRead") {
  ScratchFolder folder("v1");
  const std::string path = folder.write("ik.mot",
                                        "Coordinates\n"
                                        "version=1\n"
                                        "nRows=2\n"
                                        "nColumns=3\n"
                                        "inDegrees=yes\n"
                                        "subject=DM\n"
                                        "\n"
                                        "Units are S.I. units (second, meters, Newtons, ...)\n"
                                        "endheader\n"
                                        "time\tknee_flex_r\tknee_add_r\n"
                                        "      0.00000000\t     12.50000000\t     -1.25000000\n"
                                        "      0.01000000\t     13.00000000\t     -1.00000000\n");
  const StorageTable table = readStorage(path);
  CHECK(table.name == "Coordinates");
  CHECK(table.inDegrees);
  CHECK(table.inDegreesStated);
  CHECK(table.labels == std::vector<std::string>{"time", "knee_flex_r", "knee_add_r"});
  REQUIRE(table.rowCount() == 2);
  CHECK(table.rows[1] == std::vector<double>{0.01, 13.0, -1.0});
  REQUIRE(table.header.size() == 1);
  CHECK(table.header[0] == std::make_pair(std::string("subject"), std::string("DM")));
  CHECK(table.description ==
        std::vector<std::string>{"", "Units are S.I. units (second, meters, Newtons, ...)"});
  CHECK(table.sourceFile == path);
  CHECK(table.warnings.empty());
}

TEST_CASE("Version3HeaderIsRead") {
  ScratchFolder folder("v3");
  const std::string path = folder.write("forces.sto",
                                        "DataType=double\n"
                                        "version=3\n"
                                        "OpenSimVersion=4.3-2021-08-16-8f48f0ce8\n"
                                        "trial=overground_17\n"
                                        "endheader\n"
                                        "time\tground_force_vy\n"
                                        "0.5\t700.25\n"
                                        "0.7524999999999999\t-0\n");
  const StorageTable table = readStorage(path);
  CHECK(table.name.empty());
  CHECK_FALSE(table.inDegrees);
  CHECK_FALSE(table.inDegreesStated);
  // DataType, version and OpenSimVersion describe the file, not the data: not kept.
  REQUIRE(table.header.size() == 1);
  CHECK(table.header[0].first == "trial");
  CHECK(table.header[0].second == "overground_17");
  REQUIRE(table.rowCount() == 2);
  CHECK(table.rows[0][1] == 700.25);
  CHECK(table.rows[1][0] == 0.7524999999999999);
}

TEST_CASE("OldSimmMotionHeaderIsRead") {
  ScratchFolder folder("simm");
  const std::string path = folder.write("controls.sto",
                                        "name block_controls.sto\n"
                                        "datacolumns 2\n"
                                        "datarows 3\n"
                                        "range 0.000000 0.200000\n"
                                        "endheader\n"
                                        "                time\t   muscle.excitation\t\n"
                                        "          0.00000000\t          0.02505871\t\n"
                                        "          0.10000000\t          0.02506061\t\n"
                                        "          0.20000000\t          0.02506258\t\n");
  const StorageTable table = readStorage(path);
  CHECK(table.name == "block_controls.sto");
  CHECK(table.labels == std::vector<std::string>{"time", "muscle.excitation"});
  REQUIRE(table.rowCount() == 3);
  CHECK(table.rows[2][1] == 0.02506258);
  CHECK(table.header.empty());
  CHECK(table.warnings.empty());
}

TEST_CASE("HeaderKeyFollowedBySpacesIsRead") {
  // overground_17_grf.mot says "version=3" and then "nRows 5150" / "nColumns  28".
  ScratchFolder folder("spacekeys");
  const std::string goodPath = folder.write("good.mot",
                                            "grf.mot\nversion=3\nnRows 2\nnColumns  2\ninDegrees=no\nendheader\n"
                                            "time\tfy\n0\t1\n1\t2\n");
  const StorageTable table = readStorage(goodPath);
  CHECK(table.name == "grf.mot");
  CHECK(table.rowCount() == 2);
  CHECK(table.warnings.empty());
  // The space form is checked like the '=' form: here nColumns 3 disagrees with 2 labels.
  expectFormatError("grf.mot\nversion=3\nnRows 2\nnColumns  3\nendheader\ntime\tfy\n0\t1\n", 6, "nColumns=3");
}

TEST_CASE("SpaceSeparatedFileIsRead") {
  ScratchFolder folder("spaces");
  const std::string path = folder.write("hand.sto",
                                        "hand made\nversion=1\nnRows=2\nnColumns=3\ninDegrees=no\nendheader\n"
                                        "time knee_flex_r knee_add_r\n"
                                        "0.0   0.1  -0.2\n"
                                        "  0.1 0.15 -0.25  \n");
  const StorageTable table = readStorage(path);
  CHECK(table.labels.size() == 3);
  REQUIRE(table.rowCount() == 2);
  CHECK(table.rows[1] == std::vector<double>{0.1, 0.15, -0.25});
}

TEST_CASE("CrlfLineEndingsAreRead") {
  ScratchFolder folder("crlf");
  const std::string path = folder.write("windows.sto",
                                        "w\r\nversion=1\r\nnRows=1\r\nnColumns=2\r\ninDegrees=yes\r\nendheader\r\n"
                                        "time\tq\r\n0.5\t1.5\r\n");
  const StorageTable table = readStorage(path);
  CHECK(table.inDegrees);
  CHECK(table.labels == std::vector<std::string>{"time", "q"});
  REQUIRE(table.rowCount() == 1);
  CHECK(table.rows[0] == std::vector<double>{0.5, 1.5});
}

TEST_CASE("NanTokensAreReadAndReportedAsNonFinite") {
  ScratchFolder folder("nan");
  const std::string path = folder.write("nan.sto", kVersion1Header +
                                                       "0.0\tnan\t1.0\n"
                                                       "0.1\t2.0\tNaN\n");
  const StorageTable table = readStorage(path);
  REQUIRE(table.rowCount() == 2);
  CHECK(std::isnan(table.rows[0][1]));
  CHECK(std::isnan(table.rows[1][2]));
  CHECK(table.rows[1][1] == 2.0);
  CHECK(table.hasNonFinite());

  const std::string cleanPath = folder.write("clean.sto", kVersion1Header + "0.0\t1\t1\n0.1\t+2\t-3e-2\n");
  const StorageTable clean = readStorage(cleanPath);
  CHECK_FALSE(clean.hasNonFinite());
  CHECK(clean.rows[1][1] == 2.0);
  CHECK(clean.rows[1][2] == -0.03);
}

TEST_CASE("RowWithMissingValueReportsFileAndLine") {
  expectFormatError(kVersion1Header + "0.0\t1.0\t2.0\n0.1\t1.5\n", 9, "has 2 values, but there are 3");
}

TEST_CASE("RowWithExtraValueReportsFileAndLine") {
  expectFormatError(kVersion1Header + "0.0\t1.0\t2.0\t3.0\n", 8, "has 4 values");
}

TEST_CASE("NonNumericValueReportsFileLineAndColumn") {
  expectFormatError(kVersion1Header + "0.0\t1.0\t2.0\n0.1\t1,5\t2.0\n", 9, "'1,5' in column 'knee_flex_r'");
  expectFormatError(kVersion1Header + "0.0\t1.0\t2.0x\n", 8, "'2.0x'");
}

TEST_CASE("EmptyTabSeparatedCellIsAnError") {
  expectFormatError(kVersion1Header + "0.0\t\t2.0\n", 8, "column 'knee_flex_r' is empty");
}

TEST_CASE("NColumnsDisagreeingWithLabelsIsAnError") {
  expectFormatError("x\nversion=1\nnRows=1\nnColumns=4\ninDegrees=no\nendheader\ntime\ta\tb\n0\t1\t2\n", 7,
                    "line 4 of the header says nColumns=4");
}

TEST_CASE("NRowsDisagreeingWithDataIsAWarning") {
  ScratchFolder folder("nrows");
  const std::string path = folder.write("short.sto", kVersion1Header + "0.0\t1.0\t2.0\n");
  const StorageTable table = readStorage(path);
  CHECK(table.rowCount() == 1);
  REQUIRE(table.warnings.size() == 1);
  CHECK_THAT(table.warnings[0], Catch::StartsWith(path + ":3: "));
  CHECK_THAT(table.warnings[0], Catch::Contains("nRows=2") && Catch::Contains("1 data rows"));
}

TEST_CASE("MissingEndheaderIsReportedAtTheLabelLine") {
  expectFormatError("x\nversion=1\nnRows=1\nnColumns=2\ntime\ta\n0\t1\n", 5, "no 'endheader'");
}

TEST_CASE("FileEndingBeforeEndheaderIsAnError") {
  expectFormatError("x\nversion=1\nnRows=1\n", 3, "ends before any 'endheader'");
  expectFormatError("", 1, "ends before any 'endheader'");
  expectFormatError("x\nendheader\n\n", 3, "without a line of column labels");
  expectFormatError("x\nendheader\n0.0\t1.0\n", 3, "numbers where the column labels should be");
}

TEST_CASE("MalformedHeaderValueReportsItsLine") {
  expectFormatError("x\nversion=1\nnRows=abc\nendheader\ntime\n", 3, "nRows='abc'");
  expectFormatError("x\nversion=1\nnRows=-2\nendheader\ntime\n", 3, "nRows='-2'");
  expectFormatError("x\nversion=1\ninDegrees=maybe\nendheader\ntime\n", 3, "neither yes nor no");
  expectFormatError("x\nversion=7\nendheader\ntime\n", 2, "version=7");
  expectFormatError("x\nrange=0 one\nendheader\ntime\n", 2, "two numbers");
}

TEST_CASE("UnsupportedDataTypeIsAnError") {
  expectFormatError("DataType=Vec3\nversion=3\nendheader\ntime\tmarker\n0\t~[1 2 3]\n", 1, "DataType=Vec3");
}

TEST_CASE("MissingFileNamesThePath") {
  ScratchFolder folder("missing");
  const std::string path = folder.path("no such trial.sto");
  try {
    readStorage(path);
    FAIL("no error for a missing file");
  } catch (const FileAccessError& error) {
    CHECK(error.path() == path);
    CHECK_THAT(error.what(), Catch::Contains(path) && Catch::Contains("No such file"));
  }
}

TEST_CASE("ProseInHeaderStaysDescription") {
  ScratchFolder folder("prose");
  const std::string path = folder.write("p.sto",
                                        "x\nversion=1\nnRows=1\nnColumns=2\ninDegrees=no\n"
                                        "version 2 of the lab protocol\nrange of motion test\nendheader\n"
                                        "time\tq\n0\t1\n");
  const StorageTable table = readStorage(path);
  CHECK(table.description == std::vector<std::string>{"version 2 of the lab protocol", "range of motion test"});
  CHECK(table.rowCount() == 1);
}

TEST_CASE("AnglesSentenceSetsDegreesInOldFiles") {
  ScratchFolder folder("angles");
  const std::string oldPath =
      folder.write("old.mot", "old\nnRows=1\nnColumns=2\nAngles are in degrees.\nendheader\ntime\tq\n0\t90\n");
  const StorageTable old = readStorage(oldPath);
  CHECK(old.inDegrees);
  CHECK(old.inDegreesStated);
  // An explicit inDegrees line wins over prose.
  const std::string explicitPath = folder.write(
      "explicit.mot", "new\nversion=1\ninDegrees=no\nAngles are in degrees.\nendheader\ntime\tq\n0\t1\n");
  CHECK_FALSE(readStorage(explicitPath).inDegrees);
}

TEST_CASE("TimeGoingBackwardsIsAnErrorNamingTheRow") {
  expectFormatError(kVersion1Header + "0.5\t1\t1\n0.4\t1\t1\n", 9, "time goes backwards here (0.4 after 0.5)");
}

TEST_CASE("NonFiniteTimeIsAnError") {
  expectFormatError(kVersion1Header + "0\t1\t1\nnan\t1\t1\n", 9, "not a finite number");
  expectFormatError(kVersion1Header + "inf\t1\t1\n", 8, "not a finite number");
}

TEST_CASE("RepeatedTimeIsAOneLineWarning") {
  ScratchFolder folder("repeat");
  const std::string path =
      folder.write("r.sto", kVersion1Header + "0.5\t1\t1\n0.5\t2\t2\n0.6\t1\t1\n0.6\t1\t1\n");
  StorageTable table = readStorage(path);
  table.warnings.erase(std::remove_if(table.warnings.begin(), table.warnings.end(),
                                      [](const std::string& w) { return w.find("nRows") != std::string::npos; }),
                       table.warnings.end());
  REQUIRE(table.warnings.size() == 1);
  CHECK_THAT(table.warnings[0], Catch::StartsWith(path + ":9: ") && Catch::Contains("time 0.5 repeats") &&
                                    Catch::Contains("1 more rows"));
  CHECK(table.rowCount() == 4);
}

TEST_CASE("StorageWithoutDataRowsIsAnError") {
  expectFormatError("x\nversion=1\nnRows=0\nnColumns=2\nendheader\ntime\tq\n\n", 7, "no data rows");
}

TEST_CASE("LabelNamingTwoColumnsIsAnErrorNamingBoth") {
  expectFormatError("x\nversion=1\nnRows=1\nnColumns=3\nendheader\ntime\tq\tq\n0\t1\t2\n", 6,
                    "the label 'q' names both column 2 and column 3");
}

TEST_CASE("FirstColumnNotCalledTimeIsAWarning") {
  ScratchFolder folder("frame");
  const std::string path = folder.write("f.sto", "x\nversion=1\nnRows=1\nnColumns=2\nendheader\nframe\tq\n0\t1\n");
  const StorageTable table = readStorage(path);
  REQUIRE(table.warnings.size() == 1);
  CHECK_THAT(table.warnings[0], Catch::StartsWith(path + ":6: ") && Catch::Contains("not 'time'"));
}

TEST_CASE("StoragePathThatIsADirectoryIsNamedSo") {
  ScratchFolder folder("dir");
  const std::string dir = folder.path("results.sto");
  std::filesystem::create_directories(dir);
  try {
    readStorage(dir);
    FAIL("a directory was read as a storage file");
  } catch (const FileAccessError& error) {
    CHECK_THAT(error.what(), Catch::Contains(dir) && Catch::Contains("is a directory, not a file"));
  }
}

TEST_CASE("StorageTextInMemoryReadsAsTheFileWould") {
  const StorageTable table = kneesim::io::readStorageText(kVersion1Header + "0\t1\t2\n0.1\t3\t4\n", "mem.sto");
  CHECK(table.rowCount() == 2);
  CHECK(table.sourceFile == "mem.sto");
  CHECK(table.warnings.empty());
}

TEST_CASE("ReadingTenMegabyteStorageTakesUnderASecond") {
  ScratchFolder folder("big");
  std::string content = "big\nversion=1\nnRows=40000\nnColumns=16\ninDegrees=no\nendheader\ntime";
  for (int j = 1; j < 16; ++j) content += "\tq" + std::to_string(j);
  content += '\n';
  char cell[32];
  for (int i = 0; i < 40000; ++i) {
    std::snprintf(cell, sizeof cell, "%16.8f", i * 0.001);
    content += cell;
    for (int j = 1; j < 16; ++j) {
      std::snprintf(cell, sizeof cell, "\t%16.8f", std::sin(i * 0.001 * j) * 100.0);
      content += cell;
    }
    content += '\n';
  }
  REQUIRE(content.size() > 10'000'000);
  const std::string path = folder.write("big.sto", content);

  const auto start = std::chrono::steady_clock::now();
  const StorageTable table = readStorage(path);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  INFO("reading " << content.size() / 1e6 << " MB took " << seconds << " s");
  CHECK(table.rowCount() == 40000);
  CHECK(table.rows[39999][0] == Approx(39.999));
  CHECK(seconds < 1.0);
}
