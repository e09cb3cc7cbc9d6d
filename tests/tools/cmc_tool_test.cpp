// CMCTool on opensim-core's hanging block: the forward setup makes the desired motion, CMC tracks it.
#include "TestSupport.h"
#include "io/StorageReader.h"
#include "io/StorageWriter.h"
#include "tools/CMCControlBounds.h"
#include "tools/CMCReport.h"
#include "tools/CMCTool.h"
#include "tools/ForwardTool.h"
#include "tools/CoordinateTrajectory.h"
#include "tools/KneeCMCController.h"
#include "simulation/StepIntegrator.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <sstream>

using namespace kneesim;
namespace fs = std::filesystem;

namespace {

struct BlockRun {
  io::StorageTable forward, forwardForces, pErr, actuation, states, controls;
  std::string log, dir, base, error;  // error: the InputError's message when the run stopped
};

// What a test changes in the block's files (each a text edit of OpenSim's file), and files it adds.
struct BlockEdits {
  std::string kp, kv;                                          // replace the task's "100 1 1" and "20 1 1"
  std::string setupExtra;                                      // inserted before </CMCTool>
  std::string constraints, exclude;                            // fill the setup's empty <constraints_file /> and <actuators_to_exclude />
  std::string finalTime;                                       // replaces final_time 0.9
  std::string externalLoads;                                   // fills the setup's empty <external_loads_file />
  std::function<void(std::string& model)> model;               // edits block_hanging_from_muscle.osim
  std::vector<std::pair<std::string, std::string>> files;      // added beside the setup
};

// The block's forward run (its Setup_Forward.xml) writes the desired kinematics where the CMC setup
// looks for them; the CMC setup, its task file and the model are copied beside it unchanged except for
// the edits. The forward run is of the unchanged model.
BlockRun runBlock(const std::string& tag, const BlockEdits& edits = {}) {
  BlockRun run;
  const std::string setup = test::realData("opensim-core-tests/block_hanging_from_muscle_Setup_CMC.xml");
  if (setup.empty()) return run;
  test::loadMusclePlugins();
  const fs::path data = fs::path(setup).parent_path();
  const std::string dir = test::tempDirectory(tag);
  run.dir = dir;
  std::string setupText = test::readFileText((data / "block_hanging_from_muscle_Setup_CMC.xml").string());
  if (!edits.setupExtra.empty()) setupText.replace(setupText.find("</CMCTool>"), 10, edits.setupExtra + "\n</CMCTool>");
  if (!edits.constraints.empty())
    setupText.replace(setupText.find("<constraints_file />"), 20, "<constraints_file>" + edits.constraints + "</constraints_file>");
  if (!edits.exclude.empty())
    setupText.replace(setupText.find("<actuators_to_exclude />"), 24, "<actuators_to_exclude>" + edits.exclude + "</actuators_to_exclude>");
  if (!edits.externalLoads.empty())
    setupText.replace(setupText.find("<external_loads_file />"), 23, "<external_loads_file>" + edits.externalLoads + "</external_loads_file>");
  if (!edits.finalTime.empty()) setupText.replace(setupText.find("<final_time>0.9</final_time>"), 28, "<final_time>" + edits.finalTime + "</final_time>");
  test::writeFile(dir + "/block_hanging_from_muscle_Setup_CMC.xml", setupText);
  std::string model = test::readFileText((data / "block_hanging_from_muscle.osim").string());
  if (edits.model) edits.model(model);
  test::writeFile(dir + "/block_hanging_from_muscle.osim", model);
  std::string tasks = test::readFileText((data / "block_hanging_from_muscle_CMC_Tasks.xml").string());
  if (!edits.kp.empty()) {
    tasks.replace(tasks.find("<kp> 100 1 1</kp>"), 17, "<kp>" + edits.kp + " 1 1</kp>");
    tasks.replace(tasks.find("<kv> 20 1 1</kv>"), 16, "<kv>" + edits.kv + " 1 1</kv>");
  }
  test::writeFile(dir + "/block_hanging_from_muscle_CMC_Tasks.xml", tasks);
  for (const auto& [name, text] : edits.files) test::writeFile(dir + "/" + name, text);
  ToolOptions options;
  options.quiet = true;
  options.resultsDirectoryOverride = dir + "/block_hanging_from_muscle_ForwardResults";
  const ForwardRunResult fwd = runForwardTool((data / "block_hanging_from_muscle_Setup_Forward.xml").string(), test::registry(),
                                              test::pluginLoader(), options);
  options.resultsDirectoryOverride = dir + "/block_hanging_from_muscle_ResultsCMC";
  std::string said;
  options.log = [&](const std::string& m) { said += m + "\n"; };
  options.quiet = false;
  try {
    runToolSetup(dir + "/block_hanging_from_muscle_Setup_CMC.xml", test::registry(), test::pluginLoader(), options);
  } catch (const InputError& e) {
    run.error = e.what();
  }
  const std::string base = dir + "/block_hanging_from_muscle_ResultsCMC/block_hanging_from_muscle";
  run.base = base;
  run.forward = io::readStorage(fwd.statesFile);
  run.forwardForces = io::readStorage(fwd.forcesFile);
  if (!fs::exists(base + "_pErr.sto")) return run;
  run.pErr = io::readStorage(base + "_pErr.sto");
  run.actuation = io::readStorage(base + "_Actuation_force.sto");
  run.states = io::readStorage(base + "_states.sto");
  run.controls = io::readStorage(base + "_controls.sto");
  run.log = test::readFileText(base + "_log.txt") + said;
  return run;
}

// The block's model with a second muscle "twin", the same as "muscle" (same path, same parameters): the
// two carry the block together.
void addTwin(std::string& model) {
  const std::size_t from = model.find("<Thelen2003Muscle name=\"muscle\">");
  const std::size_t to = model.find("</Thelen2003Muscle>", from) + std::string("</Thelen2003Muscle>").size();
  std::string twin = model.substr(from, to - from);
  twin.replace(0, std::string("<Thelen2003Muscle name=\"muscle\">").size(), "<Thelen2003Muscle name=\"twin\">");
  model.insert(to, "\n" + twin);
}

// A ControlSet of one control, `body` its properties after the name.
std::string controlSet(const std::string& control, const std::string& body) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<OpenSimDocument Version=\"30000\">\n<ControlSet name=\"bounds\">\n<objects>\n"
         "<ControlLinear name=\"" + control + "\">\n" + body + "\n</ControlLinear>\n</objects>\n<groups/>\n</ControlSet>\n</OpenSimDocument>\n";
}


}  // namespace

