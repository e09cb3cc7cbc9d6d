#include "muscles/ForceVelocityInverseCurve.h"

#include <stdexcept>
#include <string>

namespace kneesim::muscles {
namespace {

ForceVelocityCurveParameters forwardParameters(const ForceVelocityInverseCurveParameters& p) {
  if (!(p.concentric_slope_at_vmax > 0.0))
    throw std::invalid_argument("ForceVelocityInverseCurve: concentric_slope_at_vmax must be > 0 to invert, got " +
                                std::to_string(p.concentric_slope_at_vmax));
  if (!(p.eccentric_slope_at_vmax > 0.0))
    throw std::invalid_argument("ForceVelocityInverseCurve: eccentric_slope_at_vmax must be > 0 to invert, got " +
                                std::to_string(p.eccentric_slope_at_vmax));
  return {p.concentric_slope_at_vmax, p.concentric_slope_near_vmax, p.isometric_slope, p.eccentric_slope_at_vmax,
          p.eccentric_slope_near_vmax, p.max_eccentric_velocity_force_multiplier, p.concentric_curviness,
          p.eccentric_curviness};
}

}  // namespace

ForceVelocityInverseCurve::ForceVelocityInverseCurve(const ForceVelocityInverseCurveParameters& parameters)
    : curve_(forceVelocitySegments(forwardParameters(parameters), "ForceVelocityInverseCurve")) {}

}  // namespace kneesim::muscles
