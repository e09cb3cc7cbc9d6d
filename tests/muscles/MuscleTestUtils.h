#pragma once
// Small references for the muscle-curve tests: composite Simpson quadrature and central differences.
#include <cmath>
#include <functional>

namespace kneesim::muscles::test {

// int_a^b f by composite Simpson with n (even) intervals.
inline double simpson(const std::function<double(double)>& f, double a, double b, int n = 20000) {
  const double h = (b - a) / n;
  double sum = f(a) + f(b);
  for (int i = 1; i < n; ++i) sum += f(a + i * h) * ((i % 2) ? 4.0 : 2.0);
  return sum * h / 3.0;
}

inline double centralDifference(const std::function<double(double)>& f, double x, double h = 1e-6) {
  return (f(x + h) - f(x - h)) / (2.0 * h);
}

inline bool near(double a, double b, double relative, double absolute = 0.0) {
  return std::abs(a - b) <= absolute + relative * std::max(std::abs(a), std::abs(b));
}

}  // namespace kneesim::muscles::test
