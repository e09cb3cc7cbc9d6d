// The bad-input catalogue: files and commands a hostile but realistic user gives kneesim. Each row must end in
// the expected exit status, never a crash, and a message that names the file (and the line where there is one)
// and says what to do. The rows are grouped by what is wrong; each group is one test.
#include "BadInputCase.h"

#include "TestSupport.h"
#include "io/StorageReader.h"
#include "io/TrcReader.h"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using namespace kneesim;
using test::BadInputCase;
using test::forwardSetup;
using test::oneBodyModel;

namespace {

// A ForceSet of one Millard2012EquilibriumMuscle "mu" from ground to body "b", with `extra` properties (one line).
std::string millardMuscle(const std::string& extra) {
  return "<ForceSet name=\"forceset\"><objects><Millard2012EquilibriumMuscle name=\"mu\"><GeometryPath><PathPointSet><objects>"
         "<PathPoint name=\"p0\"><socket_parent_frame>/ground</socket_parent_frame><location>0 0.3 0</location></PathPoint>"
         "<PathPoint name=\"p1\"><socket_parent_frame>/bodyset/b</socket_parent_frame><location>0 0 0</location></PathPoint>"
         "</objects></PathPointSet></GeometryPath>" + extra + "</Millard2012EquilibriumMuscle></objects></ForceSet>";
}

const std::string kKneesim = KNEESIM_BINARY;

void checkAll(const std::vector<BadInputCase>& cases) {
  for (const auto& c : cases) test::checkBadInput(c, kKneesim);
}

// An OpenSim 3.x model (converted on read): ground and body "b"; `jointXml` is the inside of b's <Joint>, from line 5.
std::string opensim3Model(const std::string& jointXml) {
  return "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"30000\"><Model name=\"m\"><BodySet><objects>\n"
         "<Body name=\"ground\"><mass>0</mass><Joint/></Body>\n"
         "<Body name=\"b\"><mass>1</mass><inertia_xx>0.1</inertia_xx><inertia_yy>0.1</inertia_yy><inertia_zz>0.1</inertia_zz><Joint>\n" +
         jointXml + "\n</Joint></Body></objects></BodySet></Model></OpenSimDocument>\n";
}

const std::string kPin3 = "<CoordinateSet><objects><Coordinate name=\"q\"/></objects></CoordinateSet></PinJoint>";

// Model files: line 6 holds the body's properties, line 12 the first extra set (see oneBodyModel).
std::vector<BadInputCase> modelCases() {
  const std::string inspect = "inspect model.osim";
  return {
      {"an empty model file", {{"model.osim", ""}}, inspect, 1, {"model.osim"}},
      {"a model file with only an XML declaration", {{"model.osim", "<?xml version=\"1.0\"?>\n"}}, inspect, 1, {"model.osim", "no root element"}},
      {"a declaration and a comment, no element", {{"model.osim", "<?xml version=\"1.0\"?>\n<!-- nothing -->\n"}}, inspect, 1,
       {"model.osim", "no root element"}},
      {"malformed XML (an unclosed tag)", {{"model.osim", "<OpenSimDocument><Model name=\"m\">\n<Ground name=\"ground\">\n</Model>"}}, inspect, 1,
       {"model.osim:", "malformed XML"}},
      {"a model path that is a directory", {{"model.osim/keep", ""}}, inspect, 1, {"model.osim", "is a directory"}, {"malformed XML"}},
      {"a model file that does not exist", {}, "inspect missing.osim", 1, {"missing.osim"}},
      {"an unknown component type", {{"model.osim", oneBodyModel("<mass>1</mass>", "<ForceSet name=\"forceset\"><objects><Spring2000 name=\"s\"/></objects></ForceSet>")}},
       inspect, 1, {"model.osim:12", "Spring2000"}},
      {"an unknown property", {{"model.osim", oneBodyModel("<mass>1</mass><masss>2</masss>")}}, inspect, 1, {"model.osim:6", "masss"}},
      {"a mass that is a word", {{"model.osim", oneBodyModel("<mass>heavy</mass>")}}, inspect, 1, {"model.osim:6", "heavy"}, {"missing required"}},
      {"a mass of two numbers", {{"model.osim", oneBodyModel("<mass>1 2</mass>")}}, inspect, 1, {"model.osim:6", "mass"}, {"missing required"}},
      {"a mass of NaN", {{"model.osim", oneBodyModel("<mass>nan</mass>")}}, inspect, 1, {"model.osim:6", "mass"}, {"missing required"}},
      {"an infinite mass", {{"model.osim", oneBodyModel("<mass>inf</mass>")}}, inspect, 1, {"model.osim:6", "mass"}, {"missing required"}},
      {"a negative mass", {{"model.osim", oneBodyModel("<mass>-3</mass>")}}, inspect, 1, {"model.osim:6", "negative"}},
      {"zero mass with non-zero inertia", {{"model.osim", oneBodyModel("<mass>0</mass><inertia>0.1 0.1 0.1 0 0 0</inertia>")}}, inspect, 1,
       {"model.osim:6", "Body 'b'", "mass is 0 kg but the inertia"}},
      {"an inertia of five numbers", {{"model.osim", oneBodyModel("<mass>1</mass><inertia>1 1 1 0 0</inertia>")}}, inspect, 1,
       {"model.osim:6", "6 numbers"}},
      {"inertia moments breaking the triangle inequality", {{"model.osim", oneBodyModel("<mass>1</mass><inertia>1 1 5 0 0 0</inertia>")}}, inspect, 1,
       {"model.osim:6", "triangle inequality"}},
      {"a property given twice", {{"model.osim", oneBodyModel("<mass>3.6</mass><mass>99</mass>")}}, inspect, 1, {"model.osim:6", "mass", "twice"}},
      {"a missing required property", {{"model.osim", oneBodyModel("<inertia>0.1 0.1 0.1 0 0 0</inertia>")}}, inspect, 1,
       {"model.osim:6", "missing required property <mass>"}},
      {"a socket path that names nothing",
       {{"model.osim", oneBodyModel("<mass>1</mass>", "<MarkerSet name=\"markerset\"><objects><Marker name=\"m1\"><socket_parent_frame>/bodyset/nobody</socket_parent_frame></Marker></objects></MarkerSet>")}},
       inspect, 1, {"model.osim:12", "/bodyset/nobody"}},
      {"gravity of two numbers", {{"model.osim", oneBodyModel("<mass>1</mass>", "<gravity>0 -9.8</gravity>")}}, inspect, 1, {"model.osim:12", "gravity"}},
      {"an OpenSim 3 joint whose parent body does not exist", {{"model.osim", opensim3Model("<PinJoint name=\"pin\"><parent_body>femur</parent_body>" + kPin3)}},
       inspect, 1, {"model.osim:5", "/bodyset/femur"}},
      {"an OpenSim 3 joint without a parent body", {{"model.osim", opensim3Model("<PinJoint name=\"pin\">" + kPin3)}}, inspect, 1,
       {"model.osim:5", "no <parent_body>"}},
      {"an OpenSim 3 body with two joints",
       {{"model.osim", opensim3Model("<PinJoint name=\"a\"><parent_body>ground</parent_body>" + kPin3 +
                                     "\n<PinJoint name=\"c\"><parent_body>ground</parent_body></PinJoint>")}},
       inspect, 1, {"model.osim:6", "2 joints"}},
      {"an OpenSim 3 location_in_parent of two numbers",
       {{"model.osim", opensim3Model("<PinJoint name=\"pin\"><parent_body>ground</parent_body>\n<location_in_parent>0 1</location_in_parent>" + kPin3)}},
       inspect, 1, {"model.osim:6", "translation"}},
      {"two coincident path points (a zero-length segment: a warning)",
       {{"model.osim", oneBodyModel("<mass>1</mass><inertia>0.1 0.1 0.1 0 0 0</inertia>",
                                    "<ForceSet name=\"forceset\"><objects><Blankevoort1991Ligament name=\"lig\"><GeometryPath name=\"geometrypath\">"
                                    "<PathPointSet><objects><PathPoint name=\"p1\"><socket_parent_frame>/ground</socket_parent_frame><location>0 0.1 0</location></PathPoint>"
                                    "<PathPoint name=\"p1b\"><socket_parent_frame>/ground</socket_parent_frame><location>0 0.1 0</location></PathPoint>"
                                    "<PathPoint name=\"p2\"><socket_parent_frame>/bodyset/b</socket_parent_frame><location>0 0 0</location></PathPoint>"
                                    "</objects></PathPointSet></GeometryPath><linear_stiffness>100</linear_stiffness><slack_length>0.1</slack_length>"
                                    "</Blankevoort1991Ligament></objects></ForceSet>")}},
       inspect, 0, {"model.osim:12", "'p1b'", "zero length", "delete one of the two points"}},
      {"a wrong value in the <defaults> block (reported once, at its line)",
       {{"model.osim", oneBodyModel("", "<defaults><Body name=\"default\"><mass>heavy</mass></Body></defaults>")}}, inspect, 1,
       {"model.osim:12", "heavy"}},
      {"a Millard muscle with negative fibre damping",
       {{"model.osim", oneBodyModel("<mass>1</mass>", millardMuscle("<fiber_damping>-1</fiber_damping>"))}}, inspect, 1,
       {"model.osim:12", "fiber_damping must be >= 0"}},
      {"a Millard muscle without damping whose active force-length curve reaches zero",
       {{"model.osim", oneBodyModel("<mass>1</mass>", millardMuscle("<fiber_damping>0</fiber_damping><ActiveForceLengthCurve name=\"c\"><minimum_value>0</minimum_value></ActiveForceLengthCurve>"))}},
       inspect, 1, {"model.osim:12", "minimum_value > 0"}},
      {"a body that no joint moves",
       {{"model.osim", oneBodyModel("<mass>1</mass></Body><Body name=\"loose\"><mass>1</mass>")}, {"setup.xml", forwardSetup("model.osim", "")}},
       "run setup.xml", 1, {"loose"}},
  };
}

std::string customJoint(const std::string& translation2Axis) {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<OpenSimDocument Version="40000"><Model name="m">
<Ground name="ground"/>
<BodySet name="bodyset"><objects><Body name="b"><mass>1</mass><inertia>0.1 0.1 0.1 0 0 0</inertia></Body></objects></BodySet>
<JointSet name="jointset"><objects>
<CustomJoint name="knee"><socket_parent_frame>/ground</socket_parent_frame><socket_child_frame>/bodyset/b</socket_child_frame>
<coordinates><Coordinate name="flex"/><Coordinate name="tx"/><Coordinate name="ty"/></coordinates>
<SpatialTransform>
<TransformAxis name="rotation1"><coordinates>flex</coordinates><axis>0 0 1</axis></TransformAxis>
<TransformAxis name="rotation2"><axis>1 0 0</axis></TransformAxis>
<TransformAxis name="rotation3"><axis>0 1 0</axis></TransformAxis>
<TransformAxis name="translation1"><coordinates>tx</coordinates><axis>1 0 0</axis></TransformAxis>
<TransformAxis name="translation2"><coordinates>ty</coordinates><axis>)" + translation2Axis + R"(</axis></TransformAxis>
<TransformAxis name="translation3"><axis>0 0 1</axis></TransformAxis>
</SpatialTransform></CustomJoint>
</objects></JointSet>
</Model></OpenSimDocument>
)";
}

