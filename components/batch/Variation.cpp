#include "batch/Variation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace kneesim::batch {

const Choices<Distribution>& distributionChoices() {
  static const Choices<Distribution> c{{{Distribution::None, "none", {}},
                                        {Distribution::Normal, "normal", {"gaussian"}},
                                        {Distribution::Uniform, "uniform", {}},
                                        {Distribution::TruncatedNormal, "truncated_normal", {"truncated"}}}};
  return c;
}

void Variation::validate(DiagnosticList& out) const {
  if (properties().empty())
    out.error(locationOf(properties), describe() + ": <properties> names nothing", "name what is varied, e.g. model:/forceset/MCL/linear_stiffness");
  const int ways = (values().empty() ? 0 : 1) + (range().empty() ? 0 : 1) + (sampled() ? 1 : 0) + (isFixed() ? 1 : 0);
  if (ways != 1)
    out.error(location(), describe() + ": give exactly one of <values>, <range>, <distribution> or <fixed> (it has " + std::to_string(ways) + ")",
              "a list: <values>1 2 3</values>; a range: <range>start end step</range>; <distribution>uniform</distribution> with its bounds; "
              "or <fixed>TEXT</fixed> for one setting in every case");
  if (!factors().empty() && factors().size() != properties().size())
    out.error(locationOf(factors), describe() + ": " + std::to_string(factors().size()) + " factors for " + std::to_string(properties().size()) +
                                      " entries of properties", "give one factor per entry, or none");
  if (!factors().empty() && isFixed()) out.error(locationOf(factors), describe() + ": factors do not apply to a fixed text");
  if (relative() && additive())
    out.error(locationOf(additive), describe() + ": relative and additive both set; a value is either a factor of the base value or added to it",
              "keep one of <relative>true</relative> (factors) or <additive>true</additive> (changes)");
  if ((relative() || additive()) && isFixed())
    out.error(locationOf(additive() ? additive : relative), describe() + ": <fixed> text replaces the property; relative and additive do not apply",
              "remove <relative>/<additive>, or give <values>");
  if (!range().empty()) {
    if (range().size() != 3)
      out.error(locationOf(range), describe() + ": <range> needs start end step (3 numbers), got " + std::to_string(range().size()));
    else if (!(range()[2] > 0) || range()[1] < range()[0])
      out.error(locationOf(range), describe() + ": <range> " + range.text() + " has no values", "use a step > 0 and end >= start");
  }
  if (distribution() == Distribution::Normal || distribution() == Distribution::TruncatedNormal) {
    if (!(standardDeviation() >= 0))
      out.error(locationOf(standardDeviation), describe() + ": standard_deviation " + standardDeviation.text() + " is negative",
                "a spread is >= 0 (0 gives the mean every time)");
  }
  if (distribution() == Distribution::Uniform || distribution() == Distribution::TruncatedNormal) {
    if (!(upper() >= lower()))
      out.error(locationOf(upper), describe() + ": upper " + upper.text() + " is below lower " + lower.text() + " (a negative spread)",
                "give lower <= upper");
  }
  if (distribution() == Distribution::TruncatedNormal && standardDeviation() >= 0 && upper() >= lower()) {
    // Rejection sampling needs the interval to hold some probability: within 6 SD of the mean.
    const double sd = standardDeviation() > 0 ? standardDeviation() : 1e-300;
    if ((lower() - mean()) / sd > 6 || (mean() - upper()) / sd > 6)
      out.error(locationOf(lower), describe() + ": [lower, upper] lies more than 6 standard deviations from the mean",
                "put the mean inside or near the truncation interval");
  }
}

std::vector<double> Variation::listedValues() const {
  if (!values().empty()) return values();
  std::vector<double> out;
  if (range().size() == 3 && range()[2] > 0)
    for (int i = 0;; ++i) {
      const double v = range()[0] + i * range()[2];
      if (v > range()[1] + 1e-9 * range()[2]) break;  // end inclusive, forgiving rounding of the step
      out.push_back(v);
    }
  return out;
}

namespace {

// splitmix64: a well-mixed 64-bit hash, the same on every platform.
std::uint64_t mix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Uniform in (0, 1), 53 bits, from (seed, property, case, draw).
double unit(unsigned long long seed, int property, int caseIndex, int draw) {
  std::uint64_t h = mix(seed);
  h = mix(h ^ static_cast<std::uint64_t>(property));
  h = mix(h ^ static_cast<std::uint64_t>(caseIndex));
  h = mix(h ^ static_cast<std::uint64_t>(draw));
  return (static_cast<double>(h >> 11) + 0.5) * 0x1.0p-53;
}

double standardNormal(unsigned long long seed, int property, int caseIndex, int& draw) {
  const double u1 = unit(seed, property, caseIndex, draw++), u2 = unit(seed, property, caseIndex, draw++);
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);  // Box-Muller
}

}  // namespace

double drawSample(const Variation& v, unsigned long long seed, int propertyIndex, int caseIndex) {
  int draw = 0;
  switch (v.distribution()) {
    case Distribution::Uniform:
      return v.lower() + (v.upper() - v.lower()) * unit(seed, propertyIndex, caseIndex, 0);
    case Distribution::Normal:
      return v.mean() + v.standardDeviation() * standardNormal(seed, propertyIndex, caseIndex, draw);
    case Distribution::TruncatedNormal:
      // validate() keeps [lower, upper] within 6 SD of the mean, so 100000 tries leave no plausible failure.
      for (int tries = 0; tries < 100000; ++tries) {
        const double x = v.mean() + v.standardDeviation() * standardNormal(seed, propertyIndex, caseIndex, draw);
        if (x >= v.lower() && x <= v.upper()) return x;
      }
      return std::clamp(v.mean(), v.lower(), v.upper());
    case Distribution::None:
      break;
  }
  return std::nan("");
}

}  // namespace kneesim::batch
