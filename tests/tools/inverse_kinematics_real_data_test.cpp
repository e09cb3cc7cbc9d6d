// The inverse-kinematics tool on the real models and trials of ../shared/data, against the kinematics their
// authors computed with OpenSim (gait2354) and JAM (lenhart2015), and on DM's gait trial (no reference).
#include "TestSupport.h"
#include "framework/XmlComponentReader.h"
#include "io/StorageReader.h"
#include "io/TrcReader.h"
#include "tools/InverseKinematicsSolver.h"
#include "tools/InverseKinematicsTool.h"
#include "tools/MarkerSetFile.h"
#include "tools/ModelLoading.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>
#include <map>
#include <sstream>

using namespace kneesim;

namespace {

// Forces play no part in IK; the models load whole (muscles included) except the ligament and contact plugins,
// which are not in the tests' registry.
const std::set<std::string> kForcesLeftOut = {"Blankevoort1991Ligament", "Smith2018ArticularContactForce", "Smith2018ContactMesh"};

ToolOptions quietOptions(const std::string& dir) {
  test::loadMusclePlugins();  // the models load whole, muscles included
  ToolOptions o;
  o.quiet = true;
  o.resultsDirectoryOverride = dir;
  o.extraSkipTypes.assign(kForcesLeftOut.begin(), kForcesLeftOut.end());
  return o;
}

std::unique_ptr<InverseKinematicsTool> readSetup(const std::string& file) {
  test::loadMusclePlugins();
  ReadResult read = XmlComponentReader(test::registry()).readFile(file, "InverseKinematicsTool");
  REQUIRE_FALSE(read.diagnostics.hasErrors());
  return std::unique_ptr<InverseKinematicsTool>(static_cast<InverseKinematicsTool*>(read.root.release()));
}

// RMS over the rows of the difference of one column of two motions with the same times.
double rmsDifference(const io::StorageTable& a, const io::StorageTable& b, const std::string& label) {
  const int ia = a.columnIndex(label), ib = b.columnIndex(label);
  REQUIRE(ia > 0);
  REQUIRE(ib > 0);
  double sum = 0;
  for (std::size_t r = 0; r < a.rowCount(); ++r) sum += std::pow(a.rows[r][ia] - b.rows[r][ib], 2);
  return std::sqrt(sum / static_cast<double>(a.rowCount()));
}

double columnMean(const io::StorageTable& t, const std::string& label) {
  const auto column = t.column(label);
  double sum = 0;
  for (double v : column) sum += v;
  return sum / static_cast<double>(column.size());
}

// The mean over frames of the marker RMS error of `motion`'s poses (a .mot in degrees), the marker errors
// evaluated as the tool evaluates its own: over the setup's tasks with apply and weight > 0.
double meanMarkerRmsAtPoses(const InverseKinematicsTool& tool, const io::StorageTable& motion) {
  ModelLoadOptions load;
  load.skipTypes = kForcesLeftOut;
  LoadedModel loaded = loadModel(tool.resolve(tool.modelFile()), test::registry(), load);
  Model& model = *loaded.model;
  model.build();
  const io::TrcTable trc = io::readTrc(tool.resolve(tool.markerFile()));
  REQUIRE(trc.units == "mm");
  std::vector<const Marker*> markers;
  std::vector<int> columns;
  for (const auto& task : tool.ikTaskSet.get()->objects)
    if (dynamic_cast<const IKMarkerTask*>(task.get()) && task->apply() && task->weight() > 0)
      for (const auto& m : model.markerSet.get()->objects)
        if (m->name() == task->name()) {
          markers.push_back(m.get());
          columns.push_back(trc.markerIndex(task->name()));
        }
  SimTK::State s = model.initialState();
  double sum = 0;
  for (const auto& row : motion.rows) {
    std::size_t frame = 0;  // the nearest (the .trc's times are rounded: 0.417 for 0.41666667)
    for (std::size_t f = 1; f < trc.frameCount(); ++f)
      if (std::abs(trc.times[f] - row[0]) < std::abs(trc.times[frame] - row[0])) frame = f;
    for (Coordinate* c : model.coordinates()) {
      const int col = motion.columnIndex(c->name());
      if (col < 0) continue;
      model.setCoordinateValue(s, *c, c->motionType() == Coordinate::MotionType::Rotational ? row[col] * SimTK::Pi / 180 : row[col]);
    }
    model.system().realize(s, SimTK::Stage::Position);
    std::vector<SimTK::Vec3> observed;
    for (int col : columns) {
      const io::Vec3& p = trc.positions[col][frame];
      const bool seen = std::isfinite(p[0]) && !(p[0] == 0 && p[1] == 0 && p[2] == 0);  // the tool's policy
      observed.push_back(seen ? SimTK::Vec3(p[0], p[1], p[2]) / 1000 : SimTK::Vec3(SimTK::NaN));
    }
    sum += markerErrors(model, s, markers, observed).rms;
  }
  return sum / static_cast<double>(motion.rowCount());
}

}  // namespace

