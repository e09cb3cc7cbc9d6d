// The kneesim command line as a user runs it.
#include "TestSupport.h"
#include "io/StorageReader.h"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <filesystem>
#include <cstdio>
#include <sys/wait.h>

using Catch::Contains;

namespace {

struct Output {
  int exitCode;
  std::string text;  // stdout and stderr
};

Output runKneesim(const std::string& args) {
  const kneesim::test::CommandOutput r = kneesim::test::runCapturingOutput(std::string(KNEESIM_BINARY) + " " + args);
  return {r.exitCode, r.text};
}

}  // namespace

TEST_CASE("VersionAndHelpAreAvailable") {
  CHECK_THAT(runKneesim("--version").text, Contains("kneesim 0."));
  const auto help = runKneesim("--help");
  CHECK(help.exitCode == 0);
  CHECK_THAT(help.text, Contains("inspect MODEL.osim") && Contains("--skip-type"));
}

TEST_CASE("UnknownOptionIsAUsageError") {
  const auto r = runKneesim("inspect x.osim --frobnicate");
  CHECK(r.exitCode == 2);
  CHECK_THAT(r.text, Contains("unknown option --frobnicate"));
}

TEST_CASE("InspectGait2354PrintsTotalMassAndCoordinateCount") {
  const std::string path = kneesim::test::realData("gait2354/gait2354_simbody.osim");
  if (path.empty()) return;
  const auto r = runKneesim("inspect '" + path + "'");
  CHECK_THAT(r.text, Contains("total mass: 75.16") && Contains("23 coordinates") && Contains("12 bodies"));
  // With the muscles plugin (issue 15) every type is known: the 54 muscles load, none is unknown.
  CHECK_THAT(r.text, Contains("54 forces: 54 Thelen2003Muscle"));
  CHECK_THAT(r.text, !Contains("unknown"));
  CHECK(r.exitCode == 0);
  const auto skipped = runKneesim("inspect '" + path + "' --skip-type Thelen2003Muscle");
  CHECK(skipped.exitCode == 0);
  CHECK_THAT(skipped.text, Contains("Thelen2003Muscle x54") && Contains("skipped types"));
}

TEST_CASE("InspectDMListsTheTreeWithSkippedTypes") {
  const std::string path = kneesim::test::realData("tka-grand-challenge-DM/DM.osim");
  if (path.empty()) return;
  const auto r = runKneesim("inspect '" + path + "' --skip-type Millard2012EquilibriumMuscle --skip-type Blankevoort1991Ligament "
                         "--skip-type Smith2018ArticularContactForce --skip-type Smith2018ContactMesh");
  CHECK(r.exitCode == 0);
  CHECK_THAT(r.text, Contains("knee_r") && Contains("femur_r -> tibia_r  (6 dof)") && Contains("52 coordinates") &&
                         Contains("Blankevoort1991Ligament x149") && Contains("display mesh"));
}

TEST_CASE("InspectReadsTheOpenSim3And2ModelsOfOpenSimsTests") {
  struct OldModel {
    const char* file;
    const char* skip;  // what KneeSim does not provide
    const char* joint;
  };
  for (const OldModel& m : {OldModel{"block_hanging_from_muscle.osim", "", "SliderJoint"},
                            OldModel{"pendulum.osim", "BodyDragForce", "CustomJoint"},
                            OldModel{"BouncingBallModelEF.osim",
                                     "ElasticFoundationForce --skip-type ContactHalfSpace --skip-type ContactMesh", "FreeJoint"}}) {
    const std::string path = kneesim::test::realData(std::string("opensim-core-tests/") + m.file);
    if (path.empty()) return;
    const auto r = runKneesim("inspect '" + path + "'" + (*m.skip ? std::string(" --skip-type ") + m.skip : std::string()));
    INFO(r.text);
    CHECK(r.exitCode == 0);
    CHECK_THAT(r.text, Contains("1 bodies") && Contains(m.joint) && Contains("converted on read to the OpenSim 4.0 layout"));
  }
}

TEST_CASE("InspectTheDmAndLenhartModelsWholeListsNoUnknownType") {
  // With the shipped plugins (muscles included), nothing is unknown. DM loads clean; lenhart2015's femur cartilage
  // mesh is not in the data: its one error says so, naming the file.
  const std::string dm = kneesim::test::realData("tka-grand-challenge-DM/DM.osim");
  const std::string lenhart = kneesim::test::realData("lenhart2015/lenhart2015.osim");
  if (dm.empty() || lenhart.empty()) return;
  const auto r = runKneesim("inspect '" + dm + "'");
  CHECK(r.exitCode == 0);
  CHECK_THAT(r.text, Contains("44 Millard2012EquilibriumMuscle") && !Contains("unknown"));
  const auto l = runKneesim("inspect '" + lenhart + "'");
  CHECK(l.exitCode == 1);
  CHECK_THAT(l.text, Contains("44 Millard2012EquilibriumMuscle") && !Contains("unknown") &&
                         Contains("mesh_file 'lenhart2015-R-femur-cartilage.stl' not found"));
  CHECK(l.text.find("error:") == l.text.rfind("error:"));  // that one error only
}

