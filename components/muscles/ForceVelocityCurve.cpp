#include "muscles/ForceVelocityCurve.h"

#include <stdexcept>
#include <string>

namespace kneesim::muscles {

std::vector<BezierControlPoints> forceVelocitySegments(const ForceVelocityCurveParameters& p, const char* caller) {
  const auto fail = [caller](const std::string& what) {
    throw std::invalid_argument(std::string(caller) + ": " + what);
  };
  const double fmaxE = p.max_eccentric_velocity_force_multiplier;
  if (!(fmaxE > 1.0))
    fail("max_eccentric_velocity_force_multiplier must be > 1, got " + std::to_string(fmaxE));
  if (!(p.concentric_slope_at_vmax >= 0.0 && p.concentric_slope_at_vmax < 1.0))
    fail("concentric_slope_at_vmax must be in [0, 1), got " + std::to_string(p.concentric_slope_at_vmax));
  if (!(p.concentric_slope_near_vmax > p.concentric_slope_at_vmax && p.concentric_slope_near_vmax <= 1.0))
    fail("concentric_slope_near_vmax must be in (concentric_slope_at_vmax, 1], got " +
         std::to_string(p.concentric_slope_near_vmax));
  if (!(p.isometric_slope > 1.0 && p.isometric_slope > fmaxE - 1.0))
    fail("isometric_slope must be > max(1, max_eccentric_velocity_force_multiplier - 1), got " +
         std::to_string(p.isometric_slope));
  if (!(p.eccentric_slope_at_vmax >= 0.0 && p.eccentric_slope_at_vmax < fmaxE - 1.0))
    fail("eccentric_slope_at_vmax must be in [0, max_eccentric_velocity_force_multiplier - 1), got " +
         std::to_string(p.eccentric_slope_at_vmax));
  if (!(p.eccentric_slope_near_vmax >= p.eccentric_slope_at_vmax && p.eccentric_slope_near_vmax < fmaxE - 1.0))
    fail("eccentric_slope_near_vmax must be in [eccentric_slope_at_vmax, max_eccentric_velocity_force_multiplier"
         " - 1), got " + std::to_string(p.eccentric_slope_near_vmax));
  const double cC = scaleCurviness(p.concentric_curviness);
  const double cE = scaleCurviness(p.eccentric_curviness);

  const double xC = -1.0, yC = 0.0;
  const double xNearC = -0.9;
  const double yNearC = yC + 0.5 * (p.concentric_slope_near_vmax + p.concentric_slope_at_vmax) * (xNearC - xC);
  const double xIso = 0.0, yIso = 1.0;
  const double xE = 1.0, yE = fmaxE;
  const double xNearE = 0.9;
  const double yNearE = yE + 0.5 * (p.eccentric_slope_near_vmax + p.eccentric_slope_at_vmax) * (xNearE - xE);
  return {cornerControlPoints(xC, yC, p.concentric_slope_at_vmax, xNearC, yNearC, p.concentric_slope_near_vmax, cC),
          cornerControlPoints(xNearC, yNearC, p.concentric_slope_near_vmax, xIso, yIso, p.isometric_slope, cC),
          cornerControlPoints(xIso, yIso, p.isometric_slope, xNearE, yNearE, p.eccentric_slope_near_vmax, cE),
          cornerControlPoints(xNearE, yNearE, p.eccentric_slope_near_vmax, xE, yE, p.eccentric_slope_at_vmax, cE)};
}

ForceVelocityCurve::ForceVelocityCurve(const ForceVelocityCurveParameters& parameters)
    : MillardCurve(QuinticBezierCurve(forceVelocitySegments(parameters, "ForceVelocityCurve"))),
      parameters_(parameters) {}

}  // namespace kneesim::muscles
