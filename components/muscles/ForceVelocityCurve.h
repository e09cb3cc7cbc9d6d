#pragma once
// Millard 2012 force-velocity curve (Millard et al. 2013; OpenSim ForceVelocityCurve): the force multiplier
// f_V(v~) of the normalized fibre velocity v~ = v_M / (max_contraction_velocity l_M0), negative when shortening.
//
// Four quintic Bézier elbows (QuinticBezierCurve.h) through the documented corners
//   (-1, 0) slope concentric_slope_at_vmax -> (-0.9, near-C) slope concentric_slope_near_vmax
//   -> (0, 1) slope isometric_slope -> (0.9, near-E) slope eccentric_slope_near_vmax
//   -> (1, max_eccentric_velocity_force_multiplier) slope eccentric_slope_at_vmax,
// the near points on the average of the two slopes from their end (y = y_end + (s_near + s_end)/2 (x - x_end)),
// concentric_curviness on the two concentric elbows, eccentric_curviness on the eccentric ones. Beyond |v~| = 1
// the curve continues along its end slopes. C2 everywhere.
#include <vector>

#include "muscles/MillardCurve.h"
#include "muscles/QuinticBezierCurve.h"

namespace kneesim::muscles {

// Property names and defaults as OpenSim's ForceVelocityCurve documents them ("Default Parameter Values").
struct ForceVelocityCurveParameters {
  double concentric_slope_at_vmax = 0.0;                 // [1] slope at v~ = -1 (OpenSim docs)
  double concentric_slope_near_vmax = 0.25;              // [1] slope near v~ = -1 (OpenSim docs)
  double isometric_slope = 5.0;                          // [1] slope at v~ = 0; Lieber 2010 p. 55 (OpenSim docs)
  double eccentric_slope_at_vmax = 0.0;                  // [1] slope at v~ = 1 (OpenSim docs)
  double eccentric_slope_near_vmax = 0.15;               // [1] slope near v~ = 1 (OpenSim docs)
  double max_eccentric_velocity_force_multiplier = 1.4;  // [1] f_V(1) (OpenSim docs)
  double concentric_curviness = 0.6;                     // [1] in [0, 1] (OpenSim docs)
  double eccentric_curviness = 0.9;                      // [1] in [0, 1] (OpenSim docs)
};

// The four elbows above. Throws std::invalid_argument naming the property when OpenSim's conditions fail:
// 0 <= slope_at_vmax < slope_near_vmax (concentric < 1, eccentric < fmaxE - 1), isometric_slope > max(1, fmaxE - 1),
// fmaxE > 1, curviness in [0, 1]. `caller` names the curve in the message.
std::vector<BezierControlPoints> forceVelocitySegments(const ForceVelocityCurveParameters& parameters,
                                                       const char* caller);

class ForceVelocityCurve : public MillardCurve {
 public:
  explicit ForceVelocityCurve(const ForceVelocityCurveParameters& parameters = {});

  const ForceVelocityCurveParameters& parameters() const { return parameters_; }

 private:
  ForceVelocityCurveParameters parameters_;
};

}  // namespace kneesim::muscles
