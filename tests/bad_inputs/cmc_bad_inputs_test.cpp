// Bad computed-muscle-control setups (issue 16): each is an error naming the file and element and the
// fix, before any output is written.
#include "BadInputCase.h"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using kneesim::test::BadInputCase;
using kneesim::test::oneBodyModel;

namespace {

// The setup's lines: 8 desired_kinematics_file, 9 task_set_file, 10 cmc_time_window, 11 `extra`.
std::string cmcSetup(const std::string& window = "0.01", const std::string& extra = "", const std::string& initialTime = "0",
                     const std::string& finalTime = "0.05") {
  return "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"30000\">\n<CMCTool name=\"run\">\n<model_file>model.osim</model_file>\n"
         "<results_directory>out</results_directory>\n<initial_time>" + initialTime + "</initial_time>\n<final_time>" + finalTime + "</final_time>\n"
         "<desired_kinematics_file>q.sto</desired_kinematics_file>\n<task_set_file>tasks.xml</task_set_file>\n"
         "<cmc_time_window>" + window + "</cmc_time_window>\n" + extra + "\n</CMCTool>\n</OpenSimDocument>\n";
}

// oneBodyModel with a Thelen2003Muscle "mus" across the pin (a moment arm about q), on the model file's line 12.
std::string muscleModel() {
  return oneBodyModel("<mass>1</mass><inertia>0.1 0.1 0.1 0 0 0</inertia>",
                      "<ForceSet name=\"forceset\"><objects><Thelen2003Muscle name=\"mus\"><GeometryPath name=\"geometrypath\"><PathPointSet><objects>"
                      "<PathPoint name=\"p1\"><socket_parent_frame>/ground</socket_parent_frame><location>0 0.2 0</location></PathPoint>"
                      "<PathPoint name=\"p2\"><socket_parent_frame>/bodyset/b</socket_parent_frame><location>0.05 -0.2 0</location></PathPoint>"
                      "</objects></PathPointSet></GeometryPath><max_isometric_force>1000</max_isometric_force><optimal_fiber_length>0.3</optimal_fiber_length>"
                      "<tendon_slack_length>0.1</tendon_slack_length></Thelen2003Muscle></objects></ForceSet>");
}

// oneBodyModel with a CoordinateActuator "act" on q.
std::string actuatedModel() {
  return oneBodyModel("<mass>1</mass><inertia>0.1 0.1 0.1 0 0 0</inertia>",
                      "<ForceSet name=\"forceset\"><objects><CoordinateActuator name=\"act\"><coordinate>q</coordinate>"
                      "<min_control>-1</min_control><max_control>1</max_control></CoordinateActuator></objects></ForceSet>");
}

// A ControlSet with one control `name`; its properties on line 5.
std::string controlSet(const std::string& name, const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"30000\">\n<ControlSet name=\"c\">\n<objects>\n<ControlLinear name=\"" + name + "\">" +
         body + "</ControlLinear>\n</objects>\n</ControlSet>\n</OpenSimDocument>\n";
}

// q(t) of the pin's coordinate at 10 rows from t0 every 0.01 s.
std::string kinematics(double t0) {
  std::string rows;
  for (int i = 0; i < 10; ++i) rows += std::to_string(t0 + 0.01 * i) + "\t" + std::to_string(0.1 * i) + "\n";
  return "q\nversion=1\nnRows=10\nnColumns=2\ninDegrees=no\nendheader\ntime\tq\n" + rows;
}

std::string tasks(const std::string& coordinate) {
  return "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"30000\">\n<CMC_TaskSet name=\"t\">\n<objects>\n"
         "<CMC_Joint name=\"track\"><active>true false false</active><kp>100 1 1</kp><kv>20 1 1</kv>"
         "<coordinate>" + coordinate + "</coordinate></CMC_Joint>\n</objects>\n</CMC_TaskSet>\n</OpenSimDocument>\n";
}

// A 6-dof-mode test model: one body on a CustomJoint "knee" with flex (about z) and translations tx, ty (locked when
// `lockedTranslations`), each translation on a 1e4 N/m spring; coordinates on the model file's line 12.
std::string kneeModel(bool lockedTranslations, bool springs = true) {
  const std::string locked = lockedTranslations ? "<locked>true</locked>" : "";
  auto axis = [](const std::string& tag, const std::string& coord, const std::string& dir) {
    return "<TransformAxis name=\"" + tag + "\"><coordinates>" + coord + "</coordinates><axis>" + dir + "</axis>" +
           (coord.empty() ? "<Constant><value>0</value></Constant>" : "<LinearFunction><coefficients>1 0</coefficients></LinearFunction>") + "</TransformAxis>";
  };
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<OpenSimDocument Version=\"40000\">\n<Model name=\"m\">\n<Ground name=\"ground\"/>\n"
         "<BodySet name=\"bodyset\"><objects>\n<Body name=\"b\"><mass>1</mass><inertia>0.1 0.1 0.1 0 0 0</inertia></Body>\n</objects></BodySet>\n"
         "<JointSet name=\"jointset\"><objects>\n"
         "<CustomJoint name=\"knee\"><socket_parent_frame>/ground</socket_parent_frame><socket_child_frame>/bodyset/b</socket_child_frame>\n"
         "<coordinates><Coordinate name=\"flex\"/><Coordinate name=\"tx\">" + locked + "</Coordinate><Coordinate name=\"ty\">" + locked +
         "</Coordinate></coordinates>\n<SpatialTransform>" + axis("rotation1", "flex", "0 0 1") + axis("rotation2", "", "1 0 0") +
         axis("rotation3", "", "0 1 0") + axis("translation1", "tx", "1 0 0") + axis("translation2", "ty", "0 1 0") + axis("translation3", "", "0 0 1") +
         "</SpatialTransform></CustomJoint>\n</objects></JointSet>\n<ForceSet name=\"forceset\"><objects>"
         + std::string(springs ? "<SpringGeneralizedForce name=\"sx\"><coordinate>tx</coordinate><stiffness>1e4</stiffness></SpringGeneralizedForce>"
                                 "<SpringGeneralizedForce name=\"sy\"><coordinate>ty</coordinate><stiffness>1e4</stiffness></SpringGeneralizedForce>" : "") +
         "<CoordinateActuator name=\"act\"><coordinate>flex</coordinate><min_control>-100</min_control><max_control>100</max_control></CoordinateActuator>"
         "</objects></ForceSet>\n</Model>\n</OpenSimDocument>\n";
}

// flex(t), tx, ty at 10 rows from 0 every 0.01 s.
std::string kneeKinematics() {
  std::string rows;
  for (int i = 0; i < 10; ++i) rows += std::to_string(0.01 * i) + "\t" + std::to_string(0.1 * i) + "\t0\t0\n";
  return "q\nversion=1\nnRows=10\nnColumns=4\ninDegrees=no\nendheader\ntime\tflex\ttx\tty\n" + rows;
}

}  // namespace

