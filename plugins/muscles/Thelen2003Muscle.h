#pragma once
// Thelen2003Muscle (Thelen 2003, J Biomech Eng 125:70-77, as OpenSim 4's Thelen2003Muscle): a
// PathMuscle with first-order activation dynamics (Eq. 1), Gaussian active and exponential passive
// force-length (Eqs. 2-3), exponential-linear tendon (Eq. 5), pennation at constant fibre width,
// and the fibre velocity from the inverse of the force-velocity relation (Eqs. 6-7, with OpenSim's
// linear extrapolation) — the curves are components/muscles (Thelen2003Curves, FirstOrderActivation,
// FixedWidthPennation).
//
// With l~ = l_M / l_M0, l~_T = l_T / l_Ts, and the fibre-length state l_M (clamped below at
// l_min = max(0.01 l_M0, h / sin(maximum_pennation_angle)), h = l_M0 sin(alpha_0)):
//   cos(alpha) from l_M sin(alpha) = h;   l_T = l_MT - l_M cos(alpha)
//   F_T = F_max f_T(l~_T)                       tendon force = the path's tension
//   F_PE = F_max f_PE(l~)                       passive fibre force
//   f_v = (F_T / cos(alpha) - F_PE) / (a f_L(l~) F_max)   force-velocity multiplier the tendon imposes
//   dl_M/dt = v~(a, f_v) v_max l_M0             (Thelen2003Curves::fiberVelocity); 0 while l_M = l_min
//                                                and shortening
//   da/dt = (u - a) / tau(u, a)                 (FirstOrderActivation), a >= minimum_activation
// ignore_tendon_compliance (KneeSim honours it; OpenSim's Thelen does not offer it): l_T = l_Ts,
// l_M from the pennation, dl_M/dt = cos(alpha) dl_MT/dt, F_T = (a f_L f_v(v~) + f_PE) F_max cos(alpha).
// ignore_activation_dynamics: a = max(u, minimum_activation), no activation state.
//
// Equilibrium at t0: the fibre length where F_T = (a f_L f_v + f_PE) F_max cos(alpha), solved in
// [l_min, the length at which the tendon is just slack]. The fibre velocity in it is OpenSim's split of
// the path speed between the series springs, dl_M/dt cos(alpha) = dl_MT/dt k_T / (k_T + k_M)
// (k_T = dF_T/dl_T, k_M = dF_M/dl_M cos^2(alpha)); at rest (dl_MT/dt = 0) it is 0.
#include "PathMuscle.h"

#include "muscles/FirstOrderActivation.h"
#include "muscles/FixedWidthPennation.h"
#include "muscles/Thelen2003Curves.h"

namespace kneesim::muscles {

class Thelen2003Muscle : public PathMuscle {
  KNEESIM_COMPONENT(Thelen2003Muscle)
 public:
  // OpenSim 4's Thelen2003Muscle: min_control defaults to minimum_activation's default, 0.01.
  Thelen2003Muscle() { minControl.setDefault(0.01); }

  Property<double> activationTimeConstant{this, "activation_time_constant", 0.015, "s", "ta: activation time constant (OpenSim default; Thelen 2003)"};
  Property<double> deactivationTimeConstant{this, "deactivation_time_constant", 0.050, "s", "td: deactivation time constant (OpenSim default; Thelen 2003)"};
  Property<double> FmaxTendonStrain{this, "FmaxTendonStrain", 0.04, "", "e0: tendon strain at max isometric force (OpenSim 4 default; paper 0.033)"};
  Property<double> FmaxMuscleStrain{this, "FmaxMuscleStrain", 0.6, "", "e0M: passive fibre strain at max isometric force (OpenSim default; paper)"};
  Property<double> KshapeActive{this, "KshapeActive", 0.45, "", "gamma: shape factor of the Gaussian active force-length (OpenSim default; paper)"};
  Property<double> KshapePassive{this, "KshapePassive", 5.0, "", "kPE: exponential shape factor of passive force-length (OpenSim default; paper)"};
  Property<double> Af{this, "Af", 0.25, "", "Force-velocity shape factor (OpenSim default; paper)"};
  Property<double> Flen{this, "Flen", 1.4, "", "Maximum normalized lengthening force (OpenSim 4 default; paper 1.8)"};
  Property<double> fvLinearExtrapThreshold{this, "fv_linear_extrap_threshold", 0.95, "",
                                           "Fraction of Flen above which the force-velocity inverse is extrapolated linearly (OpenSim default)"};
  Property<double> maximumPennationAngle{this, "maximum_pennation_angle", 1.4706289056333368, "rad",
                                         "Largest pennation angle, acos(0.1) (OpenSim default): keeps 1/cos(alpha) finite"};
  Property<double> minimumActivation{this, "minimum_activation", 0.01, "", "Floor of excitation and activation (OpenSim default)"};

  void validate(DiagnosticList& out) const override;
  std::unique_ptr<MuscleLaw> makeLaw() const override;

  Thelen2003CurveParameters curveParameters() const;
  FirstOrderActivationParameters activationParameters() const;
  FixedWidthPennationParameters pennationParameters() const;
};

// The equations above, built from a muscle's parameters (exposed for tests and benchmarks).
class Thelen2003Law : public MuscleLaw {
 public:
  Thelen2003Law(const MuscleParameters& muscle, const Thelen2003CurveParameters& curves, const FirstOrderActivationParameters& activation,
                const FixedWidthPennationParameters& pennation, bool rigidTendon, bool activationDynamics);
  bool hasActivationState() const override { return activationDynamics_; }
  bool hasFiberLengthState() const override { return !rigidTendon_; }
  void evaluate(const MuscleInputs& in, MuscleDynamics& out) const override;
  double activationRate(double excitation, double activation) const override;
  double equilibriumFiberLength(const MuscleInputs& in) const override;

  const Thelen2003Curves& curves() const { return curves_; }
  const FixedWidthPennation& pennation() const { return pennation_; }
  const MuscleParameters& parameters() const { return p_; }
  // Tendon force minus fibre force along the tendon [N] at fibre length l_M (the equilibrium residual).
  double equilibriumResidual(const MuscleInputs& in, double fiberLength) const;

 private:
  MuscleParameters p_;
  Thelen2003Curves curves_;
  FirstOrderActivationParameters activation_;
  FixedWidthPennation pennation_;
  bool rigidTendon_, activationDynamics_;
};

}  // namespace kneesim::muscles
