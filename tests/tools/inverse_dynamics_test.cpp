// The inverse dynamics tool: closed-form torques of a pendulum, and gait2354 subject01 with OpenSim's own
// setup, whose generalized forces drive a forward simulation back onto the kinematics.
#include "TestSupport.h"
#include "framework/XmlComponentReader.h"
#include "io/StorageReader.h"
#include "tools/ForwardTool.h"
#include "tools/InverseDynamicsReport.h"
#include "tools/InverseDynamicsTool.h"

#include <catch2/catch.hpp>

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
  return worst / peak;
}

}  // namespace

TEST_CASE("PendulumInverseDynamicsTorqueIsTheClosedForm") {
  // tau = m L^2 theta'' + m g L sin(theta). Unfiltered, only the quintic spline's second derivative errs:
  // O(h^4 theta^(6)) = (1/200 s)^4 a w^6 ~ 4e-5 rad/s^2 against a w^2 = 20 rad/s^2 (2e-6 relative);
  // the ends' natural conditions are 0.5 s (100 samples) outside the solved range.
  CHECK(pendulumTorqueError("<lowpass_cutoff_frequency_for_coordinates>-1</lowpass_cutoff_frequency_for_coordinates>") < 1e-4);
}

TEST_CASE("FilteredPendulumTorqueIsTheClosedFormBelowTheCutoff") {
  // A 1 Hz swing through the 6 Hz filter keeps its amplitude to 1 - 1/(1 + 6^6) ~ 2e-5 (ButterworthLowpass.h):
  // the filter and padding path must not change a motion well below the cutoff (1e-3 of the peak torque).
  CHECK(pendulumTorqueError("<lowpass_cutoff_frequency_for_coordinates>6</lowpass_cutoff_frequency_for_coordinates>") < 1e-3);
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
  CHECK_THAT(warnings, Contains("setup.xml:9") && Contains("joints_to_report_body_forces"));

  test::writeFile(dir + "/bad.xml", idSetup("<lowpass_cutoff>6</lowpass_cutoff>"));
  ReadResult bad = XmlComponentReader(test::registry()).readFile(dir + "/bad.xml", "InverseDynamicsTool");
  CHECK(bad.diagnostics.hasErrors());
}

