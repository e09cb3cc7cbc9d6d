#pragma once
// Millard 2012 passive fibre force-length curve (Millard et al. 2013; OpenSim FiberForceLengthCurve): the
// normalized parallel-element force f_PE(l~), l~ = l_M / l_M0, force normalized by max_isometric_force.
//
// Two quintic Bézier elbows (QuinticBezierCurve.h): from (1 + strain_at_zero_force, 0) slope 0 to a low-force
// point (x_low, y_low) with slope stiffness_at_low_force, then to (1 + strain_at_one_norm_force, 1) with slope
// stiffness_at_one_norm_force; x_low = x_zero + min(0.1 / k_iso, 0.1 (x_iso - x_zero)), y_low =
// k_low (x_low - x_foot), x_foot the middle of [x_zero, x_low]. Zero below x_zero, linear with slope k_iso beyond
// x_iso. C2 everywhere. integral() is the normalized stored energy (multiply by F_max l_M0 for joules).
#include <optional>

#include "muscles/QuinticBezierCurve.h"

namespace kneesim::muscles {

// Property names and defaults as OpenSim's FiberForceLengthCurve documents them ("Default Parameter Values",
// fitted to Winters et al. 2010, Fig. 3a). The optional ones are all given or all left out.
struct FiberForceLengthCurveParameters {
  double strain_at_zero_force = 0.0;                       // [1] fibre strain where f_PE starts (OpenSim docs)
  double strain_at_one_norm_force = 0.7;                   // [1] fibre strain at f_PE = 1 (OpenSim docs)
  std::optional<double> stiffness_at_low_force;            // [1] default 0.2 (OpenSim docs)
  std::optional<double> stiffness_at_one_norm_force;       // [1] default 2 / (e1 - e0) = 2.86 (OpenSim docs)
  std::optional<double> curviness;                         // [1] in [0, 1], default 0.75 (OpenSim docs)
};

class FiberForceLengthCurve {
 public:
  // Throws std::invalid_argument naming the property when e0 < e1, k_iso > 1/(e1 - e0),
  // 0 < k_low < 1/(e1 - e0), 0 <= curviness <= 1, or "all optional or none" fails.
  explicit FiberForceLengthCurve(const FiberForceLengthCurveParameters& parameters = {});

  double value(double normFiberLength) const { return curve_.value(normFiberLength); }
  double derivative(double normFiberLength) const { return curve_.derivative(normFiberLength); }
  double secondDerivative(double normFiberLength) const { return curve_.secondDerivative(normFiberLength); }
  // int_{-inf}^{l~} f_PE: the normalized elastic energy of the parallel element.
  double integral(double normFiberLength) const { return curve_.integral(normFiberLength); }
  // l~ at which f_PE = normForce (> 0); 1 + strain_at_zero_force for 0.
  double inverse(double normForce) const { return curve_.inverse(normForce); }

  double stiffnessAtLowForceInUse() const { return kLow_; }
  double stiffnessAtOneNormForceInUse() const { return kIso_; }
  double curvinessInUse() const { return curviness_; }
  const QuinticBezierCurve& curve() const { return curve_; }

 private:
  FiberForceLengthCurve(const FiberForceLengthCurveParameters& p, double kLow, double kIso, double curviness);
  double kLow_, kIso_, curviness_;
  QuinticBezierCurve curve_;
};

}  // namespace kneesim::muscles