namespace {

struct Comparison {
  double worstAngle = 0, worstTranslation = 0;  // deg, m: the largest RMS difference over the coordinates
  std::string worstAngleName;
  std::ostringstream table;
};

// Every coordinate of OpenSim's motion against ours: RMS differences over the rows (same times).
Comparison compareMotions(const io::StorageTable& ours, const io::StorageTable& opensim) {
  Comparison c;
  REQUIRE(ours.rowCount() == opensim.rowCount());
  for (std::size_t r = 0; r < ours.rowCount(); ++r) REQUIRE(ours.rows[r][0] == Approx(opensim.rows[r][0]).margin(1e-6));
  for (std::size_t j = 1; j < opensim.labels.size(); ++j) {
    const std::string& label = opensim.labels[j];
    const double d = rmsDifference(ours, opensim, label);
    const bool translation = label == "pelvis_tx" || label == "pelvis_ty" || label == "pelvis_tz";
    c.table << " " << label << " " << (translation ? 1000 * d : d) << (translation ? "mm" : "");
    if (translation) c.worstTranslation = std::max(c.worstTranslation, d);
    else if (d > c.worstAngle) {
      c.worstAngle = d;
      c.worstAngleName = label;
    }
  }
  return c;
}

}  // namespace

// OpenSim's subject01_walk1_ik.mot holds subtalar_angle_r at 5.173 deg and subtalar_angle_l at 14.949 deg in every
// row, where the setup's tasks (value_type default_value, weight 1000) ask for the model's default_value, which
// subject01_simbody.osim gives as 0: OpenSim ran with another model's defaults. So the unmodified setup reproduces
// OpenSim except where those 5 and 15 degrees move the feet: the right side and trunk to 0.5-2.7 deg, the left leg
// by up to 8 deg (measured, 2026-12). The second case gives the subtalar tasks OpenSim's values and checks the
// issue's tolerances on every coordinate.
TEST_CASE("Gait2354IKOfSubject01Walk1ReproducesOpenSimsMotion") {
  const std::string setupFile = test::realData("gait2354/pipeline/subject01_Setup_IK.xml");
  const std::string referenceFile = test::realData("gait2354/pipeline/subject01_walk1_ik.mot");
  if (setupFile.empty() || referenceFile.empty()) return;
  const io::StorageTable opensim = io::readStorage(referenceFile);
  const auto tool = readSetup(setupFile);

  SECTION("the setup as OpenSim wrote it, through kneesim run's path with only the results folder moved") {
    const std::string dir = test::tempDirectory("ik_gait2354");
    runToolSetup(setupFile, test::registry(), test::pluginLoader(), quietOptions(dir));
    const io::StorageTable ours = io::readStorage(dir + "/subject01_walk1_ik.mot");
    REQUIRE(ours.inDegrees);
    const Comparison c = compareMotions(ours, opensim);
    std::cout << "gait2354 subject01 IK, setup unmodified, RMS difference to OpenSim (deg):" << c.table.str() << std::endl;
    CHECK(c.worstTranslation <= 0.002);  // m
    for (const std::string label : {"pelvis_tilt", "pelvis_rotation", "lumbar_extension", "lumbar_rotation", "mtp_angle_r", "mtp_angle_l"})
      CHECK(rmsDifference(ours, opensim, label) <= 0.6);  // deg: the trunk and pelvis, barely moved by the feet
    // Marker fit: no worse than OpenSim's poses by more than 10 %, both evaluated by KneeSim's marker errors.
    const double oursRms = columnMean(io::readStorage(dir + "/subject01_ik_marker_errors.sto"), "marker_error_RMS");
    const double opensimRms = meanMarkerRmsAtPoses(*tool, opensim);
    std::cout << "gait2354 subject01 IK: mean marker RMS " << 1000 * oursRms << " mm (OpenSim's poses: " << 1000 * opensimRms << " mm)"
              << std::endl;
    CHECK(oursRms <= 1.1 * opensimRms);
  }

  SECTION("the subtalar tasks at OpenSim's values: every coordinate within the issue's tolerances") {
    for (const auto& task : tool->ikTaskSet.get()->objects)
      if (auto* ct = dynamic_cast<IKCoordinateTask*>(task.get()); ct && ct->name().rfind("subtalar_angle_", 0) == 0) {
        ct->valueType.set(IKValueType::ManualValue);
        ct->value.set(opensim.rows[0][opensim.columnIndex(ct->name())] * SimTK::Pi / 180);
      }
    const std::string dir = test::tempDirectory("ik_gait2354_subtalar");
    const InverseKinematicsResult result = tool->solve(test::registry(), test::pluginLoader(), quietOptions(dir));
    const io::StorageTable ours = io::readStorage(result.motionFile);
    const Comparison c = compareMotions(ours, opensim);
    std::cout << "gait2354 subject01 IK, subtalar at OpenSim's values, RMS difference to OpenSim (deg):" << c.table.str()
              << "; mean marker RMS " << 1000 * result.meanRms << " mm" << std::endl;
    INFO("worst: " << c.worstAngleName);
    CHECK(c.worstAngle <= 0.5);          // deg (the tolerance)
    CHECK(c.worstTranslation <= 0.002);  // m (the tolerance)
    const double opensimRms = meanMarkerRmsAtPoses(*tool, opensim);
    CHECK(result.meanRms <= 1.1 * opensimRms);
  }
}

