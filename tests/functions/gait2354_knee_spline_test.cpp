// SimmSpline on the knee translation data of gait2354 (CustomJoint knee_r,
// TransformAxis translation1 / translation2), read from the shared data file.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "FunctionTestUtils.h"
#include "functions/SimmSpline.h"

using namespace kneesim::functions;
using namespace kneesim::functions::test;

namespace {

// The knot values as they appear in gait2354_simbody.osim; used to check the
// ad-hoc text extraction.
const std::vector<double> kT1x = {-2.0944,   -1.74533,  -1.39626, -1.0472,  -0.698132, -0.349066,
                                  -0.174533, 0.197344,  0.337395, 0.490178, 1.52146,   2.0944};
const std::vector<double> kT1y = {-0.0032,   0.00179,   0.00411,   0.0041,    0.00212,   -0.001,
                                  -0.0031,   -0.005227, -0.005435, -0.005574, -0.005435, -0.00525};
const std::vector<double> kT2x = {-2.0944, -1.22173, -0.523599, -0.349066,
                                  -0.174533, 0.159149, 2.0944};
const std::vector<double> kT2y = {-0.4226, -0.4082, -0.399, -0.3976, -0.3966, -0.395264, -0.396};

struct KneeAxis {
  const char* name;
  Knots knots;
};

// Empty when the real data are skipped (KNEESIM_SKIP_REAL_DATA=1); the test then returns.
std::vector<KneeAxis> kneeAxes() {
  const std::string path = gait2354Path();
  if (path.empty()) return {};
  const std::string osim = readFile(path);
  return {{"translation1", simmSplineKnots(osim, "knee_r", "translation1")},
          {"translation2", simmSplineKnots(osim, "knee_r", "translation2")}};
}

}  // namespace

TEST_CASE("gait2354 knee_r translation SimmSpline knots are extracted from the model file") {
  const auto axes = kneeAxes();
  if (axes.empty()) return;
  CHECK(axes[0].knots.x == kT1x);
  CHECK(axes[0].knots.y == kT1y);
  CHECK(axes[1].knots.x == kT2x);
  CHECK(axes[1].knots.y == kT2y);
}

TEST_CASE("gait2354 knee_r translation SimmSplines interpolate their knots") {
  for (const auto& axis : kneeAxes()) {  // none when the real data are skipped
    const SimmSpline s(axis.knots.x, axis.knots.y);
    for (std::size_t i = 0; i < axis.knots.x.size(); ++i) {
      INFO(axis.name << " knot " << i);
      CHECK(std::abs(s.valueAt(axis.knots.x[i]) - axis.knots.y[i]) <= 1e-12);
    }
  }
}

TEST_CASE("gait2354 knee_r translation SimmSplines are C1 and C2 at interior knots") {
  // Left limit: one ulp below the knot (cubic of the left interval); right:
  // at the knot (cubic of the right interval). Tolerance 1e-9 on value, first
  // and second derivative.
  for (const auto& axis : kneeAxes()) {  // none when the real data are skipped
    const SimmSpline s(axis.knots.x, axis.knots.y);
    const auto& x = axis.knots.x;
    for (std::size_t i = 1; i + 1 < x.size(); ++i) {
      const double left = std::nextafter(x[i], -std::numeric_limits<double>::infinity());
      INFO(axis.name << " knot " << i << " x=" << x[i]);
      CHECK(std::abs(s.valueAt(left) - s.valueAt(x[i])) <= 1e-9);
      CHECK(std::abs(s.derivativeAt(left, 1) - s.derivativeAt(x[i], 1)) <= 1e-9);
      CHECK(std::abs(s.derivativeAt(left, 2) - s.derivativeAt(x[i], 2)) <= 1e-9);
      // The same through the stored polynomial coefficients of the left cubic.
      const double h = x[i] - x[i - 1];
      const double b = s.b()[i - 1], c = s.c()[i - 1], d = s.d()[i - 1];
      CHECK(std::abs(axis.knots.y[i - 1] + h * (b + h * (c + h * d)) - axis.knots.y[i]) <= 1e-12);
      CHECK(std::abs(b + h * (2 * c + 3 * d * h) - s.b()[i]) <= 1e-9);
      CHECK(std::abs(2 * c + 6 * d * h - 2 * s.c()[i]) <= 1e-9);
    }
  }
}

TEST_CASE("gait2354 knee_r translation SimmSplines satisfy the FMM end conditions") {
  // s''' on the end intervals = 6 * third divided difference of the end four
  // knots (what makes them OpenSim's SimmSpline). Relative tolerance 1e-9.
  for (const auto& axis : kneeAxes()) {  // none when the real data are skipped
    const SimmSpline s(axis.knots.x, axis.knots.y);
    const auto& x = axis.knots.x;
    const auto& y = axis.knots.y;
    auto dd1 = [&](std::size_t j) { return (y[j + 1] - y[j]) / (x[j + 1] - x[j]); };
    auto dd2 = [&](std::size_t j) { return (dd1(j + 1) - dd1(j)) / (x[j + 2] - x[j]); };
    auto dd3 = [&](std::size_t j) { return (dd2(j + 1) - dd2(j)) / (x[j + 3] - x[j]); };
    const std::size_t n = x.size();
    INFO(axis.name);
    CHECK(6.0 * s.d()[0] == Approx(6.0 * dd3(0)).epsilon(1e-9));
    CHECK(6.0 * s.d()[n - 2] == Approx(6.0 * dd3(n - 4)).epsilon(1e-9));
  }
}

