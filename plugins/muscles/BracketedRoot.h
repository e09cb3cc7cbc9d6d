#pragma once
// A root of a continuous scalar function in a bracket [lo, hi] where it changes sign: the
// Illinois variant of regula falsi (superlinear), falling back to bisection when a step makes too
// little progress. For the muscles' equilibrium solves (not per step): the result x has
// |f(x)| <= fTolerance or a bracket narrower than xTolerance.
#include <cmath>
#include <stdexcept>
#include <string>

namespace kneesim::muscles {

struct RootResult {
  double x = 0;
  double f = 0;
  int evaluations = 0;
};

template <class F>
RootResult bracketedRoot(F&& f, double lo, double hi, double fTolerance, double xTolerance, int maxEvaluations = 200) {
  double flo = f(lo), fhi = f(hi);
  int n = 2;
  if (flo == 0) return {lo, 0, n};
  if (fhi == 0) return {hi, 0, n};
  if ((flo > 0) == (fhi > 0))
    throw std::runtime_error("no sign change in [" + std::to_string(lo) + ", " + std::to_string(hi) + "] (f = " +
                             std::to_string(flo) + ", " + std::to_string(fhi) + ")");
  int side = 0;  // which end was kept last (Illinois halving)
  double x = lo, fx = flo;
  while (n < maxEvaluations) {
    x = (lo * fhi - hi * flo) / (fhi - flo);
    const double width = hi - lo;
    if (!(x > lo + 0.01 * width && x < hi - 0.01 * width)) x = 0.5 * (lo + hi);  // guard: bisect
    fx = f(x);
    ++n;
    if (std::abs(fx) <= fTolerance) break;
    if ((fx > 0) == (fhi > 0)) {
      hi = x, fhi = fx;
      if (side == -1) flo *= 0.5;
      side = -1;
    } else {
      lo = x, flo = fx;
      if (side == 1) fhi *= 0.5;
      side = 1;
    }
    if (hi - lo <= xTolerance) break;
  }
  return {x, fx, n};
}

}  // namespace kneesim::muscles
