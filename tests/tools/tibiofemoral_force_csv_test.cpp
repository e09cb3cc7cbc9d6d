// The tibiofemoral_forces.csv writer (tools/TibiofemoralForceReplay.h): the header scripts rely on, one row per state,
// each on disk as soon as it is written (a run that fails later keeps the rows before).
#include "TestSupport.h"
#include "io/CsvReader.h"
#include "tools/TibiofemoralForceReplay.h"

#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

using namespace kneesim;

TEST_CASE("TheForcesCsvHasTheAgreedHeaderAndOneRowPerStateOnDiskAtOnce") {
  const std::string path = test::tempDirectory("tf_csv") + "/tibiofemoral_forces.csv";
  TibiofemoralForcesCsv csv(path);
  csv.write({2.406667, 812.25, 401.5, 1213.75});
  // Before close: the row is the OS's already (a killed run keeps it).
  CHECK(test::readFileText(path) == "time,medial_N,lateral_N,total_N\n2.406667,812.25,401.5,1213.75\n");
  csv.write({2.416667, -0.001, 1e-12, 1234.567890123});
  csv.write({2.425, -0.0, 0.0, -0.0});  // a compartment out of contact
  csv.close();
  std::istringstream lines(test::readFileText(path));
  std::string header, first, second, third, extra;
  std::getline(lines, header);
  std::getline(lines, first);
  std::getline(lines, second);
  std::getline(lines, third);
  CHECK(header == std::string(TibiofemoralForcesCsv::kHeader));
  // 10 significant digits: a 1/120 s time and forces below a millinewton survive.
  CHECK(second == "2.416667,-0.001,1e-12,1234.56789");
  CHECK(third == "2.425,0,0,0");  // no "-0"
  CHECK_FALSE(std::getline(lines, extra));
}

TEST_CASE("TheForcesCsvReadsBackWithTheProjectsCsvReader") {
  const std::string path = test::tempDirectory("tf_csv_read") + "/f.csv";
  {
    TibiofemoralForcesCsv csv(path);
    for (int i = 0; i < 3; ++i) csv.write({1 + i / 120.0, 100.0 * i, 50.0 * i, 150.0 * i});
  }
  const auto table = io::readCsv(path);
  REQUIRE(table.labels == std::vector<std::string>{"time", "medial_N", "lateral_N", "total_N"});
  REQUIRE(table.rows.size() == 3);
  CHECK(table.rows[2][0] == Approx(1 + 2 / 120.0).epsilon(1e-9));
  CHECK(table.rows[2][3] == Approx(300));
}

TEST_CASE("AForcesCsvThatCannotBeCreatedIsAnErrorNamingThePath") {
  const std::string path = test::tempDirectory("tf_csv_bad") + "/no_such_folder/f.csv";
  CHECK_THROWS_WITH(TibiofemoralForcesCsv(path), Catch::Contains("no_such_folder/f.csv"));
}