std::vector<BadInputCase> jointCases() {
  const std::string setup = forwardSetup("model.osim", "");
  return {
      {"parallel translation axes (inspect)", {{"model.osim", customJoint("2 0 0")}}, "inspect model.osim", 1,
       {"model.osim:13", "parallel"}},
      {"parallel translation axes (run: no abort)", {{"model.osim", customJoint("-1 0 0")}, {"setup.xml", setup}}, "run setup.xml", 1,
       {"model.osim:13", "parallel"}},
      {"a zero translation axis", {{"model.osim", customJoint("0 0 0")}}, "inspect model.osim", 1, {"model.osim:13", "zero axis"}},
      {"a NaN translation axis", {{"model.osim", customJoint("nan 0 0")}}, "inspect model.osim", 1, {"model.osim:13"}},
      {"a nearly parallel translation axis", {{"model.osim", customJoint("1 0.0001 0")}}, "inspect model.osim", 1, {"model.osim:13", "parallel"}},
  };
}

std::vector<BadInputCase> setupCases() {
  const std::string model = oneBodyModel();
  auto withSetup = [&](const std::string& setup) { return std::vector<std::pair<std::string, std::string>>{{"model.osim", model}, {"setup.xml", setup}}; };
  return {
      {"a setup file with only a declaration", {{"setup.xml", "<?xml version=\"1.0\"?>\n"}}, "run setup.xml", 1, {"setup.xml", "no root element"}},
      {"a setup file with a comment and no element", {{"setup.xml", "<?xml version=\"1.0\"?>\n<!-- forward -->\n"}}, "run setup.xml", 1,
       {"setup.xml", "no root element"}},
      {"a setup file that does not exist", {}, "run nothere.xml", 1, {"nothere.xml"}},
      {"an unknown tool", {{"setup.xml", "<OpenSimDocument><ForwardToool name=\"x\"/></OpenSimDocument>"}}, "run setup.xml", 1,
       {"setup.xml:1", "ForwardToool", "ForwardTool"}},
      {"final_time before initial_time", withSetup(forwardSetup("model.osim", "<initial_time>1</initial_time>", "0.5")), "run setup.xml", 1,
       {"setup.xml:6", "final_time"}},
      {"final_time of 1e300", withSetup(forwardSetup("model.osim", "", "1e300")), "run setup.xml", 1, {"setup.xml:6", "rows"}},
      {"a reporting interval of zero", withSetup(forwardSetup("model.osim", "<reporting_interval>0</reporting_interval>")), "run setup.xml", 1,
       {"setup.xml:7", "reporting_interval"}},
      {"an unknown integrator", withSetup(forwardSetup("model.osim", "<integrator>RK4</integrator>")), "run setup.xml", 1,
       {"setup.xml:7", "RK4", "CVODE"}},
      {"a tolerance of 2", withSetup(forwardSetup("model.osim", "<integrator_error_tolerance>2</integrator_error_tolerance>")), "run setup.xml", 1,
       {"setup.xml:7", "integrator_error_tolerance"}},
      {"a model_file that does not exist", {{"setup.xml", forwardSetup("nomodel.osim", "")}}, "run setup.xml", 1, {"nomodel.osim"}},
      {"a model_file that is a directory", {{"setup.xml", forwardSetup("models", "")}, {"models/keep", ""}}, "run setup.xml", 1,
       {"models", "is a directory"}, {"malformed XML"}},
      {"a setup missing final_time", withSetup(R"(<OpenSimDocument><ForwardTool name="r"><model_file>model.osim</model_file></ForwardTool></OpenSimDocument>)"),
       "run setup.xml", 1, {"setup.xml:1", "final_time"}},
      {"an unknown setup property", withSetup(forwardSetup("model.osim", "<final_tme>1</final_tme>")), "run setup.xml", 1, {"setup.xml:7", "final_tme"}},
      {"a results directory blocked by a file", {{"model.osim", model}, {"setup.xml", forwardSetup("model.osim", "")}, {"out", "a file"}}, "run setup.xml", 1,
       {"results directory 'out'", "--results-dir"}},
      {"a missing external loads file", withSetup(forwardSetup("model.osim", "<external_loads_file>grf.xml</external_loads_file>")), "run setup.xml", 1,
       {"grf.xml"}},
      {"a missing controls file", withSetup(forwardSetup("model.osim", "<controls_file>c.sto</controls_file>")), "run setup.xml", 1, {"c.sto"}},
      {"a missing plugin in the setup", withSetup(forwardSetup("model.osim", "<plugins>libnothere.so</plugins>")), "run setup.xml", 1, {"libnothere.so"}},
      {"a flexion_step so small that the frame count overflows",
       {{"setup.xml", "<OpenSimDocument><PassiveMechanicsTool name=\"p\">\n<model_file>knee.osim</model_file>\n<flexion_coordinate>knee_flex_r</flexion_coordinate>\n"
                      "<flexion_step>1e-12</flexion_step>\n</PassiveMechanicsTool></OpenSimDocument>"}},
       "run setup.xml", 1, {"setup.xml:4", "flexion_step"}},
      {"a massless body the integrator cannot start", {{"model.osim", oneBodyModel("<mass>0</mass>")}, {"setup.xml", forwardSetup("model.osim", "")}},
       "run setup.xml", 1, {"Body 'b'", "mass 0 kg"}, {"before initialize"}},
  };
}

