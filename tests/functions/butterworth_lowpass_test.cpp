// OpenSim's coordinate filter (ButterworthLowpass.h): zero phase, -6 dB at the cutoff, end padding that keeps
// value and slope.
#include "functions/ButterworthLowpass.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace kneesim::functions;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<double> sine(double f, double h, std::size_t n) {
  std::vector<double> y(n);
  for (std::size_t k = 0; k < n; ++k) y[k] = std::sin(2 * kPi * f * h * static_cast<double>(k));
  return y;
}

// Amplitude and the sample of the largest value in the middle half of y.
double middleAmplitude(const std::vector<double>& y) {
  double a = 0;
  for (std::size_t k = y.size() / 4; k < 3 * y.size() / 4; ++k) a = std::max(a, std::abs(y[k]));
  return a;
}

}  // namespace

TEST_CASE("ForwardBackwardButterworthHalvesASineAtTheCutoff") {
  // The gain of the two passes is |H|^2 and a Butterworth's |H(fc)| is 1/sqrt(2) (pre-warped bilinear
  // transform: exact at fc), so a sine at the cutoff comes out at half its amplitude.
  const double h = 1.0 / 600, fc = 6;
  CHECK(butterworth3ZeroPhaseGain(h, fc, fc) == Approx(0.5).epsilon(1e-9));
  const std::vector<double> y = butterworth3ZeroPhase(sine(fc, h, 6000), h, fc);
  CHECK(middleAmplitude(y) == Approx(0.5).epsilon(2e-3));  // sampling of the peak: 600/6 = 100 samples a period
  // Well below the cutoff the motion passes unchanged (3rd order, both ways: 1 - (f/fc)^6 / ...).
  CHECK(butterworth3ZeroPhaseGain(h, fc, 1.0) == Approx(1.0).epsilon(1e-4));
  // Far above, it is gone: 6th order overall, (fc / f)^6 at f = 10 fc.
  CHECK(butterworth3ZeroPhaseGain(h, fc, 60.0) < 2e-6);
}

TEST_CASE("ForwardBackwardButterworthHasNoPhaseLag") {
  // A 2 Hz sine through a 6 Hz filter: its zero crossings stay where they were (a single pass would
  // lag by about 30 ms). Compare the sample where the filtered and the raw signal peak.
  const double h = 1.0 / 600, f = 2, fc = 6;
  const std::vector<double> raw = sine(f, h, 3000);
  const std::vector<double> filtered = butterworth3ZeroPhase(raw, h, fc);
  const std::size_t from = 1200, to = 1200 + 300;  // one period in the middle
  const auto peakRaw = std::max_element(raw.begin() + from, raw.begin() + to) - raw.begin();
  const auto peakFiltered = std::max_element(filtered.begin() + from, filtered.begin() + to) - filtered.begin();
  CHECK(std::abs(peakRaw - peakFiltered) <= 1);
}

TEST_CASE("OddReflectionPaddingKeepsValueAndSlopeAtTheEnds") {
  const std::vector<double> y{1, 3, 4, 7, 8};
  const std::vector<double> p = padByOddReflection(y, 2);
  REQUIRE(p.size() == 9);
  // Before: 2 y0 - y2, 2 y0 - y1; after: 2 y4 - y3, 2 y4 - y2.
  CHECK(p == std::vector<double>{-2, -1, 1, 3, 4, 7, 8, 9, 12});
  // A straight line padded this way is the same line, and the filter leaves it as it is.
  // (The recursion's start transient decays within the pad: time constant 1 / (2 pi 6 Hz) = 3 samples.)
  std::vector<double> line(200);
  for (std::size_t k = 0; k < line.size(); ++k) line[k] = 2.0 + 0.5 * static_cast<double>(k);
  const std::vector<double> padded = padByOddReflection(line, 100);
  for (std::size_t k = 0; k < padded.size(); ++k) CHECK(padded[k] == Approx(2.0 + 0.5 * (static_cast<double>(k) - 100)));
  const std::vector<double> filtered = butterworth3ZeroPhase(padded, 0.01, 6);
  for (std::size_t k = 100; k < 300; ++k) CHECK(filtered[k] == Approx(padded[k]).margin(1e-6));
}

TEST_CASE("CutoffAtOrAboveNyquistIsLoweredAsOpenSimDoes") {
  CHECK(usableCutoff(0.01, 60) == Approx(49));
  CHECK(usableCutoff(0.01, 6) == 6);
  CHECK_THROWS(butterworth3ZeroPhase({1, 2, 3}, 0.01, 6));
  CHECK_THROWS(padByOddReflection({1, 2, 3}, 3));
}
