#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "IoTestSupport.h"
#include "io/FileErrors.h"
#include "io/StorageReader.h"
#include "io/StorageWriter.h"

using kneesim::io::FileAccessError;
using kneesim::io::readStorage;
using kneesim::io::StorageTable;
using kneesim::io::writeCsv;
using kneesim::io::writeStorage;
using kneesim::io::test::readText;
using kneesim::io::test::ScratchFolder;
using kneesim::test::realData;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Values with many significant digits, of very different sizes and signs.
StorageTable awkwardTable() {
  StorageTable table;
  table.name = "awkward";
  table.labels = {"time", "small", "large", "negative"};
  for (int i = 0; i < 50; ++i) {
    const double t = i * 0.0123456789;
    table.rows.push_back({t, std::sin(t) * 1e-3 + 1e-7 / 3.0, 12345.678901234 * std::cos(t), -kPi * (i + 1) / 7.0});
  }
  return table;
}

double largestDifference(const StorageTable& a, const StorageTable& b) {
  double largest = 0.0;
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    for (std::size_t j = 0; j < a.rows[i].size(); ++j) {
      largest = std::max(largest, std::fabs(a.rows[i][j] - b.rows[i][j]));
    }
  }
  return largest;
}

}  // namespace

TEST_CASE("StorageRoundTripPreservesValuesToPrecision") {
  ScratchFolder folder("roundtrip");
  StorageTable original = awkwardTable();
  original.inDegrees = true;
  original.header = {{"subject", "DM"}, {"trial", "walk 1"}};
  original.description = {"Units are S.I. units (second, meters, Newtons, ...)"};
  const std::string path = folder.path("roundtrip.sto");
  writeStorage(path, original);

  const StorageTable back = readStorage(path);
  CHECK(back.name == original.name);
  CHECK(back.labels == original.labels);
  CHECK(back.inDegrees);
  CHECK(back.header == original.header);
  CHECK(back.description == original.description);
  CHECK(back.warnings.empty());
  REQUIRE(back.rowCount() == original.rowCount());
  // 8 decimals: each value is within half a unit of the 8th decimal (plus double rounding).
  CHECK(largestDifference(original, back) <= 0.5e-8 + 1e-12);
  CHECK(largestDifference(original, back) > 0.0);  // 8 decimals do lose something here

  const std::string precisePath = folder.path("precise.sto");
  writeStorage(precisePath, original, 20);
  CHECK(largestDifference(original, readStorage(precisePath)) <= 1e-11);
}

TEST_CASE("LowPrecisionRoundsValues") {
  ScratchFolder folder("lowprecision");
  const StorageTable original = awkwardTable();
  const std::string path = folder.path("coarse.sto");
  writeStorage(path, original, 2);
  const StorageTable back = readStorage(path);
  CHECK(largestDifference(original, back) <= 0.005 + 1e-9);
  CHECK(largestDifference(original, back) > 1e-4);
  CHECK(back.rows[1][3] == -0.90);  // -pi*2/7 = -0.8976 rounds to -0.90
}

TEST_CASE("Version1LayoutMatchesOpenSim") {
  ScratchFolder folder("v1layout");
  StorageTable table;
  table.name = "Coordinates";
  table.labels = {"time", "knee_angle_r", "pelvis_tx"};
  table.rows = {{0.4, -55.24623342, 0.60162386}, {0.41666667, 5.0, -1.0e-9}};
  table.inDegrees = true;
  table.description = {"", "Units are S.I. units (second, meters, Newtons, ...)", "Angles are in degrees.", ""};
  const std::string path = folder.path("ik.mot");
  writeStorage(path, table);
  CHECK(readText(path) ==
        "Coordinates\n"
        "version=1\n"
        "nRows=2\n"
        "nColumns=3\n"
        "inDegrees=yes\n"
        "\n"
        "Units are S.I. units (second, meters, Newtons, ...)\n"
        "Angles are in degrees.\n"
        "\n"
        "endheader\n"
        "time\tknee_angle_r\tpelvis_tx\n"
        "      0.40000000\t    -55.24623342\t      0.60162386\n"
        "      0.41666667\t      5.00000000\t     -0.00000000\n");
}

TEST_CASE("Version3LayoutMatchesOpenSimStoFileAdapter") {
  ScratchFolder folder("v3layout");
  StorageTable table;
  table.labels = {"time", "knee_flex_r", "pelvis_tilt"};
  table.rows = {{0.0, 0.0, 90.0}, {0.7524999999999999, 89.19135225000002, 90.0}};
  const std::string path = folder.path("prescribed.sto");
  writeStorage(path, table, 16, 3);
  CHECK(readText(path) ==
        "inDegrees=no\n"
        "nColumns=3\n"
        "nRows=2\n"
        "DataType=double\n"
        "version=3\n"
        "OpenSimVersion=4.0\n"
        "endheader\n"
        "time\tknee_flex_r\tpelvis_tilt\n"
        "0\t0\t90\n"
        "0.7524999999999999\t89.19135225000002\t90\n");
}

