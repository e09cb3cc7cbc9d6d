// The inverse-kinematics tool on a two-coordinate model whose markers are made from known coordinates:
// a body on a pin joint about ground's Z (coordinate q) and a second body on a slider along the first
// body's X (coordinate s). Marker m on the first body at p sits at R_z(q) p; on the second at R_z(q) (p + s x).
#include "TestSupport.h"
#include "framework/XmlComponentReader.h"
#include "io/StorageReader.h"
#include "tools/InverseKinematicsTool.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>

using namespace kneesim;
using Catch::Contains;

namespace {

constexpr double kQ0 = 0.1, kS0 = 0.05;  // the model's default values (rad, m)

std::string markerXml(const std::string& name, const std::string& body, const std::string& p) {
  return "<Marker name=\"" + name + "\"><socket_parent_frame>/bodyset/" + body + "</socket_parent_frame><location>" + p +
         "</location></Marker>";
}

std::string model(const std::string& markers, const std::string& sLocked = "false") {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<OpenSimDocument Version="40000"><Model name="arm">
<Ground name="ground"/>
<BodySet name="bodyset"><objects>
<Body name="a"><mass>1</mass><inertia>0.1 0.1 0.1 0 0 0</inertia></Body>
<Body name="c"><mass>1</mass><inertia>0.1 0.1 0.1 0 0 0</inertia></Body>
</objects></BodySet>
<JointSet name="jointset"><objects>
<PinJoint name="pin"><socket_parent_frame>/ground</socket_parent_frame><socket_child_frame>/bodyset/a</socket_child_frame>
<coordinates><Coordinate name="q"><default_value>)" + std::to_string(kQ0) + R"(</default_value></Coordinate></coordinates></PinJoint>
<SliderJoint name="slide"><socket_parent_frame>/bodyset/a</socket_parent_frame><socket_child_frame>/bodyset/c</socket_child_frame>
<coordinates><Coordinate name="s"><default_value>)" + std::to_string(kS0) + "</default_value><locked>" + sLocked + R"(</locked></Coordinate></coordinates></SliderJoint>
</objects></JointSet>
<MarkerSet name="markerset"><objects>)" + markers + R"(</objects></MarkerSet>
</Model></OpenSimDocument>
)";
}

const std::string kMarkers = markerXml("m1", "a", "1 0 0") + markerXml("m2", "a", "0 0.5 0") + markerXml("m3", "c", "0 0.3 0.2") +
                             markerXml("m4", "c", "0.4 0 0");

// The coordinates that made frame k (100 Hz).
double trueQ(int k) { return 0.2 + 0.3 * std::sin(0.2 * k); }
double trueS(int k) { return 0.1 + 0.01 * k; }

SimTK::Vec3 markerAt(const SimTK::Vec3& p, bool onC, double q, double s) {
  const SimTK::Vec3 local = onC ? p + SimTK::Vec3(s, 0, 0) : p;
  return SimTK::Rotation(q, SimTK::ZAxis) * local;
}

// A .trc in millimetres of `frames` frames; `blank` (frame, marker) cells are left empty.
std::string trc(int frames, std::pair<int, int> blank = {-1, -1}) {
  const std::vector<std::pair<SimTK::Vec3, bool>> markers{
      {{1, 0, 0}, false}, {{0, 0.5, 0}, false}, {{0, 0.3, 0.2}, true}, {{0.4, 0, 0}, true}};
  std::ostringstream out;
  out << "PathFileType\t4\t(X/Y/Z)\tarm.trc\nDataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n"
      << "100\t100\t" << frames << "\t4\tmm\t100\t1\t" << frames << "\nFrame#\tTime\tm1\t\t\tm2\t\t\tm3\t\t\tm4\t\t\t\n"
      << "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\tX3\tY3\tZ3\tX4\tY4\tZ4\n\n";
  out.precision(12);
  for (int k = 0; k < frames; ++k) {
    out << k + 1 << "\t" << 0.01 * k;
    for (std::size_t m = 0; m < markers.size(); ++m) {
      const SimTK::Vec3 p = 1000 * markerAt(markers[m].first, markers[m].second, trueQ(k), trueS(k));
      if (blank == std::make_pair(k, static_cast<int>(m))) out << "\t\t\t";
      else out << "\t" << p[0] << "\t" << p[1] << "\t" << p[2];
    }
    out << "\n";
  }
  return out.str();
}

std::string markerTasks() {
  std::string t;
  for (const char* m : {"m1", "m2", "m3", "m4"}) t += std::string("<IKMarkerTask name=\"") + m + "\"><apply>true</apply><weight>1</weight></IKMarkerTask>\n";
  return t;
}

std::string setup(const std::string& tasks, const std::string& extra = "") {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<OpenSimDocument Version="30000"><InverseKinematicsTool name="arm">
<model_file>arm.osim</model_file>
<constraint_weight>Infinity</constraint_weight>
<accuracy>1e-8</accuracy>
<IKTaskSet name="tasks"><objects>
)" + tasks + R"(</objects><groups/></IKTaskSet>
<marker_file>arm.trc</marker_file>
<output_motion_file>arm_ik.mot</output_motion_file>
)" + extra + R"(
</InverseKinematicsTool></OpenSimDocument>
)";
}

