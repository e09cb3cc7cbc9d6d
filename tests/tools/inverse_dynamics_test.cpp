// The inverse dynamics tool: closed-form torques of a pendulum, and gait2354 subject01 with OpenSim's own
// setup, whose generalized forces drive a forward simulation back onto the kinematics.
#include "TestSupport.h"
#include "framework/XmlComponentReader.h"
#include "io/StorageReader.h"
#include "tools/ForwardTool.h"
#include "tools/InverseDynamicsReport.h"
#include "tools/InverseDynamicsSolver.h"
#include "tools/InverseDynamicsTool.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

using namespace kneesim;
using Catch::Contains;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.80665;  // the pendulum model's gravity

// theta(t) = b + a sin(w t): a pendulum swinging about an offset angle.
struct Swing {
  double a = 0.5, b = 0.2, w = 2 * kPi * 1.0;
  double q(double t) const { return b + a * std::sin(w * t); }
  double qddot(double t) const { return -a * w * w * std::sin(w * t); }
};

// The motion as a .mot in degrees (as IK writes it), sampled at `rate` Hz from 0 to 2 s.
std::string motionFile(const Swing& s, double rate) {
  std::ostringstream rows;
  rows.precision(12);
  const int n = static_cast<int>(2 * rate) + 1;
  for (int k = 0; k < n; ++k) rows << k / rate << "\t" << s.q(k / rate) * 180 / kPi << "\n";
  return "pendulum swing\nversion=1\nnRows=" + std::to_string(n) + "\nnColumns=2\ninDegrees=yes\nendheader\ntime\ttheta\n" + rows.str();
}

std::string idSetup(const std::string& extra) {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<OpenSimDocument Version="20302">
<InverseDynamicsTool name="swing">
<results_directory>out</results_directory>
<model_file>pendulum.osim</model_file>
<coordinates_file>swing.mot</coordinates_file>
<time_range>0.5 1.5</time_range>
)" + extra + R"(
</InverseDynamicsTool>
</OpenSimDocument>
)";
}

// The largest |ID torque - closed form| over the frames, relative to the largest closed-form torque.
double pendulumTorqueError(const std::string& extraSetup) {
  const double m = 2.0, L = 0.8;
  const Swing swing;
  const std::string dir = test::tempDirectory("id_pendulum");
  test::writeFile(dir + "/pendulum.osim", test::pendulumModelXml(m, L, 0.0));
  test::writeFile(dir + "/swing.mot", motionFile(swing, 200));
  test::writeFile(dir + "/setup.xml", idSetup(extraSetup));
  ToolOptions options;
  options.quiet = true;
  const InverseDynamicsResult r = runInverseDynamicsTool(dir + "/setup.xml", test::registry(), test::pluginLoader(), options);
  REQUIRE(r.labels == std::vector<std::string>{"time", "theta_moment"});
  REQUIRE(r.times.size() == 201);  // 0.5 to 1.5 s at 200 Hz
  double worst = 0, peak = 0;
  for (std::size_t k = 0; k < r.times.size(); ++k) {
    const double t = r.times[k];
    // The bob at R(theta) (0, -L, 0): gravity's moment about the pivot is -m g L sin(theta).
    const double expected = m * L * L * swing.qddot(t) + m * kG * L * std::sin(swing.q(t));
    worst = std::max(worst, std::abs(r.forces[k][0] - expected));
    peak = std::max(peak, std::abs(expected));
  }
  // The file holds what the result holds.
  const io::StorageTable written = io::readStorage(r.forcesFile);
  REQUIRE(written.rowCount() == r.times.size());
  CHECK(written.labels == r.labels);
  CHECK(written.rows[100][1] == Approx(r.forces[100][0]).epsilon(1e-7));
  CHECK(std::filesystem::exists(r.reportFile));
  CHECK(std::filesystem::exists(r.plotFile));
  std::cout << "  pendulum (" << extraSetup << "): worst |ID - closed form| / peak torque = " << worst / peak << "\n";
  return worst / peak;
}

}  // namespace

TEST_CASE("PendulumInverseDynamicsTorqueIsTheClosedForm") {
  // tau = m L^2 theta'' + m g L sin(theta). Unfiltered, only the quintic spline's second derivative errs:
  // O(h^4 theta^(6)) = (1/200 s)^4 a w^6 ~ 4e-5 rad/s^2 against a w^2 = 20 rad/s^2 (2e-6 relative);
  // the ends' natural conditions are 0.5 s (100 samples) outside the solved range. Measured 1.6e-8.
  CHECK(pendulumTorqueError("<lowpass_cutoff_frequency_for_coordinates>-1</lowpass_cutoff_frequency_for_coordinates>") < 1e-6);
}