TEST_CASE("gait2354 knee_r translation SimmSplines extrapolate linearly outside the knot range") {
  // Outside [-2.0944, 2.0944] rad: tangent line at the end knot, continuous in
  // value and slope there, zero second derivative. Tolerance 1e-12.
  for (const auto& axis : kneeAxes()) {  // none when the real data are skipped
    const SimmSpline s(axis.knots.x, axis.knots.y);
    const double x0 = axis.knots.x.front(), xn = axis.knots.x.back();
    const double y0 = axis.knots.y.front(), yn = axis.knots.y.back();
    const double b0 = s.derivativeAt(x0, 1), bn = s.derivativeAt(xn, 1);
    INFO(axis.name);
    for (double dx : {1e-6, 0.1, 1.0}) {
      CHECK(std::abs(s.valueAt(x0 - dx) - (y0 - dx * b0)) <= 1e-12);
      CHECK(std::abs(s.valueAt(xn + dx) - (yn + dx * bn)) <= 1e-12);
      CHECK(s.derivativeAt(x0 - dx, 1) == b0);
      CHECK(s.derivativeAt(xn + dx, 1) == bn);
      CHECK(s.derivativeAt(x0 - dx, 2) == 0.0);
      CHECK(s.derivativeAt(xn + dx, 2) == 0.0);
    }
    // Slope continuity across the end knots (the inside cubic just inside).
    CHECK(std::abs(s.derivativeAt(std::nextafter(x0, 1.0), 1) - b0) <= 1e-9);
    CHECK(std::abs(s.derivativeAt(std::nextafter(xn, -10.0), 1) - bn) <= 1e-9);
  }
}

TEST_CASE("gait2354 knee_angle_r range lies inside the knee SimmSpline knot range") {
  // So in normal motion the splines are never extrapolated.
  const std::string path = gait2354Path();
  if (path.empty()) return;
  const std::string osim = readFile(path);
  std::size_t pos = osim.find("<Coordinate name=\"knee_angle_r\">");
  REQUIRE(pos != std::string::npos);
  const std::vector<double> range = parseNumbers(between(osim, "<range>", "</range>", pos,
                                                         osim.find("</Coordinate>", pos)));
  REQUIRE(range.size() == 2);
  for (const auto& axis : kneeAxes()) {  // none when the real data are skipped
    CHECK(range[0] >= axis.knots.x.front());
    CHECK(range[1] <= axis.knots.x.back());
  }
}

TEST_CASE("gait2354 knee_r translation SimmSplines reproduce OpenSim's SimmSpline numbers") {
  // Reference values (value, d/dq, d2/dq2) at knee angles q [rad], produced by
  // evaluating opensim-core's SimmSpline::calcCoefficients/calcValue/
  // calcDerivative arithmetic (transcribed into a throwaway script, not part of
  // KneeSim) on these knots. Includes both extrapolation sides. Tolerance 1e-14.
  struct Ref {
    double q, v, d1, d2;
  };
  const Ref t1[] = {
      {-2.5, -0.010689669209195545, 0.018465653868825298, 0.0},
      {-1.9, -6.9577203513001076e-05, 0.013790685520673678, -0.023271284596449442},
      {-0.6, 0.0013862810074832487, -0.0078332734968040857, -0.0089779461177845049},
      {0.1, -0.0049555398530740473, -0.0035651233681497085, 0.017867382405691575},
      {1.0, -0.0056652777964533848, 0.0002459399440392846, 0.0012139744790588824},
      {2.5, -0.0052554862030171996, -1.3526141561142778e-05, 0.0},
  };
  const Ref t2[] = {
      {-2.5, -0.4288276036353883, 0.015354052355493853, 0.0},
      {-1.2, -0.40785366903513803, 0.015881945121792574, -0.0052483566212771313},
      {-0.25, -0.39699494987449407, 0.0055475077851282794, -0.0096135921639185946},
      {0.0, -0.39582069644835033, 0.0039606354797486094, -0.0057982258935112291},
      {0.4, -0.39469447421407355, 0.001730030471850084, -0.0049812113629191523},
      {2.5, -0.39662927299087386, -0.001551462009057843, 0.0},
  };
  const auto axes = kneeAxes();
  if (axes.empty()) return;
  auto check = [](const SimmSpline& s, const Ref& r) {
    INFO("q = " << r.q);
    CHECK(std::abs(s.valueAt(r.q) - r.v) <= 1e-14);
    CHECK(std::abs(s.derivativeAt(r.q, 1) - r.d1) <= 1e-14);
    CHECK(std::abs(s.derivativeAt(r.q, 2) - r.d2) <= 1e-14);
  };
  const SimmSpline s1(axes[0].knots.x, axes[0].knots.y);
  const SimmSpline s2(axes[1].knots.x, axes[1].knots.y);
  for (const Ref& r : t1) check(s1, r);
  for (const Ref& r : t2) check(s2, r);
}