std::string storage(const std::string& header, const std::string& labels, const std::string& rows) {
  return "controls\nversion=1\n" + header + "inDegrees=no\nendheader\n" + labels + "\n" + rows;
}

std::vector<BadInputCase> storageCases() {
  const std::string actuated = oneBodyModel(
      "<mass>1</mass><inertia>0.1 0.1 0.1 0 0 0</inertia>",
      "<ForceSet name=\"forceset\"><objects><CoordinateActuator name=\"drive\"><coordinate>q</coordinate></CoordinateActuator></objects></ForceSet>");
  auto controls = [&](const std::string& sto) {
    return std::vector<std::pair<std::string, std::string>>{
        {"model.osim", actuated}, {"setup.xml", forwardSetup("model.osim", "<controls_file>c.sto</controls_file>")}, {"c.sto", sto}};
  };
  auto states = [&](const std::string& sto) {
    return std::vector<std::pair<std::string, std::string>>{
        {"model.osim", actuated}, {"setup.xml", forwardSetup("model.osim", "<states_file>s.sto</states_file>")}, {"s.sto", sto}};
  };
  const std::string run = "run setup.xml";
  return {
      {"controls whose time goes backwards", controls(storage("", "time\tdrive", "0\t0\n0.2\t1\n0.1\t2\n")), run, 1, {"c.sto:8", "backwards"}},
      {"controls with a repeated time", controls(storage("", "time\tdrive", "0\t0\n0.1\t1\n0.1\t2\n")), run, 1, {"c.sto"}},
      {"controls naming no actuator", controls(storage("", "time\tsoleus_r", "0\t0\n0.1\t1\n")), run, 1, {"c.sto", "no column names an actuator"}},
      {"controls with a word for a number", controls(storage("", "time\tdrive", "0\t0\n0.1\tlots\n")), run, 1, {"c.sto:7"}},
      {"controls without endheader", controls("controls\nversion=1\ntime\tdrive\n0\t0\n"), run, 1, {"c.sto"}},
      {"controls with a repeated column label", controls(storage("", "time\tdrive\tdrive", "0\t0\t1\n0.1\t1\t1\n")), run, 1, {"c.sto:5", "drive"}},
      {"controls whose first column is not time", controls(storage("", "drive\ttime", "0\t0\n1\t0.1\n")), run, 1, {"c.sto:5", "time"}},
      {"controls with a row short of values", controls(storage("", "time\tdrive", "0\t0\n0.1\n")), run, 1, {"c.sto:7"}},
      {"controls with NaN", controls(storage("", "time\tdrive", "0\tnan\n0.1\t1\n")), run, 1, {"c.sto", "NaN"}},
      {"states with no data rows", states(storage("", "time\tq", "")), run, 1, {"s.sto"}},
      {"states whose columns name no coordinate", states(storage("", "time\tknee_angle_r", "0\t0.1\n")), run, 1, {"s.sto", "names a coordinate"}},
      {"storage with nRows disagreeing with the rows", states(storage("nRows=5\n", "time\tq", "0\t0.1\n")), run, 0, {"s.sto", "nRows"}},
  };
}