TEST_CASE("CMCTracksTheHangingBlockToATenthOfAMillimetreAndItsMuscleCarriesTheBlocksWeightAndInertia") {
  const BlockRun run = runBlock("cmc_block");
  if (run.pErr.rows.empty()) return;
  // One row per window of 0.01 s from 0 to 0.9 s, and the end.
  CHECK(run.pErr.rows.size() == 91);
  const std::vector<double> err = run.pErr.column("block_ty");
  INFO("pErr RMS " << test::rootMeanSquare(err) << " m, max " << *std::max_element(err.begin(), err.end()));
  WARN("pErr RMS " << test::rootMeanSquare(err) << " m");
  CHECK(test::rootMeanSquare(err) <= 1e-4);
  CHECK(run.log.find("optimizer FAILED") == std::string::npos);
  // The options the setup gives that KneeSim does not act on are named once.
  CHECK(run.log.find("ignored (not implemented): AnalysisSet, ControllerSet") != std::string::npos);

  // The lag: the controls computed at t_k-1 make the muscle force at t_k = t_k-1 + T the one that gives
  // q''_des(t_k-1) = y''_exp(t_k) + kv e'(t_k-1) + kp e(t_k-1) (Eq. 7; e = q_exp - q), so, one window late,
  //   F_cmc(t_k) = m (g + y''_exp(t_k) + kp e(t_k-1) + kv e'(t_k-1)),
  // to within what the force solve's prediction misses: it integrates the muscle over the window with the
  // kinematics of the plan (constant q''_des, as OpenSim's CMC prescribes the kinematics), while the block's
  // acceleration ramps as the force does; 0.075 N (1 % of the force) measured. y''_exp is the desired
  // kinematics' spline (the tool's CoordinateTrajectory over the forward run's states), as is q'_exp.
  auto model = test::modelFromXml(test::readFileText(test::realData("opensim-core-tests/block_hanging_from_muscle.osim")));
  model->build();
  const CoordinateTrajectory desired(run.forward, *model, -1, [](const std::string&) {});
  const auto tc = run.actuation.time();
  const auto fcmc = run.actuation.column("muscle");
  const auto v = run.states.column("/jointset/ground_block/block_ty/speed");
  const double m = 1, g = 9.80665, kp = 100, kv = 20;  // the block's mass and gravity, the task file's gains
  double worst = 0;
  for (std::size_t k = 1; k < tc.size(); ++k) {
    const double asked = m * (g + desired.acceleration(0, tc[k]) + kp * err[k - 1] + kv * (desired.speed(0, tc[k - 1]) - v[k - 1]));
    INFO("t = " << tc[k] << ": CMC " << fcmc[k] << " N, asked one window earlier " << asked << " N");
    CHECK(std::abs(fcmc[k] - asked) <= 0.1);  // the 0.075 N the plan's kinematics miss (above), with margin; not the solve's 1e-4 N
    worst = std::max(worst, std::abs(fcmc[k] - asked));
  }
  WARN("muscle force against m (g + y''_des) asked one window earlier: largest difference " << worst << " N");
}