TEST_CASE("Lenhart2015IKOfOverground17StaysNearJamsMotionWithTheSecondaryCoordinatesHeld") {
  const std::string referenceFile = test::realData("lenhart2015/motion_data/overground_17_ik.mot");
  if (referenceFile.empty() || test::realData("lenhart2015/motion_data/overground_17.trc").empty()) return;
  auto tool = readSetup(std::string(KNEESIM_SOURCE_DIR) + "/examples/lenhart2015_ik/overground_17_Setup_IK.xml");
  tool->timeRange.set({0.5, 0.6});  // 21 frames of 473 (200 Hz): the whole trial is the example's
  const std::string dir = test::tempDirectory("ik_lenhart");
  const InverseKinematicsResult result = tool->solve(test::registry(), test::pluginLoader(), quietOptions(dir));
  const io::StorageTable ours = io::readStorage(result.motionFile);
  io::StorageTable jam = io::readStorage(referenceFile);
  // JAM's rows at our times.
  io::StorageTable jamAtOurs = jam;
  jamAtOurs.rows.clear();
  for (const auto& row : ours.rows)
    for (const auto& j : jam.rows)
      if (std::abs(j[0] - row[0]) < 1e-6) jamAtOurs.rows.push_back(j);
  REQUIRE(jamAtOurs.rowCount() == ours.rowCount());
  std::ostringstream figures;
  // JAM moves the knee's secondary coordinates with flexion; KneeSim holds them at their defaults (see the setup),
  // so the right shank sits a little differently on its markers: the right ankle differs most (2.0 deg measured,
  // 2026-12), the right hip and knee by under 1 deg (0.87, 0.47), and through the pelvis the rest by under 0.25 deg.
  // The bounds are those figures rounded up, so the test fails when the solve changes, not when it is as measured.
  // knee_flex_l and ankle_flex_l are Coupled coordinates (every axis a spline): in radians in both files.
  const std::vector<std::pair<std::string, double>> bounds{
      {"pelvis_tilt", 0.5}, {"pelvis_list", 0.5}, {"pelvis_rot", 0.5}, {"hip_flex_r", 1.0}, {"hip_add_r", 1.0}, {"hip_rot_r", 1.0},
      {"knee_flex_r", 1.0}, {"ankle_flex_r", 3.0}, {"hip_flex_l", 0.5}, {"hip_add_l", 0.5}, {"hip_rot_l", 0.5},
      {"knee_flex_l", 0.5}, {"ankle_flex_l", 0.5}};
  for (const auto& [label, bound] : bounds) {
    const bool coupled = label == "knee_flex_l" || label == "ankle_flex_l";
    const double d = rmsDifference(ours, jamAtOurs, label) * (coupled ? 180 / SimTK::Pi : 1.0);
    figures << " " << label << " " << d;
    INFO(label << ": RMS difference " << d << " deg");
    CHECK(d <= bound);
  }
  for (const std::string label : {"pelvis_tx", "pelvis_ty", "pelvis_tz"}) {
    const double d = rmsDifference(ours, jamAtOurs, label);
    figures << " " << label << " " << 1000 * d << "mm";
    CHECK(d <= 0.002);  // m: measured under 0.7 mm
  }
  std::cout << "lenhart2015 overground_17 IK, RMS difference to JAM (deg):" << figures.str() << "; mean marker RMS "
            << 1000 * result.meanRms << " mm" << std::endl;
  CHECK(result.meanRms < 0.02);  // m: skin markers on a well-scaled model fit within ~1-2 cm
}

