// Issue 17's test (b): CMC in the 6-dof mode (thesis Eq. 8-11) tracks a prescribed knee flexion on the generated knee
// (models/generated_knee) driven by quadriceps and hamstrings, while the knee's secondary coordinates (adduction,
// rotation, translations) and the patella move freely under contact, ligaments and muscles.
//
// The test model: the generated knee (femur welded to ground, 6-dof tibiofemoral joint, the patella on its groove
// track with a radial lift, tibiofemoral and patellofemoral contact, 19 ligament bundles) with five muscles added
// and gravity switched on, written beside the generated meshes. Seated posture: the thigh horizontal, the femur's
// anterior axis (x) up, so gravity (-x) flexes the extended knee and the quadriceps must hold the shank up.
// Quadriceps: the three vasti, from the femoral shaft to the patella's superior pole. The generated knee models the
// extensor mechanism anatomically (the patella rides its groove, held to the tibial tuberosity by the three
// patellar ligament bundles), so the vasti pull the patella and the patellar ligament carries their force to the
// tibia, as in Lenhart et al. 2015's knee; a tendon straight onto the tibia would bypass the patellofemoral joint.
// Hamstrings: semimembranosus (medial) and biceps femoris short head (lateral), from the femur to the posterior tibia;
// semimembranosus' pelvic origin is a femoral point here, the hip being fixed (the femur is welded to ground).
// The run plans q_x with their quasi-static equilibrium (plan_zero_acceleration_coordinates_at_equilibrium): without it
// the patella's plan costs the tracking 0.7 deg RMS (the tracking check says how).
#include "KneeGenerator.h"
#include "TestSupport.h"
#include "io/StorageReader.h"
#include "io/StorageTable.h"
#include "tools/Tool.h"

#include <Simbody.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

using namespace kneesim;