// trace_coordinates integrates each window once more on a copy (KneeCMCController::traceWindowPath, the true path
// against the plan at the window's quarters): a diagnostic that must not change the run it reports on.
TEST_CASE("TracingTheWindowsPathAgainstItsPlanLeavesTheRunUnchangedToTheLastDigit") {
  BlockEdits plain, traced;
  plain.finalTime = traced.finalTime = "0.3";
  traced.setupExtra = "<trace_coordinates>.*</trace_coordinates>";
  const BlockRun a = runBlock("cmc_block_untraced", plain), b = runBlock("cmc_block_traced", traced);
  if (a.pErr.rows.empty()) return;  // the real data skipped (test::realData says)
  REQUIRE(a.error.empty());
  REQUIRE(b.error.empty());
  REQUIRE(a.states.rowCount() > 10);
  CHECK(test::readFileText(a.base + "_states.sto") == test::readFileText(b.base + "_states.sto"));
  CHECK(test::readFileText(a.base + "_controls.sto") == test::readFileText(b.base + "_controls.sto"));
}

TEST_CASE("UnderAGrowingExternalLoadTheBlocksMuscleCarriesTheLoadOfTheWindowsEndNotOfItsStart") {
  // The block pushed down by an external force growing as F_ext(t) = -c t. The controls computed at t_k-1 are for
  // the accelerations at t_k = t_k-1 + T, so the force they ask of the muscle is that of the load at t_k (OpenSim's
  // fast target is posed on the state at the window's end):
  //   F_cmc(t_k) = m (g + y''_exp(t_k) + kp e(t_k-1) + kv e'(t_k-1)) + c t_k;
  // posed at t_k-1 the load would lag one window, c T = 0.4 N here, four times the 0.1 N of the lag test above.
  const double c = 40;  // [N/s]: 12 N at 0.3 s, within the 100 N muscle with the 9.8 N weight
  BlockEdits loaded;
  loaded.finalTime = "0.3";
  loaded.externalLoads = "push.xml";
  loaded.files = {{"push.mot", "push\nversion=1\nnRows=2\nnColumns=7\ninDegrees=no\nendheader\n"
                               "time\tpush_vx\tpush_vy\tpush_vz\tpush_px\tpush_py\tpush_pz\n"
                               "0\t0\t0\t0\t0\t0\t0\n1\t0\t-40\t0\t0\t0\t0\n"},
                  {"push.xml", "<OpenSimDocument Version=\"40000\"><ExternalLoads name=\"loads\"><objects>\n"
                               "<ExternalForce name=\"push\"><applied_to_body>block</applied_to_body><force_expressed_in_body>ground</force_expressed_in_body>\n"
                               "<point_expressed_in_body>block</point_expressed_in_body><force_identifier>push_v</force_identifier><point_identifier>push_p</point_identifier>\n"
                               "</ExternalForce></objects><datafile>push.mot</datafile></ExternalLoads></OpenSimDocument>\n"}};
  const BlockRun run = runBlock("cmc_block_loaded", loaded);
  if (run.pErr.rows.empty()) return;
  REQUIRE(run.error.empty());
  const std::vector<double> err = run.pErr.column("block_ty");
  INFO("pErr RMS " << test::rootMeanSquare(err) << " m");
  CHECK(test::rootMeanSquare(err) <= 2e-4);  // it still tracks (1.2e-4 m measured; the unloaded block's 1e-4 m above is not the claim here)
  auto model = test::modelFromXml(test::readFileText(test::realData("opensim-core-tests/block_hanging_from_muscle.osim")));
  model->build();
  const CoordinateTrajectory desired(run.forward, *model, -1, [](const std::string&) {});
  const auto tc = run.actuation.time();
  const auto fcmc = run.actuation.column("muscle");
  const auto v = run.states.column("/jointset/ground_block/block_ty/speed");
  const double m = 1, g = 9.80665, kp = 100, kv = 20;  // the block's mass and gravity, the task file's gains
  for (std::size_t k = 1; k < tc.size(); ++k) {
    const double asked = m * (g + desired.acceleration(0, tc[k]) + kp * err[k - 1] + kv * (desired.speed(0, tc[k - 1]) - v[k - 1])) + c * tc[k];
    INFO("t = " << tc[k] << ": CMC " << fcmc[k] << " N, asked one window earlier for the load at t " << asked << " N");
    CHECK(std::abs(fcmc[k] - asked) <= 0.1);  // as the lag test above
  }
}

