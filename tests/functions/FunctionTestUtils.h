#pragma once
// Helpers shared by the function tests.
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "RealData.h"
#include "functions/ScalarFunction.h"

namespace kneesim::functions::test {

/// Central difference of f along argument `arg` at x (n-argument f).
inline double centralDifference(const ScalarFunction& f, std::vector<double> x, int arg,
                                double h) {
  const double x0 = x[static_cast<std::size_t>(arg)];
  x[static_cast<std::size_t>(arg)] = x0 + h;
  const double fp = f.value(x.data());
  x[static_cast<std::size_t>(arg)] = x0 - h;
  const double fm = f.value(x.data());
  return (fp - fm) / (2.0 * h);
}

/// Central difference, along argument `arg`, of the analytic first partial
/// derivative d f / d x_j: approximates d2 f / (dx_j dx_arg).
inline double centralDifferenceOfDerivative(const ScalarFunction& f, std::vector<double> x,
                                            int j, int arg, double h) {
  const int comp[1] = {j};
  const double x0 = x[static_cast<std::size_t>(arg)];
  x[static_cast<std::size_t>(arg)] = x0 + h;
  const double dp = f.derivative(comp, 1, x.data());
  x[static_cast<std::size_t>(arg)] = x0 - h;
  const double dm = f.derivative(comp, 1, x.data());
  return (dp - dm) / (2.0 * h);
}

/// Agreement test used for finite differences: |a - b| <= rel*|b| + abs.
inline bool near(double a, double b, double rel, double abs) {
  return std::abs(a - b) <= rel * std::abs(b) + abs;
}

struct Knots {
  std::vector<double> x, y;
};

inline std::string readFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::vector<double> parseNumbers(const std::string& text) {
  std::istringstream in(text);
  std::vector<double> v;
  double d;
  while (in >> d) v.push_back(d);
  return v;
}

/// Text between `open` and the next `close` at or after `from`; advances from.
inline std::string between(const std::string& s, const std::string& open,
                           const std::string& close, std::size_t& from, std::size_t limit) {
  const std::size_t a = s.find(open, from);
  if (a == std::string::npos || a >= limit) throw std::runtime_error("missing " + open);
  const std::size_t b = s.find(close, a + open.size());
  if (b == std::string::npos || b >= limit) throw std::runtime_error("missing " + close);
  from = b + close.size();
  return s.substr(a + open.size(), b - a - open.size());
}

/// Ad-hoc extraction (no XML parser): the SimmSpline <x>/<y> of TransformAxis
/// `axisName` in CustomJoint `jointName` of an .osim text.
inline Knots simmSplineKnots(const std::string& osim, const std::string& jointName,
                             const std::string& axisName) {
  std::size_t pos = osim.find("<CustomJoint name=\"" + jointName + "\">");
  if (pos == std::string::npos) throw std::runtime_error("no CustomJoint " + jointName);
  const std::size_t jointEnd = osim.find("</CustomJoint>", pos);
  pos = osim.find("<TransformAxis name=\"" + axisName + "\">", pos);
  if (pos == std::string::npos || pos >= jointEnd)
    throw std::runtime_error("no TransformAxis " + axisName);
  const std::size_t axisEnd = osim.find("</TransformAxis>", pos);
  between(osim, "<SimmSpline", ">", pos, axisEnd);
  Knots k;
  k.x = parseNumbers(between(osim, "<x>", "</x>", pos, axisEnd));
  k.y = parseNumbers(between(osim, "<y>", "</y>", pos, axisEnd));
  return k;
}

// The real gait2354 model, or "" when KNEESIM_SKIP_REAL_DATA=1 skips it (missing otherwise: the test fails).
inline std::string gait2354Path() { return kneesim::test::realData("gait2354/gait2354_simbody.osim"); }

}  // namespace kneesim::functions::test
