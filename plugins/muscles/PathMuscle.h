#pragma once
// The base of every muscle along a GeometryPath (OpenSim's Muscle): a muscle-tendon unit whose
// tendon force pulls the path's points together (moment arms from the path, wrapping included).
// Its excitation u is the actuator's control, clamped to [min_control, max_control] = [0, 1] by
// default (OpenSim Muscle; a muscle type may lower min_control, as Thelen2003Muscle does to 0.01). The muscle type (Thelen2003Muscle, Millard2012EquilibriumMuscle) gives
// its equations as a MuscleLaw, made once at build from its properties; this base does the rest:
//
//   states   activation a       (unless the law says it has no activation dynamics: a = u)
//            fibre length l_M   (unless the law has a rigid tendon: l_M from l_MT and l_T = l_Ts)
//            as Simbody Z variables of the force subsystem (model/AuxiliaryStates.h), defaults
//            default_activation and default_fiber_length; named "activation" and "fiber_length".
//   per state  MuscleInputs (u, a, l_M, l_MT = path length, dl_MT/dt = path lengthening speed)
//            -> MuscleLaw::evaluate -> MuscleDynamics, kept in a lazy cache entry of the force
//            subsystem (valid from Velocity, invalidated by q, u, t and z), computed once per state;
//   force    tension tendon_force along the path (BuiltPath::applyTension);
//   rates    da/dt and dl_M/dt (the MuscleDynamics' activationRate and fiberVelocity) as the Z
//            derivatives, in realizeAcceleration;
//   energy   the law's stored elastic energy (tendon + passive fibre) as potential energy (OpenSim).
//   t0       equilibrate(): l_M = MuscleLaw::equilibriumFiberLength (tendon force = fibre force x
//            cos(pennation)); activation is left as it is (OpenSim's equilibrateMuscles).
//
// Units: lengths m, speeds m/s, forces N, angles rad; normalized lengths by optimal_fiber_length,
// normalized fibre velocity by max_contraction_velocity x optimal_fiber_length.
#include "model/AuxiliaryStates.h"
#include "model/Coordinate.h"
#include "model/Force.h"
#include "paths/GeometryPath.h"

#include <memory>

