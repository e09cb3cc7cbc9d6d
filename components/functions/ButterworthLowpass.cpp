#include "functions/ButterworthLowpass.h"

#include <array>
#include <cmath>
#include <complex>
#include <stdexcept>

namespace kneesim::functions {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Coefficients of H(z) = (b0 + b1 z^-1 + b2 z^-2 + b3 z^-3) / (1 + a1 z^-1 + a2 z^-2 + a3 z^-3).
struct Coefficients {
  std::array<double, 4> b, a;
};

// The analog prototype 1 / ((s + 1)(s^2 + s + 1)) (3rd-order Butterworth, cutoff 1 rad/s) with
// s = (1 - z^-1) / (wa (1 + z^-1)). Multiplying through by wa^3 (1 + z^-1)^3:
//   numerator   wa^3 (1 + z^-1)^3
//   denominator [(1 + wa) + (wa - 1) z^-1] [(1 + wa + wa^2) + (2 wa^2 - 2) z^-1 + (1 - wa + wa^2) z^-2]
Coefficients coefficients(double sampleInterval, double cutoffHz) {
  const double wa = std::tan(kPi * cutoffHz * sampleInterval);  // pre-warped: wa = tan(wc h / 2)
  const double wa2 = wa * wa, wa3 = wa2 * wa;
  const std::array<double, 2> first{1 + wa, wa - 1};
  const std::array<double, 3> second{1 + wa + wa2, 2 * wa2 - 2, 1 - wa + wa2};
  std::array<double, 4> den{0, 0, 0, 0};
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 3; ++j) den[i + j] += first[i] * second[j];
  Coefficients c;
  const double d0 = den[0];
  c.b = {wa3 / d0, 3 * wa3 / d0, 3 * wa3 / d0, wa3 / d0};
  c.a = {1, den[1] / d0, den[2] / d0, den[3] / d0};
  return c;
}

// One causal pass; the first three outputs are the inputs.
std::vector<double> pass(const std::vector<double>& x, const Coefficients& c) {
  std::vector<double> y(x.size());
  for (std::size_t i = 0; i < 3 && i < x.size(); ++i) y[i] = x[i];
  for (std::size_t i = 3; i < x.size(); ++i)
    y[i] = c.b[0] * x[i] + c.b[1] * x[i - 1] + c.b[2] * x[i - 2] + c.b[3] * x[i - 3] - c.a[1] * y[i - 1] - c.a[2] * y[i - 2] -
           c.a[3] * y[i - 3];
  return y;
}

}  // namespace

std::vector<double> padByOddReflection(const std::vector<double>& y, std::size_t pad) {
  if (pad == 0) return y;
  if (pad >= y.size()) throw std::invalid_argument("padByOddReflection: pad must be smaller than the number of samples");
  const std::size_t n = y.size();
  std::vector<double> out;
  out.reserve(n + 2 * pad);
  for (std::size_t k = pad; k >= 1; --k) out.push_back(2 * y.front() - y[k]);
  out.insert(out.end(), y.begin(), y.end());
  for (std::size_t k = 1; k <= pad; ++k) out.push_back(2 * y.back() - y[n - 1 - k]);
  return out;
}

std::vector<double> padTimes(const std::vector<double>& t, std::size_t pad) {
  // Odd reflection of evenly spaced times is their even continuation.
  return padByOddReflection(t, pad);
}

double usableCutoff(double sampleInterval, double cutoffHz) {
  const double nyquist = 0.5 / sampleInterval;
  return cutoffHz >= nyquist ? 0.49 / sampleInterval : cutoffHz;
}

std::vector<double> butterworth3ZeroPhase(const std::vector<double>& y, double sampleInterval, double cutoffHz) {
  if (!(sampleInterval > 0) || !(cutoffHz > 0) || y.size() < 4)
    throw std::invalid_argument("butterworth3ZeroPhase: needs sampleInterval > 0, cutoffHz > 0 and at least 4 samples");
  const Coefficients c = coefficients(sampleInterval, usableCutoff(sampleInterval, cutoffHz));
  std::vector<double> forward = pass(y, c);
  std::vector<double> reversed(forward.rbegin(), forward.rend());
  std::vector<double> backward = pass(reversed, c);
  return std::vector<double>(backward.rbegin(), backward.rend());
}

double butterworth3ZeroPhaseGain(double sampleInterval, double cutoffHz, double f) {
  const Coefficients c = coefficients(sampleInterval, usableCutoff(sampleInterval, cutoffHz));
  const std::complex<double> zinv = std::polar(1.0, -2 * kPi * f * sampleInterval);
  std::complex<double> num = 0, den = 0, p = 1;
  for (int k = 0; k < 4; ++k, p *= zinv) {
    num += c.b[k] * p;
    den += c.a[k] * p;
  }
  return std::norm(num / den);  // |H|^2: forward and backward
}

}  // namespace kneesim::functions
