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

#include "muscles/MillardCurve.h"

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

class FiberForceLengthCurve : public MillardCurve {
 public:
  // Throws std::invalid_argument naming the property when e0 < e1, k_iso > 1/(e1 - e0),
  // 0 < k_low < 1/(e1 - e0), 0 <= curviness <= 1, or "all optional or none" fails.
  explicit FiberForceLengthCurve(const FiberForceLengthCurveParameters& parameters = {});

  // value(l~), derivatives; integral(l~) = int f_PE, the normalized elastic energy of the parallel element;
  // inverse(f) = the l~ at which f_PE = f (1 + strain_at_zero_force for 0): see MillardCurve.

  double stiffnessAtLowForceInUse() const { return kLow_; }
  double stiffnessAtOneNormForceInUse() const { return kIso_; }
  double curvinessInUse() const { return curviness_; }

 private:
  FiberForceLengthCurve(const FiberForceLengthCurveParameters& p, double kLow, double kIso, double curviness);
  double kLow_, kIso_, curviness_;
};

}  // namespace kneesim::muscles
