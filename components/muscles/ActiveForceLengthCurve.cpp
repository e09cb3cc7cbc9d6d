#include "muscles/ActiveForceLengthCurve.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace kneesim::muscles {
namespace {

const ActiveForceLengthCurveParameters& validated(const ActiveForceLengthCurveParameters& p) {
  const auto fail = [](const std::string& what) {
    throw std::invalid_argument("ActiveForceLengthCurve: " + what);
  };
  if (!(p.min_norm_active_fiber_length > 0.0 &&
        p.min_norm_active_fiber_length < p.transition_norm_fiber_length))
    fail("min_norm_active_fiber_length must be in (0, transition_norm_fiber_length), got " +
         std::to_string(p.min_norm_active_fiber_length));
  if (!(p.transition_norm_fiber_length < 0.95))
    fail("transition_norm_fiber_length must be < 0.95 (the plateau's shoulder starts there), got " +
         std::to_string(p.transition_norm_fiber_length));
  if (!(p.max_norm_active_fiber_length > 1.05))
    fail("max_norm_active_fiber_length must be > 1.05 (past the plateau's shoulder), got " +
         std::to_string(p.max_norm_active_fiber_length));
  if (!(p.shallow_ascending_slope >= 0.0 && p.shallow_ascending_slope < 1.0 / (1.0 - p.transition_norm_fiber_length)))
    fail("shallow_ascending_slope must be in [0, 1/(1 - transition_norm_fiber_length)), got " +
         std::to_string(p.shallow_ascending_slope));
  if (!(p.minimum_value >= 0.0 && p.minimum_value < 1.0))
    fail("minimum_value must be in [0, 1), got " + std::to_string(p.minimum_value));
  return p;
}

std::vector<BezierControlPoints> segments(const ActiveForceLengthCurveParameters& p) {
  const double c = scaleCurviness(1.0);  // fixed (OpenSim ActiveForceLengthCurve::buildCurve)
  const double x0 = p.min_norm_active_fiber_length;
  const double x1 = p.transition_norm_fiber_length;
  const double x2 = 1.0;
  const double x3 = p.max_norm_active_fiber_length;
  const double ylow = p.minimum_value;
  const double slope = p.shallow_ascending_slope;
  const double xDelta = 0.05 * x2;  // half-width of the plateau's shoulder
  const double xs = x2 - xDelta;
  // Steep ascending limb: from 0 at x0 to y1 at x1, its middle at (x01, y01).
  const double y1 = 1.0 - slope * (xs - x1);
  const double dydx01 = 1.25 * y1 / (x1 - x0);
  const double x01 = x0 + 0.5 * (x1 - x0);
  const double y01 = 0.5 * y1;
  // Shallow ascending limb: its middle.
  const double x1s = x1 + 0.5 * (xs - x1);
  const double y1s = y1 + 0.5 * (1.0 - y1);
  // Descending limb: its middle and slope.
  const double x23 = (x2 + xDelta) + 0.5 * (x3 - (x2 + xDelta));
  const double y23 = 0.5;
  const double dydx23 = -1.0 / ((x3 - xDelta) - (x2 + xDelta));
  return {cornerControlPoints(x0, ylow, 0.0, x01, y01, dydx01, c),
          cornerControlPoints(x01, y01, dydx01, x1s, y1s, slope, c),
          cornerControlPoints(x1s, y1s, slope, x2, 1.0, 0.0, c),
          cornerControlPoints(x2, 1.0, 0.0, x23, y23, dydx23, c),
          cornerControlPoints(x23, y23, dydx23, x3, ylow, 0.0, c)};
}

}  // namespace

ActiveForceLengthCurve::ActiveForceLengthCurve(const ActiveForceLengthCurveParameters& parameters)
    : MillardCurve(QuinticBezierCurve(segments(validated(parameters)))), parameters_(parameters) {}

}  // namespace kneesim::muscles
