// A run killed with SIGKILL midway (a cluster's time limit, a user's Ctrl-\) keeps what it computed: the states,
// forces and outputs files end after a whole row that the project's own reader accepts, and the log has every
// line written before the kill.
#include "KneeGenerator.h"
#include "RealData.h"
#include "TestSupport.h"
#include "io/StorageReader.h"

#include <catch2/catch.hpp>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <regex>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

using namespace kneesim;
using Catch::Contains;

namespace {

// Data rows of a .sto file as it is now (lines after "endheader" and the label line).
std::size_t rowsOnDisk(const std::string& path) {
  if (!std::filesystem::exists(path)) return 0;
  const std::string text = test::readFileText(path);
  const auto end = text.find("endheader");
  if (end == std::string::npos) return 0;
  const std::size_t lines = static_cast<std::size_t>(std::count(text.begin() + static_cast<long>(end), text.end(), '\n'));
  return lines >= 2 ? lines - 2 : 0;
}

// Starts `kneesim run setup` in `folder`, waits until `watched` has at least `rows` data rows (at most 120 s),
// then kills it with SIGKILL. Returns whether it was still running when killed.
bool runAndKill(const std::string& setup, const std::string& folder, const std::string& watched, std::size_t rows) {
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    if (chdir(folder.c_str()) != 0) _exit(126);
    execl(KNEESIM_BINARY, KNEESIM_BINARY, "run", setup.c_str(), "--quiet", static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto start = std::chrono::steady_clock::now();
  bool running = true;
  while (std::chrono::steady_clock::now() - start < std::chrono::seconds(120)) {
    int status = 0;
    if (waitpid(child, &status, WNOHANG) == child) {
      running = false;
      break;
    }
    if (rowsOnDisk(watched) >= rows) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (running) {
    kill(child, SIGKILL);
    int status = 0;
    waitpid(child, &status, 0);
  }
  return running;
}

// Every row whole: the reader accepts the file, and the last character ends a row. nRows never counts rows that
// are not there: the writer hands the rows to the OS before it rewrites nRows, so a kill landing between those two
// writes leaves nRows one flush behind (the reader says so and reads every row present), never ahead.
void checkWholeRows(const std::string& path, std::size_t atLeast) {
  INFO(path);
  const io::StorageTable table = io::readStorage(path);
  CHECK(table.rowCount() >= atLeast);
  const std::string text = test::readFileText(path);
  REQUIRE_FALSE(text.empty());
  std::smatch header;
  if (std::regex_search(text, header, std::regex("nRows=\\s*([0-9]+)"))) CHECK(std::stoul(header[1].str()) <= table.rowCount());
  CHECK(text.back() == '\n');
}

}  // namespace

TEST_CASE("AForwardRunKilledMidwayKeepsWholeRowsAndItsLog") {
  const std::string dir = test::tempDirectory("kill_forward");
  test::writeFile(dir + "/pendulum.osim", test::pendulumModelXml(1.0, 1.0, 0.5));
  // Long enough that it is still running when killed: 1e5 s of swinging, a row every 1 ms.
  test::writeFile(dir + "/setup.xml", R"(<OpenSimDocument Version="40000"><ForwardTool name="long">
<model_file>pendulum.osim</model_file><results_directory>out</results_directory>
<final_time>100000</final_time><reporting_interval>0.001</reporting_interval>
</ForwardTool></OpenSimDocument>)");
  // The tool hands both files to the OS together once a second: wait for the smaller one's first rows.
  REQUIRE(runAndKill("setup.xml", dir, dir + "/out/long_forces.sto", 1));
  checkWholeRows(dir + "/out/long_states.sto", 1);
  checkWholeRows(dir + "/out/long_forces.sto", 1);
  CHECK_THAT(test::readFileText(dir + "/out/long_log.txt"), Contains("KneeSim forward simulation") && Contains("integrator:"));
}

TEST_CASE("APassiveFlexionRunKilledMidwayKeepsWholeRows") {
  const std::string dir = test::tempDirectory("kill_passive");
  knee::KneeGeneratorOptions options;
  options.elementSize = 0.003;
  const auto knee = knee::generateKnee(dir + "/model", options);
  std::string setup = test::readFileText(std::string(KNEESIM_SOURCE_DIR) + "/examples/passive_flexion/passive_flexion_setup.xml");
  setup = std::regex_replace(setup, std::regex("<model_file>[^<]*</model_file>"), "<model_file>" + knee.modelFile + "</model_file>");
  setup = std::regex_replace(setup, std::regex("<flexion_step>[^<]*</flexion_step>"), "<flexion_step>1</flexion_step>");
  test::writeFile(dir + "/setup.xml", setup);
  REQUIRE(runAndKill("setup.xml", dir, dir + "/results/passive_flexion_kinematics.sto", 3));
  checkWholeRows(dir + "/results/passive_flexion_kinematics.sto", 1);
  checkWholeRows(dir + "/results/passive_flexion_outputs.sto", 1);
}

TEST_CASE("AJointMechanicsRunKilledMidwayKeepsWholeRows") {
  if (test::realData("tka-grand-challenge-DM/DM.osim").empty()) return;  // realData has failed the test, or reported the skip
  const std::string dir = test::tempDirectory("kill_jm");
  std::string text = test::readFileText(std::string(KNEESIM_SOURCE_DIR) + "/examples/dm_fluoroscopy_contact/joint_mechanics_setup.xml");
  text = std::regex_replace(text, std::regex("\\.\\./\\.\\./\\.\\./shared/data"), test::realDataRoot());
  test::writeFile(dir + "/setup.xml", text);
  REQUIRE(runAndKill("setup.xml", dir, dir + "/results/dm_gait_contact_outputs.sto", 5));
  checkWholeRows(dir + "/results/dm_gait_contact_outputs.sto", 1);
}
