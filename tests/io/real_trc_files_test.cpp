// Real .trc marker files (../shared/data). Expected values were read from the files with awk.
#include <catch2/catch.hpp>

#include <string>

#include "IoTestSupport.h"
#include "io/TrcReader.h"

using kneesim::io::readTrc;
using kneesim::io::TrcTable;
using kneesim::io::Vec3;
using kneesim::test::realData;

TEST_CASE("RealGaitTrcHasExpectedMarkers") {
  const std::string path = realData("gait2354/pipeline/subject01_walk1.trc");
  if (path.empty()) return;
  const TrcTable table = readTrc(path);
  CHECK(table.units == "mm");
  CHECK(table.dataRate == 60.0);
  CHECK(table.markerCount() == 41);
  CHECK(table.frameCount() == 151);
  CHECK(table.markerNames.front() == "R.ASIS");
  CHECK(table.markerNames.back() == "Top.Head");
  CHECK(table.marker("R.ASIS")[0] == Vec3{617.247620, 1055.275020, 170.781980});
  CHECK(table.marker("R.ASIS")[99] == Vec3{601.016240, 1087.035160, 118.725510});
  CHECK(table.marker("Top.Head")[150] == Vec3{614.139710, 1776.270510, 23.298670});
  CHECK(table.frameNumbers.back() == 151);
  CHECK(table.times.back() == 2.5);
  CHECK(table.warnings.empty());
}

TEST_CASE("RealLenhartTrcHasExpectedMarkers") {
  // "PathFileType  4" with spaces; header values padded with spaces ("  200.0 ").
  const std::string path = realData("lenhart2015/motion_data/overground_17.trc");
  if (path.empty()) return;
  const TrcTable table = readTrc(path);
  CHECK(table.units == "mm");
  CHECK(table.dataRate == 200.0);
  CHECK(table.markerCount() == 40);
  CHECK(table.frameCount() == 515);
  CHECK(table.marker("R.Shoulder")[0] == Vec3{-1697.800, 1355.952, -80.047});
  CHECK(table.marker("L.MT5")[514] == Vec3{1444.641, 73.891, -290.920});
  CHECK(table.times[99] == 0.495);
  CHECK(table.warnings.empty());
}

TEST_CASE("RealGrandChallengeTrcHasExpectedMarkers") {
  const std::string path = realData("tka-grand-challenge-DM/experimental_data/motion_analysis/DM_ngait_og1_new.trc");
  if (path.empty()) return;
  const TrcTable table = readTrc(path);
  CHECK(table.units == "mm");
  CHECK(table.dataRate == 120.0);
  CHECK(table.markerCount() == 68);
  CHECK(table.frameCount() == 381);
  CHECK(table.marker("Sternum")[0] == Vec3{-1446.17, 1356.48, 134.832});
  CHECK(table.marker("Zglobal")[380] == Vec3{-0.0, 200.0, 0.0});
  CHECK(table.times[4] == 0.7833329999999999);
  CHECK(table.warnings.empty());
}