namespace {

const double kDeg = SimTK::Pi / 180;

struct Vec {
  double x, y, z;
};

// The patella's frame at the reference pose (pf_flex_r = pf_lift_r = 0) is the femur's, moved to the patella centre:
// the trochlear centre (8, 4, 0) mm plus the groove radius and the patella offset (24 + 12 mm) along x
// (models/generated_knee/KneeGenerator.cpp). Tibia and femur frames coincide at the reference pose.
const Vec kPatellaOrigin_F{0.044, 0.004, 0};

// One muscle of Lenhart et al. 2015 (lenhart2015.osim, ../shared/data/lenhart2015: Millard2012EquilibriumMuscle
// parameters after Arnold et al. 2010), on a straight path from a femoral origin to its insertion.
struct MuscleSpec {
  const char* name;
  double maxIsometricForce, optimalFiberLength, tendonSlackLength, pennation;  // [N, m, m, rad]: Lenhart 2015
  const char* insertionBody;                                                  // "patella" or "tibia"
  Vec insertion;                                                              // in that body's frame [m]
  double originX, originZ;                                                    // femur frame [m]: the origin's height follows
};

// Insertions: Lenhart 2015's points, taken in this model's frames (its patella and tibia frames have their origins
// near this model's, the patella centre and the knee): the vasti on the patella's superior pole, 15-18 mm above its
// centre, vastus lateralis lateral and medialis medial of it; the hamstrings on the posterior tibia 42 mm below the
// flexion axis, semimembranosus medial and biceps femoris short head lateral (the fibular head). Origins: anterior of
// the femoral shaft for the vasti, posterior for the hamstrings, so that the straight paths pass outside the cartilage:
// the vasti in front of the trochlea, the hamstrings 7-9 mm behind the posterior condyles at the flexion axis' height.
const std::vector<MuscleSpec>& muscleSpecs() {
  static const std::vector<MuscleSpec> specs = {
      {"vasint_r", 1024.2, 0.0911008, 0.1115595, 0.0792379, "patella", {-0.0038, 0.0181, -0.0004}, 0.028, 0.0},
      {"vaslat_r", 2255.4, 0.0915232, 0.1310236, 0.3207915, "patella", {0.0017, 0.0151, 0.0118}, 0.025, 0.025},
      {"vasmed_r", 1443.7, 0.0890137, 0.1164167, 0.5167920, "patella", {-0.0004, 0.0157, -0.0093}, 0.025, -0.015},
      {"semimem_r", 1162.7, 0.0636834, 0.3488744, 0.2633702, "tibia", {-0.0292, -0.0420, -0.0198}, -0.050, -0.020},
      {"bfsh_r", 631.6, 0.1038323, 0.0979017, 0.2151991, "tibia", {-0.0303, -0.0422, 0.0321}, -0.015, 0.025},
  };
  return specs;
}

// The insertion in the femur frame at the reference pose.
Vec insertionAtReference(const MuscleSpec& m) {
  if (std::string(m.insertionBody) == "patella")
    return {kPatellaOrigin_F.x + m.insertion.x, kPatellaOrigin_F.y + m.insertion.y, kPatellaOrigin_F.z + m.insertion.z};
  return m.insertion;
}

// Each origin's height: the muscle-tendon length at the reference pose is l_Ts + l_M0 cos(alpha_0), so the fibres
// (rigid tendon) are at their optimal length in extension. Over the 30 deg of flexion the vasti lengthen to 1.16 l_M0;
// the hamstrings shorten, biceps short head to 0.83 l_M0 and semimembranosus, whose fibres are short (64 mm), to 0.64
// (measured): all on the active force-length curve's useful part.
Vec originOf(const MuscleSpec& m) {
  const Vec p = insertionAtReference(m);
  const double length = m.tendonSlackLength + m.optimalFiberLength * std::cos(m.pennation);
  const double dx = m.originX - p.x, dz = m.originZ - p.z;
  return {m.originX, p.y + std::sqrt(length * length - dx * dx - dz * dz), m.originZ};
}

std::string text(const Vec& v) {
  std::ostringstream out;
  out.precision(10);
  out << v.x << " " << v.y << " " << v.z;
  return out.str();
}

std::string muscleXml(const MuscleSpec& m) {
  std::ostringstream out;
  out.precision(10);
  out << "<Millard2012EquilibriumMuscle name=\"" << m.name << "\"><GeometryPath name=\"geometrypath\"><PathPointSet><objects>"
      << "<PathPoint name=\"" << m.name << "_origin\"><socket_parent_frame>/bodyset/femur</socket_parent_frame><location>" << text(originOf(m))
      << "</location></PathPoint>"
      << "<PathPoint name=\"" << m.name << "_insertion\"><socket_parent_frame>/bodyset/" << m.insertionBody << "</socket_parent_frame><location>"
      << text(m.insertion) << "</location></PathPoint></objects></PathPointSet></GeometryPath>"
      << "<max_isometric_force>" << m.maxIsometricForce << "</max_isometric_force><optimal_fiber_length>" << m.optimalFiberLength
      << "</optimal_fiber_length><tendon_slack_length>" << m.tendonSlackLength << "</tendon_slack_length><pennation_angle_at_optimal>"
      << m.pennation << "</pennation_angle_at_optimal>"
      // Rigid tendon: no fibre-length state (at the <= 610 N here a compliant tendon would stretch 1-3 mm; the test is
      // about the knee's free coordinates, and a rigid tendon keeps the run to seconds).
      << "<ignore_tendon_compliance>true</ignore_tendon_compliance>"
      << "</Millard2012EquilibriumMuscle>\n";
  return out.str();
}

// The generated knee (coarse meshes: 3 mm, as the settle tests of tests/knee_mechanics and tests/tools use) with the
// muscles and seated gravity, as DIR/knee_with_muscles.osim beside the generated Geometry/. The patellar ligament keeps
// Table 3's zero reference strain: the vasti's activation floor (minimum_activation 0.01) and the shank's weight keep it
// taut from the initial settle on (tensions below), so S_x's patella block is never singular.
std::string kneeWithMuscles(const std::string& dir) {
  knee::KneeGeneratorOptions options;
  options.elementSize = 0.003;
  const auto generated = knee::generateKnee(dir, options);
  std::string model = test::readFileText(generated.modelFile);
  const std::size_t at = model.find("<objects>", model.find("<ForceSet name=\"forceset\">"));
  REQUIRE(at != std::string::npos);
  std::string muscles;
  for (const MuscleSpec& m : muscleSpecs()) muscles += muscleXml(m);
  model.insert(at + std::string("<objects>").size(), "\n" + muscles);
  const std::string noGravity = "<gravity>0 0 0</gravity>";
  const std::size_t g = model.find(noGravity);
  REQUIRE(g != std::string::npos);
  model.replace(g, noGravity.size(), "<gravity>-9.80665 0 0</gravity>");  // seated: the femur's anterior axis up
  const std::string file = dir + "/knee_with_muscles.osim";
  test::writeFile(file, model);
  return file;
}

// The prescribed flexion: held straight to 0.05 s, then 0 -> 30 deg -> 0 as 15 (1 - cos(2 pi (t - 0.05) / 0.4)) deg.
// Its peak acceleration, 15 deg (2 pi / 0.4 s)^2 = 65 rad/s^2, times the shank's 0.17 kg m^2 about the knee (3.7 kg at
// 0.18 m) is 11 N m, more than gravity's 6.5 N m: the hamstrings must start the flexion (the knee asks a flexor moment
// of ~4.5 N m at 0.05 s), the quadriceps must reverse it at its peak (an extensor moment of ~16 N m at 0.25 s), and
// the hamstrings must brake the extension at its end.
const double kStill = 0.05, kPeriod = 0.4, kAmplitude = 30 * kDeg;
double flexionOf(double t) {
  if (t <= kStill || t >= kStill + kPeriod) return 0;
  return 0.5 * kAmplitude * (1 - std::cos(2 * SimTK::Pi * (t - kStill) / kPeriod));
}

const char* const kSecondary[] = {"knee_add_r", "knee_rot_r", "knee_tx_r", "knee_ty_r", "knee_tz_r", "pf_flex_r", "pf_lift_r"};
// q_x: the tibia's translations and both patellar coordinates (the patella's travel along its groove stands for the
// thesis' superior translation; its lift is held by the patellofemoral contact).
const char* const kQx = "knee_tx_r knee_ty_r knee_tz_r pf_flex_r pf_lift_r";

struct KneeRun {
  io::StorageTable q, forces, actuation;
  std::string log, error;
};

// CMCTool from t = 0.03 s (its initial-state window covers [0, 0.03] s) to 0.45 s, knee_flex_r tracked (kp 100, kv 20:
// the thesis' gains), every secondary coordinate free, settled into equilibrium at the start; `zeroAcceleration` the q_x,
// planned with their equilibrium unless `planAtEquilibrium` is false.
KneeRun runKneeCMC(const std::string& tag, const std::string& zeroAcceleration, bool planAtEquilibrium = true) {
  test::loadMusclePlugins();
  for (const char* p : {"libkneesim_contact.so", "libkneesim_ligaments.so"}) test::pluginLoader().load(std::string(KNEESIM_PLUGIN_DIR) + "/" + p);
  const std::string dir = test::tempDirectory(tag);
  kneeWithMuscles(dir);
  std::string labels = "time\tknee_flex_r", rows;
  for (const char* c : kSecondary) labels += std::string("\t") + c;
  const int n = 101;  // 5 ms samples over [0, 0.5] s
  for (int i = 0; i < n; ++i) {
    std::ostringstream row;
    row.precision(12);
    row << 0.005 * i << "\t" << flexionOf(0.005 * i);
    for (std::size_t k = 0; k < std::size(kSecondary); ++k) row << "\t0";  // the free coordinates' start, then settled
    rows += row.str() + "\n";
  }
  test::writeFile(dir + "/q.sto", "q\nversion=1\nnRows=" + std::to_string(n) + "\nnColumns=9\ninDegrees=no\nendheader\n" + labels + "\n" + rows);
  test::writeFile(dir + "/tasks.xml", "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"30000\"><CMC_TaskSet name=\"t\"><objects>"
                                      "<CMC_Joint name=\"knee_flex_r\"><active>true false false</active><kp>100 1 1</kp><kv>20 1 1</kv></CMC_Joint>"
                                      "</objects></CMC_TaskSet></OpenSimDocument>\n");
  test::writeFile(dir + "/setup.xml", "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"30000\"><CMCTool name=\"run\">"
                                      "<model_file>knee_with_muscles.osim</model_file><results_directory>out</results_directory>"
                                      "<initial_time>0.03</initial_time><final_time>0.45</final_time>"
                                      "<desired_kinematics_file>q.sto</desired_kinematics_file><task_set_file>tasks.xml</task_set_file>"
                                      "<free_coordinates>knee_add_r knee_rot_r knee_t?_r pf_*_r</free_coordinates>"
                                      "<zero_acceleration_coordinates>" + zeroAcceleration + "</zero_acceleration_coordinates>"
                                      "<plan_zero_acceleration_coordinates_at_equilibrium>" + (planAtEquilibrium ? "true" : "false") +
                                      "</plan_zero_acceleration_coordinates_at_equilibrium>"
                                      "</CMCTool></OpenSimDocument>\n");
  ToolOptions options;
  options.quiet = true;
  options.log = [](const std::string&) {};
  KneeRun run;
  try {
    runToolSetup(dir + "/setup.xml", test::registry(), test::pluginLoader(), options);
  } catch (const std::exception& e) {
    run.error = e.what();
    return run;
  }
  run.log = test::readFileText(dir + "/out/run_log.txt");
  run.q = io::readStorage(dir + "/out/run_Kinematics_q.sto");  // rotations in degrees
  run.forces = io::readStorage(dir + "/out/run_forces.sto");
  run.actuation = io::readStorage(dir + "/out/run_Actuation_force.sto");
  return run;
}

double largest(const std::vector<double>& v) {
  double out = 0;
  for (double x : v) out = std::max(out, std::abs(x));
  return out;
}
std::vector<double> sum(const io::StorageTable& table, std::initializer_list<const char*> columns) {
  std::vector<double> out(table.rows.size(), 0.0);
  for (const char* c : columns) {
    const std::vector<double> v = table.column(c);
    for (std::size_t i = 0; i < v.size(); ++i) out[i] += v[i];
  }
  return out;
}
// The magnitude of a force output's x, y, z columns, per row.
std::vector<double> magnitude(const io::StorageTable& table, const std::string& force) {
  const auto x = table.column(force + "_x"), y = table.column(force + "_y"), z = table.column(force + "_z");
  std::vector<double> out;
  for (std::size_t i = 0; i < x.size(); ++i) out.push_back(std::sqrt(x[i] * x[i] + y[i] * y[i] + z[i] * z[i]));
  return out;
}
// The largest of v over the rows whose time is in [t0, t1].
double peakOver(const std::vector<double>& time, const std::vector<double>& v, double t0, double t1) {
  double out = -1e300;
  for (std::size_t i = 0; i < time.size(); ++i)
    if (time[i] >= t0 - 1e-9 && time[i] <= t1 + 1e-9) out = std::max(out, v[i]);
  return out;
}

// knee_flex_r minus the prescribed flexion per row [deg].
std::vector<double> flexionError(const KneeRun& run) {
  const std::vector<double> t = run.q.time(), flex = run.q.column("knee_flex_r");
  std::vector<double> error;
  for (std::size_t i = 0; i < t.size(); ++i) error.push_back(flex[i] - flexionOf(t[i]) / kDeg);
  return error;
}

}  // namespace