TEST_CASE("FilteredPendulumTorqueIsTheClosedFormBelowTheCutoff") {
  // A 1 Hz swing through the 6 Hz filter keeps its amplitude to 1 - 1/(1 + 6^6) ~ 2e-5 (ButterworthLowpass.h):
  // the filter and padding path must not change a motion well below the cutoff: 5x that (measured 2.0e-5).
  CHECK(pendulumTorqueError("<lowpass_cutoff_frequency_for_coordinates>6</lowpass_cutoff_frequency_for_coordinates>") < 1e-4);
}

TEST_CASE("InverseDynamicsToolReadsOpenSimSetupPropertiesAndRejectsUnknownOnes") {
  const std::string dir = test::tempDirectory("id_setup");
  test::writeFile(dir + "/setup.xml", idSetup("<joints_to_report_body_forces>pivot</joints_to_report_body_forces>"
                                              "<output_gen_force_file>tau.sto</output_gen_force_file>"));
  ReadResult read = XmlComponentReader(test::registry()).readFile(dir + "/setup.xml", "InverseDynamicsTool");
  REQUIRE_FALSE(read.diagnostics.hasErrors());
  auto& tool = static_cast<InverseDynamicsTool&>(*read.root);
  CHECK(tool.outputGenForceFile() == "tau.sto");
  CHECK(tool.timeRange() == std::vector<double>{0.5, 1.5});
  // The option not computed yet is said once, as a warning naming its line.
  std::string warnings;
  for (const auto& d : read.diagnostics.all()) warnings += d.format() + "\n";
  CHECK_THAT(warnings, Contains("setup.xml:8") && Contains("joints_to_report_body_forces"));

  test::writeFile(dir + "/bad.xml", idSetup("<lowpass_cutoff>6</lowpass_cutoff>"));
  ReadResult bad = XmlComponentReader(test::registry()).readFile(dir + "/bad.xml", "InverseDynamicsTool");
  CHECK(bad.diagnostics.hasErrors());
}

namespace {

// The largest difference between a forward run's states and the filtered kinematics, per coordinate.
struct ReplayErrors {
  std::vector<double> worst;  // per model coordinate: deg (rotational) or mm (translational)
  std::vector<std::string> names;
  double worstOf(const std::vector<std::string>& which) const {
    double w = 0;
    for (std::size_t i = 0; i < names.size(); ++i)
      if (std::find(which.begin(), which.end(), names[i]) != which.end()) w = std::max(w, worst[i]);
    return w;
  }
  std::string table() const {
    std::ostringstream o;
    o.precision(3);
    for (std::size_t i = 0; i < names.size(); ++i) o << " " << names[i] << " " << worst[i] << ";";
    return o.str();
  }
};

// gait2354's subject01 forward from the filtered IK state at t0 for 0.1 s, one CoordinateActuator per coordinate
// (named after the ID columns, optimal force 1) driven by `controls`, with the trial's ground reaction loads.
ReplayErrors replay(const std::string& dir, const std::string& pipeline, const Model& model, const CoordinateTrajectory& q,
                    const std::string& controls, double t0, double tf) {
  const std::vector<Coordinate*> coords = model.coordinates();
  std::ostringstream actuators, states;
  states.precision(17);
  std::string labels = "time";
  for (Coordinate* c : coords) labels += "\t" + c->name();
  for (Coordinate* c : coords) labels += "\t" + c->name() + "_u";
  states << t0;
  for (std::size_t i = 0; i < coords.size(); ++i) states << "\t" << q.value(i, t0);
  for (std::size_t i = 0; i < coords.size(); ++i) states << "\t" << q.speed(i, t0);
  for (Coordinate* c : coords)
    actuators << "<CoordinateActuator name=\"" << c->name() << (c->motionType() == Coordinate::MotionType::Rotational ? "_moment" : "_force")
              << "\"><coordinate>" << c->name() << "</coordinate><optimal_force>1</optimal_force></CoordinateActuator>\n";
  test::writeFile(dir + "/actuators.xml", "<OpenSimDocument Version=\"40000\"><ForceSet name=\"id\"><objects>\n" + actuators.str() +
                                              "</objects></ForceSet></OpenSimDocument>\n");
  test::writeFile(dir + "/initial.sto", "initial\nversion=1\nnRows=1\nnColumns=" + std::to_string(1 + 2 * coords.size()) +
                                            "\ninDegrees=no\nendheader\n" + labels + "\n" + states.str() + "\n");
  std::ostringstream forward;
  forward << "<OpenSimDocument Version=\"40000\"><ForwardTool name=\"replay\">\n<model_file>" << pipeline
          << "/subject01_simbody.osim</model_file>\n<results_directory>fwd</results_directory>\n"
          << "<skip_types>Thelen2003Muscle</skip_types>\n"  // ID left the muscles out (forces_to_exclude Muscles): so does the replay
          << "<force_set_files>actuators.xml</force_set_files>\n<controls_file>" << controls << "</controls_file>\n"
          << "<external_loads_file>" << pipeline << "/subject01_walk1_grf.xml</external_loads_file>\n"
          << "<states_file>initial.sto</states_file>\n<initial_time>" << t0 << "</initial_time><final_time>" << tf << "</final_time>\n"
          << "<integrator_error_tolerance>1e-8</integrator_error_tolerance><reporting_interval>0.01</reporting_interval>\n"
          << "</ForwardTool></OpenSimDocument>\n";
  test::writeFile(dir + "/forward.xml", forward.str());
  ToolOptions forwardOptions;
  forwardOptions.quiet = true;
  const ForwardRunResult run = runForwardTool(dir + "/forward.xml", test::registry(), test::pluginLoader(), forwardOptions);
  const io::StorageTable sim = io::readStorage(run.statesFile);
  REQUIRE(sim.rowCount() == 11);
  ReplayErrors e;
  for (std::size_t i = 0; i < coords.size(); ++i) {
    const int col = sim.columnIndex(coords[i]->path() + "/value");
    REQUIRE(col > 0);
    const double unit = coords[i]->motionType() == Coordinate::MotionType::Rotational ? 180 / kPi : 1000;
    double w = 0;
    for (const auto& row : sim.rows) w = std::max(w, std::abs(row[static_cast<std::size_t>(col)] - q.value(i, row[0])) * unit);
    e.names.push_back(coords[i]->name());
    e.worst.push_back(w);
  }
  return e;
}

}  // namespace

