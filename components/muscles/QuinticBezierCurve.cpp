#include "muscles/QuinticBezierCurve.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace kneesim::muscles {
namespace {

// Power-basis coefficients of a quintic Bézier: a_j = C(5,j) sum_{i<=j} (-1)^(j-i) C(j,i) P_i.
std::array<double, 6> powerCoefficients(const std::array<double, 6>& p) {
  return {p[0],
          5.0 * (p[1] - p[0]),
          10.0 * (p[2] - 2.0 * p[1] + p[0]),
          10.0 * (p[3] - 3.0 * p[2] + 3.0 * p[1] - p[0]),
          5.0 * (p[4] - 4.0 * p[3] + 6.0 * p[2] - 4.0 * p[1] + p[0]),
          p[5] - 5.0 * p[4] + 10.0 * p[3] - 10.0 * p[2] + 5.0 * p[1] - p[0]};
}

struct Poly3 {
  double f, d1, d2;
};

// f(u), f'(u), f''(u) of sum_j a_j u^j by Horner.
Poly3 evalPoly(const std::array<double, 6>& a, double u) {
  const double f = a[0] + u * (a[1] + u * (a[2] + u * (a[3] + u * (a[4] + u * a[5]))));
  const double d1 = a[1] + u * (2.0 * a[2] + u * (3.0 * a[3] + u * (4.0 * a[4] + u * 5.0 * a[5])));
  const double d2 = 2.0 * a[2] + u * (6.0 * a[3] + u * (12.0 * a[4] + u * 20.0 * a[5]));
  return {f, d1, d2};
}

bool nonDecreasing(const std::array<double, 6>& p) {
  for (int i = 1; i < 6; ++i)
    if (p[i] < p[i - 1]) return false;
  return true;
}

// Root of the non-decreasing g(u) = f(u) - target on [0, 1] (g(0) <= 0 <= g(1)) by Newton kept inside a
// shrinking bracket, bisecting whenever a step would leave it.
double solveMonotone(const std::array<double, 6>& a, double target) {
  double lo = 0.0, hi = 1.0;
  const double f0 = a[0];
  const double f1 = evalPoly(a, 1.0).f;
  const double span = f1 - f0;
  if (!(span > 0.0)) return 0.0;
  double u = std::clamp((target - f0) / span, 0.0, 1.0);
  const double tol = 1e-15 * (std::abs(f0) + std::abs(f1) + std::abs(span));
  for (int iter = 0; iter < 100; ++iter) {
    const Poly3 p = evalPoly(a, u);
    const double g = p.f - target;
    if (std::abs(g) <= tol) return u;
    if (g < 0.0) lo = u; else hi = u;
    double next = (p.d1 > 0.0) ? u - g / p.d1 : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (hi - lo <= 4.0 * std::numeric_limits<double>::epsilon()) return next;
    u = next;
  }
  return u;
}

// Five-point Gauss-Legendre on [0, 1]: exact for polynomials up to degree 9. Nodes (1 + xi)/2 and weights w/2
// of the rule on [-1, 1]: xi = 0, +-sqrt(5 -+ 2 sqrt(10/7))/3; w = 128/225, (322 +- 13 sqrt(70))/900.
constexpr std::array<double, 5> kGaussNodes = {0.04691007703066802, 0.23076534494715845, 0.5,
                                               0.7692346550528415, 0.9530899229693319};
constexpr std::array<double, 5> kGaussWeights = {0.11846344252809454, 0.23931433524968324, 0.28444444444444444,
                                                 0.23931433524968324, 0.11846344252809454};

}  // namespace

double scaleCurviness(double curviness) {
  if (!(curviness >= 0.0 && curviness <= 1.0))
    throw std::invalid_argument("curviness must be in [0, 1], got " + std::to_string(curviness) +
                                "; 0 is nearly straight, 1 fills the corner");
  return 0.1 + 0.8 * curviness;
}

BezierControlPoints cornerControlPoints(double x0, double y0, double dydx0, double x1, double y1, double dydx1,
                                        double c) {
  // The corner: intersection of y = y0 + dydx0 (x - x0) and y = y1 + dydx1 (x - x1).
  double xC = 0.5 * (x0 + x1);
  if (std::abs(dydx0 - dydx1) > std::sqrt(std::numeric_limits<double>::epsilon()))
    xC = (y1 - y0 - x1 * dydx1 + x0 * dydx0) / (dydx0 - dydx1);
  const double yC = (xC - x1) * dydx1 + y1;
  // A 'C'-shaped elbow needs the chord longer than either leg to the corner.
  const double leg0 = (xC - x0) * (xC - x0) + (yC - y0) * (yC - y0);
  const double leg1 = (xC - x1) * (xC - x1) + (yC - y1) * (yC - y1);
  const double chord = (x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0);
  if (!(chord > leg0 && chord > leg1))
    throw std::invalid_argument("quintic Bézier corner from (" + std::to_string(x0) + ", " + std::to_string(y0) +
                                ") to (" + std::to_string(x1) + ", " + std::to_string(y1) +
                                "): the end slopes meet outside the two points; change the curve's slopes");
  const double xm0 = x0 + c * (xC - x0), ym0 = y0 + c * (yC - y0);
  const double xm1 = x1 + c * (xC - x1), ym1 = y1 + c * (yC - y1);
  return {{x0, xm0, xm0, xm1, xm1, x1}, {y0, ym0, ym0, ym1, ym1, y1}};
}

