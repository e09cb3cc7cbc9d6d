#pragma once
// Millard 2012 active force-length curve (Millard et al. 2013, J Biomech Eng 135:021005; OpenSim
// ActiveForceLengthCurve): the active force multiplier f_L(l~) of the normalized fibre length l~ = l_M / l_M0.
//
// Five quintic Bézier elbows (QuinticBezierCurve.h) through the corners
//   (l0, minimum_value) slope 0 -> mid steep ascending limb -> mid shallow ascending limb -> (1, 1) slope 0
//   -> mid descending limb -> (l3, minimum_value) slope 0,
// with l0 = min_norm_active_fiber_length, l1 = transition_norm_fiber_length, l3 = max_norm_active_fiber_length,
// the shoulder half-width 0.05 (at l2 = 1) and curviness 1 (fixed, OpenSim ActiveForceLengthCurve::buildCurve).
// The steep ascending limb rises from 0 at l0 to y1 = 1 - shallow_ascending_slope (l2 - 0.05 - l1) at l1; the
// shallow limb rises with slope shallow_ascending_slope to the plateau. Outside [l0, l3] the curve stays at
// minimum_value (slope 0). Peak: f_L(1) = 1, f_L'(1) = 0. C2 everywhere.
#include "muscles/MillardCurve.h"

namespace kneesim::muscles {

// Property names and defaults as OpenSim's ActiveForceLengthCurve documents them ("Default Parameter Values").
struct ActiveForceLengthCurveParameters {
  double min_norm_active_fiber_length = 0.4441;  // [1] steep ascending limb starts; 0.47 - 0.0259 (OpenSim docs)
  double transition_norm_fiber_length = 0.73;    // [1] steep -> shallow ascending limb (OpenSim docs)
  double max_norm_active_fiber_length = 1.8123;  // [1] descending limb ends; Gollapudi & Lin 2009 (OpenSim docs)
  double shallow_ascending_slope = 0.8616;       // [1] slope of the shallow ascending limb (OpenSim docs)
  double minimum_value = 0.1;                    // [1] floor of the curve; > 0 for an equilibrium model (OpenSim docs)
};

class ActiveForceLengthCurve : public MillardCurve {
 public:
  // Throws std::invalid_argument naming the property when
  // 0 < min < transition < 1 < max, 0 <= slope < 1/(1 - transition) or 0 <= minimum_value < 1 fails.
  explicit ActiveForceLengthCurve(const ActiveForceLengthCurveParameters& parameters = {});

  const ActiveForceLengthCurveParameters& parameters() const { return parameters_; }

 private:
  ActiveForceLengthCurveParameters parameters_;
};

}  // namespace kneesim::muscles
