#pragma once
// Forces and actuators. A force adds Simbody force elements in addToSystem(); it may also
// publish named outputs (e.g. a ligament's length, strain and force) that tools record.
#include "model/ModelComponent.h"

#include <SimTKcommon.h>

#include <string>
#include <vector>

namespace kneesim {

class Force : public ModelComponent {
 public:
  static constexpr const char* ClassTypeName = "Force";
  Property<bool> appliesForce{this, "appliesForce", true, "", "Whether the force is applied"};
  // OpenSim 3 name of the same switch (inverted).
  Property<bool> isDisabled{this, "isDisabled", false, "", "OpenSim 3: true turns the force off"};
  bool enabled() const { return appliesForce() && !isDisabled(); }

  // Output channel names, e.g. {"force", "length"}; recorded as NAME.CHANNEL.
  virtual std::vector<std::string> outputNames() const { return {}; }
  // Values of the outputs at a state realized to Dynamics; `values` has outputNames().size() slots.
  virtual void computeOutputs(const SimTK::State& state, double* values) const {}
  // Writes per-report files a person looks at (e.g. a contact's VTP pressure map and its PVD
  // series), named from `outputStem` (RESULTS_DIR/RUN_NAME). Tools call it at each report.
  virtual void writeFrame(const SimTK::State& state, const std::string& outputStem) const {}
};

class ControlSource;
class Model;
class ModelBuildContext;

// Reads one actuator's control at a state: the model's control source (a tool may set or change
// it after build) at the actuator's index, clamped to [min_control, max_control]; 0 without a
// source. Made at build (Actuator::controlReader); held by the actuator's Simbody element, so a
// step reads its control without looking anything up.
struct ActuatorControl {
  const Model* model = nullptr;
  int index = -1;
  double min = -SimTK::Infinity, max = SimTK::Infinity;
  double operator()(const SimTK::State& state) const;
};

// A force whose magnitude is set by a control signal.
class Actuator : public Force {
 public:
  static constexpr const char* ClassTypeName = "Actuator";
  Property<double> minControl{this, "min_control", -SimTK::Infinity, "", "Lower bound of the control"};
  Property<double> maxControl{this, "max_control", SimTK::Infinity, "", "Upper bound of the control"};
  // The control at this state, clamped to [min_control, max_control]; 0 without a source or
  // before the model is built. Looks the actuator up in its model (for outputs, not per step).
  double control(const SimTK::State& state) const;
  // For the actuator's element, from addToSystem().
  ActuatorControl controlReader(const ModelBuildContext& context) const;
  // Whether this actuator is a muscle (OpenSim's Muscle class): tools select forces by it, e.g. the
  // "Muscles" group of inverse dynamics' forces_to_exclude.
  virtual bool isMuscle() const { return false; }
};

// Supplies actuator controls: prescribed from a file, or computed by a controller.
class ControlSource {
 public:
  virtual ~ControlSource() = default;
  virtual double control(int actuatorIndex, const SimTK::State& state) const = 0;
};

}  // namespace kneesim
