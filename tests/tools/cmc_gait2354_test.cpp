// CMCTool on gait2354 subject01 (the examples/cmc_gait2354 setup, OpenSim's files), a few windows from 0.8 s:
// the real-data check that runs in seconds. The full 0.8-1.2 s run is examples/cmc_gait2354 and bench/cmc_bench.
#include "TestSupport.h"
#include "io/StorageReader.h"
#include "tools/CMCTool.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <regex>

using namespace kneesim;

namespace {

struct GaitRun {
  io::StorageTable pErr, actuation;
  std::string log;
};

// OpenSim's setup with every file named by its path in the shared data, final_time and the target changed.
GaitRun runGait(const std::string& tag, double finalTime, bool fastTarget) {
  GaitRun run;
  const std::string setupPath = test::realData("gait2354/pipeline/subject01_Setup_CMC.xml");
  if (setupPath.empty()) return run;
  test::loadMusclePlugins();
  const std::string dataDir = setupPath.substr(0, setupPath.rfind('/') + 1);
  std::string setup = test::readFileText(setupPath);
  for (const char* f : {"subject01_simbody_adjusted.osim", "gait2354_CMC_Actuators.xml", "subject01_walk1_grf.xml", "gait2354_CMC_Tasks.xml",
                        "gait2354_CMC_ControlConstraints.xml"})
    setup = std::regex_replace(setup, std::regex(std::string("> ") + f + " <"), "> " + dataDir + f + " <");
  setup = std::regex_replace(setup, std::regex("ResultsRRA/subject01_walk1_RRA_Kinematics_q.sto"), dataDir + "subject01_walk1_RRA_Kinematics_q.sto");
  setup = std::regex_replace(setup, std::regex("<final_time>[^<]*</final_time>"), "<final_time>" + std::to_string(finalTime) + "</final_time>");
  setup = std::regex_replace(setup, std::regex("<use_fast_optimization_target> true"), std::string("<use_fast_optimization_target> ") + (fastTarget ? "true" : "false"));
  const std::string dir = test::tempDirectory(tag);
  test::writeFile(dir + "/setup.xml", setup);
  ToolOptions options;
  options.quiet = true;
  options.resultsDirectoryOverride = dir + "/results";
  runToolSetup(dir + "/setup.xml", test::registry(), test::pluginLoader(), options);
  const std::string base = dir + "/results/subject01_walk1";
  run.pErr = io::readStorage(base + "_pErr.sto");
  run.actuation = io::readStorage(base + "_Actuation_force.sto");
  run.log = test::readFileText(base + "_log.txt");
  return run;
}


}  // namespace

TEST_CASE("CMCOnGait2354MeetsEveryWindowsAccelerationsAndMuscleForcesWhileTheGroundCarriesTheBody") {
  const GaitRun run = runGait("cmc_gait2354_fast", 0.83, true);
  if (run.pErr.rows.empty()) return;
  CHECK(run.pErr.rows.size() == 4);  // 0.80, 0.81, 0.82 and the end
  CHECK(run.log.find("FAILED") == std::string::npos);
  // Every window: the fast target's accelerations met, every muscle's force at t+T within 0.05 N of the optimal one
  // (force solve converged on the window integrated with the planned kinematics).
  const std::regex window("acceleration residual ([^,]+), force solve \\d+ it\\., residual ([^ ]+) N");
  int windows = 0;
  for (auto it = std::sregex_iterator(run.log.begin(), run.log.end(), window); it != std::sregex_iterator(); ++it) {
    ++windows;
    CHECK(std::stod((*it)[1]) < 1e-6);
    CHECK(std::stod((*it)[2]) < 0.05);
  }
  CHECK(windows == 3 + 0);
  // The ground reactions (external_loads_file) carry the 72 kg subject: the pelvis residual forces stay far below
  // body weight (~700 N, what FY would carry without them).
  for (const char* r : {"FX", "FY", "FZ"}) {
    INFO(r);
    CHECK(test::rootMeanSquare(run.actuation.column(r)) < 50);
  }
  // From the first window on, every tracked coordinate follows the RRA kinematics (the muscles start on the forces
  // of the desired accelerations, from the 0.03 s pre-roll before initial_time): rotations within 0.1 deg RMS over the
  // three windows (measured 0.003-0.07 deg; 0.1-1.8 deg when the muscle states started in equilibrium at initial_time),
  // translations within 0.1 mm (measured 0.01-0.03 mm). The mtp angles, driven by their reserves alone through toes
  // of ~0.2 kg, are left aside as the issue leaves them (measured 0.03-0.13 deg here, up to 3 deg over 0.8-1.2 s).
  for (std::size_t j = 1; j < run.pErr.labels.size(); ++j) {
    const std::string& c = run.pErr.labels[j];
    if (c.rfind("mtp_angle", 0) == 0) continue;
    const bool translation = c == "pelvis_tx" || c == "pelvis_ty" || c == "pelvis_tz";
    const double e = test::rootMeanSquare(run.pErr.column(c));
    INFO(c << " RMS " << (translation ? e * 1e3 : e * 180 / M_PI) << (translation ? " mm" : " deg"));
    CHECK(e < (translation ? 1e-4 : 0.1 * M_PI / 180));
  }
}

TEST_CASE("CMCSlowTargetOnGait2354PenalisesTheAccelerationsInsteadOfMeetingThem") {
  const GaitRun run = runGait("cmc_gait2354_slow", 0.81, false);
  if (run.pErr.rows.empty()) return;
  CHECK(run.log.find("slow target") != std::string::npos);
  CHECK(run.log.find("FAILED") == std::string::npos);
  const std::regex window("acceleration residual ([^,]+),");
  std::smatch m;
  REQUIRE(std::regex_search(run.log, m, window));
  // Penalties with the task weights (1) trade tracking against activation: the accelerations are missed, a little.
  CHECK(std::stod(m[1]) > 1e-6);
  CHECK(std::stod(m[1]) < 50);
}