struct Case {
  std::string dir;
  InverseKinematicsResult result;
  io::StorageTable motion, errors;
};

Case runCase(const std::string& modelXml, const std::string& trcText, const std::string& setupXml,
             const std::vector<std::pair<std::string, std::string>>& extraFiles = {}) {
  Case c;
  c.dir = test::tempDirectory("ik");
  test::writeFile(c.dir + "/arm.osim", modelXml);
  test::writeFile(c.dir + "/arm.trc", trcText);
  test::writeFile(c.dir + "/setup.xml", setupXml);
  for (const auto& [name, text] : extraFiles) test::writeFile(c.dir + "/" + name, text);
  ReadResult read = XmlComponentReader(test::registry()).readFile(c.dir + "/setup.xml", "InverseKinematicsTool");
  REQUIRE_FALSE(read.diagnostics.hasErrors());
  ToolOptions options;
  options.quiet = true;
  options.resultsDirectoryOverride = c.dir + "/out";
  c.result = static_cast<InverseKinematicsTool&>(*read.root).solve(test::registry(), test::pluginLoader(), options);
  c.motion = io::readStorage(c.result.motionFile);
  c.errors = io::readStorage(c.result.errorsFile);
  return c;
}

}  // namespace

TEST_CASE("InverseKinematicsRecoversTheCoordinatesThatMadeTheMarkers") {
  const Case c = runCase(model(kMarkers), trc(11), setup(markerTasks()));
  REQUIRE(c.motion.rowCount() == 11);
  CHECK(c.motion.inDegrees);
  CHECK(c.motion.labels == std::vector<std::string>{"time", "q", "s"});
  CHECK(c.result.motionFile == c.dir + "/out/arm_ik.mot");
  for (int k = 0; k < 11; ++k) {
    CHECK(c.motion.rows[k][1] == Approx(trueQ(k) * 180 / SimTK::Pi).margin(1e-5));  // degrees
    CHECK(c.motion.rows[k][2] == Approx(trueS(k)).margin(1e-7));                     // metres, not converted
    CHECK(c.errors.rows[k][c.errors.columnIndex("marker_error_RMS")] < 1e-6);
  }
  CHECK(c.errors.labels == std::vector<std::string>{"time", "total_squared_error", "marker_error_RMS", "marker_error_max"});
}

TEST_CASE("AMarkerWithoutDataInAFrameSitsThatFrameOutAndTheFrameIsSolvedWithTheRest") {
  const Case c = runCase(model(kMarkers), trc(6, {3, 2}), setup(markerTasks()));  // frame 3 has no m3
  REQUIRE(c.motion.rowCount() == 6);
  CHECK(c.motion.rows[3][1] == Approx(trueQ(3) * 180 / SimTK::Pi).margin(1e-5));
  CHECK(c.motion.rows[3][2] == Approx(trueS(3)).margin(1e-7));
  // Three markers seen: total squared error stays ~0 and counts no error for the missing one.
  CHECK(c.errors.rows[3][c.errors.columnIndex("total_squared_error")] < 1e-10);
}

TEST_CASE("ALockedCoordinateStaysAtItsDefaultWhileTheOthersFitTheMarkers") {
  SECTION("locked in the model") {
    const Case c = runCase(model(kMarkers, "true"), trc(4), setup(markerTasks()));
    for (const auto& row : c.motion.rows) CHECK(row[2] == Approx(kS0).margin(1e-12));
    CHECK(c.errors.rows[3][c.errors.columnIndex("marker_error_RMS")] > 1e-3);  // s really moved in the data (0.13 m)
  }
  SECTION("locked by the setup's locked_coordinates") {
    const Case c = runCase(model(kMarkers), trc(4), setup(markerTasks(), "<locked_coordinates>s</locked_coordinates>"));
    for (const auto& row : c.motion.rows) CHECK(row[2] == Approx(kS0).margin(1e-12));
    // q still follows the data: s held 0.05 m short of frame 0's 0.1 m turns it by about half a degree
    // (measured 0.55 deg), against the 11.5 deg it has.
    CHECK(c.motion.rows[0][1] == Approx(trueQ(0) * 180 / SimTK::Pi).margin(1.0));
    CHECK(c.errors.rows[0][c.errors.columnIndex("marker_error_RMS")] > 1e-3);
  }
}

TEST_CASE("ACoordinateTaskHoldsItsCoordinateAtItsValueAgainstTheMarkers") {
  // A heavy task on q at 0.7 rad against the markers, which say 0.2 rad at frame 0.
  const std::string task = "<IKCoordinateTask name=\"q\"><apply>true</apply><weight>1e6</weight><value_type>manual_value</value_type><value>0.7</value></IKCoordinateTask>";
  const Case c = runCase(model(kMarkers), trc(2), setup(markerTasks() + task));
  CHECK(c.motion.rows[0][1] == Approx(0.7 * 180 / SimTK::Pi).margin(0.01));
}