TEST_CASE("BadSixDofCMCSetupsNameTheListAndTheCoordinateWithNoOutputs") {
  const std::string run = "run setup.xml";
  auto knee = [](bool locked, const std::string& extra, bool springs = true) {
    return std::vector<std::pair<std::string, std::string>>{
        {"model.osim", kneeModel(locked, springs)}, {"setup.xml", cmcSetup("0.01", extra)}, {"q.sto", kneeKinematics()}, {"tasks.xml", tasks("flex")}};
  };
  const std::vector<BadInputCase> cases = {
      {"a knee whose secondary coordinates are all locked while the 6-dof mode is asked for",
       knee(true, "<free_coordinates>tx ty</free_coordinates><zero_acceleration_coordinates>t?</zero_acceleration_coordinates>"), run, 1,
       {"setup.xml:11", "<zero_acceleration_coordinates>", "6-dof mode", "(tx, ty) are all locked", "model.osim", "<locked>false</locked>"}, {"done:"}},
      {"a zero-acceleration coordinate that is not free", knee(false, "<zero_acceleration_coordinates>tx ty</zero_acceleration_coordinates>"), run, 1,
       {"setup.xml:11", "tx, ty is not among the free coordinates", "add it to <free_coordinates>"}, {"done:"}},
      {"a prescribed coordinate that names no coordinate", knee(false, "<prescribed_coordinates>pelvis_tx</prescribed_coordinates>"), run, 1,
       {"setup.xml:11", "<prescribed_coordinates>", "'pelvis_tx'", "matches no coordinate"}, {"done:"}},
      {"a free-coordinate glob that matches no coordinate", knee(false, "<free_coordinates>knee_t?_r</free_coordinates>"), run, 1,
       {"setup.xml:11", "<free_coordinates>", "'knee_t?_r'", "matches no coordinate", "globs"}, {"done:"}},
      {"a tracked coordinate listed as free", knee(false, "<free_coordinates>flex tx</free_coordinates>"), run, 1,
       {"setup.xml:11", "flex is tracked", "drop it from <free_coordinates>"}, {"done:"}},
      {"a tracked coordinate listed as prescribed", knee(false, "<prescribed_coordinates>flex</prescribed_coordinates>"), run, 1,
       {"setup.xml:11", "flex is tracked", "and prescribed", "drop it from <prescribed_coordinates>"}, {"done:"}},
      {"a coordinate both prescribed and free", knee(false, "<prescribed_coordinates>tx</prescribed_coordinates><free_coordinates>t?</free_coordinates>"),
       run, 1, {"setup.xml:11", "tx is prescribed", "and free", "one role"}, {"done:"}},
      {"secondary coordinates that nothing holds at initial_time (no spring, contact or ligament)",
       knee(false, "<free_coordinates>tx ty</free_coordinates><zero_acceleration_coordinates>tx ty</zero_acceleration_coordinates>", false), run, 1,
       {"setup.xml:11", "<zero_acceleration_coordinates> at initial_time", "t = 0 s", "(tx, ty) meet no stiffness", "contact surfaces touch"},
       {"done:", "control bounds"}},
      {"a free coordinate that the model locks", knee(true, "<free_coordinates>tx</free_coordinates>"), run, 1,
       {"setup.xml:11", "tx is locked in the model", "model.osim", "unlock it"}, {"done:"}},
  };
  for (auto c : cases) {
    c.mustNotExist = {"out"};
    kneesim::test::checkBadInput(c, KNEESIM_BINARY);
  }
}