TEST_CASE("TheControlsXmlGivesBackTheControlsAppliedInEachWindowAndTheReportSummarisesTheRun") {
  BlockEdits shorter;
  shorter.finalTime = "0.2";
  const BlockRun run = runBlock("cmc_block_outputs", shorter);
  if (run.pErr.rows.empty()) return;
  REQUIRE(run.error.empty());
  // NAME_controls.xml, read back as OpenSim's ControlSet: its step rule at mid-window gives the control
  // held over that window, the row of NAME_controls.sto at the window's start.
  const std::unique_ptr<ControlSet> xml = readControlSet(run.base + "_controls.xml", test::registry());
  REQUIRE(xml->objects.size() == 1);
  const ControlLinear& c = xml->objects[0];
  CHECK(c.name() == "muscle.excitation");
  CHECK(c.useSteps());
  const auto t = run.controls.time();
  const auto u = run.controls.column("muscle");
  REQUIRE(c.xNodes.size() == t.size());  // one node per window's end and one at initial_time
  for (std::size_t k = 0; k + 1 < t.size(); ++k) CHECK(std::abs(c.valueAt(t[k] + 0.005) - u[k]) <= 1e-7);
  // The report: the tracking error of block_ty and the plots beside it.
  const std::string html = test::readFileText(run.base + "_report.html");
  CHECK_THAT(html, Catch::Contains("block_ty"));
  CHECK_THAT(html, Catch::Contains("Tracking errors"));
  CHECK_THAT(html, Catch::Contains("none failed"));
  CHECK_THAT(html, Catch::Contains("Residual forces and reserve torques"));
  for (const char* plot : {"errors", "excitations", "muscle_forces"}) CHECK(fs::exists(run.base + "_report_" + std::string(plot) + ".svg"));
  // NAME_forces.sto: the forces' outputs (here the muscle's), one row per window as the other files.
  const io::StorageTable forces = io::readStorage(run.base + "_forces.sto");
  CHECK(forces.rowCount() == t.size());
  CHECK(forces.columnIndex("muscle.activation") > 0);
}

TEST_CASE("ResidualsAndReservesAreRecognisedByTheirOpenSimNamesAndGroups") {
  const std::map<std::string, std::vector<std::string>> groups{{"pelvis_residuals", {"pelvis_tx_force"}}, {"Reserves", {"knee_extra"}}};
  CHECK(actuatorRole("FX", false, groups) == ActuatorRole::Residual);
  CHECK(actuatorRole("MZ", false, groups) == ActuatorRole::Residual);
  CHECK(actuatorRole("pelvis_tx_force", false, groups) == ActuatorRole::Residual);
  CHECK(actuatorRole("hip_flexion_r_reserve", false, groups) == ActuatorRole::Reserve);
  CHECK(actuatorRole("knee_extra", false, groups) == ActuatorRole::Reserve);
  CHECK(actuatorRole("soleus_r", true, groups) == ActuatorRole::Muscle);
  CHECK(actuatorRole("fx", true, groups) == ActuatorRole::Muscle);  // a muscle is a muscle whatever its name
  CHECK(actuatorRole("knee_actuator", false, groups) == ActuatorRole::Other);
}

TEST_CASE("TheReportSummarisesResidualForcesAndReserveTorquesAsRmsAndPeak") {
  // A pelvis residual FX = 3 sin(2 pi t), a reserve +-2 N m square wave, a muscle; sampled at 100 Hz over 1 s.
  const std::string dir = test::tempDirectory("cmc_report");
  io::StorageTable pErr, controls, forces;
  pErr.labels = {"time", "knee_angle_r", "pelvis_ty"};
  controls.labels = forces.labels = {"time", "FX", "knee_angle_r_reserve", "soleus_r"};
  for (int k = 0; k <= 100; ++k) {
    const double t = 0.01 * k;
    pErr.rows.push_back({t, 1e-3 * std::sin(2 * M_PI * t), 2e-4});
    controls.rows.push_back({t, 0.1, 0.2, 0.3});
    forces.rows.push_back({t, 3 * std::sin(2 * M_PI * t), k % 2 ? 2.0 : -2.0, 500.0});
  }
  CMCReportInput in;
  in.title = "synthetic";
  in.reportFile = dir + "/r_report.html";
  in.pErrFile = dir + "/r_pErr.sto";
  in.controlsFile = dir + "/r_controls.sto";
  in.actuationFile = dir + "/r_Actuation_force.sto";
  in.logFile = dir + "/r_log.txt";
  io::writeStorage(in.pErrFile, pErr);
  io::writeStorage(in.controlsFile, controls);
  io::writeStorage(in.actuationFile, forces);
  in.rotationalTasks = {"knee_angle_r"};
  in.actuators = {"FX", "knee_angle_r_reserve", "soleus_r"};
  in.isMuscle = {false, false, true};
  in.windows = 100;
  const std::vector<ColumnSummary> summary = summarizeResidualsAndReserves(in);
  REQUIRE(summary.size() == 2);
  CHECK(summary[0].name == "FX");
  CHECK(summary[0].role == ActuatorRole::Residual);
  CHECK(summary[0].rms == Approx(3 / std::sqrt(2.0)).epsilon(0.02));  // a sine's RMS, over whole periods sampled
  CHECK(summary[0].peak == Approx(3).epsilon(1e-3));
  CHECK(summary[1].role == ActuatorRole::Reserve);
  CHECK(summary[1].rms == Approx(2));
  CHECK(summary[1].peak == Approx(2));
  writeCMCReport(in);
  const std::string html = test::readFileText(in.reportFile);
  CHECK_THAT(html, Catch::Contains("<td>FX</td><td>residual</td>"));
  CHECK_THAT(html, Catch::Contains("<td>knee_angle_r_reserve</td><td>reserve</td>"));
  CHECK_THAT(html, Catch::Contains("<td>pelvis_ty</td><td>0.2</td>"));  // 0.2 mm RMS, translations in mm
  for (const char* plot : {"errors", "excitations", "controls", "muscle_forces", "actuator_forces"})
    CHECK(fs::exists(dir + "/r_report_" + std::string(plot) + ".svg"));
}