std::string contactModel(const std::string& meshFile) {
  return oneBodyModel("<mass>1</mass><inertia>0.1 0.1 0.1 0 0 0</inertia>",
                      "<ContactGeometrySet name=\"contactgeometryset\"><objects><Smith2018ContactMesh name=\"insert\">"
                      "<socket_frame>/bodyset/b</socket_frame><mesh_file>" + meshFile + "</mesh_file><thickness>0.003</thickness>"
                      "</Smith2018ContactMesh></objects></ContactGeometrySet>");
}

std::string binaryStlHeaderClaiming(std::uint32_t triangles) {
  std::string s(80, ' ');
  for (int i = 0; i < 4; ++i) s.push_back(static_cast<char>((triangles >> (8 * i)) & 0xff));
  s.append(50, '\0');  // one triangle of zeros, then nothing
  return s;
}

// Two flat patches in contact, for the outputs of a contact (its VTP pressure-map folder).
std::string twoPatchContactModel() {
  return oneBodyModel("<mass>1</mass><inertia>0.1 0.1 0.1 0 0 0</inertia>",
                      "<ContactGeometrySet name=\"contactgeometryset\"><objects>"
                      "<Smith2018ContactMesh name=\"lower\"><socket_frame>/ground</socket_frame><mesh_file>patch.obj</mesh_file><thickness>0.003</thickness></Smith2018ContactMesh>"
                      "<Smith2018ContactMesh name=\"upper\"><socket_frame>/bodyset/b</socket_frame><mesh_file>patch.obj</mesh_file><thickness>0.003</thickness></Smith2018ContactMesh>"
                      "</objects></ContactGeometrySet><ForceSet name=\"forceset\"><objects><Smith2018ArticularContactForce name=\"contact\">"
                      "<socket_casting_mesh>/contactgeometryset/lower</socket_casting_mesh><socket_target_mesh>/contactgeometryset/upper</socket_target_mesh>"
                      "</Smith2018ArticularContactForce></objects></ForceSet>");
}

