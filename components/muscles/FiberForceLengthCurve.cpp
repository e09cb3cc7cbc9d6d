#include "muscles/FiberForceLengthCurve.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace kneesim::muscles {
namespace {

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument("FiberForceLengthCurve: " + what); }

const FiberForceLengthCurveParameters& checkedStrains(const FiberForceLengthCurveParameters& p) {
  if (!(p.strain_at_one_norm_force > p.strain_at_zero_force))
    fail("strain_at_one_norm_force must be > strain_at_zero_force, got " +
         std::to_string(p.strain_at_one_norm_force) + " <= " + std::to_string(p.strain_at_zero_force));
  const int given = int(p.stiffness_at_low_force.has_value()) + int(p.stiffness_at_one_norm_force.has_value()) +
                    int(p.curviness.has_value());
  if (given != 0 && given != 3)
    fail("stiffness_at_low_force, stiffness_at_one_norm_force and curviness are given together or not at all");
  return p;
}

std::vector<BezierControlPoints> segments(const FiberForceLengthCurveParameters& p, double kLow, double kIso,
                                          double curviness) {
  const double range = p.strain_at_one_norm_force - p.strain_at_zero_force;
  if (!(kIso > 1.0 / range))
    fail("stiffness_at_one_norm_force must be > 1/(strain_at_one_norm_force - strain_at_zero_force) = " +
         std::to_string(1.0 / range) + ", got " + std::to_string(kIso));
  if (!(kLow > 0.0 && kLow < 1.0 / range))
    fail("stiffness_at_low_force must be in (0, 1/(strain_at_one_norm_force - strain_at_zero_force)), got " +
         std::to_string(kLow));
  const double c = scaleCurviness(curviness);
  const double xZero = 1.0 + p.strain_at_zero_force;
  const double xIso = 1.0 + p.strain_at_one_norm_force;
  const double deltaX = std::min(0.1 / kIso, 0.1 * (xIso - xZero));
  const double xLow = xZero + deltaX;
  const double xFoot = xZero + 0.5 * (xLow - xZero);
  const double yLow = kLow * (xLow - xFoot);
  return {cornerControlPoints(xZero, 0.0, 0.0, xLow, yLow, kLow, c),
          cornerControlPoints(xLow, yLow, kLow, xIso, 1.0, kIso, c)};
}

}  // namespace

FiberForceLengthCurve::FiberForceLengthCurve(const FiberForceLengthCurveParameters& parameters)
    : FiberForceLengthCurve(
          checkedStrains(parameters),
          parameters.stiffness_at_low_force.value_or(0.2),  // OpenSim docs default
          parameters.stiffness_at_one_norm_force.value_or(
              2.0 / (parameters.strain_at_one_norm_force - parameters.strain_at_zero_force)),  // OpenSim docs
          parameters.curviness.value_or(0.75)) {}                                               // OpenSim docs

FiberForceLengthCurve::FiberForceLengthCurve(const FiberForceLengthCurveParameters& p, double kLow, double kIso,
                                             double curviness)
    : MillardCurve(QuinticBezierCurve(segments(p, kLow, kIso, curviness))), kLow_(kLow), kIso_(kIso),
      curviness_(curviness) {}

}  // namespace kneesim::muscles