TEST_CASE("Gait2354sControlConstraintsReadAsOpenSimsControlSetOfExcitationBounds") {
  const std::string file = test::realData("gait2354/pipeline/gait2354_CMC_ControlConstraints.xml");
  if (file.empty()) return;
  const std::unique_ptr<ControlSet> set = readControlSet(file, test::registry());
  REQUIRE(set->objects.size() == 54);  // the 54 muscles of gait2354; the 55th ControlLinear is the set's default
  for (const auto& c : set->objects) {
    INFO(c->name());
    CHECK(c->name().size() > 11);
    CHECK(c->name().substr(c->name().size() - 11) == ".excitation");
    CHECK(c->isModelControl());
    CHECK(c->useSteps());
    CHECK(c->minNodes.size() == 0);
    // No nodes: the default bounds at every time.
    for (double t : {0.0, 0.8, 1.2, 5.0}) {
      CHECK(c->minAt(t) == 0.02);
      CHECK(c->maxAt(t) == 1.0);
    }
  }
  CHECK(set->objects[0].name() == "glut_med1_r.excitation");
  CHECK(set->objects[53].name() == "extobl_l.excitation");
}

TEST_CASE("Gait2354sControlConstraintsBoundEachOfItsMusclesAndLeaveTheOtherActuatorsTheirOwn") {
  const std::string file = test::realData("gait2354/pipeline/gait2354_CMC_ControlConstraints.xml");
  const std::string modelFile = test::realData("gait2354/pipeline/subject01_simbody_adjusted.osim");
  if (file.empty() || modelFile.empty()) return;
  test::loadMusclePlugins();
  auto model = test::modelFromXml(test::readFileText(modelFile), modelFile);
  const std::unique_ptr<ControlSet> set = readControlSet(file, test::registry());
  const std::vector<Actuator*> actuators = model->actuators();
  const CMCControlBounds bounds(actuators, set.get());
  CHECK(bounds.unusedControls().empty());  // every "NAME.excitation" names a muscle of the model
  std::vector<double> lo, hi;
  bounds.at(1.0, lo, hi);
  int bounded = 0;
  for (std::size_t i = 0; i < actuators.size(); ++i) {
    INFO(actuators[i]->name());
    CHECK((bounds.controlOf(i) != nullptr) == actuators[i]->isMuscle());
    if (!bounds.controlOf(i)) continue;
    ++bounded;
    CHECK(lo[i] == std::max(0.02, actuators[i]->minControl()));
    CHECK(hi[i] == std::min(1.0, actuators[i]->maxControl()));
  }
  CHECK(bounded == 54);
}

TEST_CASE("AControlLinearsBoundsFollowOpenSimsNodeRules") {
  const std::string xml = controlSet("m.excitation",
                                     "<default_min>0.1</default_min><max_nodes>"
                                     "<ControlLinearNode><t>1</t><value>0.5</value></ControlLinearNode>"
                                     "<ControlLinearNode><t>2</t><value>0.7</value></ControlLinearNode>"
                                     "<ControlLinearNode><t>3</t><value>0.3</value></ControlLinearNode></max_nodes>");
  auto read = [&](const std::string& flags) {
    std::string text = xml;
    text.replace(text.find("<default_min>"), 0, flags);
    const std::string file = test::tempDirectory("control_set") + "/bounds.xml";
    test::writeFile(file, text);
    return readControlSet(file, test::registry());
  };
  {  // linear between nodes, extrapolated along the end segments
    const auto set = read("<use_steps>false</use_steps><extrapolate>true</extrapolate>");
    const ControlLinear& c = set->objects[0];
    CHECK(c.minAt(2.5) == 0.1);  // no min nodes: default_min
    CHECK(c.maxAt(1.5) == Approx(0.6));
    CHECK(c.maxAt(2) == Approx(0.7));
    CHECK(c.maxAt(0.5) == Approx(0.4));   // before the first node: the line through nodes 1 and 2
    CHECK(c.maxAt(3.5) == Approx(0.1));   // after the last: the line through nodes 2 and 3
  }
  {  // steps: between t_i and t_i+1 the value of node i+1; outside, the end nodes held
    const auto set = read("<use_steps>true</use_steps><extrapolate>false</extrapolate>");
    const ControlLinear& c = set->objects[0];
    CHECK(c.maxAt(1.0) == 0.7);
    CHECK(c.maxAt(1.5) == 0.7);
    CHECK(c.maxAt(2.5) == 0.3);
    CHECK(c.maxAt(0.5) == 0.5);
    CHECK(c.maxAt(4.0) == 0.3);
  }
}

