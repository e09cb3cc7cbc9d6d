#pragma once
// The equations of Millard 2012's equilibrium muscle (Millard, Uchida, Seth, Delp 2013, J Biomech Eng 135:021005,
// the "damped equilibrium" model; OpenSim Millard2012EquilibriumMuscle), on the curves of this folder and fixed-width
// pennation. No Simbody: the component (plugins/muscles/Millard2012EquilibriumMuscle) keeps activation and fibre
// length in Simbody states and calls these per state.
//
// Normalized quantities: l~ = l_M / l_M0, v~ = v_M / (v_max l_M0) (negative shortening), l~_T = l_T / l_Ts,
// forces divided by F_max. Along the fibre the force is
//   f_M(l~, v~) = a f_L(l~) f_V(v~) + f_PE(l~) + beta v~                        (paper Eq. 20, beta = fiber_damping)
// and the tendon carries f_T(l~_T) = f_M cos(alpha), the equilibrium of the fibre and the tendon in series.
//  - Elastic tendon (the state is l_M): l_T = l_MT - l_M cos(alpha), and the fibre velocity is the v~ that solves
//      (a f_L f_V(v~) + f_PE + beta v~) cos(alpha) = f_T(l~_T):
//    with beta > 0 by safeguarded Newton on v~ (d/dv~ = a f_L f_V'(v~) + beta >= beta > 0, one root); with beta = 0
//    the closed form v~ = f_V^-1((f_T / cos(alpha) - f_PE) / (a f_L)) (ForceVelocityInverseCurve), which needs
//    a >= minimum_activation > 0 and f_L >= minimum_value > 0.
//  - Rigid tendon (ignore_tendon_compliance; no fibre-length state): l_T = l_Ts, l_M from the path length
//    (FixedWidthPennation), v_M = cos(alpha) v_MT, and the tendon force is f_M cos(alpha).
// The fibre never gets shorter than l_min = max(min_norm_active_fiber_length l_M0, h / sin(maximum_pennation_angle))
// (the active curve is zero below the first, pennation would reach 90 deg below the second): at l_min a shortening
// fibre is held (v_M = 0, "clamped", as OpenSim does).
#include <optional>

#include "muscles/ActiveForceLengthCurve.h"
#include "muscles/FiberForceLengthCurve.h"
#include "muscles/FixedWidthPennation.h"
#include "muscles/ForceVelocityCurve.h"
#include "muscles/ForceVelocityInverseCurve.h"
#include "muscles/TendonForceLengthCurve.h"

namespace kneesim::muscles {

// Property names and defaults of OpenSim 4's Millard2012EquilibriumMuscle (constructProperties) and Muscle.
struct Millard2012EquilibriumParameters {
  double max_isometric_force = 1000.0;           // [N] F_max >= 0 (OpenSim Muscle default)
  double optimal_fiber_length = 0.1;             // [m] l_M0 > 0 (OpenSim Muscle default)
  double tendon_slack_length = 0.2;              // [m] l_Ts > 0 (OpenSim Muscle default)
  double pennation_angle_at_optimal = 0.0;       // [rad] alpha_0 in [0, maximum_pennation_angle) (OpenSim)
  double max_contraction_velocity = 10.0;        // [l_M0/s] v_max > 0 (OpenSim Muscle default)
  double fiber_damping = 0.1;                    // [1] beta >= 0, the damping's force per unit v~ (OpenSim)
  double maximum_pennation_angle = 1.4706289056333368;  // [rad] acos(0.1) (OpenSim)
  double minimum_activation = 0.01;              // [1] floor of a, in [0, 1) (OpenSim)
  bool ignore_tendon_compliance = false;         // rigid tendon (OpenSim)
};

// One evaluation of the muscle at a state: everything a force, a state derivative or an output needs.
struct MillardEvaluation {
  double activation = 0;          // [1] clamped to [minimum_activation, 1]
  double fiberLength = 0;         // [m] l_M (held at l_min when asked for less)
  double normFiberLength = 0;     // [1] l~
  double pennationAngle = 0;      // [rad] alpha
  double cosPennation = 1;        // [1]
  double tendonLength = 0;        // [m] l_T
  double normTendonLength = 0;    // [1] l~_T
  double fiberVelocity = 0;       // [m/s] v_M, dl_M/dt (0 when clamped)
  double normFiberVelocity = 0;   // [1] v~
  double tendonVelocity = 0;      // [m/s] v_T = v_MT - v_M / cos(alpha)
  double activeForceLengthMultiplier = 0;  // [1] f_L(l~)
  double forceVelocityMultiplier = 0;      // [1] f_V(v~)
  double activeFiberForce = 0;    // [N] F_max a f_L f_V, along the fibre
  double passiveFiberForce = 0;   // [N] F_max f_PE
  double dampingForce = 0;        // [N] F_max beta v~ (its power -dampingForce v_M <= 0: it dissipates)
  double fiberForce = 0;          // [N] the sum, along the fibre
  double tendonForce = 0;         // [N] F_max f_T (elastic) or fiberForce cos(alpha) (rigid): the path's tension
  bool clamped = false;           // the fibre is at l_min and would shorten further
  int iterations = 0;             // Newton iterations of the velocity solve (0: closed form)
};

class Millard2012Equilibrium {
 public:
  // Throws std::invalid_argument naming the property when a value is out of range, or (beta = 0 with an elastic
  // tendon) when minimum_activation, the active curve's minimum_value or the force-velocity slopes at v_max are
  // not > 0.
  Millard2012Equilibrium(const Millard2012EquilibriumParameters& parameters,
                         const ActiveForceLengthCurveParameters& activeForceLength,
                         const ForceVelocityCurveParameters& forceVelocity,
                         const FiberForceLengthCurveParameters& fiberForceLength,
                         const TendonForceLengthCurveParameters& tendonForceLength);