QuinticBezierCurve::QuinticBezierCurve(const std::vector<BezierControlPoints>& segments) {
  if (segments.empty()) throw std::invalid_argument("QuinticBezierCurve: at least one segment is needed");
  monotone_ = true;
  double runningIntegral = 0.0;
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const BezierControlPoints& p = segments[k];
    if (!nonDecreasing(p.x) || !(p.x[5] > p.x[0]))
      throw std::invalid_argument("QuinticBezierCurve: segment " + std::to_string(k) +
                                  " has x control points that decrease; y(x) would not be a function");
    if (k > 0) {
      const BezierControlPoints& q = segments[k - 1];
      const double scale = 1.0 + std::abs(q.x[5]) + std::abs(q.y[5]);
      if (std::abs(q.x[5] - p.x[0]) > 1e-12 * scale || std::abs(q.y[5] - p.y[0]) > 1e-12 * scale)
        throw std::invalid_argument("QuinticBezierCurve: segment " + std::to_string(k) +
                                    " does not start where segment " + std::to_string(k - 1) + " ends");
    }
    monotone_ = monotone_ && nonDecreasing(p.y);
    Segment s;
    s.ax = powerCoefficients(p.x);
    s.ay = powerCoefficients(p.y);
    s.x0 = p.x[0];
    s.x1 = p.x[5];
    s.y0 = p.y[0];
    s.y1 = p.y[5];
    s.integralAtStart = runningIntegral;
    runningIntegral += integralWithin(s, 1.0);
    segments_.push_back(s);
  }
  left_ = evaluateSegment(0, 0.0);
  right_ = evaluateSegment(segments_.size() - 1, 1.0);
  left_.second = right_.second = 0.0;  // the extrapolations are straight lines
}

std::size_t QuinticBezierCurve::segmentAt(double x) const {
  std::size_t k = 0;
  while (k + 1 < segments_.size() && x >= segments_[k + 1].x0) ++k;
  return k;
}

double QuinticBezierCurve::parameterAtX(const Segment& s, double x) const { return solveMonotone(s.ax, x); }
double QuinticBezierCurve::parameterAtY(const Segment& s, double y) const { return solveMonotone(s.ay, y); }

double QuinticBezierCurve::integralWithin(const Segment& s, double u) const {
  double sum = 0.0;
  for (std::size_t i = 0; i < kGaussNodes.size(); ++i) {
    const double t = u * kGaussNodes[i];
    sum += kGaussWeights[i] * evalPoly(s.ay, t).f * evalPoly(s.ax, t).d1;
  }
  return u * sum;
}

CurvePoint QuinticBezierCurve::evaluateSegment(std::size_t k, double u) const {
  const Segment& s = segments_[k];
  const Poly3 x = evalPoly(s.ax, u);
  const Poly3 y = evalPoly(s.ay, u);
  const double dydx = y.d1 / x.d1;
  const double d2ydx2 = (y.d2 * x.d1 - y.d1 * x.d2) / (x.d1 * x.d1 * x.d1);
  return {y.f, dydx, d2ydx2};
}

CurvePoint QuinticBezierCurve::evaluate(double x) const {
  if (x <= domainStart()) return {left_.value + left_.first * (x - domainStart()), left_.first, 0.0};
  if (x >= domainEnd()) return {right_.value + right_.first * (x - domainEnd()), right_.first, 0.0};
  const std::size_t k = segmentAt(x);
  return evaluateSegment(k, parameterAtX(segments_[k], x));
}

double QuinticBezierCurve::integral(double x) const {
  if (x <= domainStart()) {
    const double dx = x - domainStart();
    return left_.value * dx + 0.5 * left_.first * dx * dx;
  }
  if (x >= domainEnd()) {
    const Segment& last = segments_.back();
    const double dx = x - domainEnd();
    return last.integralAtStart + integralWithin(last, 1.0) + right_.value * dx + 0.5 * right_.first * dx * dx;
  }
  const Segment& s = segments_[segmentAt(x)];
  return s.integralAtStart + integralWithin(s, parameterAtX(s, x));
}

double QuinticBezierCurve::inverse(double y) const {
  if (!monotone_) throw std::logic_error("QuinticBezierCurve::inverse: the curve is not monotone");
  if (y < left_.value) {
    if (left_.first > 0.0) return domainStart() + (y - left_.value) / left_.first;
    throw std::domain_error("QuinticBezierCurve::inverse: " + std::to_string(y) +
                            " is below every value of the curve");
  }
  if (y > right_.value) {
    if (right_.first > 0.0) return domainEnd() + (y - right_.value) / right_.first;
    throw std::domain_error("QuinticBezierCurve::inverse: " + std::to_string(y) +
                            " is above every value of the curve");
  }
  std::size_t k = 0;
  while (k + 1 < segments_.size() && y > segments_[k].y1) ++k;
  const Segment& s = segments_[k];
  return evalPoly(s.ax, parameterAtY(s, y)).f;
}

}  // namespace kneesim::muscles
