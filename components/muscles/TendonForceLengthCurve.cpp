#include "muscles/TendonForceLengthCurve.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace kneesim::muscles {
namespace {

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument("TendonForceLengthCurve: " + what); }

std::vector<BezierControlPoints> segments(double e0, double kIso, double fToe, double curviness, int given) {
  if (given != 0 && given != 3)
    fail("stiffness_at_one_norm_force, norm_force_at_toe_end and curviness are given together or not at all");
  if (!(e0 > 0.0)) fail("strain_at_one_norm_force must be > 0, got " + std::to_string(e0));
  if (!(kIso > 1.0 / e0))
    fail("stiffness_at_one_norm_force must be > 1/strain_at_one_norm_force = " + std::to_string(1.0 / e0) +
         ", got " + std::to_string(kIso));
  if (!(fToe > 0.0 && fToe < 1.0)) fail("norm_force_at_toe_end must be in (0, 1), got " + std::to_string(fToe));
  const double c = scaleCurviness(curviness);
  const double xIso = 1.0 + e0;
  const double xToe = (fToe - 1.0) / kIso + xIso;  // where the toe meets the linear stretch
  const double xFoot = 1.0 + (xToe - 1.0) / 10.0;  // keeps the toe's second derivative bounded
  const double yToeMid = 0.5 * fToe;
  const double xToeMid = (yToeMid - 1.0) / kIso + xIso;
  const double dydxToeMid = yToeMid / (xToeMid - xFoot);
  const double xToeCtrl = xFoot + 0.5 * (xToeMid - xFoot);
  const double yToeCtrl = dydxToeMid * (xToeCtrl - xFoot);
  return {cornerControlPoints(1.0, 0.0, 0.0, xToeCtrl, yToeCtrl, dydxToeMid, c),
          cornerControlPoints(xToeCtrl, yToeCtrl, dydxToeMid, xToe, fToe, kIso, c)};
}

}  // namespace

TendonForceLengthCurve::TendonForceLengthCurve(const TendonForceLengthCurveParameters& p)
    : TendonForceLengthCurve(p.strain_at_one_norm_force,
                             p.stiffness_at_one_norm_force.value_or(1.375 / p.strain_at_one_norm_force),  // docs
                             p.norm_force_at_toe_end.value_or(2.0 / 3.0),                                 // docs
                             p.curviness.value_or(0.5),                                                   // docs
                             int(p.stiffness_at_one_norm_force.has_value()) + int(p.norm_force_at_toe_end.has_value()) +
                                 int(p.curviness.has_value())) {}

TendonForceLengthCurve::TendonForceLengthCurve(double e0, double kIso, double fToe, double curviness, int given)
    : MillardCurve(QuinticBezierCurve(segments(e0, kIso, fToe, curviness, given))), e0_(e0), kIso_(kIso), fToe_(fToe),
      curviness_(curviness) {}

}  // namespace kneesim::muscles