std::vector<BadInputCase> meshCases() {
  const std::string inspect = "inspect model.osim";
  auto with = [&](const std::string& name, const std::string& content) {
    return std::vector<std::pair<std::string, std::string>>{{"model.osim", contactModel(name)}, {name, content}};
  };
  const std::string ply = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                          "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n0.01 0 0\n0 0.01 0\n";
  const std::string vtp = "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\"><PolyData><Piece NumberOfPoints=\"3\" NumberOfPolys=\"1\">\n"
                          "<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0 0.01 0 0 0 0.01 0</DataArray></Points>\n"
                          "<Polys><DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1 ";
  return {
      {"a missing contact mesh", {{"model.osim", contactModel("insert.stl")}}, inspect, 1, {"insert.stl"}},
      {"an empty STL file", with("insert.stl", ""), inspect, 1, {"insert.stl"}},
      {"a binary STL shorter than its triangle count", with("insert.stl", binaryStlHeaderClaiming(1000)), inspect, 1, {"insert.stl", "1000"}},
      {"an ASCII STL with a word for a coordinate",
       with("insert.stl", "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 abc\nvertex 0 1 0\nendloop\nendfacet\nendsolid s\n"), inspect, 1,
       {"insert.stl:5"}},
      {"an OBJ face naming a vertex that does not exist", with("insert.obj", "v 0 0 0\nv 0.01 0 0\nv 0 0.01 0\nf 1 2 4\n"), inspect, 1, {"insert.obj:4"}},
      {"an OBJ face index above 2^32 that would wrap", with("insert.obj", "v 0 0 0\nv 0.01 0 0\nv 0 0.01 0\nf 1 2 4294967299\n"), inspect, 1,
       {"insert.obj:4"}},
      {"an OBJ vertex of NaN", with("insert.obj", "v nan 0 0\nv 0.01 0 0\nv 0 0.01 0\nf 1 2 3\n"), inspect, 1, {"insert.obj"}},
      {"a PLY face index of 2^31", with("insert.ply", ply + "3 0 1 2147483648\n"), inspect, 1, {"insert.ply"}},
      {"a PLY file cut short", with("insert.ply", ply), inspect, 1, {"insert.ply"}},
      {"a VTP connectivity value of 1e30", with("insert.vtp", vtp + "1e30</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">3</DataArray></Polys></Piece></PolyData></VTKFile>\n"),
       inspect, 1, {"insert.vtp"}},
      {"a VTP connectivity value that is negative", with("insert.vtp", vtp + "-7</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">3</DataArray></Polys></Piece></PolyData></VTKFile>\n"),
       inspect, 1, {"insert.vtp"}},
      {"a mesh format kneesim does not read", with("insert.3ds", "MM"), inspect, 1, {"insert.3ds"}},
      {"a contact mesh in millimetres in a metre model (a warning, not silence)",
       with("insert.obj", "v 0 0 0\nv 40 0 0\nv 0 40 0\nv 40 40 0\nf 1 2 3\nf 2 4 3\n"), inspect, 0, {"model.osim:12", "insert.obj", "millimetres"}},
  };
}

// Outputs that cannot be written: each names the path and the system's reason (exit 1, never a raw exception).
std::vector<BadInputCase> outputCases() {
  return {
      {"a file where the contact's VTP pressure-map folder must go",
       {{"model.osim", twoPatchContactModel()}, {"patch.obj", "v 0 0 0\nv 0.01 0 0\nv 0 0.01 0\nv 0.01 0.01 0\nf 1 2 3\nf 2 4 3\n"},
        {"setup.xml", forwardSetup("model.osim", "<visualization_interval>1</visualization_interval>")}, {"out/run_contact_vtp", "in the way"}},
       "run setup.xml", 1, {"out/run_contact_vtp", "VTP pressure maps of contact 'contact'", "in the way"}},
      {"a folder where the forward log must go",
       {{"model.osim", oneBodyModel()}, {"setup.xml", forwardSetup("model.osim", "")}, {"out/run_log.txt/keep", ""}},
       "run setup.xml", 1, {"out/run_log.txt", "cannot create the file", "Is a directory"}},
  };
}

std::vector<BadInputCase> commandLineCases() {
  return {
      {"no arguments at all", {}, "", 2, {"usage: kneesim"}},
      {"an unknown command", {}, "frobnicate", 2, {"unknown command 'frobnicate'"}},
      {"an unknown option", {}, "inspect x.osim --frobnicate", 2, {"unknown option --frobnicate"}},
      {"an option missing its value", {}, "run setup.xml --integrator", 2, {"--integrator needs a value"}},
      {"run without a setup file", {}, "run", 1, {"usage: kneesim run SETUP.xml"}},
      {"an unknown integrator on the command line", {{"model.osim", oneBodyModel()}, {"setup.xml", forwardSetup("model.osim", "")}},
       "run setup.xml --integrator Euler", 2, {"Euler", "CVODE"}},
      {"an unknown broadphase on the command line", {{"model.osim", oneBodyModel()}, {"setup.xml", forwardSetup("model.osim", "")}},
       "run setup.xml --broadphase cuda", 2, {"cuda", "cpu, gpu or auto"}},
      {"a plugin that does not exist", {}, "list-types --plugin ./libnothere.so", 1, {"libnothere.so"}},
      {"a tool type that does not exist", {}, "tool NoSuchTool a=1", 1, {"NoSuchTool"}},
      {"a tool assignment without =", {}, "tool ForwardTool final_time", 1, {"expected key=value"}},
      {"a tool property that does not exist", {}, "tool ForwardTool final_tim=1", 1, {"final_tim", "final_time"}},
  };
}

// Inverse dynamics setups (lines: 7 time_range, 8 cutoff, 9 forces_to_exclude) on the one-body model with a
// spring "spring", and a motion whose column labels are on line 7.
std::vector<BadInputCase> inverseDynamicsCases() {
  const std::string model = oneBodyModel("<mass>1</mass><inertia>0.1 0.1 0.1 0 0 0</inertia>",
                                         "<ForceSet name=\"forceset\"><objects><SpringGeneralizedForce name=\"spring\"><coordinate>q</coordinate>"
                                         "<stiffness>1</stiffness></SpringGeneralizedForce></objects></ForceSet>");
  auto motion = [](const std::string& column) {
    std::string rows;
    for (int k = 0; k <= 10; ++k) rows += std::to_string(0.1 * k) + "\t" + std::to_string(5.0 * k) + "\n";
    return "motion\nversion=1\nnRows=11\nnColumns=2\ninDegrees=yes\nendheader\ntime\t" + column + "\n" + rows;
  };
  auto setup = [](const std::string& range, const std::string& cutoff, const std::string& exclude) {
    return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<OpenSimDocument Version=\"20302\">\n<InverseDynamicsTool name=\"id\">\n"
           "<results_directory>out</results_directory>\n<model_file>model.osim</model_file>\n<coordinates_file>motion.mot</coordinates_file>\n"
           "<time_range>" + range + "</time_range>\n<lowpass_cutoff_frequency_for_coordinates>" + cutoff +
           "</lowpass_cutoff_frequency_for_coordinates>\n<forces_to_exclude>" + exclude + "</forces_to_exclude>\n"
           "</InverseDynamicsTool>\n</OpenSimDocument>\n";
  };
  auto files = [&](const std::string& column, const std::string& setupText) {
    return std::vector<std::pair<std::string, std::string>>{{"model.osim", model}, {"motion.mot", motion(column)}, {"setup.xml", setupText}};
  };
  return {
      {"an inverse dynamics run that works (the rows below differ in one thing)", files("q", setup("0 1", "3", "Muscles")), "run setup.xml", 0,
       {"done: 11 frames"}},
      {"a coordinates file without a column for a model coordinate", files("p", setup("0 1", "3", "")), "run setup.xml", 1,
       {"motion.mot:7", "no column for the model coordinate(s) q", "add the column"}},
      {"a time_range outside the coordinates file", files("q", setup("5 6", "3", "")), "run setup.xml", 1,
       {"setup.xml:7", "holds no frame", "0 to 1 s"}},
      {"a negative lowpass cutoff other than -1", files("q", setup("0 1", "-2", "")), "run setup.xml", 1,
       {"setup.xml:8", "-2", "-1 for no filtering"}},
      {"forces_to_exclude naming no force of the model", files("q", setup("0 1", "3", "sprng")), "run setup.xml", 1,
       {"setup.xml:9", "'sprng'", "did you mean 'spring'", "All, Actuators, Muscles"}},
  };
}

}  // namespace

TEST_CASE("BadModelFilesAreReportedWithTheirFileAndLineAndNeverCrash") { checkAll(modelCases()); }
TEST_CASE("JointsSimbodyCannotBuildAreRejectedAtLoadTimeWithTheirLine") { checkAll(jointCases()); }
TEST_CASE("BadSetupFilesAreReportedWithTheirFileAndLineAndNeverCrash") { checkAll(setupCases()); }
TEST_CASE("BadStorageFilesAreReportedWithTheirFileAndNeverCrash") { checkAll(storageCases()); }
TEST_CASE("BadMeshFilesAreReportedWithTheirFileAndNeverCrash") { checkAll(meshCases()); }
TEST_CASE("BadCommandLinesAreUsageErrorsOrNameWhatIsMissing") { checkAll(commandLineCases()); }
TEST_CASE("BadInverseDynamicsInputsNameTheFileLineAndFix") { checkAll(inverseDynamicsCases()); }
TEST_CASE("OutputsThatCannotBeWrittenNameThePathAndTheReason") { checkAll(outputCases()); }

namespace {

struct ReaderCase {
  std::string name, content, mustSay;
};

std::string trc(const std::string& rows, const std::string& frames = "2") {
  return "PathFileType\t4\t(X/Y/Z)\tm.trc\n"
         "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n"
         "100\t100\t" + frames + "\t2\tmm\t100\t1\t" + frames + "\n"
         "Frame#\tTime\tRKNE\t\t\tLKNE\t\t\n"
         "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n\n" + rows;
}

}  // namespace

TEST_CASE("BadMarkerFilesAreErrorsNamingTheFileAndLine") {
  const std::vector<ReaderCase> cases = {
      {"a first line that is not PathFileType 4", "PathFileType\t3\n", "m.trc:1"},
      {"a header without NumMarkers", "PathFileType\t4\t(X/Y/Z)\tm.trc\nDataRate\tNumFrames\tUnits\n100\t2\tmm\n", "m.trc:"},
      {"a word for a coordinate", trc("1\t0\t1\t2\tthree\t4\t5\t6\n2\t0.01\t1\t2\t3\t4\t5\t6\n"), "m.trc:7"},
      {"a missing time", trc("1\t\t1\t2\t3\t4\t5\t6\n"), "m.trc:7"},
      {"times out of order", trc("1\t0.02\t1\t2\t3\t4\t5\t6\n2\t0.01\t1\t2\t3\t4\t5\t6\n"), "m.trc:8"},
      {"more values than markers", trc("1\t0\t1\t2\t3\t4\t5\t6\t7\t8\t9\n"), "m.trc:7"},
      {"fewer marker names than NumMarkers says",
       "PathFileType\t4\t(X/Y/Z)\tm.trc\nDataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\n100\t100\t1\t3\tmm\nFrame#\tTime\tRKNE\t\t\n\t\tX1\tY1\tZ1\n\n1\t0\t1\t2\t3\n",
       "m.trc:"},
  };
  for (const auto& c : cases) {
    const std::string dir = test::tempDirectory("bad_trc");
    test::writeFile(dir + "/m.trc", c.content);
    INFO("case: " << c.name);
    CHECK_THROWS_WITH(io::readTrc(dir + "/m.trc"), Catch::Contains(c.mustSay));
  }
}

namespace {

// Inverse kinematics: the one-body model with markers RKNE, LKNE and THGH on its body; a .trc (mm) of RKNE, LKNE
// and RASI; a setup whose tasks RKNE and LKNE are on lines 8 and 9, `task` on line 10 and `extra` on line 12.
std::string ikModel() {
  auto marker = [](const std::string& name, const std::string& p) {
    return "<Marker name=\"" + name + "\"><socket_parent_frame>/bodyset/b</socket_parent_frame><location>" + p + "</location></Marker>";
  };
  return oneBodyModel("<mass>1</mass><inertia>0.1 0.1 0.1 0 0 0</inertia>",
                      "<MarkerSet name=\"markerset\"><objects>" + marker("RKNE", "0.5 0 0") + marker("LKNE", "0 0.5 0.1") +
                          marker("THGH", "0.2 0.2 0") + "</objects></MarkerSet>");
}

std::string ikTrc(const std::string& rows = "1\t0\t497.5\t49.9\t0\t-49.9\t497.5\t100\t1\t2\t3\n"
                                            "2\t0.01\t497.5\t49.9\t0\t-49.9\t497.5\t100\t1\t2\t3\n") {
  return "PathFileType\t4\t(X/Y/Z)\tm.trc\n"
         "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n"
         "100\t100\t2\t3\tmm\t100\t1\t2\n"
         "Frame#\tTime\tRKNE\t\t\tLKNE\t\t\tRASI\t\t\n"
         "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\tX3\tY3\tZ3\n\n" + rows;
}

std::string ikSetup(const std::string& task, const std::string& extra = "") {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<OpenSimDocument Version=\"30000\">\n<InverseKinematicsTool name=\"ik\">\n"
         "<model_file>model.osim</model_file>\n<marker_file>m.trc</marker_file>\n<results_directory>out</results_directory>\n"
         "<IKTaskSet name=\"tasks\"><objects>\n<IKMarkerTask name=\"RKNE\"><apply>true</apply></IKMarkerTask>\n"
         "<IKMarkerTask name=\"LKNE\"><apply>true</apply></IKMarkerTask>\n" + task + "\n</objects></IKTaskSet>\n" + extra +
         "\n</InverseKinematicsTool>\n</OpenSimDocument>\n";
}

std::vector<BadInputCase> inverseKinematicsCases() {
  const std::string run = "run setup.xml";
  auto files = [](const std::string& setup, const std::string& trcText = ikTrc()) {
    return std::vector<std::pair<std::string, std::string>>{{"model.osim", ikModel()}, {"m.trc", trcText}, {"setup.xml", setup}};
  };
  return {
      {"an IK task marker the model lacks", files(ikSetup("<IKMarkerTask name=\"RASI\"><apply>true</apply></IKMarkerTask>")), run, 1,
       {"setup.xml:10", "marker task 'RASI'", "the model m has no such marker", "<marker_set_file>", "apply>false"}, {"m.trc has no such marker"}},
      {"an IK task marker the .trc lacks", files(ikSetup("<IKMarkerTask name=\"THGH\"><apply>true</apply></IKMarkerTask>")), run, 1,
       {"setup.xml:10", "marker task 'THGH'", "m.trc has no such marker", "line 4"}, {"model m has no such marker"}},
      {"an IK task marker in neither, not applied", files(ikSetup("<IKMarkerTask name=\"XYZ\"><apply>false</apply></IKMarkerTask>")), run, 0,
       {"done: 2 frames"}},
      {"an IK coordinate task naming no coordinate",
       files(ikSetup("<IKCoordinateTask name=\"knee\"><apply>true</apply><weight>1</weight></IKCoordinateTask>")), run, 1,
       {"setup.xml:10", "coordinate task 'knee'", "no such coordinate"}},
      {"a .trc frame with blank cells (a marker not seen) is solved with the rest",
       files(ikSetup(""), ikTrc("1\t0\t497.5\t49.9\t0\t-49.9\t497.5\t100\t1\t2\t3\n2\t0.01\t\t\t\t-49.9\t497.5\t100\t1\t2\t3\n")), run, 0,
       {"done: 2 frames"}},
      {"a .trc with times out of order",
       files(ikSetup(""), ikTrc("1\t0.01\t497.5\t49.9\t0\t-49.9\t497.5\t100\t1\t2\t3\n2\t0\t497.5\t49.9\t0\t-49.9\t497.5\t100\t1\t2\t3\n")), run, 1,
       {"m.trc:8"}},
      {"an IK constraint_weight that is a word", files(ikSetup("", "<constraint_weight>strong</constraint_weight>")), run, 1,
       {"setup.xml:12", "constraint_weight", "Infinity"}},
      {"an IK time_range outside the marker data", files(ikSetup("", "<time_range>5 6</time_range>")), run, 1,
       {"setup.xml:12", "time_range", "holds no frame of", "m.trc"}},
      {"an unknown IK setup option", files(ikSetup("", "<report_marker_errors>true</report_marker_errors>")), run, 1,
       {"setup.xml:12", "unknown property <report_marker_errors>"}},
      {"IK locked_coordinates naming no coordinate", files(ikSetup("", "<locked_coordinates>q qq</locked_coordinates>")), run, 1,
       {"setup.xml:12", "locked_coordinates names 'qq'"}},
      {"a marker set file with a body the model lacks",
       [&] {
         auto f = files(ikSetup("", "<marker_set_file>markers.xml</marker_set_file>"));
         f.push_back({"markers.xml", "<MarkerSet>\n<objects>\n<Marker name=\"RKNE\"><body>tibia</body><location>0 0 0</location></Marker>\n</objects>\n</MarkerSet>\n"});
         return f;
       }(),
       run, 1, {"markers.xml:3", "/bodyset/tibia"}},
      {"a marker set file marker without a location",
       [&] {
         auto f = files(ikSetup("", "<marker_set_file>markers.xml</marker_set_file>"));
         f.push_back({"markers.xml", "<MarkerSet>\n<objects>\n<Marker name=\"RKNE\"><body>b</body></Marker>\n</objects>\n</MarkerSet>\n"});
         return f;
       }(),
       run, 1, {"markers.xml:3", "has no <location>"}},
  };
}

}  // namespace

TEST_CASE("BadInverseKinematicsInputsAreErrorsNamingTheFileAndLine") { checkAll(inverseKinematicsCases()); }

namespace {

// kneesim gait-cycle: external loads "loads.xml" (FP1 on calcn_r, data grf.mot), the plate's data, and markers R_Heel,
// R_Psis, L_Psis standing still (ikTrc's layout, renamed).
std::vector<BadInputCase> gaitCycleCases() {
  const std::string loads = "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"40000\"><ExternalLoads name=\"l\"><objects>\n"
                            "<ExternalForce name=\"FP1\"><applied_to_body>calcn_r</applied_to_body><force_identifier>f_v</force_identifier>"
                            "<point_identifier>f_p</point_identifier></ExternalForce>\n</objects><datafile>grf.mot</datafile></ExternalLoads></OpenSimDocument>\n";
  const std::string grf = "grf\nversion=1\nnRows=3\nnColumns=7\ninDegrees=no\nendheader\ntime\tf_vx\tf_vy\tf_vz\tf_px\tf_py\tf_pz\n"
                          "0\t0\t0\t0\t0\t0\t0\n0.01\t0\t500\t0\t0\t0\t0\n0.02\t0\t500\t0\t0\t0\t0\n";
  std::string markers = ikTrc();
  markers.replace(markers.find("RKNE"), 4, "R_Heel");
  markers.replace(markers.find("LKNE"), 4, "R_Psis");
  markers.replace(markers.find("RASI"), 4, "L_Psis");
  const std::vector<std::pair<std::string, std::string>> files{{"loads.xml", loads}, {"grf.mot", grf}, {"m.trc", markers}};
  return {
      {"gait-cycle for a foot no plate force acts on", files, "gait-cycle loads.xml m.trc calcn_l", 1,
       {"loads.xml", "no ExternalForce is applied_to_body 'calcn_l'"}},
      {"gait-cycle naming a heel marker the trial lacks", files, "gait-cycle loads.xml m.trc calcn_r L_Heel", 1,
       {"m.trc", "no marker 'L_Heel'"}},
      {"gait-cycle of a trial whose pelvis markers stand still", files, "gait-cycle loads.xml m.trc", 1,
       {"m.trc", "the trial is not walking"}},
      {"gait-cycle with too few arguments", {}, "gait-cycle loads.xml", 1, {"usage: kneesim gait-cycle"}},
  };
}

}  // namespace

TEST_CASE("BadGaitCycleInputsNameTheFileAndWhatIsMissing") { checkAll(gaitCycleCases()); }

namespace {

// kneesim knee-report: a results folder "r" with a run's force outputs (r/run_forces.sto), three rows.
std::vector<BadInputCase> kneeReportCases() {
  const std::string forces =
      "Force outputs\nversion=1\nnRows=3\nnColumns=8\ninDegrees=no\nendheader\n"
      "time\tknee_contact.casting_force_y\tknee_contact.medial_casting_force_x\tknee_contact.medial_casting_force_y\t"
      "knee_contact.medial_casting_force_z\tknee_contact.lateral_casting_force_x\tknee_contact.lateral_casting_force_y\t"
      "knee_contact.lateral_casting_force_z\n"
      "0\t-1000\t0\t-600\t0\t0\t-400\t0\n0.5\t-1500\t0\t-900\t0\t0\t-600\t0\n1\t-1000\t0\t-600\t0\t0\t-400\t0\n";
  const std::string noContact = "Force outputs\nversion=1\nnRows=1\nnColumns=2\ninDegrees=no\nendheader\ntime\tMCL.force\n0\t10\n";
  return {
      {"knee-report of a folder without force outputs", {{"empty/notes.txt", "x"}}, "knee-report empty --body-weight 700", 1,
       {"empty", "no NAME_forces.sto", "CMCTool"}},
      {"knee-report of a run without a contact's region outputs", {{"r/run_forces.sto", noContact}}, "knee-report r --body-weight 700", 1,
       {"run_forces.sto", "region_names are medial lateral"}},
      {"knee-report without the body weight", {{"r/run_forces.sto", forces}}, "knee-report r", 1, {"--body-weight N, --mass KG or --model"}},
      {"knee-report with a cycle that is not a number", {{"r/run_forces.sto", forces}}, "knee-report r --cycle a 1 --body-weight 700", 2,
       {"--cycle needs a number, got 'a'"}},
      {"knee-report with measured forces lacking the implant's columns", {{"r/run_forces.sto", forces}, {"m.csv", "a,b\n1,2\n"}},
       "knee-report r --measured m.csv --body-weight 700", 1, {"m.csv", "no column 't_jam_s'"}},
      {"knee-report with an option it does not know", {{"r/run_forces.sto", forces}}, "knee-report r --bodyweight 700", 2,
       {"unknown option --bodyweight"}},
  };
}

}  // namespace

TEST_CASE("BadKneeReportInputsNameTheFileAndWhatWritesIt") { checkAll(kneeReportCases()); }