TEST_CASE("SixDofCMCTracksKneeFlexionWithQuadricepsAndHamstringsWhileTheTibiaAndPatellaMoveFreelyInContact") {
  const KneeRun run = runKneeCMC("cmc_knee_flexion", kQx);
  INFO(run.error);
  REQUIRE(run.error.empty());
  CHECK_THAT(run.log, Catch::Contains("windows: 42, failed: 0"));
  const std::vector<double> t = run.q.time(), flex = run.q.column("knee_flex_r");
  REQUIRE(t.size() == 43);  // a row per 10 ms window from 0.03 s, and the end
  const std::vector<double> error = flexionError(run);

  // Tracking. The thesis' gains are critically damped (kv^2 = 4 kp), so the error obeys e'' + kv e' + kp e = d, d the
  // windows' shortfall of the desired acceleration, with a non-negative impulse response of integral 1/kp: |e| never
  // exceeds max|d| / kp, and it follows d with a lag of ~2 / sqrt(kp) = 0.2 s. What makes d here is the plan of q_x:
  // the patella travels with the knee (pf_flex_r moves 30 deg for 30 deg of flexion) at the knee's 65 rad/s^2, and the
  // vasti insert on it. Planned unaccelerated (plan_zero_acceleration_coordinates_at_equilibrium false, as before), the
  // vasti's fibre velocity at t+T was off by ~0.65 rad/s x 40 mm = 0.026 m/s (0.03 of v_max l_M0, ~10 % of force on
  // the force-velocity slope): 1.03 deg RMS, 2.0 deg worst, the error drifting with the knee's acceleration (the same
  // knee with its tibiofemoral secondaries locked 0.83 / 1.59 deg; with the vasti straight onto the tibial tuberosity
  // instead, 0.23 / 0.48 deg; with max_contraction_velocity 100 l_M0/s, 0.13 / 0.24 deg). Planned with their
  // quasi-static equilibrium (tools/KneeCMCController.h) at q''_x = J q''_des with the tracked coordinate on its earlier
  // feedback plan: 0.41 deg RMS, 1.0 deg worst, the error now swinging with the free tibia's rotation instead of
  // drifting; since session 27 the tracked coordinate on OpenSim's predictor plan and q_x along its increments: 0.30 deg
  // RMS, 0.65 deg worst (OpenSim's plan with q_x still at J q''_des: 0.54 deg RMS). Bounds: the 0.5 deg RMS (its
  // judge on DM gait), and the worst measured plus 20 %; the unaccelerated plan fails both, and the session-24 plan the
  // second.
  INFO("flexion error RMS " << test::rootMeanSquare(error) << " deg, worst " << largest(error) << " deg");
  CHECK(test::rootMeanSquare(error) <= 0.5);
  CHECK(largest(error) <= 0.8);
  // Tracked, not merely held: the knee reached the prescribed 30 deg (within the worst error).
  CHECK(peakOver(t, flex, 0.2, 0.3) >= 30 - 0.8);

  // Free and bounded. Translations within 6 mm: the generated knee's own anterior drawer under 90 N at 30 deg is
  // 5.2 mm (models/generated_knee/README.md), and here the ligaments and contact carry the muscles' few hundred N.
  // Measured: tx -1.3 .. 3.3 mm, ty 0.8 .. 2.2 mm, tz -4.6 .. 0.5 mm.
  for (const char* c : {"knee_tx_r", "knee_ty_r", "knee_tz_r"}) {
    INFO(c << " largest " << largest(run.q.column(c)) << " m");
    CHECK(largest(run.q.column(c)) < 0.006);
  }
  // The tibia moved: the secondary coordinates are free, not held at their start (measured: rotation 4.8 -> 12.7 deg).
  const auto rotation = run.q.column("knee_rot_r");
  CHECK(*std::max_element(rotation.begin(), rotation.end()) - *std::min_element(rotation.begin(), rotation.end()) > 3);
  // Rotations within the knee's passive envelope: internal rotation with flexion is +9.2 deg over 0-40 deg of passive
  // flexion, varus-valgus laxity at 0 deg under +-10 N m 3.8 deg (README.md). Measured: rotation -2.4 .. 12.7 deg,
  // adduction -1.6 .. 1.8 deg.
  CHECK(largest(rotation) < 20);
  CHECK(largest(run.q.column("knee_add_r")) < 5);
  // The patella rides its groove: its lift stays within 1 mm of it (measured -0.14 mm), and its travel follows the
  // knee (measured -7.1 .. 22.9 deg for 0 .. 30 deg of flexion).
  CHECK(largest(run.q.column("pf_lift_r")) < 0.001);
  const auto patella = run.q.column("pf_flex_r");
  CHECK(peakOver(t, patella, 0.2, 0.3) - patella.front() > 15);
  // No dislocation: both joints stay in contact at every row (measured at least 362 N tibiofemoral and 40 N
  // patellofemoral), and the patellar ligament stays taut (measured at least 134 N over its three bundles), so the
  // vasti act on the tibia through it.
  const auto tf = magnitude(run.forces, "tf_contact.force"), pf = magnitude(run.forces, "pf_contact.force");
  const auto ligament = sum(run.forces, {"mPL.force", "cPL.force", "lPL.force"});
  INFO("least tibiofemoral contact " << *std::min_element(tf.begin(), tf.end()) << " N, patellofemoral "
                                      << *std::min_element(pf.begin(), pf.end()) << " N, patellar ligament "
                                      << *std::min_element(ligament.begin(), ligament.end()) << " N");
  CHECK(*std::min_element(tf.begin(), tf.end()) > 100);
  CHECK(*std::min_element(pf.begin(), pf.end()) > 10);
  CHECK(*std::min_element(ligament.begin(), ligament.end()) > 30);

  // The muscles' roles. Held straight against gravity (the rows before 0.05 s) the vasti carry the shank's 6.5 N m (measured
  // 261 N against 50 N of hamstrings, at their activation floor). Starting the flexion (0.05-0.12 s) the hamstrings
  // rise (measured to 370 N); reversing it at its peak (0.2-0.3 s) the vasti do (measured to 610 N, the hamstrings
  // below 130 N); braking the extension at its end (0.4-0.45 s) the hamstrings rise again (measured to 259 N).
  const std::vector<double> ta = run.actuation.time();
  const auto vasti = sum(run.actuation, {"vasint_r", "vaslat_r", "vasmed_r"});
  const auto hamstrings = sum(run.actuation, {"semimem_r", "bfsh_r"});
  const double vastiStill = peakOver(ta, vasti, 0.03, 0.045), hamstringsStill = peakOver(ta, hamstrings, 0.03, 0.045);
  INFO("vasti: still " << vastiStill << " N, reversing " << peakOver(ta, vasti, 0.2, 0.3) << " N; hamstrings: still " << hamstringsStill
                       << " N, starting " << peakOver(ta, hamstrings, 0.05, 0.12) << " N, reversing " << peakOver(ta, hamstrings, 0.2, 0.3)
                       << " N, braking " << peakOver(ta, hamstrings, 0.4, 0.45) << " N");
  CHECK(vastiStill > 2 * hamstringsStill);
  CHECK(peakOver(ta, hamstrings, 0.05, 0.12) > 3 * hamstringsStill);
  CHECK(peakOver(ta, vasti, 0.2, 0.3) > 1.5 * vastiStill);
  CHECK(peakOver(ta, vasti, 0.2, 0.3) > 3 * peakOver(ta, hamstrings, 0.2, 0.3));
  CHECK(peakOver(ta, hamstrings, 0.4, 0.45) > 2 * hamstringsStill);
}