namespace kneesim::muscles {

// The muscle-tendon parameters every muscle has (OpenSim Muscle's properties).
struct MuscleParameters {
  double maxIsometricForce = 1000;  // F_max [N]
  double optimalFiberLength = 0.1;  // l_M0 [m]
  double tendonSlackLength = 0.2;   // l_Ts [m]
  double pennationAngleAtOptimal = 0;  // alpha_0 [rad]
  double maxContractionVelocity = 10;  // v_max [l_M0 / s]
};

// What a muscle's equations need at one state.
struct MuscleInputs {
  double excitation = 0;          // u [1]: the control, clamped to [min_control, max_control]
  double activation = 0;          // a [1]: the state, or u for a law without activation dynamics
  double fiberLength = 0;         // l_M [m]: the state; NaN for a law with a rigid tendon
  double muscleTendonLength = 0;  // l_MT [m]: the path length
  double muscleTendonSpeed = 0;   // dl_MT/dt [m/s]: the path's lengthening speed
};

// What they give at that state (the cached values, and the muscle's outputs).
struct MuscleDynamics {
  double excitation = 0;              // u [1]
  double activation = 0;              // a [1]
  double activationRate = 0;          // da/dt [1/s] (0 without activation dynamics)
  double fiberLength = 0;             // l_M [m]
  double fiberVelocity = 0;           // dl_M/dt [m/s] (the fibre-length state's derivative)
  double normalizedFiberLength = 0;   // l_M / l_M0
  double normalizedFiberVelocity = 0; // (dl_M/dt) / (v_max l_M0)
  double pennationAngle = 0;          // alpha [rad]
  double cosPennation = 1;            // cos(alpha)
  double tendonLength = 0;            // l_T [m]
  double tendonStrain = 0;            // (l_T - l_Ts) / l_Ts
  double activeFiberForce = 0;        // a f_L f_V F_max [N], along the fibre
  double passiveFiberForce = 0;       // f_PE F_max (+ damping, if the law has it) [N], along the fibre
  double fiberForce = 0;              // active + passive [N], along the fibre
  double tendonForce = 0;             // [N], the tension along the path; fibreForce cos(alpha) in equilibrium
  double fiberPotentialEnergy = 0;    // F_max l_M0 int f_PE [J]
  double tendonPotentialEnergy = 0;   // F_max l_Ts int f_T [J]
};

// A muscle type's equations, made once from its properties at build (immutable; no per-state data;
// evaluation allocates nothing).
class MuscleLaw {
 public:
  virtual ~MuscleLaw() = default;
  // Which states it has (ignore_activation_dynamics, ignore_tendon_compliance).
  virtual bool hasActivationState() const = 0;
  virtual bool hasFiberLengthState() const = 0;
  // Everything at one state. For a law with a fibre-length state, fiberVelocity is the state's
  // derivative; for one without, the velocity from the path speed.
  virtual void evaluate(const MuscleInputs& in, MuscleDynamics& out) const = 0;
  // The activationRate that evaluate() gives for excitation u and activation a (0 without activation dynamics),
  // which depends on nothing else (first-order activation, muscles/FirstOrderActivation.h): computed muscle control's
  // activation bisection asks it ~10^4 times per window at one state (tools/KneeCMCController.cpp, step 4), where
  // evaluate() would also redo the path's lengthening speed and the whole contraction each time.
  virtual double activationRate(double excitation, double activation) const = 0;
  // The fibre length [m] at which tendon force = fibre force x cos(pennation) for these inputs
  // (in.fiberLength: the current value, a starting guess). Only called when hasFiberLengthState().
  // Throws std::runtime_error saying why when there is none.
  virtual double equilibriumFiberLength(const MuscleInputs& in) const = 0;
};

class PathMuscle : public Actuator {
 public:
  static constexpr const char* ClassTypeName = "PathMuscle";
  PathMuscle();
  bool isMuscle() const override { return true; }

  ObjectProperty<paths::GeometryPath> path{this, "geometrypath", "The path of the muscle-tendon unit (OpenSim's <GeometryPath>)", true};
  Property<double> optimalForce{this, "optimal_force", 1.0, "N",
                                "OpenSim PathActuator's force per unit control; not used by muscles (they use max_isometric_force)"};
  Property<double> maxIsometricForce{this, "max_isometric_force", 1000.0, "N", "F_max: force of the fibres at optimal length and rest (OpenSim default)"};
  Property<double> optimalFiberLength{this, "optimal_fiber_length", 0.1, "m", "l_M0: fibre length of peak active force (OpenSim default)"};
  Property<double> tendonSlackLength{this, "tendon_slack_length", 0.2, "m", "l_Ts: tendon length below which it carries no force (OpenSim default)"};
  Property<double> pennationAngleAtOptimal{this, "pennation_angle_at_optimal", 0.0, "rad",
                                           "alpha_0: angle between fibres and tendon at optimal fibre length (OpenSim default)"};
  Property<double> maxContractionVelocity{this, "max_contraction_velocity", 10.0, "l_M0/s",
                                          "v_max: maximum shortening speed of the fibres, in optimal lengths per second (OpenSim default)"};
  Property<bool> ignoreTendonCompliance{this, "ignore_tendon_compliance", false, "",
                                        "Rigid tendon (l_T = tendon_slack_length): no fibre-length state (OpenSim)"};
  Property<bool> ignoreActivationDynamics{this, "ignore_activation_dynamics", false, "",
                                          "Activation equals excitation: no activation state (OpenSim)"};
  Property<double> defaultActivation{this, "default_activation", 0.05, "", "Initial activation (OpenSim default)"};
  Property<double> defaultFiberLength{this, "default_fiber_length", 0.1, "m", "Initial fibre length before equilibration (OpenSim: optimal_fiber_length's default, 0.1)"};
  Property<std::vector<std::string>> momentArmCoordinates{
      this, "moment_arm_coordinates", std::vector<std::string>{}, "",
      "KneeSim: coordinates whose moment arms are outputs moment_arm_COORD (m, or m/m for a translation); none by default"};

