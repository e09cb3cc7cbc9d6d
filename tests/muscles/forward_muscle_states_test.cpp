// The forward tool with muscles: it equilibrates them when asked, writes their states with OpenSim 4's
// labels, reads them back from a states file, and runs opensim-core's block_hanging_from_muscle setup.
#include "MuscleModels.h"
#include "MuscleTestSupport.h"
#include "io/StorageReader.h"
#include "tools/ForwardTool.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>

using namespace kneesim;

namespace {

ForwardRunResult runSetup(const std::string& setup, std::vector<std::string>* lines = nullptr) {
  test::muscleRegistry();
  ToolOptions options;
  options.quiet = lines == nullptr;
  if (lines) options.log = [lines](const std::string& line) { lines->push_back(line); };
  return runForwardTool(setup, test::registry(), test::pluginLoader(), options);
}

std::string setupXml(const std::string& extra) {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<OpenSimDocument Version="40000"><ForwardTool name="block">
<model_file>block.osim</model_file><results_directory>out</results_directory>
<initial_time>0</initial_time><final_time>0.05</final_time><reporting_interval>0.01</reporting_interval>
<integrator_error_tolerance>1e-8</integrator_error_tolerance>
)" + extra + R"(
</ForwardTool></OpenSimDocument>
)";
}

}  // namespace

TEST_CASE("ForwardToolEquilibratesMusclesAndWritesTheirStatesWithOpenSimLabels") {
  const std::string dir = test::tempDirectory("forward_muscle");
  test::writeFile(dir + "/block.osim", test::blockModelXml());
  test::writeFile(dir + "/setup.xml", setupXml("<solve_for_equilibrium_for_auxiliary_states>true</solve_for_equilibrium_for_auxiliary_states>"));
  std::vector<std::string> lines;
  const ForwardRunResult r = runSetup(dir + "/setup.xml", &lines);
  CHECK(std::count_if(lines.begin(), lines.end(), [](const std::string& l) { return l.find("2 auxiliary (muscle) states equilibrated") != std::string::npos; }) == 1);
  const io::StorageTable states = io::readStorage(r.statesFile);
  const int activation = states.columnIndex("/forceset/muscle/activation");
  const int fiber = states.columnIndex("/forceset/muscle/fiber_length");
  REQUIRE(activation > 0);
  REQUIRE(fiber > 0);
  CHECK(states.rows.front()[activation] == Approx(0.025));
  // Equilibrated: at t0 the fibre is at rest (|v~| < 1e-6, the equilibrium solve's 1e-10 F_max and more)
  // and the tendon carries force.
  const io::StorageTable forces = io::readStorage(r.forcesFile);
  REQUIRE(forces.columnIndex("muscle.tendon_force") > 0);
  REQUIRE(forces.columnIndex("muscle.normalized_fiber_velocity") > 0);
  CHECK(forces.rows.front()[forces.columnIndex("muscle.tendon_force")] > 0);
  CHECK(std::abs(forces.rows.front()[forces.columnIndex("muscle.normalized_fiber_velocity")]) < 1e-6);
}

TEST_CASE("ForwardToolStartsFromTheMuscleStatesOfAStatesFile") {
  const std::string dir = test::tempDirectory("forward_muscle_states");
  test::writeFile(dir + "/block.osim", test::blockModelXml());
  // OpenSim 4 labels, and one value each that is not the default.
  test::writeFile(dir + "/start.sto",
                  "start\nversion=1\nnRows=1\nnColumns=5\ninDegrees=no\nendheader\n"
                  "time\t/jointset/ground_block/block_ty/value\t/jointset/ground_block/block_ty/speed\t/forceset/muscle/activation\t/forceset/muscle/fiber_length\n"
                  "0\t-0.45\t0\t0.2\t0.25\n");
  test::writeFile(dir + "/setup.xml", setupXml("<states_file>start.sto</states_file>"));
  const ForwardRunResult r = runSetup(dir + "/setup.xml");
  const io::StorageTable states = io::readStorage(r.statesFile);
  CHECK(states.rows.front()[states.columnIndex("/jointset/ground_block/block_ty/value")] == Approx(-0.45));
  CHECK(states.rows.front()[states.columnIndex("/forceset/muscle/activation")] == Approx(0.2));
  CHECK(states.rows.front()[states.columnIndex("/forceset/muscle/fiber_length")] == Approx(0.25));
}

// opensim-core's test model is an OpenSim 3.x file: this passes once the 3.x reader (H5's branch) is merged.
TEST_CASE("BlockHangingFromMuscleOsim3FileRunsWithItsForwardSetupAfterTheOpenSim3Reader") {
  const std::string setup = test::realData("opensim-core-tests/block_hanging_from_muscle_Setup_Forward.xml");
  if (setup.empty()) return;
  test::muscleRegistry();
  ToolOptions options;
  options.quiet = true;
  options.resultsDirectoryOverride = test::tempDirectory("block_forward");
  const ForwardRunResult r = runForwardTool(setup, test::registry(), test::pluginLoader(), options);
  const io::StorageTable states = io::readStorage(r.statesFile);
  const int q = states.columnIndex("/jointset/ground_block/block_ty/value");
  const int a = states.columnIndex("/forceset/muscle/activation");
  const int l = states.columnIndex("/forceset/muscle/fiber_length");
  REQUIRE(q > 0);
  REQUIRE(a > 0);
  REQUIRE(l > 0);
  // The same motion from an independent RK4 of the block's ODE (MuscleModels.h) with the controls
  // file's excitation, linearly interpolated as the tool does; from the tool's own initial state.
  const io::StorageTable controls = io::readStorage(test::realData("opensim-core-tests/block_hanging_from_muscle_controls.sto"));
  const auto time = controls.time();
  const auto u = controls.column("muscle.excitation");
  test::BlockOde ode;
  ode.excitation = [&](double t) {
    if (t <= time.front()) return u.front();
    if (t >= time.back()) return u.back();
    const auto hi = std::upper_bound(time.begin(), time.end(), t) - time.begin();
    const double w = (t - time[hi - 1]) / (time[hi] - time[hi - 1]);
    return (1 - w) * u[hi - 1] + w * u[hi];
  };
  const auto& first = states.rows.front();
  const std::array<double, 4> y{first[q], first[states.columnIndex("/jointset/ground_block/block_ty/speed")], first[a], first[l]};
  const auto& last = states.rows.back();
  // RK4 at 10 us with the controls' kinks every 1 ms: error well below the 1e-6 m checked.
  const auto yf = ode.integrate(y, first[0], last[0], 1e-5);
  CHECK(last[q] == Approx(yf[0]).margin(1e-6));
  CHECK(last[a] == Approx(yf[2]).margin(1e-6));
  CHECK(last[l] == Approx(yf[3]).margin(1e-6));
}