  const Millard2012EquilibriumParameters& parameters() const { return p_; }
  double minimumFiberLength() const { return pennation_.minimumFiberLength(); }  // l_min [m]
  double clampActivation(double a) const;

  // Elastic tendon: the state (activation, fibre length) with the path's length and lengthening speed.
  MillardEvaluation evaluate(double activation, double fiberLength, double pathLength, double pathSpeed) const;
  // Rigid tendon: the fibre follows the path.
  MillardEvaluation evaluateRigidTendon(double activation, double pathLength, double pathSpeed) const;
  // Whichever the parameters ask for (fiberLength unused with a rigid tendon).
  MillardEvaluation evaluateAny(double activation, double fiberLength, double pathLength, double pathSpeed) const {
    return p_.ignore_tendon_compliance ? evaluateRigidTendon(activation, pathLength, pathSpeed)
                                       : evaluate(activation, fiberLength, pathLength, pathSpeed);
  }

  // The fibre length at which fibre and tendon are in equilibrium (OpenSim's computeInitialFiberEquilibrium): the
  // root of (a f_L f_V(v~) + f_PE + beta v~) cos(alpha) - f_T(l~_T) in l_M, with the fibre velocity its share of
  // the path speed as two springs in series share it: v_M = cos(alpha) v_MT k_T / (k_T + k_M cos^2(alpha)),
  // k_T = dF_T/dl_T, k_M = max(0, d(a f_L f_V + f_PE)F_max/dl_M) (OpenSim's estimate; zero at rest). Safeguarded
  // Newton in [l_min, the length at tendon slack]; l_min when even there the fibre pulls more than the tendon.
  // `residual` (if given) receives the equation's value there, in N.
  double equilibriumFiberLength(double activation, double pathLength, double pathSpeed,
                                double* residual = nullptr) const;

  // Stored elastic energy [J]: tendon F_max l_Ts int_1^l~T f_T, parallel element F_max l_M0 int f_PE.
  double tendonPotentialEnergy(double tendonLength) const;
  double fiberPotentialEnergy(double fiberLength) const;

  const ActiveForceLengthCurve& activeForceLengthCurve() const { return fL_; }
  const ForceVelocityCurve& forceVelocityCurve() const { return fV_; }
  const FiberForceLengthCurve& fiberForceLengthCurve() const { return fPE_; }
  const TendonForceLengthCurve& tendonForceLengthCurve() const { return fT_; }

 private:
  // Fills the length-level fields of `e` for fibre length l_M and path length l_MT.
  void lengths(MillardEvaluation& e, double fiberLength, double pathLength) const;
  // Fills the forces of `e` for its lengths, activation and v~, given f_V(v~) and f_PE(l~).
  void forces(MillardEvaluation& e, double forceVelocity, double passive) const;

  Millard2012EquilibriumParameters p_;
  ActiveForceLengthCurve fL_;
  ForceVelocityCurve fV_;
  FiberForceLengthCurve fPE_;
  TendonForceLengthCurve fT_;
  std::optional<ForceVelocityInverseCurve> fVInverse_;  // only for beta = 0 with an elastic tendon
  FixedWidthPennation pennation_;
  double tendonIntegralAtSlack_;  // int f_T from the curve's start to l~_T = 1 (0 for OpenSim's curve)
};

}  // namespace kneesim::muscles