TEST_CASE("DmOg1IKWritesDesiredKinematicsWithTheKneesSecondaryCoordinatesHeld") {
  if (test::realData("tka-grand-challenge-DM/DM.osim").empty() ||
      test::realData("tka-grand-challenge-DM/experimental_data/motion_analysis/DM_ngait_og1_new.trc").empty())
    return;
  auto tool = readSetup(std::string(KNEESIM_SOURCE_DIR) + "/examples/dm_ik/DM_og1_Setup_IK.xml");
  tool->timeRange.set({1.5, 1.6});  // 13 frames of 381 (120 Hz)
  const std::string dir = test::tempDirectory("ik_dm");
  const InverseKinematicsResult result = tool->solve(test::registry(), test::pluginLoader(), quietOptions(dir));
  const io::StorageTable ours = io::readStorage(result.motionFile);
  REQUIRE(ours.rowCount() == 13);
  // The secondary coordinates at DM.osim's defaults in every row.
  LoadedModel dm = loadModel(tool->resolve(tool->modelFile()), test::registry(), {kForcesLeftOut});
  dm.model->build();  // motion types are known once the joints are built
  for (const std::string name : {"knee_add_r", "knee_tx_r", "pf_flex_r"}) {
    const Coordinate* c = dm.model->findCoordinate(name);
    const double expected = c->motionType() == Coordinate::MotionType::Rotational ? c->defaultValue() * 180 / SimTK::Pi : c->defaultValue();
    for (double v : ours.column(name)) CHECK(v == Approx(expected).margin(1e-9));
  }
  std::cout << "DM og1 IK: mean marker RMS " << 1000 * result.meanRms << " mm, largest marker error " << 1000 * result.worstMax << " mm"
            << std::endl;
  // m: plausible for skin markers. Measured 19.6 mm; DM.osim's R_Thigh_Lateral sits ~75 mm from its data in every
  // frame (the model's markers are not registered to this trial), ~11 mm of the RMS by itself.
  CHECK(result.meanRms < 0.025);
}

TEST_CASE("DmMarkersXmlInOpenSim3LayoutLoadsIntoDm") {
  const std::string markers = test::realData("tka-grand-challenge-DM/DM_markers.xml");
  const std::string model = test::realData("tka-grand-challenge-DM/DM.osim");
  if (markers.empty() || model.empty()) return;
  test::loadMusclePlugins();
  LoadedModel dm = loadModel(model, test::registry(), {kForcesLeftOut});
  const std::size_t before = dm.model->markerSet.get()->objects.size();
  CHECK(addMarkerSetFile(*dm.model, markers) == 72);
  // 7 names are in both (Sacral, Sternum, ...): the file's replace DM.osim's; the other 65 are added.
  CHECK(dm.model->markerSet.get()->objects.size() == before + 72 - 7);
  dm.model->build();
  for (const auto& m : dm.model->markerSet.get()->objects) CHECK(m->parentFrame.isConnected());
}

