#pragma once
// Thelen 2003 muscle curves (Thelen, J Biomech Eng 125:70-77, 2003), as OpenSim's Thelen2003Muscle evaluates them.
// Lengths normalized by optimal_fiber_length (fibre) or tendon_slack_length (tendon), forces by
// max_isometric_force, fibre velocity by max_contraction_velocity * optimal_fiber_length.
//
//   active force-length  f_L(l~)  = exp(-(l~ - 1)^2 / KshapeActive)                         (paper Eq. 3)
//   passive force-length f_PE(l~) = (exp(KshapePassive (l~ - 1) / FmaxMuscleStrain) - 1) / (exp(KshapePassive) - 1)
//                                   for l~ > 1, 0 below (OpenSim; the paper's Eq. 2 without its negative branch)
//   tendon               f_T(e)   = F_toe (exp(k_toe e / e_toe) - 1) / (exp(k_toe) - 1)   for 0 < e <= e_toe,
//                                   k_lin (e - e_toe) + F_toe                             for e > e_toe, 0 for e <= 0
//     with e = l~_T - 1, F_toe = 0.33, k_toe = 3 (paper Eq. 5) and, instead of the paper's rounded
//     e_toe = 0.609 e0 and k_lin = 1.712 / e0, the exact values of C1 continuity at the toe end (OpenSim):
//     e_toe = 99 e0 e^3 / (166 e^3 - 67), k_lin = 0.67 / (e0 - e_toe), e0 = FmaxTendonStrain; so f_T(e0) = 1.
//   fibre velocity       v~ = (0.25 + 0.75 a) (f - 1) / b,  f = F_M / (a f_L) the force-velocity multiplier,
//                        b = 1 + f / Af                             for f <= 1 (shortening),
//                        b = (2 + 2/Af) (Flen - f) / (Flen - 1)     for f > 1 (lengthening)      (paper Eqs. 6, 7)
//     OpenSim's variant, which makes it invertible: below f = 0 and above f = fv_linear_extrap_threshold * Flen
//     v~ continues along the tangent at those points. fiberVelocity() is that variant; forceVelocity() is its exact
//     inverse (closed form in each of the four pieces), f(v~), the multiplier at a given velocity.
//     At a = 1: f = 0 at v~ = -1 (-max_contraction_velocity), f = 1 at rest, f -> Flen as v~ -> inf (paper form).
// Energies are the closed-form integrals of f_PE and f_T (normalized; times F_max l_M0 or F_max l_Ts for joules).
namespace kneesim::muscles {

// Property names and defaults of OpenSim's Thelen2003Muscle (4.x constructProperties).
struct Thelen2003CurveParameters {
  double FmaxTendonStrain = 0.04;           // [1] tendon strain at max isometric force (OpenSim 4; paper 0.033)
  double FmaxMuscleStrain = 0.6;            // [1] passive fibre strain at max isometric force (paper, OpenSim)
  double KshapeActive = 0.45;               // [1] Gaussian shape factor of f_L (paper, OpenSim)
  double KshapePassive = 5.0;               // [1] exponential shape factor of f_PE (paper, OpenSim)
  double Af = 0.25;                         // [1] force-velocity shape factor (paper, OpenSim)
  double Flen = 1.4;                        // [1] max normalized lengthening force (OpenSim 4; paper 1.8)
  double fv_linear_extrap_threshold = 0.95;  // [1] fraction of Flen above which v~ is extrapolated (OpenSim)
};

class Thelen2003Curves {
 public:
  // Throws std::invalid_argument naming the property when a strain, shape factor or Af is not > 0, Flen <= 1, or
  // the threshold is not in (1/Flen, 1).
  explicit Thelen2003Curves(const Thelen2003CurveParameters& parameters = {});

  double activeForceLength(double normFiberLength) const;
  double activeForceLengthDerivative(double normFiberLength) const;

  double passiveForceLength(double normFiberLength) const;
  double passiveForceLengthDerivative(double normFiberLength) const;
  double passiveEnergy(double normFiberLength) const;  // int_1^{l~} f_PE

  double tendonForceLength(double normTendonLength) const;
  double tendonForceLengthDerivative(double normTendonLength) const;
  double tendonEnergy(double normTendonLength) const;  // int_1^{l~_T} f_T
  double toeStrain() const { return eToe_; }
  double linearStiffness() const { return kLin_; }

  // OpenSim's variant of Eqs. 6-7: v~(a, f) and dv~/df.
  double fiberVelocity(double activation, double forceVelocityMultiplier) const;
  double fiberVelocityDerivative(double activation, double forceVelocityMultiplier) const;
  // Its inverse: f with fiberVelocity(a, f) == v~. Clamped at 0 below the concentric tangent (as OpenSim).
  double forceVelocity(double activation, double normFiberVelocity) const;

  const Thelen2003CurveParameters& parameters() const { return p_; }

 private:
  Thelen2003CurveParameters p_;
  double eToe_ = 0.0, kLin_ = 0.0;
};

}  // namespace kneesim::muscles