TEST_CASE("ControlsThatGiveNoBoundsOfTheirOwnTakeThoseOfTheSetsDefault") {
  // OpenSim's <defaults>: every ControlLinear starts from the default one, then takes its own values.
  const std::string file = test::tempDirectory("control_defaults") + "/bounds.xml";
  test::writeFile(file, "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"20302\">\n<ControlSet name=\"c\">\n<defaults>\n"
                        "<ControlLinear name=\"default\"><default_min>0.02</default_min><default_max>0.8</default_max><use_steps>true</use_steps></ControlLinear>\n"
                        "</defaults>\n<objects>\n<ControlLinear name=\"a.excitation\"/>\n"
                        "<ControlLinear name=\"b.excitation\"><default_max>0.5</default_max></ControlLinear>\n</objects>\n</ControlSet>\n</OpenSimDocument>\n");
  const std::unique_ptr<ControlSet> set = readControlSet(file, test::registry());
  REQUIRE(set->objects.size() == 2);
  CHECK(set->objects[0].minAt(0.3) == 0.02);
  CHECK(set->objects[0].maxAt(0.3) == 0.8);
  CHECK(set->objects[0].useSteps());
  CHECK(set->objects[1].minAt(0.3) == 0.02);
  CHECK(set->objects[1].maxAt(0.3) == 0.5);
}

TEST_CASE("AnUpperBoundOnOneOfTwoTwinMusclesShiftsTheBlocksLoadOntoTheOther") {
  // Two identical muscles share the block equally (the fast target's sum of V a^2 is least with equal
  // activations); a max excitation on one below its share leaves the rest to the other, and the block still tracks.
  BlockEdits twins;
  twins.finalTime = "0.3";
  twins.model = addTwin;
  const BlockRun free = runBlock("cmc_twins", twins);
  if (free.pErr.rows.empty()) return;
  REQUIRE(free.error.empty());
  const auto uMuscle = free.controls.column("muscle"), uTwin = free.controls.column("twin");
  double shareMin = 1;
  for (std::size_t k = 0; k < uTwin.size(); ++k) {
    CHECK(std::abs(uMuscle[k] - uTwin[k]) <= 1e-6);
    shareMin = std::min(shareMin, uTwin[k]);
  }
  const double bound = 0.5 * shareMin;  // well below the twin's share at every window
  BlockEdits bounded = twins;
  std::ostringstream max;
  max << "<default_max>" << bound << "</default_max>";
  bounded.files = {{"bounds.xml", controlSet("twin.excitation", max.str())}};
  bounded.constraints = "bounds.xml";
  const BlockRun run = runBlock("cmc_twins_bounded", bounded);
  REQUIRE(run.error.empty());
  const auto fMuscle = run.actuation.column("muscle"), fTwin = run.actuation.column("twin");
  const auto bTwin = run.controls.column("twin");
  for (std::size_t k = 0; k + 1 < bTwin.size(); ++k) {
    INFO("t = " << run.controls.time()[k]);
    CHECK(bTwin[k] <= bound + 1e-12);
    if (k > 2) CHECK(fMuscle[k] > 1.5 * fTwin[k]);
  }
  INFO("pErr RMS " << test::rootMeanSquare(run.pErr.column("block_ty")));
  CHECK(test::rootMeanSquare(run.pErr.column("block_ty")) <= 1e-4);
}

TEST_CASE("BoundsThatLeaveTheBlocksAccelerationOutOfReachAtInitialTimeAreAnInputErrorWithNoOutputFile") {
  BlockEdits edits;
  edits.finalTime = "0.1";
  edits.files = {{"bounds.xml", controlSet("muscle.excitation", "<default_max>0.005</default_max>")}};
  edits.constraints = "bounds.xml";
  const BlockRun run = runBlock("cmc_block_infeasible", edits);
  if (run.forward.rows.empty()) return;
  INFO(run.error);
  CHECK_THAT(run.error, Catch::Contains("at t = 0 s (initial_time)"));
  CHECK_THAT(run.error, Catch::Contains("coordinate block_ty"));
  CHECK_THAT(run.error, Catch::Contains("muscle (max 0.005)"));
  CHECK_THAT(run.error, Catch::Contains("muscle.excitation at"));
  CHECK_FALSE(fs::exists(run.dir + "/block_hanging_from_muscle_ResultsCMC"));
}

TEST_CASE("AnExcludedMuscleGetsNoExcitationAndItsTwinCarriesTheBlockAlone") {
  BlockEdits edits;
  edits.finalTime = "0.3";
  edits.model = [](std::string& model) {
    addTwin(model);
    // The twin in a ForceSet group, excluded by the group's name (OpenSim's actuators_to_exclude).
    const std::size_t set = model.find("</objects>", model.find("<Thelen2003Muscle name=\"twin\">"));
    const std::size_t groups = model.find("<groups />", set);
    model.replace(groups, 10, "<groups><ObjectGroup name=\"helpers\"><members>twin</members></ObjectGroup></groups>");
  };
  edits.exclude = "helpers";
  const BlockRun run = runBlock("cmc_twin_excluded", edits);
  if (run.pErr.rows.empty()) return;
  REQUIRE(run.error.empty());
  for (double u : run.controls.column("twin")) CHECK(u == 0);
  CHECK_THAT(run.log, Catch::Contains("excluded from CMC (control 0): twin"));
  CHECK(test::rootMeanSquare(run.pErr.column("block_ty")) <= 1e-4);
}

