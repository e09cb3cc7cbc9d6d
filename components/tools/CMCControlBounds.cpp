#include "tools/CMCControlBounds.h"

#include "framework/Registry.h"
#include "framework/XmlComponentReader.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace kneesim {

namespace {

// A bound curve at `time` (the header's rule); `fallback` where there are no nodes.
double curveAt(const ListProperty<ControlLinearNode>& nodes, double fallback, bool extrapolate, bool steps, double time) {
  const std::size_t n = nodes.size();
  if (n == 0) return fallback;
  if (n == 1) return nodes[0].value();
  auto line = [&](std::size_t i, std::size_t j) {
    const double t0 = nodes[i].t(), t1 = nodes[j].t();
    if (!(t1 > t0)) return nodes[j].value();
    return nodes[i].value() + (nodes[j].value() - nodes[i].value()) * (time - t0) / (t1 - t0);
  };
  if (time < nodes[0].t()) return extrapolate ? line(0, 1) : nodes[0].value();
  if (time >= nodes[n - 1].t()) return extrapolate ? line(n - 2, n - 1) : nodes[n - 1].value();
  // i: the last node at or before t (t_i <= t < t_i+1).
  std::size_t i = 0;
  while (i + 1 < n && nodes[i + 1].t() <= time) ++i;
  return steps ? nodes[i + 1].value() : line(i, i + 1);
}

std::string formatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

void ControlLinearNode::validate(DiagnosticList& out) const {
  if (!std::isfinite(t()) || !std::isfinite(value()))
    out.error(location(), describe() + ": <t> and <value> must be finite numbers", "give the time [s] and the bound at it");
}

double ControlLinear::valueAt(double time) const { return curveAt(xNodes, SimTK::NaN, extrapolate(), useSteps(), time); }
double ControlLinear::minAt(double time) const { return curveAt(minNodes, defaultMin(), extrapolate(), useSteps(), time); }
double ControlLinear::maxAt(double time) const { return curveAt(maxNodes, defaultMax(), extrapolate(), useSteps(), time); }

void ControlLinear::validate(DiagnosticList& out) const {
  if (defaultMin() > defaultMax())
    out.error(locationOf(defaultMin),
              describe() + ": default_min " + defaultMin.text() + " exceeds default_max " + defaultMax.text(),
              "give default_min <= default_max (e.g. 0.02 and 1 for a muscle's excitation)");
  for (const ListProperty<ControlLinearNode>* nodes : {&xNodes, &minNodes, &maxNodes})
    for (std::size_t i = 1; i < nodes->size(); ++i)
      if (!((*nodes)[i].t() > (*nodes)[i - 1].t()))
        out.error((*nodes)[i].location(),
                  describe() + ": <" + nodes->name() + "> node at t = " + (*nodes)[i].t.text() + " s does not come after the one before it (t = " +
                      (*nodes)[i - 1].t.text() + " s)",
                  "list the nodes in increasing time");
}

std::unique_ptr<ControlSet> readControlSet(const std::string& file, const Registry& registry) {
  XmlComponentReader reader(registry);
  ReadResult read = reader.readFile(file, "ControlSet");
  if (read.diagnostics.hasErrors()) throw InputError("constraints_file " + file + " has errors:", read.diagnostics);
  std::unique_ptr<ControlSet> set(static_cast<ControlSet*>(read.root.release()));
  return set;
}

CMCControlBounds::CMCControlBounds(const std::vector<Actuator*>& actuators, const ControlSet* constraints, std::vector<bool> excluded)
    : actuators_(actuators), controls_(actuators.size(), nullptr), excluded_(std::move(excluded)) {
  if (!constraints) return;
  std::map<std::string, std::size_t> byName;
  for (std::size_t i = 0; i < actuators_.size(); ++i) byName[actuators_[i]->name()] = i;
  const std::string suffix = ".excitation";
  for (const auto& control : constraints->objects) {
    std::string name = control->name();
    auto it = byName.find(name);
    if (it == byName.end() && name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      it = byName.find(name.substr(0, name.size() - suffix.size()));
    if (it == byName.end()) {
      unused_.push_back(name);
      continue;
    }
    if (const ControlLinear* first = controls_[it->second])
      throw InputError(control->location().str() + ": " + control->describe() + " bounds actuator '" + it->first + "', as " + first->describe() +
                       " at " + first->location().str() + " does already; keep one of them");
    controls_[it->second] = control.get();
  }
}

void CMCControlBounds::at(double t, std::vector<double>& min, std::vector<double>& max) const {
  min.resize(actuators_.size());
  max.resize(actuators_.size());
  for (std::size_t i = 0; i < actuators_.size(); ++i) {
    if (excluded(i)) {
      min[i] = max[i] = 0;
      continue;
    }
    min[i] = actuators_[i]->minControl();
    max[i] = actuators_[i]->maxControl();
    if (const ControlLinear* c = controls_[i]) {
      min[i] = std::max(min[i], c->minAt(t));
      max[i] = std::min(max[i], c->maxAt(t));
    }
  }
}

bool CMCControlBounds::firstEmptyBound(double t0, double t1, double T, double& time, std::size_t& actuator) const {
  std::vector<double> lo, hi;
  const long windows = std::max<long>(1, static_cast<long>(std::ceil((t1 - t0) / T - 1e-9)));
  for (long k = 0; k < windows; ++k) {
    const double t = t0 + static_cast<double>(k) * T;
    at(t, lo, hi);
    for (std::size_t i = 0; i < lo.size(); ++i)
      if (lo[i] > hi[i]) return time = t, actuator = i, true;
  }
  return false;
}

std::string diagnoseUnreachableAccelerations(const std::vector<std::string>& coordinates, const std::vector<double>& desired,
                                             const std::vector<std::vector<double>>& A, const std::vector<double>& gain,
                                             const std::vector<double>& bias, const std::vector<double>& rhs, const std::vector<double>& lo,
                                             const std::vector<double>& hi, const std::vector<std::string>& actuatorNames,
                                             const std::vector<double>& controlLo, const std::vector<double>& controlHi) {
  const std::vector<double>& shownLo = controlLo.empty() ? lo : controlLo;
  const std::vector<double>& shownHi = controlHi.empty() ? hi : controlHi;
  std::ostringstream out;
  for (std::size_t k = 0; k < A.size(); ++k) {
    // The row's sum over the box, each term at the end that makes it smallest (largest).
    double low = -rhs[k], high = -rhs[k];
    std::vector<std::pair<double, std::size_t>> reach;  // each actuator's span of this row
    for (std::size_t i = 0; i < gain.size(); ++i) {
      const double a = A[k][i] * (gain[i] * lo[i] + bias[i]), b = A[k][i] * (gain[i] * hi[i] + bias[i]);
      low += std::min(a, b);
      high += std::max(a, b);
      reach.push_back({std::abs(b - a), i});
    }
    // Rounding of the sums: a target on the interval's end is within reach.
    const double margin = 1e-9 * std::max(1.0, std::abs(desired[k]));
    if (low <= margin && high >= -margin) continue;
    const bool needsMore = high < 0;  // even with every actuator at its bound the acceleration falls short (else it overshoots)
    if (out.tellp() > 0) out << " ";
    out << "coordinate " << coordinates[k] << ": desired acceleration " << desired[k] << " is out of reach; with every actuator within its bounds it lies in ["
        << desired[k] + low << ", " << desired[k] + high << "]";
    std::sort(reach.begin(), reach.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
    out << "; limited by";
    for (std::size_t j = 0; j < std::min<std::size_t>(3, reach.size()); ++j) {
      const std::size_t i = reach[j].second;
      if (reach[j].first == 0 && j > 0) break;
      // The bound a wider range would need: the end that moves the row toward the target.
      // A force line of no slope (a level that cannot move over the window) pushes as its actuator's unit force does.
      const bool upper = (A[k][i] * (gain[i] != 0 ? gain[i] : 1.0) > 0) == needsMore;
      out << (j ? "," : "") << " " << actuatorNames[i] << " (" << (upper ? "max " : "min ") << formatNumber(upper ? shownHi[i] : shownLo[i]) << ")";
    }
    out << ".";
  }
  return out.str();
}

void registerControlSetTypes(Registry& registry) {
  registry.add<ControlSet>("Controls or control bounds over time (OpenSim ControlSet)");
  registry.add<ControlLinear>("A control over time as nodes, with its bounds (OpenSim ControlLinear)");
  registry.add<ControlLinearNode>("One node of a ControlLinear: time and value");
}

}  // namespace kneesim