// gait2354 subject01, OpenSim's setup unmodified (results elsewhere): the generalized forces, applied as one
// CoordinateActuator per coordinate with the ID .sto as prescribed controls and the same ground reaction
// loads, drive a forward simulation from the filtered IK state at t0 for 0.1 s back onto the filtered kinematics.
TEST_CASE("Gait2354GeneralizedForcesReproduceTheFilteredKinematicsForward") {
  const std::string setup = test::realData("gait2354/pipeline/subject01_Setup_InverseDynamics.xml");
  if (setup.empty()) return;
  const std::string dir = test::tempDirectory("id_gait2354");
  ToolOptions options;
  options.quiet = true;
  options.resultsDirectoryOverride = dir + "/id";
  options.extraSkipTypes = {"Thelen2003Muscle"};  // TODO(merge): muscles (forces_to_exclude Muscles leaves them out anyway)
  ReadResult read = XmlComponentReader(test::registry()).readFile(setup, "InverseDynamicsTool");
  REQUIRE_FALSE(read.diagnostics.hasErrors());
  auto& tool = static_cast<InverseDynamicsTool&>(*read.root);
  const InverseDynamicsResult id = tool.solve(test::registry(), test::pluginLoader(), options);
  REQUIRE(id.times.size() == 73);  // 0.4 to 1.6 s at 60 Hz
  REQUIRE(id.labels.size() == 24);
  CHECK(id.labels[1] == "pelvis_tilt_moment");
  CHECK(id.labels[4] == "pelvis_tx_force");
  CHECK(id.labels[10] == "knee_angle_r_moment");

  // Report figure: peak sagittal moments per body mass beside Winter's walking range (not a tight test).
  for (const PeakMoment& p : sagittalPeaks(id))
    std::cout << "  peak |" << p.column << "| = " << p.peakPerKg << " N m/kg (walking: " << p.publishedLow << "-" << p.publishedHigh << ")\n";

  // The forward run: actuators named after the .sto columns, so the file is their controls as it is.
  const std::unique_ptr<Model> model = tool.loadModel(test::registry(), test::pluginLoader(), options);
  const CoordinateTrajectory q = tool.trajectory(*model, options);
  const std::vector<Coordinate*> coords = model->coordinates();
  std::ostringstream actuators, states;
  states.precision(17);
  std::string labels = "time";
  for (Coordinate* c : coords) labels += "\t" + c->name();
  for (Coordinate* c : coords) labels += "\t" + c->name() + "_u";
  const double t0 = 0.6, tf = t0 + 0.1;  // single stance of the right foot, both loads defined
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
  const std::string pipeline = std::filesystem::path(setup).parent_path().string();
  std::ostringstream forward;
  forward << "<OpenSimDocument Version=\"40000\"><ForwardTool name=\"replay\">\n<model_file>" << pipeline
          << "/subject01_simbody.osim</model_file>\n<results_directory>fwd</results_directory>\n"
          << "<skip_types>Thelen2003Muscle</skip_types>\n"  // ID left the muscles out (forces_to_exclude Muscles): so does the replay
          << "<force_set_files>actuators.xml</force_set_files>\n<controls_file>" << id.forcesFile << "</controls_file>\n"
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

  // Tolerance: the forces reach the forward run as controls interpolated linearly between the 60 Hz frames,
  // so the applied force errs by up to h^2/8 |tau''| (h = 1/60 s) and the accelerations by M^-1 of that;
  // open loop, a double integrator turns an acceleration error da into da T^2 / 2 after T = 0.1 s (5e-3 da).
  // At heel strike-free stance |tau''| reaches ~1e4 N m/s^2 at the hip, da ~ 0.5 rad/s^2 for a thigh: ~0.15 deg.
  // The filter and the spline are common to both sides (the IK state and the forces come from the same
  // splines), so they add nothing here; against the raw IK they add the filter's own effect (reported below).
  constexpr double kRotationalDeg = 0.5, kTranslationalMm = 2.0;
  double worstDeg = 0, worstMm = 0, worstRawDeg = 0;
  std::string worstName;
  const io::StorageTable raw = io::readStorage(pipeline + "/subject01_walk1_ik.mot");
  for (std::size_t row = 0; row < sim.rowCount(); ++row) {
    const double t = sim.rows[row][0];
    for (std::size_t i = 0; i < coords.size(); ++i) {
      const int col = sim.columnIndex(coords[i]->path() + "/value");
      REQUIRE(col > 0);
      const double err = std::abs(sim.rows[row][static_cast<std::size_t>(col)] - q.value(i, t));
      if (coords[i]->motionType() == Coordinate::MotionType::Rotational) {
        if (err * 180 / kPi > worstDeg) worstName = coords[i]->name();
        worstDeg = std::max(worstDeg, err * 180 / kPi);
        // The filter's effect: the filtered spline against the raw IK at the frames of the file.
        const int rawCol = raw.columnIndex(coords[i]->name());
        for (std::size_t k = 0; k < raw.rowCount(); ++k)
          if (std::abs(raw.rows[k][0] - t) < 1e-6)
            worstRawDeg = std::max(worstRawDeg, std::abs(raw.rows[k][static_cast<std::size_t>(rawCol)] - q.value(i, t) * 180 / kPi));
      } else {
        worstMm = std::max(worstMm, err * 1000);
      }
    }
  }
  std::cout << "  forward replay over " << t0 << "-" << tf << " s: worst rotation " << worstDeg << " deg (" << worstName
            << "), translation " << worstMm << " mm; filtered vs raw IK at the same frames: " << worstRawDeg << " deg\n";
  CHECK(worstDeg < kRotationalDeg);
  CHECK(worstMm < kTranslationalMm);
}
