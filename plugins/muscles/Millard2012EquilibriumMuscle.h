#pragma once
// Millard2012EquilibriumMuscle (Millard, Uchida, Seth, Delp 2013, J Biomech Eng 135:021005, the damped equilibrium
// model; as OpenSim 4's Millard2012EquilibriumMuscle): a PathMuscle whose equations are
// components/muscles/Millard2012Equilibrium (the fibre-velocity solve with damping, the force-velocity inverse
// without, the rigid tendon, the shortest fibre; the equations and sources are in that header) with first-order
// activation (components/muscles/FirstOrderActivation, as OpenSim's Millard), on the four curve objects of its XML
// (MillardCurveObjects.h). Property names and defaults are OpenSim 4's; an .osim <defaults> block may give any of
// them, the curve objects' included (the reader applies it).
//
// States (PathMuscle): activation unless ignore_activation_dynamics (then a = max(u, minimum_activation)); fibre
// length unless ignore_tendon_compliance (then l_M follows the path with l_T = tendon_slack_length).
// Equilibrium at t0 (PathMuscle::equilibrate): Millard2012Equilibrium::equilibriumFiberLength, (a f_L f_V + f_PE +
// beta v~) cos(alpha) = f_T, with the fibre's share of the path speed split between the series springs as the
// stiffnesses do (OpenSim's estimate; zero at rest).
#include "MillardCurveObjects.h"
#include "PathMuscle.h"

#include "muscles/FirstOrderActivation.h"
#include "muscles/Millard2012Equilibrium.h"

namespace kneesim::muscles {

class Millard2012EquilibriumMuscle : public PathMuscle {
  KNEESIM_COMPONENT(Millard2012EquilibriumMuscle)
  static constexpr Millard2012EquilibriumParameters kDefault{};
  static constexpr FirstOrderActivationParameters kActivation = millard2012ActivationDefaults();

 public:
  Property<double> fiberDamping{this, "fiber_damping", kDefault.fiber_damping, "",
                                "beta: fibre damping force per unit normalized velocity, in units of F_max (OpenSim default)"};
  Property<double> activationTimeConstant{this, "activation_time_constant", kActivation.activation_time_constant, "s",
                                          "Activation time constant (OpenSim Millard default)"};
  Property<double> deactivationTimeConstant{this, "deactivation_time_constant", kActivation.deactivation_time_constant,
                                            "s", "Deactivation time constant (OpenSim Millard default)"};
  Property<double> minimumActivation{this, "minimum_activation", kDefault.minimum_activation, "",
                                     "Floor of excitation and activation (OpenSim default)"};
  Property<double> maximumPennationAngle{this, "maximum_pennation_angle", kDefault.maximum_pennation_angle, "rad",
                                         "Largest pennation angle, acos(0.1) (OpenSim default): keeps 1/cos(alpha) finite"};
  // OpenSim's unnamed properties: the XML names each by its type (<ActiveForceLengthCurve name="...">); absent, the
  // curve has its documented defaults.
  ObjectProperty<osim::ActiveForceLengthCurve> activeForceLengthCurve{this, "active_force_length_curve",
                                                                     "f_L(l~) (<ActiveForceLengthCurve>)"};
  ObjectProperty<osim::ForceVelocityCurve> forceVelocityCurve{this, "force_velocity_curve",
                                                             "f_V(v~) (<ForceVelocityCurve>)"};
  ObjectProperty<osim::FiberForceLengthCurve> fiberForceLengthCurve{this, "fiber_force_length_curve",
                                                                   "f_PE(l~) (<FiberForceLengthCurve>)"};
  ObjectProperty<osim::TendonForceLengthCurve> tendonForceLengthCurve{this, "tendon_force_length_curve",
                                                                     "f_T(l~_T) (<TendonForceLengthCurve>)"};

  void validate(DiagnosticList& out) const override;
  std::unique_ptr<MuscleLaw> makeLaw() const override;

  Millard2012EquilibriumParameters equilibriumParameters() const;
  FirstOrderActivationParameters activationParameters() const;
  ActiveForceLengthCurveParameters activeForceLengthParameters() const;
  ForceVelocityCurveParameters forceVelocityParameters() const;
  FiberForceLengthCurveParameters fiberForceLengthParameters() const;
  TendonForceLengthCurveParameters tendonForceLengthParameters() const;
};

// The muscle's equations as the PathMuscle base asks for them (exposed for tests and benchmarks).
class Millard2012Law : public MuscleLaw {
 public:
  Millard2012Law(Millard2012Equilibrium equations, const FirstOrderActivationParameters& activation,
                 bool activationDynamics);
  bool hasActivationState() const override { return activationDynamics_; }
  bool hasFiberLengthState() const override { return !equations_.parameters().ignore_tendon_compliance; }
  void evaluate(const MuscleInputs& in, MuscleDynamics& out) const override;
  double activationRate(double excitation, double activation) const override;
  double equilibriumFiberLength(const MuscleInputs& in) const override;

  const Millard2012Equilibrium& equations() const { return equations_; }
  // The full evaluation (damping force, clamping, iterations) at these inputs.
  MillardEvaluation evaluation(const MuscleInputs& in) const;

 private:
  Millard2012Equilibrium equations_;
  FirstOrderActivationParameters activation_;
  bool activationDynamics_;
};

}  // namespace kneesim::muscles
