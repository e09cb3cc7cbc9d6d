#pragma once
// Stand-ins for the model and tool components, for fuzzing XmlComponentReader without Simbody: the same
// tags as an OpenSim model and a forward setup, and every kind of property (each value type, required
// values, object and list properties, ignored content, sockets) with a validate() that checks values.
#include "framework/Component.h"
#include "framework/Registry.h"

namespace kneesim::fuzz {

class Frame : public Component {
 public:
  static constexpr const char* ClassTypeName = "Frame";
};

class Ground : public Frame {
  KNEESIM_COMPONENT(Ground)
};

class Function : public Component {
 public:
  static constexpr const char* ClassTypeName = "Function";
};

class Constant : public Function {
  KNEESIM_COMPONENT(Constant)
 public:
  Property<double> value{this, "value", 0.0, "", "The constant"};
};

class Body : public Frame {
  KNEESIM_COMPONENT(Body)
 public:
  Property<double> mass{this, "mass", Required{}, "kg", "Mass"};
  Property<Vec3d> massCenter{this, "mass_center", {0, 0, 0}, "m", "Centre of mass"};
  Property<std::vector<double>> inertia{this, "inertia", {1, 1, 1, 0, 0, 0}, "kg m^2", "Inertia"};
  IgnoredProperty attachedGeometry{this, "attached_geometry", "display only"};
  void validate(DiagnosticList& out) const override;
};

class Coordinate : public Component {
  KNEESIM_COMPONENT(Coordinate)
 public:
  Property<double> defaultValue{this, "default_value", 0.0, "rad", "Initial value"};
  Property<std::vector<double>> range{this, "range", {-3.14, 3.14}, "rad", "Range"};
  Property<bool> locked{this, "locked", false, "", "Locked"};
  Property<int> index{this, "index", 0, "", "An integer"};
};

class Joint : public Component {
  KNEESIM_COMPONENT(Joint)
 public:
  Socket<Frame> parentFrame{this, "parent_frame", "Parent"};
  Socket<Frame> childFrame{this, "child_frame", "Child"};
  ListProperty<Coordinate> coordinates{this, "coordinates", "Coordinates"};
  ObjectProperty<Function> function{this, "function", "A function", false};
};

class BodySet : public Component {
  KNEESIM_COMPONENT(BodySet)
 public:
  ListProperty<Body> objects{this, "objects", "Bodies"};
};

class JointSet : public Component {
  KNEESIM_COMPONENT(JointSet)
 public:
  ListProperty<Joint> objects{this, "objects", "Joints"};
};

class Model : public Component {
  KNEESIM_COMPONENT(Model)
 public:
  ObjectProperty<Ground> ground{this, "ground", "The inertial frame"};
  ObjectProperty<BodySet> bodySet{this, "bodyset", "Bodies"};
  ObjectProperty<JointSet> jointSet{this, "jointset", "Joints"};
  Property<Vec3d> gravity{this, "gravity", {0, -9.80665, 0}, "m/s^2", "Gravity"};
  Property<std::string> credits{this, "credits", "", "", "Authors"};
};

class ForwardTool : public Component {
  KNEESIM_COMPONENT(ForwardTool)
 public:
  Property<std::string> modelFile{this, "model_file", Required{}, "", "Model"};
  Property<double> initialTime{this, "initial_time", 0.0, "s", "Start"};
  Property<double> finalTime{this, "final_time", Required{}, "s", "End"};
  Property<std::vector<std::string>> plugins{this, "plugins", std::vector<std::string>{}, "", "Plugins"};
  Property<bool> solveForEquilibrium{this, "solve_for_equilibrium_for_auxiliary_states", false, "", "Equilibrium"};
  Property<int> maximumSteps{this, "maximum_number_of_integrator_steps", 20000, "", "Steps"};
  ObjectProperty<Model> model{this, "model", "An inline model"};
  void validate(DiagnosticList& out) const override;
};

// A registry of the types above.
const Registry& fuzzRegistry();

}  // namespace kneesim::fuzz