TEST_CASE("AnExcitationBoundTooLowForTheBlocksWeightStopsTheRunAtThatTimeNamingTheCoordinateAndTheBound") {
  // The muscle's max excitation drops from 1 to 0.005 between t = 0.2 and 0.21 s: a hundredth of what
  // holds the block, so from 0.21 s no activation within the bounds meets block_ty's desired acceleration.
  BlockEdits edits;
  edits.finalTime = "0.3";
  edits.files = {{"bounds.xml", controlSet("muscle.excitation", "<use_steps>false</use_steps><extrapolate>false</extrapolate><max_nodes>"
                                                                "<ControlLinearNode><t>0</t><value>1</value></ControlLinearNode>"
                                                                "<ControlLinearNode><t>0.2</t><value>1</value></ControlLinearNode>"
                                                                "<ControlLinearNode><t>0.21</t><value>0.005</value></ControlLinearNode></max_nodes>")}};
  edits.constraints = "bounds.xml";
  const BlockRun stop = runBlock("cmc_block_stop", edits);
  if (stop.forward.rows.empty()) return;
  INFO(stop.error);
  CHECK_THAT(stop.error, Catch::Contains("failed at t = 0.21"));
  CHECK_THAT(stop.error, Catch::Contains("coordinate block_ty"));
  CHECK_THAT(stop.error, Catch::Contains("muscle (max 0.005)"));
  CHECK_THAT(stop.error, Catch::Contains("bounds.xml:5"));
  CHECK_THAT(stop.error, Catch::Contains("on_failure"));
  // The results up to the failed window stay: rows at 0, 0.01, .., 0.2 s, and the controls file and report.
  CHECK(stop.pErr.rows.size() == 21);
  CHECK_THAT(stop.log, Catch::Contains("window t = 0.21 s: optimizer FAILED"));
  CHECK(fs::exists(stop.base + "_controls.xml"));
  CHECK(fs::exists(stop.base + "_report.html"));

  // on_failure hold: the run goes on to final_time with the last controls that were found.
  edits.setupExtra = "<on_failure>hold</on_failure>";
  const BlockRun hold = runBlock("cmc_block_hold", edits);
  CHECK(hold.error.empty());
  CHECK(hold.pErr.rows.size() == 31);
  CHECK_THAT(hold.log, Catch::Contains("window t = 0.21 s: optimizer FAILED"));
  CHECK_THAT(hold.log, Catch::Contains("windows: 30, failed: 9"));
}

TEST_CASE("StifferTrackingGainsShrinkTheBlocksTrackingErrorAsTheClosedLoopPredicts") {
  const BlockRun soft = runBlock("cmc_block_soft");
  if (soft.pErr.rows.empty()) return;
  BlockEdits stiffer;
  stiffer.kp = "400";
  stiffer.kv = "40";
  const BlockRun stiff = runBlock("cmc_block_stiff", stiffer);
  const double eSoft = test::rootMeanSquare(soft.pErr.column("block_ty")), eStiff = test::rootMeanSquare(stiff.pErr.column("block_ty"));
  // The tracking error obeys e'' + kv e' + kp e = d (Eq. 7 met at each window's end), d the acceleration the
  // force misses by. The misses follow the block's motion, about one swing in its 0.9 s (w ~ 2 pi / 0.9
  // = 7 rad/s), so their content lies in 0..10 rad/s, where |H(jw)| = 1 / |kp - w^2 + j kv w|. Going from
  // (100, 20) to (400, 40) divides the error by |H_soft| / |H_stiff|: 4 at w = 0, 2.5 at w = 10 rad/s.
  auto gainRatio = [](double w) { return std::hypot(400 - w * w, 40 * w) / std::hypot(100 - w * w, 20 * w); };
  const double ratio = eSoft / eStiff;
  INFO("pErr RMS: kp 100 kv 20 " << eSoft << " m; kp 400 kv 40 " << eStiff << " m; ratio " << ratio);
  CHECK(ratio >= gainRatio(10));
  CHECK(ratio <= gainRatio(0) * 1.02);
}

namespace {
struct HeldExcitation : ControlSource {
  double u = 0;
  double control(int, const SimTK::State&) const override { return u; }
};
}  // namespace

