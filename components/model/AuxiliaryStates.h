#pragma once
// Auxiliary states: continuous states a force keeps besides the coordinates and speeds, such as a
// muscle's activation and fibre length (OpenSim's "state variables" of a component). They are
// Simbody Z variables of the model's force subsystem, allocated by the force's Simbody element in
// its realizeTopology(), with their derivatives written in realizeAcceleration(); their values at a
// state live only in that State (the component and its element hold none).
//
// Labels as OpenSim 4 writes them in a states file: COMPONENT_PATH/STATE_NAME, e.g.
// /forceset/soleus_r/activation and /forceset/soleus_r/fiber_length.
//
// A force's element offers its states by also deriving from AuxiliaryStateElement; the model lists
// them (Model::auxiliaryStates) and the tools read, write and equilibrate them through it.
#include <SimTKcommon.h>

#include <string>
#include <vector>

namespace kneesim {

class Component;

class AuxiliaryStateElement {
 public:
  virtual ~AuxiliaryStateElement() = default;
  // How many states this element has (0 is allowed, e.g. a rigid-tendon muscle without activation
  // dynamics) and OpenSim's name of each ("activation", "fiber_length").
  virtual int numAuxiliaryStates() const = 0;
  virtual std::string auxiliaryStateName(int i) const = 0;
  // The value in a state (any stage after Model), and setting it (invalidates Dynamics).
  virtual double auxiliaryStateValue(const SimTK::State& state, int i) const = 0;
  virtual void setAuxiliaryStateValue(SimTK::State& state, int i, double value) const = 0;
  // Sets the element's states so that it starts in equilibrium at `state` (for a muscle: tendon force =
  // fibre force x cos(pennation), OpenSim's computeInitialFiberEquilibrium); `state` is realized to
  // Velocity. Throws std::runtime_error saying why when there is no equilibrium.
  virtual void equilibrate(SimTK::State& state) const = 0;
  // Where state i lives among the State's Z variables (State::getZ()'s order, the system's), and its time derivative
  // at `state` realized to Velocity: the value realizeAcceleration writes as its Z derivative, to the bit, without
  // realizing Dynamics and Acceleration (tools/AuxiliaryStateDynamics.h: computed muscle control's window integration
  // needs z' alone, and the multibody accelerations and the force elements' body forces were half of its cost).
  virtual SimTK::SystemZIndex auxiliaryStateZIndex(const SimTK::State& state, int i) const = 0;
  virtual double auxiliaryStateRate(const SimTK::State& state, int i) const = 0;
};

// One auxiliary state of a built model.
struct AuxiliaryState {
  const Component* component = nullptr;        // the force that owns it
  const AuxiliaryStateElement* element = nullptr;
  int index = 0;                               // within the element
  std::string label;                           // COMPONENT_PATH/NAME, as OpenSim 4's states files
  double value(const SimTK::State& s) const { return element->auxiliaryStateValue(s, index); }
  void setValue(SimTK::State& s, double v) const { element->setAuxiliaryStateValue(s, index, v); }
};

}  // namespace kneesim