  // Checks of the common properties: l_M0 > 0, l_Ts > 0, F_max >= 0, 0 <= alpha_0 < 90 deg, v_max > 0,
  // a path, moment_arm_coordinates that name coordinates of the model. A muscle type calls it from its
  // own validate().
  void validate(DiagnosticList& out) const override;
  void addToSystem(ModelBuildContext& context) const override;

  MuscleParameters parameters() const;

 protected:
  // For the muscle types' validate(): where an error about `p` points (its line, or the muscle's when the value is
  // a default); p > 0 and finite; and the checks every fixed-width-pennation, first-order-activation muscle shares:
  // minimum_activation in [0, 1), maximum_pennation_angle in (0, pi/2] and above pennation_angle_at_optimal.
  void requirePositive(const Property<double>& p, const char* fix, DiagnosticList& out) const;
  void validateActivationFloorAndPennationLimit(const Property<double>& minimumActivation,
                                                const Property<double>& maximumPennationAngle, DiagnosticList& out) const;

 public:
  // The muscle type's equations (called once per build; properties already validated).
  virtual std::unique_ptr<MuscleLaw> makeLaw() const = 0;

  // Outputs: excitation, activation, fiber_length, fiber_velocity, pennation_angle, tendon_length,
  // tendon_force, active_fiber_force, passive_fiber_force, normalized_fiber_length,
  // normalized_fiber_velocity (OpenSim's output names), then moment_arm_COORD for each of
  // moment_arm_coordinates.
  std::vector<std::string> outputNames() const override;
  void computeOutputs(const SimTK::State& s, double* values) const override;

  // Per state (built model; the state realized to Velocity). Each finds the muscle's element in its
  // model (for outputs, tools and tests; a step does not look anything up).
  const MuscleDynamics& dynamics(const SimTK::State& s) const;
  double length(const SimTK::State& s) const;            // l_MT [m]
  double lengtheningSpeed(const SimTK::State& s) const;  // dl_MT/dt [m/s]
  // Moment arm about `coordinate` [m or m/rad's m]: r = -dl_MT/dq, from the generalized force a unit
  // tension along the path applies (wrapping included). State realized to Position.
  double momentArm(const SimTK::State& s, const Coordinate& coordinate) const;
  // The states, by value (model/AuxiliaryStates.h has the generic access).
  double activation(const SimTK::State& s) const { return dynamics(s).activation; }
  double fiberLength(const SimTK::State& s) const { return dynamics(s).fiberLength; }
  void setActivation(SimTK::State& s, double activation) const;     // no-op without an activation state
  void setFiberLength(SimTK::State& s, double fiberLength) const;   // no-op without a fibre-length state
  // equilibrate() of this muscle alone (state realized to Velocity).
  void equilibrate(SimTK::State& s) const;

  // For computed muscle control (model/Force.h): f = (a f_L f_V F_max + passive) cos(alpha), the fibre
  // force along the tendon with the fibre length and speed of the state held; the path's generalized forces per newton of tension;
  // the tendon force; the law's activation dynamics.
  ForceLine forceLine(const SimTK::State& s) const override;
  void addUnitGeneralizedForces(const SimTK::State& s, SimTK::Vector& tau) const override;
  double actuation(const SimTK::State& s) const override { return dynamics(s).tendonForce; }
  bool hasActivationDynamics() const override;
  double activationLevel(const SimTK::State& s) const override { return activation(s); }
  double activationRate(const SimTK::State& s, double excitation, double activation) const override;
};

}  // namespace kneesim::muscles
