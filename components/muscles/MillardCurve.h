#pragma once
// What the Millard 2012 curves share: y(x), its derivatives, integral and inverse, read from one
// QuinticBezierCurve built by the derived curve's constructor from its parameters.
#include <utility>

#include "muscles/QuinticBezierCurve.h"

namespace kneesim::muscles {

class MillardCurve {
 public:
  double value(double x) const { return curve_.value(x); }
  double derivative(double x) const { return curve_.derivative(x); }
  double secondDerivative(double x) const { return curve_.secondDerivative(x); }
  // int_{domainStart}^{x} y: the normalized stored energy for the passive-fibre and tendon curves.
  double integral(double x) const { return curve_.integral(x); }
  // x with value(x) == y, for the monotone curves (QuinticBezierCurve::inverse).
  double inverse(double y) const { return curve_.inverse(y); }
  const QuinticBezierCurve& curve() const { return curve_; }

 protected:
  explicit MillardCurve(QuinticBezierCurve curve) : curve_(std::move(curve)) {}

 private:
  QuinticBezierCurve curve_;
};

}  // namespace kneesim::muscles