TEST_CASE("RunFailsOnAMissingSetupFileNamingIt") {
  const auto r = runKneesim("run /nonexistent/setup.xml");
  CHECK(r.exitCode == 1);
  CHECK_THAT(r.text, Contains("/nonexistent/setup.xml") && Contains("cannot open"));
}

TEST_CASE("ListTypesShowsAliasesAndTheirPlugin") {
  const auto r = runKneesim("list-types");
  CHECK_THAT(r.text, Contains("CustomJoint") && Contains("libkneesim_opensim_basics.so") && Contains("NaturalCubicSpline"));
}

TEST_CASE("RunningThePendulumExampleExitsZeroAndReports601Rows") {
  const std::string dir = kneesim::test::tempDirectory("cli-run");
  const auto r = runKneesim("run " + std::string(KNEESIM_SOURCE_DIR) + "/examples/pendulum_test/forward_setup.xml --results-dir " + dir);
  CHECK(r.exitCode == 0);
  CHECK_THAT(r.text, Contains("601 rows"));
}

TEST_CASE("ToolFromTheCommandLineHonoursTheIntegratorOption") {
  const std::string example = std::string(KNEESIM_SOURCE_DIR) + "/examples/pendulum_test/";
  const std::string dir = kneesim::test::tempDirectory("cli-tool-integrator");
  const std::string tool = "tool ForwardTool model_file=" + example + "knee_pendulum.osim final_time=0.2 integrator=RungeKuttaMerson";
  const auto cvode = runKneesim(tool + " --integrator CVODE --results-dir " + dir);
  CHECK(cvode.exitCode == 0);
  CHECK_THAT(cvode.text, Contains("with CVODE") && Contains("21 rows"));
  CHECK_THAT(kneesim::test::readFileText(dir + "/forward_log.txt"), Contains("integrator: CVODE"));
  // Without the option the property's integrator runs; a bad name is a usage error that lists the names.
  CHECK_THAT(runKneesim(tool + " --results-dir " + dir).text, Contains("with RungeKuttaMerson"));
  const auto bad = runKneesim(tool + " --integrator RK4 --results-dir " + dir);
  CHECK(bad.exitCode == 2);
  CHECK_THAT(bad.text, Contains("'RK4' is not known") && Contains("RungeKuttaMerson, CPodes, CVODE"));
}

TEST_CASE("ListTypesOfAToolShowsTheAllowedIntegrators") {
  const auto r = runKneesim("list-types ForwardTool");
  CHECK(r.exitCode == 0);
  CHECK_THAT(r.text, Contains("integrator") && Contains("one of RungeKuttaMerson, CPodes, CVODE") && Contains("default RungeKuttaMerson") &&
                         Contains("model_file") && Contains("required"));
}

TEST_CASE("UnknownBroadphaseIsAUsageErrorNamingTheChoices") {
  const auto r = runKneesim("run " + std::string(KNEESIM_SOURCE_DIR) + "/examples/pendulum_test/forward_setup.xml --broadphase cuda");
  CHECK(r.exitCode == 2);
  CHECK_THAT(r.text, Contains("'cuda'") && Contains("cpu, gpu or auto"));
}

TEST_CASE("TheCmcBlockExampleRunsOpenSimsSetupsAndTracksTheBlockToATenthOfAMillimetre") {
  // examples/cmc_block/run.sh as its README says; the physics is checked in tests/tools/cmc_tool_test.cpp.
  const std::string setup = kneesim::test::realData("opensim-core-tests/block_hanging_from_muscle_Setup_CMC.xml");
  if (setup.empty()) return;
  const std::string dir = kneesim::test::tempDirectory("cli-cmc-block");
  const std::string data = std::filesystem::path(setup).parent_path().parent_path().string();
  const std::string cmd = "KNEESIM_SHARED_DATA=" + data + " " + std::string(KNEESIM_SOURCE_DIR) + "/examples/cmc_block/run.sh " + dir + " " +
                          KNEESIM_BINARY + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  REQUIRE(pipe);
  std::string text;
  std::array<char, 4096> buffer{};
  while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe)) text.append(buffer.data(), n);
  const int status = pclose(pipe);
  INFO(text);
  REQUIRE(WEXITSTATUS(status) == 0);
  CHECK_THAT(text, Contains("done: 90 CMC windows"));
  const std::string base = dir + "/block_hanging_from_muscle_ResultsCMC/block_hanging_from_muscle";
  const std::vector<double> err = kneesim::io::readStorage(base + "_pErr.sto").column("block_ty");
  double sum = 0;
  for (double e : err) sum += e * e;
  CHECK(std::sqrt(sum / static_cast<double>(err.size())) <= 1e-4);
  for (const char* f : {"_controls.xml", "_report.html", "_states.sto", "_Actuation_force.sto", "_Kinematics_q.sto", "_log.txt"})
    CHECK(std::filesystem::exists(base + f));
}
