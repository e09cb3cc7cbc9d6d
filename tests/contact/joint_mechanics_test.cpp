// The joint-mechanics tool poses DM from its fluoroscopic gait kinematics and writes the
// per-frame contact outputs and a ParaView series.
#include "TestSupport.h"
#include "io/StorageReader.h"
#include "tools/Tool.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <regex>

using namespace kneesim;

TEST_CASE("JointMechanicsToolWritesPerFrameContactOutputsAndAVtpSeries") {
  const std::string setup = std::string(KNEESIM_SOURCE_DIR) + "/examples/dm_fluoroscopy_contact/joint_mechanics_setup.xml";
  if (test::realData("tka-grand-challenge-DM/DM.osim").empty()) return;
  test::pluginLoader().load(std::string(KNEESIM_PLUGIN_DIR) + "/libkneesim_contact.so");
  // The example's setup, every 20th frame, into a temporary folder.
  std::string text = test::readFileText(setup);
  text = std::regex_replace(text, std::regex("\\.\\./\\.\\./\\.\\./shared/data"), test::realDataRoot());
  text = std::regex_replace(text, std::regex("<write_vtp>true</write_vtp>"), "<write_vtp>true</write_vtp><frame_step>20</frame_step>");
  const std::string dir = test::tempDirectory("jm");
  test::writeFile(dir + "/setup.xml", text);
  ToolOptions options;
  options.quiet = true;
  runToolSetup(dir + "/setup.xml", test::registry(), test::pluginLoader(), options);

  const auto out = io::readStorage(dir + "/results/dm_gait_contact_outputs.sto");
  CHECK(out.rowCount() == 6);  // frames 0, 20, 40, 60, 80, 100 (percent of the gait cycle)
  const int fy = out.columnIndex("knee_contact.force_y");
  const int area = out.columnIndex("knee_contact.contact_area");
  REQUIRE(fy > 0);
  REQUIRE(area > 0);
  // Stance (20 % of the cycle) loads the insert; the contact force pushes the tibia down (-y).
  CHECK(out.rows[1][static_cast<std::size_t>(fy)] < -100);
  CHECK(out.rows[1][static_cast<std::size_t>(area)] > 1e-5);
  // ParaView files: one casting and one target mesh per frame and contact, listed in the .pvd.
  const std::string pvd = test::readFileText(dir + "/results/dm_gait_contact_knee_contact.pvd");
  CHECK(std::count(pvd.begin(), pvd.end(), '\n') >= 6 + 4);
  const std::string vtp = test::readFileText(dir + "/results/dm_gait_contact_knee_contact_vtp/knee_contact_1_casting.vtp");
  CHECK(vtp.find("NumberOfPolys=\"15042\"") != std::string::npos);
  CHECK(vtp.find("Name=\"pressure_Pa\"") != std::string::npos);
}