TEST_CASE("ACoordinateTaskFromFileFollowsTheFilesDegreesInterpolatedInTime") {
  // q from the file: 30 deg at t = 0 and 40 deg at t = 0.02 s, so 35 deg at the frame t = 0.01 s; the heavy task
  // outweighs the markers, which say ~11.5-17 deg.
  const std::string mot = "Coordinates\nversion=1\nnRows=2\nnColumns=2\ninDegrees=yes\nendheader\ntime\tq\n0\t30\n0.02\t40\n";
  const std::string task =
      "<IKCoordinateTask name=\"q\"><apply>true</apply><weight>1e6</weight><value_type>from_file</value_type></IKCoordinateTask>";
  const Case c = runCase(model(kMarkers), trc(3), setup(markerTasks() + task, "<coordinate_file>q.mot</coordinate_file>"), {{"q.mot", mot}});
  CHECK(c.motion.rows[0][1] == Approx(30).margin(0.01));
  CHECK(c.motion.rows[1][1] == Approx(35).margin(0.01));
  CHECK(c.motion.rows[2][1] == Approx(40).margin(0.01));
}

TEST_CASE("MarkersFromAMarkerSetFileInOpenSim3LayoutAreTracked") {
  const std::string markerSet = R"(<?xml version="1.0" encoding="UTF-8"?>
<MarkerSet><objects>
<Marker name="m1"><body> a </body><location>1 0 0</location><fixed>false</fixed></Marker>
<Marker name="m2"><body>a</body><location>0 0.5 0</location></Marker>
<Marker name="m3"><body>c</body><location>0 0.3 0.2</location></Marker>
<Marker name="m4"><socket_parent_frame>/bodyset/c</socket_parent_frame><location>0.4 0 0</location></Marker>
</objects></MarkerSet>
)";
  // The model's own m1 is in the wrong place: the file's replaces it.
  const Case c = runCase(model(markerXml("m1", "c", "9 9 9")), trc(3), setup(markerTasks(), "<marker_set_file>markers.xml</marker_set_file>"),
                         {{"markers.xml", markerSet}});
  for (int k = 0; k < 3; ++k) CHECK(c.motion.rows[k][2] == Approx(trueS(k)).margin(1e-7));
}

TEST_CASE("ReportedMarkerLocationsAreTheModelsMarkersAtTheSolvedPoses") {
  const Case c = runCase(model(kMarkers), trc(3), setup(markerTasks(), "<report_marker_locations>true</report_marker_locations>"));
  const io::StorageTable locations = io::readStorage(c.result.markerLocationsFile);
  REQUIRE(locations.rowCount() == 3);
  // m1 = R_z(q) (1, 0, 0): (cos q, sin q, 0) at the data's q.
  CHECK(locations.rows[2][locations.columnIndex("m1_tx")] == Approx(std::cos(trueQ(2))).margin(1e-7));
  CHECK(locations.rows[2][locations.columnIndex("m1_ty")] == Approx(std::sin(trueQ(2))).margin(1e-7));
  CHECK(locations.columnIndex("m4_tz") > 0);
}

TEST_CASE("TimeRangeSelectsTheFramesSolved") {
  const Case c = runCase(model(kMarkers), trc(11), setup(markerTasks(), "<time_range> 0.02 0.05</time_range>"));
  REQUIRE(c.motion.rowCount() == 4);
  CHECK(c.motion.rows.front()[0] == Approx(0.02));
  CHECK(c.motion.rows.back()[0] == Approx(0.05));
}

TEST_CASE("ATaskMarkerTheModelOrTheTrcLacksIsAnErrorAtTheTasksLine") {
  const std::string dir = test::tempDirectory("ik_bad");
  test::writeFile(dir + "/arm.osim", model(kMarkers));
  test::writeFile(dir + "/arm.trc", trc(3));
  test::writeFile(dir + "/setup.xml", setup(markerTasks() + "<IKMarkerTask name=\"m9\"><apply>true</apply></IKMarkerTask>\n"));
  ReadResult read = XmlComponentReader(test::registry()).readFile(dir + "/setup.xml", "InverseKinematicsTool");
  ToolOptions options;
  options.quiet = true;
  options.resultsDirectoryOverride = dir + "/out";
  auto& tool = static_cast<InverseKinematicsTool&>(*read.root);
  CHECK_THROWS_WITH(tool.solve(test::registry(), test::pluginLoader(), options),
                    Contains("setup.xml:11") && Contains("marker task 'm9'") && Contains("model arm has no such marker") &&
                        Contains("arm.trc has no such marker"));
  // apply=false: the task is not used, and the run goes through.
  test::writeFile(dir + "/setup.xml", setup(markerTasks() + "<IKMarkerTask name=\"m9\"><apply>false</apply></IKMarkerTask>\n"));
  ReadResult again = XmlComponentReader(test::registry()).readFile(dir + "/setup.xml", "InverseKinematicsTool");
  CHECK_NOTHROW(static_cast<InverseKinematicsTool&>(*again.root).solve(test::registry(), test::pluginLoader(), options));
}