TEST_CASE("TheWindowExcitationBringsTheMusclesActivationToItsTargetWithinOneMillionth") {
  const std::string file = test::realData("opensim-core-tests/block_hanging_from_muscle.osim");
  if (file.empty()) return;
  test::loadMusclePlugins();
  auto model = test::modelFromXml(test::readFileText(file), file);
  model->build();
  auto held = std::make_shared<HeldExcitation>();
  model->setControlSource(held);
  const Actuator& muscle = *model->actuators().front();
  const double T = 0.01;  // the setup's cmc_time_window
  // Up from and down to the default activation 0.025, as far as T allows (ta 10 ms, td 40 ms).
  for (const double target : {0.0235, 0.0249, 0.03, 0.1, 0.3, 0.5}) {
    SimTK::State s = model->initialState();
    model->system().realize(s, SimTK::Stage::Velocity);
    const double a0 = muscle.activationLevel(s);
    bool atBound = true;
    held->u = excitationForActivation(s, muscle, a0, target, T, atBound);
    CHECK_FALSE(atBound);
    // The activation the whole model reaches with that excitation held, integrated by Simbody.
    simulation::IntegratorSettings settings;
    settings.accuracy = 1e-10;
    auto integrator = simulation::makeIntegrator(simulation::IntegratorKind::RungeKuttaMerson, model->system(), settings);
    integrator->initialize(s);
    integrator->stepTo(T);
    const SimTK::State& end = integrator->getState();
    model->system().realize(end, SimTK::Stage::Velocity);
    INFO("target " << target << ", excitation " << held->u);
    CHECK(std::abs(muscle.activationLevel(end) - target) <= 1e-6);
  }
}

// prediction_free_coordinates (tools/KneeCMCController.h, "Free prediction"): the force solve integrates the listed
// coordinates under the model's forces instead of prescribing them on the window's plan.
TEST_CASE("WithTheBlockFreeInTheForcePredictionItsWindowsEndNearerTheirPlan") {
  BlockEdits prescribed, forcesOnly, endState;
  prescribed.finalTime = forcesOnly.finalTime = endState.finalTime = "0.3";
  forcesOnly.setupExtra = "<prediction_free_coordinates>block_ty</prediction_free_coordinates><prediction_end_state_weight>0</prediction_end_state_weight>";
  endState.setupExtra = "<prediction_free_coordinates>block_ty</prediction_free_coordinates>";
  const BlockRun a = runBlock("cmc_block_prescribed_prediction", prescribed), b = runBlock("cmc_block_free_prediction_forces", forcesOnly),
                 c = runBlock("cmc_block_free_prediction", endState);
  if (a.forward.rows.empty()) return;  // the real data skipped (test::realData says)
  INFO(a.error << b.error << c.error);
  REQUIRE(a.error.empty());
  REQUIRE(b.error.empty());
  REQUIRE(c.error.empty());
  auto model = test::modelFromXml(test::readFileText(test::realData("opensim-core-tests/block_hanging_from_muscle.osim")));
  model->build();
  const CoordinateTrajectory desired(a.forward, *model, -1, [](const std::string&) {});
  const double m = 1, g = 9.80665, kp = 100, kv = 20;  // the block's mass and gravity, the task file's gains
  auto worstMiss = [&](const BlockRun& run) {
    const auto tc = run.actuation.time();
    const auto f = run.actuation.column("muscle");
    const auto err = run.pErr.column("block_ty");
    const auto v = run.states.column("/jointset/ground_block/block_ty/speed");
    double worst = 0;
    for (std::size_t k = 1; k < tc.size(); ++k)
      worst = std::max(worst, std::abs(f[k] - m * (g + desired.acceleration(0, tc[k]) + kp * err[k - 1] + kv * (desired.speed(0, tc[k - 1]) - v[k - 1]))));
    return worst;
  };
  const double missA = worstMiss(a), missB = worstMiss(b), missC = worstMiss(c);
  const double rmsA = test::rootMeanSquare(a.pErr.column("block_ty")), rmsB = test::rootMeanSquare(b.pErr.column("block_ty")),
               rmsC = test::rootMeanSquare(c.pErr.column("block_ty"));
  WARN("force asked at the window's end, largest miss [N] / pErr RMS [m]: on the plan " << missA << " / " << rmsA << ", free (forces) " << missB << " / "
                                                                                       << rmsB << ", free (end state) " << missC << " / " << rmsC);
  // Forces alone: each window's force at its end meets the one asked (0.0040 N measured against the plan's 0.0105 N) ...
  CHECK(missB < 0.5 * missA);
  // ... with the end state weighed in (the default): the block ends its windows nearer the plan, so it tracks closer
  // (pErr RMS 1.66e-5 m measured against 2.05e-5 m on OpenSim's plan, session 26; 1.6e-5 against 2.9e-5 on the plan
  // before it; gait2354's right ankle: examples/cmc_gait2354/README.md).
  CHECK(rmsC < 0.9 * rmsA);
  CHECK(b.log.find("free prediction") != std::string::npos);
  CHECK(a.log.find("free prediction") == std::string::npos);
}

TEST_CASE("APredictionFreeCoordinateThatAConstraintMovesIsAnInputErrorNamingIt") {
  BlockEdits edits;
  edits.finalTime = "0.05";
  edits.setupExtra = "<prediction_free_coordinates>block_ty</prediction_free_coordinates>";
  edits.model = [](std::string& model) {
    const std::size_t at = model.find("<locked>false</locked>");
    if (at != std::string::npos) model.replace(at, 22, "<locked>true</locked>");
  };
  const BlockRun run = runBlock("cmc_block_free_locked", edits);
  if (run.forward.rows.empty()) return;
  INFO(run.error);
  CHECK(run.error.find("prediction_free_coordinates: block_ty is locked") != std::string::npos);
}