TEST_CASE("BadCMCSetupsAreErrorsNamingTheFileAndElementWithNoOutputs") {
  const std::string run = "run setup.xml";
  const std::vector<BadInputCase> cases = {
      {"a cmc_time_window of 0", {{"model.osim", oneBodyModel()}, {"setup.xml", cmcSetup("0")}, {"q.sto", kinematics(0)}, {"tasks.xml", tasks("q")}},
       run, 1, {"setup.xml:10", "cmc_time_window must be > 0 s", "0.01 s"}},
      {"a negative cmc_time_window", {{"model.osim", oneBodyModel()}, {"setup.xml", cmcSetup("-0.01")}, {"q.sto", kinematics(0)}, {"tasks.xml", tasks("q")}},
       run, 1, {"setup.xml:10", "cmc_time_window must be > 0 s"}},
      {"a task for a coordinate the model lacks", {{"model.osim", oneBodyModel()}, {"setup.xml", cmcSetup()}, {"q.sto", kinematics(0)},
                                                    {"tasks.xml", tasks("knee_angle_r")}},
       run, 1, {"tasks.xml:5", "knee_angle_r", "lacks", "name a coordinate of the model"}, {"done:"}},
      {"desired kinematics that start after initial_time", {{"model.osim", oneBodyModel()}, {"setup.xml", cmcSetup()}, {"q.sto", kinematics(0.5)},
                                                            {"tasks.xml", tasks("q")}},
       run, 1, {"q.sto", "desired kinematics cover 0.5", "initial_time", "setup.xml:8"}, {"done:"}},
      {"desired kinematics that end before initial_time + cmc_time_window", {{"model.osim", oneBodyModel()}, {"setup.xml", cmcSetup("0.01", "", "0.085", "0.2")},
                                                                           {"q.sto", kinematics(0)}, {"tasks.xml", tasks("q")}},
       run, 1, {"q.sto", "desired kinematics cover 0.000000 to 0.090000 s", "initial_time 0.085", "cmc_time_window 0.01", "setup.xml:8"}, {"done:"}},
      {"an actuator set file with a type KneeSim does not know",
       {{"model.osim", oneBodyModel()}, {"setup.xml", cmcSetup("0.01", "<force_set_files>actuators.xml</force_set_files>")},
        {"actuators.xml", "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"30000\">\n<ForceSet name=\"f\">\n<objects>\n"
                          "<SuperActuator name=\"x\"><coordinate>q</coordinate></SuperActuator>\n</objects>\n</ForceSet>\n</OpenSimDocument>\n"},
        {"q.sto", kinematics(0)}, {"tasks.xml", tasks("q")}},
       run, 1, {"actuators.xml:5", "SuperActuator"}, {"done:"}},
      {"actuators_to_exclude naming no actuator", {{"model.osim", actuatedModel()}, {"setup.xml", cmcSetup("0.01", "<actuators_to_exclude>akt</actuators_to_exclude>")},
                                                   {"q.sto", kinematics(0)}, {"tasks.xml", tasks("q")}},
       run, 1, {"setup.xml:11", "actuators_to_exclude names 'akt'", "did you mean 'act'", "ForceSet"}, {"done:"}},
      {"a control bound with default_min above default_max",
       {{"model.osim", actuatedModel()}, {"setup.xml", cmcSetup("0.01", "<constraints_file>bounds.xml</constraints_file>")},
        {"bounds.xml", controlSet("act.excitation", "<default_min>0.5</default_min><default_max>0.2</default_max>")}, {"q.sto", kinematics(0)},
        {"tasks.xml", tasks("q")}},
       run, 1, {"bounds.xml:5", "default_min 0.5 exceeds default_max 0.2", "constraints_file"}, {"done:"}},
      {"control bounds whose minimum rises above their maximum during the run",
       {{"model.osim", actuatedModel()}, {"setup.xml", cmcSetup("0.01", "<constraints_file>bounds.xml</constraints_file>")},
        {"bounds.xml", controlSet("act", "<use_steps>false</use_steps><default_max>0.5</default_max><min_nodes>"
                                         "<ControlLinearNode><t>0</t><value>0</value></ControlLinearNode>"
                                         "<ControlLinearNode><t>0.04</t><value>0.8</value></ControlLinearNode></min_nodes>")},
        {"q.sto", kinematics(0)}, {"tasks.xml", tasks("q")}},
       run, 1, {"bounds.xml:5", "at t = 0.03 s the lower bound 0.6 of actuator act exceeds its upper bound 0.5"}, {"done:"}},
      {"control bounds that put the tracked acceleration out of reach at initial_time",
       {{"model.osim", muscleModel()}, {"setup.xml", cmcSetup("0.01", "<constraints_file>bounds.xml</constraints_file>")},
        {"bounds.xml", controlSet("mus.excitation", "<default_min>0.9</default_min><default_max>1</default_max>")}, {"q.sto", kinematics(0)},
        {"tasks.xml", tasks("q")}},
       run, 1, {"setup.xml:11", "bounds.xml", "at t = 0 s (initial_time)", "coordinate q: desired acceleration", "out of reach", "mus (min 0.9)",
                "mus.excitation at bounds.xml:5", "Widen those bounds"},
       {"done:"}},
      {"a constraints_file that does not exist", {{"model.osim", actuatedModel()}, {"setup.xml", cmcSetup("0.01", "<constraints_file>nobounds.xml</constraints_file>")},
                                                  {"q.sto", kinematics(0)}, {"tasks.xml", tasks("q")}},
       run, 1, {"constraints_file", "nobounds.xml", "cannot open file"}, {"done:"}},
      {"a negative pressure_frame_interval", {{"model.osim", oneBodyModel()}, {"setup.xml", cmcSetup("0.01", "<pressure_frame_interval>-1</pressure_frame_interval>")},
                                             {"q.sto", kinematics(0)}, {"tasks.xml", tasks("q")}},
       run, 1, {"setup.xml:11", "pressure_frame_interval must be >= 0", "-1", "0 writes no pressure map"}, {"done:"}},
      {"a pressure_frame_interval that is not a number", {{"model.osim", oneBodyModel()}, {"setup.xml", cmcSetup("0.01", "<pressure_frame_interval>every</pressure_frame_interval>")},
                                                         {"q.sto", kinematics(0)}, {"tasks.xml", tasks("q")}},
       run, 1, {"setup.xml:11", "pressure_frame_interval", "every"}, {"done:"}},
      {"a trace_coordinates that is not a regular expression", {{"model.osim", oneBodyModel()}, {"setup.xml", cmcSetup("0.01", "<trace_coordinates>knee_(.*_r</trace_coordinates>")},
                                                               {"q.sto", kinematics(0)}, {"tasks.xml", tasks("q")}},
       run, 1, {"setup.xml:11", "trace_coordinates 'knee_(.*_r' is not a regular expression", "e.g. knee_.*_r|pf_.*_r"}, {"done:"}},
      {"an on_failure that is neither stop nor hold", {{"model.osim", oneBodyModel()}, {"setup.xml", cmcSetup("0.01", "<on_failure>continue</on_failure>")},
                                                       {"q.sto", kinematics(0)}, {"tasks.xml", tasks("q")}},
       run, 1, {"setup.xml:11", "'continue'", "stop, hold"}, {"done:"}},
      {"free_coordinates naming a coordinate the model lacks", {{"model.osim", oneBodyModel()}, {"setup.xml", cmcSetup("0.01", "<free_coordinates>knee_add_r</free_coordinates>")},
                                                                {"q.sto", kinematics(0)}, {"tasks.xml", tasks("q")}},
       run, 1, {"setup.xml:11", "knee_add_r"}, {"done:"}},
  };
  // Every case stops before the first output: no results folder.
  for (auto c : cases) {
    c.mustNotExist = {"out"};
    kneesim::test::checkBadInput(c, KNEESIM_BINARY);
  }
}
