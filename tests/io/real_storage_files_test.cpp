// Real .sto/.mot files written by OpenSim and other groups' tools (../shared/data). Expected
// shapes and values were read from the files with awk.
#include <catch2/catch.hpp>

#include <string>

#include "IoTestSupport.h"
#include "io/StorageReader.h"

using kneesim::io::readStorage;
using kneesim::io::StorageTable;
using kneesim::test::realData;

namespace {

double valueAt(const StorageTable& table, const std::string& label, std::size_t row) {
  return table.column(label).at(row);
}

}  // namespace

TEST_CASE("RealIkMotionFileHasExpectedShape") {
  const std::string path = realData("gait2354/pipeline/subject01_walk1_ik.mot");
  if (path.empty()) return;
  const StorageTable table = readStorage(path);
  CHECK(table.name == "Coordinates");
  CHECK(table.rowCount() == 73);
  CHECK(table.columnCount() == 24);
  CHECK(table.inDegrees);
  CHECK(table.labels.front() == "time");
  CHECK(table.labels.back() == "lumbar_rotation");
  CHECK(table.time().front() == 0.4);
  CHECK(table.time().back() == 1.6);
  CHECK(valueAt(table, "knee_angle_r", 0) == -55.24623342);
  CHECK(valueAt(table, "hip_flexion_r", 72) == 16.55495549);
  CHECK_FALSE(table.hasNonFinite());
  CHECK(table.warnings.empty());
}

TEST_CASE("RealGrfMotionWithTrailingTabsHasExpectedShape") {
  // Every header line of this file ends in 18 tabs.
  const std::string path = realData("gait2354/pipeline/subject01_walk1_grf.mot");
  if (path.empty()) return;
  const StorageTable table = readStorage(path);
  CHECK(table.name == "subject01_walk1_grf.mot");
  CHECK(table.rowCount() == 1501);
  CHECK(table.columnCount() == 19);
  CHECK(table.inDegrees);  // says yes although it holds only forces, points and torques
  CHECK(valueAt(table, "ground_force_vy", 0) == 745.4661142);
  CHECK(valueAt(table, "1_ground_force_vy", 1500) == 172.6907879);
  CHECK(table.time().back() == 2.5);
  CHECK(table.warnings.empty());
}

TEST_CASE("RealRraKinematicsHasExpectedShape") {
  const std::string path = realData("gait2354/pipeline/subject01_walk1_RRA_Kinematics_q.sto");
  if (path.empty()) return;
  const StorageTable table = readStorage(path);
  CHECK(table.rowCount() == 500);
  CHECK(table.columnCount() == 24);
  CHECK(table.inDegrees);
  CHECK(table.time().front() == 0.75);
  CHECK(table.time().back() == 1.24900000000000010000);
  CHECK(valueAt(table, "knee_angle_r", 499) == -6.97318100466931770000);
  CHECK(table.warnings.empty());
}

TEST_CASE("RealLenhartIkHasExpectedShape") {
  const std::string path = realData("lenhart2015/motion_data/overground_17_ik.mot");
  if (path.empty()) return;
  const StorageTable table = readStorage(path);
  CHECK(table.rowCount() == 473);
  CHECK(table.columnCount() == 53);
  CHECK(table.inDegrees);
  CHECK(valueAt(table, "knee_flex_r", 99) == 7.75110060);
  CHECK(table.time().back() == 2.36);
  CHECK(table.warnings.empty());
}

TEST_CASE("RealLenhartGrfVersion3WithSpaceKeysIsRead") {
  // version=3, but "nRows 5150" and "nColumns  28" written without '='; labels indented.
  const std::string path = realData("lenhart2015/motion_data/overground_17_grf.mot");
  if (path.empty()) return;
  const StorageTable table = readStorage(path);
  CHECK(table.name == "overground_17_grf.mot");
  CHECK(table.rowCount() == 5150);
  CHECK(table.columnCount() == 28);
  CHECK_FALSE(table.inDegrees);
  CHECK(table.inDegreesStated);
  CHECK(table.labels.front() == "time");
  CHECK(valueAt(table, "ground_force_1_vy", 1612) == 501.05837355);
  CHECK(table.time().back() == 2.575);
  CHECK(table.warnings.empty());
}

TEST_CASE("RealPrescribedCoordinatesVersion3IsRead") {
  const std::string path = realData("lenhart2015/examples/passive_flexion/inputs/prescribed_coordinates.sto");
  if (path.empty()) return;
  const StorageTable table = readStorage(path);
  CHECK(table.labels == std::vector<std::string>{"time", "knee_flex_r", "pelvis_tilt"});
  CHECK(table.rowCount() == 251);
  // The header does not say; the values (pelvis_tilt 90, knee_flex_r 0..90) are degrees.
  CHECK_FALSE(table.inDegreesStated);
  CHECK(valueAt(table, "pelvis_tilt", 0) == 90.0);
  CHECK(valueAt(table, "knee_flex_r", 249) == 89.19135225000002);
  CHECK(valueAt(table, "knee_flex_r", 250) == 90.0);
  CHECK(table.warnings.empty());
}

TEST_CASE("RealOldSimmControlsFileIsRead") {
  // "name ...", "datacolumns 2", "datarows 1002", "range 0.000000 1.030000"; rows end in a tab.
  const std::string path = realData("opensim-core-tests/block_hanging_from_muscle_controls.sto");
  if (path.empty()) return;
  const StorageTable table = readStorage(path);
  CHECK(table.name == "block_hanging_from_muscle_controls.sto");
  CHECK(table.labels == std::vector<std::string>{"time", "muscle.excitation"});
  CHECK(table.rowCount() == 1002);
  CHECK(valueAt(table, "muscle.excitation", 2) == 0.02506061);
  CHECK(table.time().back() == 1.03);
  CHECK(table.warnings.empty());
}

TEST_CASE("RealGrandChallengeGrfVersion3IsRead") {
  const std::string path = realData("tka-grand-challenge-DM/experimental_data/motion_analysis/DM_ngait_og1_grf.sto");
  if (path.empty()) return;
  const StorageTable table = readStorage(path);
  CHECK(table.rowCount() == 3809);
  CHECK(table.columnCount() == 28);
  CHECK(table.name.empty());
  CHECK(table.time()[2] == 0.7524999999999999);
  CHECK(valueAt(table, "ground_force_1_vy", 2210) == 758.728);
  CHECK(table.warnings.empty());
}

TEST_CASE("RealFluoroscopyFileWithSpacesInNameIsRead") {
  const std::string path = realData("tka-grand-challenge-DM/experimental_data/fluoroscopy/Fluoroscopic Gait Data.sto");
  if (path.empty()) return;
  const StorageTable table = readStorage(path);
  CHECK(table.rowCount() == 101);
  CHECK(table.labels == std::vector<std::string>{"time", "knee_ant_r", "knee_sup_r", "knee_lat_r", "knee_flex_r",
                                                 "knee_add_r", "knee_rot_r"});
  CHECK(table.time().back() == 100.0);  // percent of the gait cycle, not seconds
  CHECK(valueAt(table, "knee_rot_r", 100) == -0.093);
  CHECK_FALSE(table.inDegreesStated);
  CHECK(table.warnings.empty());
}
