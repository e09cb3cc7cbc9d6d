#pragma once
// Millard 2012 inverse force-velocity curve (OpenSim ForceVelocityInverseCurve): the normalized fibre velocity
// v~ at which the force-velocity multiplier is f_V, for an equilibrium muscle that solves for its fibre velocity
// from f_V = (f_T / cos(alpha) - f_PE) / (a f_L). The same four elbows as ForceVelocityCurve.h, inverted; the
// slopes at |v~| = 1 must be > 0 so that every f_V has a velocity (OpenSim's defaults 0.1, below).
#include "muscles/ForceVelocityCurve.h"
#include "muscles/QuinticBezierCurve.h"

namespace kneesim::muscles {

// Property names as ForceVelocityCurve; defaults from OpenSim ForceVelocityInverseCurve::constructProperties.
struct ForceVelocityInverseCurveParameters {
  double concentric_slope_at_vmax = 0.1;                 // [1] > 0 for invertibility (OpenSim)
  double concentric_slope_near_vmax = 0.25;              // [1] (OpenSim)
  double isometric_slope = 5.0;                          // [1] (OpenSim)
  double eccentric_slope_at_vmax = 0.1;                  // [1] > 0 for invertibility (OpenSim)
  double eccentric_slope_near_vmax = 0.15;               // [1] (OpenSim)
  double max_eccentric_velocity_force_multiplier = 1.4;  // [1] (OpenSim)
  double concentric_curviness = 0.6;                     // [1] (OpenSim)
  double eccentric_curviness = 0.9;                      // [1] (OpenSim)
};

class ForceVelocityInverseCurve {
 public:
  // Throws std::invalid_argument as ForceVelocityCurve, and when a slope at vmax is not > 0.
  explicit ForceVelocityInverseCurve(const ForceVelocityInverseCurveParameters& parameters = {});

  // v~ with f_V(v~) = forceVelocityMultiplier, and dv~/df_V there.
  double velocity(double forceVelocityMultiplier) const { return curve_.inverse(forceVelocityMultiplier); }
  double derivative(double forceVelocityMultiplier) const {
    return 1.0 / curve_.derivative(curve_.inverse(forceVelocityMultiplier));
  }
  // The forward curve f_V(v~) that this one inverts.
  const QuinticBezierCurve& forwardCurve() const { return curve_; }

 private:
  QuinticBezierCurve curve_;
};

}  // namespace kneesim::muscles