TEST_CASE("Version3RoundTripPreservesHeaderAndValues") {
  ScratchFolder folder("v3roundtrip");
  StorageTable original = awkwardTable();
  original.header = {{"trial", "overground_17"}};
  original.description = {"made by the io tests"};
  const std::string path = folder.path("v3.sto");
  writeStorage(path, original, 17, 3);
  const StorageTable back = readStorage(path);
  CHECK(back.name == "awkward");
  CHECK(back.header == original.header);
  CHECK(back.description == original.description);
  CHECK(back.rows == original.rows);  // 17 significant digits read back exactly
  CHECK(back.warnings.empty());
}

TEST_CASE("WriterReproducesOpenSimIkFilesByteForByte") {
  // OpenSim 4 wrote these with its default precision (8); rewriting must give the same bytes.
  for (const char* relative : {"gait2354/pipeline/subject01_walk1_ik.mot", "lenhart2015/motion_data/overground_17_ik.mot"}) {
    const std::string original = realData(relative);
    if (original.empty()) return;
    ScratchFolder folder("byteforbyte");
    const std::string copy = folder.path("copy.mot");
    writeStorage(copy, readStorage(original));
    INFO(relative);
    CHECK(readText(copy) == readText(original));
  }
}

TEST_CASE("NanIsWrittenAsNanAndReadBack") {
  ScratchFolder folder("nanwrite");
  StorageTable table;
  table.name = "with gaps";
  table.labels = {"time", "q"};
  table.rows = {{0.0, std::numeric_limits<double>::quiet_NaN()}, {0.1, std::numeric_limits<double>::infinity()}};
  const std::string path = folder.path("nan.sto");
  writeStorage(path, table);
  CHECK_THAT(readText(path), Catch::Contains("             nan\n") && Catch::Contains("             inf\n"));
  const StorageTable back = readStorage(path);
  CHECK(std::isnan(back.rows[0][1]));
  CHECK(std::isinf(back.rows[1][1]));
  CHECK(back.hasNonFinite());
}

TEST_CASE("UnwritableTablesAreRefused") {
  ScratchFolder folder("refused");
  const std::string path = folder.path("refused.sto");
  auto refused = [&](const StorageTable& table) {
    CHECK_THROWS_AS(writeStorage(path, table), std::invalid_argument);
  };
  StorageTable good = awkwardTable();
  writeStorage(path, good);  // the baseline is writable

  StorageTable table = good;
  table.labels[1] = "knee flex";
  refused(table);
  table = good;
  table.labels.clear();
  table.rows.clear();
  refused(table);
  table = good;
  table.rows[3].pop_back();
  refused(table);
  table = good;
  table.header = {{"nRows", "7"}};
  refused(table);
  table = good;
  table.name = "run=3";
  refused(table);
  table = good;
  table.description = {"inDegrees=yes"};
  refused(table);
  CHECK_THROWS_AS(writeStorage(path, good, 8, 2), std::invalid_argument);
  CHECK_THROWS_AS(writeStorage(path, good, -1), std::invalid_argument);
  // The refused writes left the good file in place.
  CHECK(readStorage(path).rowCount() == good.rowCount());
}

TEST_CASE("EmptyNameIsReplacedByTheFileName") {
  ScratchFolder folder("noname");
  StorageTable table = awkwardTable();
  table.name.clear();
  const std::string path = folder.path("walk_17.mot");
  writeStorage(path, table);
  CHECK_THAT(readText(path), Catch::StartsWith("walk_17.mot\nversion=1\n"));
  CHECK(readStorage(path).name == "walk_17.mot");
}

TEST_CASE("WritingToAMissingFolderNamesThePath") {
  ScratchFolder folder("nofolder");
  const std::string path = folder.path("missing/folder/out.sto");
  CHECK_THROWS_AS(writeStorage(path, awkwardTable()), FileAccessError);
  CHECK_THROWS_WITH(writeStorage(path, awkwardTable()), Catch::Contains(path));
  CHECK_THROWS_AS(writeCsv(path, awkwardTable()), FileAccessError);
}

TEST_CASE("CsvHasLabelLineAndExactValues") {
  ScratchFolder folder("csv");
  StorageTable table;
  table.labels = {"time", "knee_flex_r"};
  table.rows = {{0.0, 0.1}, {0.5, -1.0 / 3.0}};
  const std::string path = folder.path("knee.csv");
  writeCsv(path, table);
  CHECK(readText(path) == "time,knee_flex_r\n0,0.1\n0.5,-0.3333333333333333\n");
}

TEST_CASE("CsvQuotesLabelsWithCommas") {
  ScratchFolder folder("csvquote");
  StorageTable table;
  table.labels = {"time", "force, N", "say \"hi\""};
  table.rows = {{1.0, 2.0, 3.0}};
  const std::string path = folder.path("quoted.csv");
  writeCsv(path, table);
  CHECK(readText(path) == "time,\"force, N\",\"say \"\"hi\"\"\"\n1,2,3\n");
}