// gait2354 subject01, OpenSim's setup unmodified (results elsewhere): the generalized forces, applied as one
// CoordinateActuator per coordinate with the ID .sto as prescribed controls and the same ground reaction
// loads, drive a forward simulation from the filtered IK state at t0 for 0.1 s back onto the filtered kinematics.
TEST_CASE("Gait2354GeneralizedForcesReproduceTheFilteredKinematicsForward") {
  const std::string setup = test::realData("gait2354/pipeline/subject01_Setup_InverseDynamics.xml");
  if (setup.empty()) return;
  test::loadMusclePlugins();  // the model loads whole; forces_to_exclude "Muscles" leaves its muscles out
  const std::string pipeline = std::filesystem::path(setup).parent_path().string();
  const std::string dir = test::tempDirectory("id_gait2354");
  ToolOptions options;
  options.quiet = true;
  options.resultsDirectoryOverride = dir + "/id";
  ReadResult read = XmlComponentReader(test::registry()).readFile(setup, "InverseDynamicsTool");
  REQUIRE_FALSE(read.diagnostics.hasErrors());
  auto& tool = static_cast<InverseDynamicsTool&>(*read.root);
  const InverseDynamicsResult id = tool.solve(test::registry(), test::pluginLoader(), options);
  REQUIRE(id.times.size() == 73);  // 0.4 to 1.6 s at 60 Hz
  REQUIRE(id.labels.size() == 24);
  CHECK(id.labels[1] == "pelvis_tilt_moment");
  CHECK(id.labels[4] == "pelvis_tx_force");
  CHECK(id.labels[10] == "knee_angle_r_moment");  // OpenSim's motion type: a pure rotation that also drives translations

  // Report figure: peak sagittal moments per body mass beside Winter's walking range (not a tight test).
  for (const PeakMoment& p : sagittalPeaks(id))
    std::cout << "  peak |" << p.column << "| = " << p.peakPerKg << " N m/kg (walking: " << p.publishedLow << "-" << p.publishedHigh << ")\n";

  const std::unique_ptr<Model> model = tool.loadModel(test::registry(), test::pluginLoader(), options);
  const CoordinateTrajectory q = tool.trajectory(*model, options);
  const double t0 = 0.6, tf = t0 + 0.1;  // single stance of the right foot, both loads defined

  // 1. The tool's own .sto (60 Hz frames) as the controls. PrescribedControls interpolates them linearly, so
  // the applied force errs by up to h^2/8 |tau''| (h = 1/60 s) and, open loop, a double integrator turns the
  // acceleration error da = I^-1 dtau into da T^2/2 after T = 0.1 s. Where the inertia is large (pelvis, trunk,
  // hips, knees) that stays below 0.5 deg and 2 mm; the foot segments (ankle, subtalar, toes: 0.1-1.2 kg,
  // inertias ~1e-3 kg m^2 about their joints) turn the same interpolation error into degrees, so they are
  // bounded loosely here and tightly in step 2, where the controls are dense.
  const std::vector<std::string> proximal{"pelvis_tilt", "pelvis_list", "pelvis_rotation", "hip_flexion_r", "hip_adduction_r",
                                          "hip_rotation_r", "knee_angle_r", "hip_flexion_l", "hip_adduction_l", "hip_rotation_l",
                                          "knee_angle_l", "lumbar_extension", "lumbar_bending", "lumbar_rotation"};
  const std::vector<std::string> distal{"ankle_angle_r", "subtalar_angle_r", "mtp_angle_r", "ankle_angle_l", "subtalar_angle_l", "mtp_angle_l"};
  const std::vector<std::string> translations{"pelvis_tx", "pelvis_ty", "pelvis_tz"};
  const ReplayErrors sixty = replay(dir, pipeline, *model, q, id.forcesFile, t0, tf);
  std::cout << "  replay of the 60 Hz .sto over " << t0 << "-" << tf << " s (deg or mm):" << sixty.table() << "\n";
  CHECK(sixty.worstOf(proximal) < 0.5);
  CHECK(sixty.worstOf(translations) < 2.0);
  CHECK(sixty.worstOf(distal) < 45.0);
  // The filter's own effect over the same window (report figure): filtered spline against the raw IK frames.
  {
    const io::StorageTable raw = io::readStorage(pipeline + "/subject01_walk1_ik.mot");
    const std::vector<Coordinate*> coords = model->coordinates();
    double worstRaw = 0;
    std::string which;
    for (std::size_t i = 0; i < coords.size(); ++i) {
      if (coords[i]->motionType() != Coordinate::MotionType::Rotational) continue;
      const int col = raw.columnIndex(coords[i]->name());
      REQUIRE(col > 0);
      for (const auto& row : raw.rows)
        if (row[0] >= t0 - 1e-6 && row[0] <= tf + 1e-6) {
          const double d = std::abs(row[static_cast<std::size_t>(col)] - q.value(i, row[0]) * 180 / kPi);
          if (d > worstRaw) which = coords[i]->name();
          worstRaw = std::max(worstRaw, d);
        }
    }
    std::cout << "  6 Hz filter's effect over " << t0 << "-" << tf << " s: filtered vs raw IK up to " << worstRaw << " deg (" << which << ")\n";
  }

  // 2. The same solver on the same splines every 1 ms: the interpolation error is (1 ms / 16.7 ms)^2 = 3.6e-3 of
  // step 1's, so a correct solution must shrink the drift by about that (measured: 4e-3 to 7e-3 on the foot
  // coordinates, 20x-1000x more elsewhere), and a wrong force would not shrink. Bounds: step 1's worst foot
  // drift (~30 deg) times 3.6e-3 plus margin for the integrator (accuracy 1e-8): 0.25 deg on the foot
  // coordinates; 0.01 deg and 0.01 mm on the rest (measured <= 0.002).
  {
    const InverseDynamicsSolver solver(*model);
    const std::vector<Coordinate*> coords = model->coordinates();
    SimTK::State s = model->initialState();
    std::ostringstream rows;
    rows.precision(12);
    int n = 0;
    std::vector<double> qv(coords.size()), uv(coords.size()), av(coords.size()), tau;
    for (double t = t0 - 0.01; t <= tf + 0.01 + 1e-9; t += 0.001, ++n) {
      for (std::size_t i = 0; i < coords.size(); ++i) {
        qv[i] = q.value(i, t);
        uv[i] = q.speed(i, t);
        av[i] = q.acceleration(i, t);
      }
      solver.solve(s, t, qv, uv, av, tau);
      rows << t;
      for (double v : tau) rows << "\t" << v;
      rows << "\n";
    }
    std::string header = "time";
    for (Coordinate* c : coords) header += "\t" + c->name() + (c->motionType() == Coordinate::MotionType::Rotational ? "_moment" : "_force");
    test::writeFile(dir + "/dense.sto", "dense ID\nversion=1\nnRows=" + std::to_string(n) + "\nnColumns=" + std::to_string(1 + coords.size()) +
                                            "\ninDegrees=no\nendheader\n" + header + "\n" + rows.str());
  }
  const ReplayErrors dense = replay(dir, pipeline, *model, q, dir + "/dense.sto", t0, tf);
  std::cout << "  replay of 1 kHz ID (deg or mm):" << dense.table() << "\n";
  CHECK(dense.worstOf(proximal) < 0.01);
  CHECK(dense.worstOf(translations) < 0.01);
  CHECK(dense.worstOf(distal) < 0.25);
}