TEST_CASE("WithoutThePatellaHeldAtZeroAccelerationTheQuadricepsCannotExtendTheKneeSoTheFirstWindowIsOutOfReach") {
  // The vasti pull the patella, which reaches the tibia only through the patellar ligament, a spring: a unit vasti
  // force changes the tibia's acceleration only once the patella has moved. Plain CMC (no q_x), or q_x the tibia's
  // translations alone, so leaves the knee no extensor: gravity flexes the straight knee, and the initial-state window
  // cannot hold it (measured: the reachable flexion accelerations start at +40 rad/s^2, from gravity, for a desired
  // 0.3). Holding the patella at zero acceleration (thesis Eq. 10-11) passes the vasti's force through the ligament's
  // stiffness to the tibia, as above.
  for (const char* qx : {"", "knee_tx_r knee_ty_r knee_tz_r"}) {
    const KneeRun run = runKneeCMC("cmc_knee_no_patella_qx", qx);
    INFO("q_x: '" << qx << "'");
    CHECK_THAT(run.error, Catch::Contains("coordinate knee_flex_r") && Catch::Contains("out of reach") && Catch::Contains("initial-state window"));
  }
}

TEST_CASE("PlannedUnacceleratedThePatellaTheVastiPullLagsTheKneesExtension") {
  // The same run with q_x planned unaccelerated (the plan before plan_zero_acceleration_coordinates_at_equilibrium):
  // the patella's plan misses its travel with the knee, the vasti's planned fibre velocity misses theirs, and the knee
  // lags: measured 1.03 deg RMS, 2.0 deg worst, the knee up to 2.0 deg more flexed than asked as it extends (session 27,
  // the tracked coordinate on OpenSim's plan: 1.00 deg RMS, 1.94 deg worst).
  const KneeRun run = runKneeCMC("cmc_knee_flexion_unaccelerated_plan", kQx, false);
  INFO(run.error);
  REQUIRE(run.error.empty());
  const std::vector<double> error = flexionError(run), t = run.q.time();
  INFO("flexion error RMS " << test::rootMeanSquare(error) << " deg, worst " << largest(error) << " deg, largest during the extension "
                            << peakOver(t, error, 0.3, 0.45) << " deg");
  CHECK(test::rootMeanSquare(error) > 0.8);
  CHECK(peakOver(t, error, 0.3, 0.45) > 1.5);
}
