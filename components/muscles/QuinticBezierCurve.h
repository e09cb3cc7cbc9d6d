#pragma once
// A curve y(x) made of quintic Bézier segments, as Millard et al. (2013, J Biomech Eng 135:021005, appendix)
// build their muscle curves.
//
// Segment k is the parametric curve (x(u), y(u)) = sum_i B_i,5(u) P_i, u in [0, 1], with six control points.
// cornerControlPoints() places them the way the paper does for one "elbow" between two points with given
// slopes: the two end tangents meet at a corner C; the inner control points are
//   P0 = start,  P1 = P2 = start + c (C - start),  P3 = P4 = end + c (C - end),  P5 = end,
// with c = scaleCurviness(curviness) = 0.1 + 0.8 curviness. Doubling P1 and P3 makes B''(u) parallel to B'(u)
// at both ends, so d2y/dx2 = 0 there: consecutive segments that share an end point and slope join C2, and the
// linear extrapolations beyond the first and last segment (y'' = 0) join C2 as well.
//
// Evaluation of y at x: x(u) is monotone on each segment (the x control points are non-decreasing), so u is
// found by safeguarded Newton on x(u) - x, then y, dy/dx = y_u/x_u and d2y/dx2 = (y_uu x_u - y_u x_uu)/x_u^3.
// The integral int y dx over a segment is int y(u) x'(u) du, a degree-9 polynomial in u, integrated exactly by
// five-point Gauss-Legendre. The inverse x(y) exists where the y control points are non-decreasing too.
//
// Immutable once built: every method is const, none allocates.
#include <array>
#include <cstddef>
#include <vector>

namespace kneesim::muscles {

// The six control points of one quintic Bézier segment.
struct BezierControlPoints {
  std::array<double, 6> x{};
  std::array<double, 6> y{};
};

// Value and the first two derivatives of a curve at one x.
struct CurvePoint {
  double value = 0.0;
  double first = 0.0;   // dy/dx
  double second = 0.0;  // d2y/dx2
};

// Maps the user's curviness in [0, 1] to the control-point fraction 0.1 + 0.8 curviness (Millard 2013; OpenSim
// SmoothSegmentedFunctionFactory::scaleCurviness). Throws std::invalid_argument outside [0, 1].
double scaleCurviness(double curviness);

// Control points of the elbow from (x0, y0) with slope dydx0 to (x1, y1) with slope dydx1 (see above), with
// c = scaleCurviness(curviness) already applied. Parallel slopes put the corner at the mid-x. Throws
// std::invalid_argument when the corner is not between the two points (the tangents would make an 'S').
BezierControlPoints cornerControlPoints(double x0, double y0, double dydx0, double x1, double y1, double dydx1,
                                        double c);

class QuinticBezierCurve {
 public:
  // Segments left to right; each must start where the previous one ends. Throws std::invalid_argument when the
  // list is empty, a segment's x control points decrease, or two segments do not meet.
  explicit QuinticBezierCurve(const std::vector<BezierControlPoints>& segments);

  double value(double x) const { return evaluate(x).value; }
  double derivative(double x) const { return evaluate(x).first; }
  double secondDerivative(double x) const { return evaluate(x).second; }
  CurvePoint evaluate(double x) const;

  // int_{domainStart}^{x} y dx', the extrapolations included (negative for x < domainStart when y > 0 there).
  double integral(double x) const;

  // The x at which value(x) == y. Only for a non-decreasing curve (isMonotone()); a y the curve never takes
  // (beyond a flat extrapolation) throws std::domain_error; on a flat stretch the left-most x is returned.
  double inverse(double y) const;
  bool isMonotone() const { return monotone_; }

  double domainStart() const { return segments_.front().x0; }
  double domainEnd() const { return segments_.back().x1; }
  std::size_t segmentCount() const { return segments_.size(); }
  // Segment k at parameter u in [0, 1]: for inspection (continuity at the joints is a property of the
  // construction that tests check at u = 0 and u = 1 exactly).
  CurvePoint evaluateSegment(std::size_t k, double u) const;
  double segmentStart(std::size_t k) const { return segments_[k].x0; }

 private:
  struct Segment {
    std::array<double, 6> ax{};  // x(u) = sum_j ax[j] u^j
    std::array<double, 6> ay{};  // y(u) = sum_j ay[j] u^j
    double x0 = 0.0, x1 = 0.0, y0 = 0.0, y1 = 0.0;
    double integralAtStart = 0.0;  // int_{domainStart}^{x0} y dx
  };
  std::size_t segmentAt(double x) const;
  double parameterAtX(const Segment& s, double x) const;
  double parameterAtY(const Segment& s, double y) const;
  double integralWithin(const Segment& s, double u) const;

  std::vector<Segment> segments_;
  CurvePoint left_;   // at domainStart: the left extrapolation's value and slope
  CurvePoint right_;  // at domainEnd
  bool monotone_ = false;
};

}  // namespace kneesim::muscles
