#include "tools/MassDiagnosis.h"

#include <algorithm>
#include <functional>
#include <map>
#include <sstream>

namespace kneesim {

namespace {

// Masses this far from the model's median make the mass matrix numerically singular in double precision
// (its condition number grows with the mass ratio; 1e12 leaves about 4 significant digits).
constexpr double kMassRatioLimit = 1e12;

std::string where(const Body& b) {
  const SourceLocation& at = b.locationOf(b.mass);
  return at.known() ? " (" + at.str() + ")" : "";
}

}  // namespace

std::string describeMassProblems(const Model& model) {
  const auto bodies = model.bodies();
  // The joint that moves each body, and the bodies each body carries.
  std::map<const PhysicalFrame*, std::vector<const Body*>> carried;
  std::map<const PhysicalFrame*, const Joint*> jointOf;
  for (const Joint* j : model.joints()) {
    if (!j->parentFrame.isConnected() || !j->childFrame.isConnected()) continue;
    const PhysicalFrame& parent = j->parentFrame.get().baseFrame();
    const PhysicalFrame& child = j->childFrame.get().baseFrame();
    if (auto* b = dynamic_cast<const Body*>(&child)) carried[&parent].push_back(b), jointOf[&child] = j;
  }
  std::function<double(const Body&)> massBeyond = [&](const Body& b) {
    double m = 0;
    for (const Body* c : carried[&b]) m += c->mass() + massBeyond(*c);
    return m;
  };
  std::vector<double> masses;
  for (const Body* b : bodies)
    if (b->mass() > 0) masses.push_back(b->mass());
  std::sort(masses.begin(), masses.end());
  const double median = masses.empty() ? 0 : masses[masses.size() / 2];

  std::ostringstream out;
  for (const Body* b : bodies) {
    const Joint* j = jointOf.count(b) ? jointOf[b] : nullptr;
    const bool moves = j && j->coordinates.size() > 0;
    if (b->mass() == 0 && moves && massBeyond(*b) == 0)
      out << b->describe() << where(*b) << ": mass 0 kg, and no body with mass moves beyond it, so " << j->describe()
          << " has nothing to accelerate: give the body its mass and inertia, or weld it\n";
    else if (median > 0 && b->mass() > 0 && (b->mass() > kMassRatioLimit * median || b->mass() < median / kMassRatioLimit))
      out << b->describe() << where(*b) << ": mass " << b->mass() << " kg is over " << kMassRatioLimit
          << " times away from the model's median body mass (" << median << " kg): check its units\n";
  }
  std::string text = out.str();
  if (!text.empty()) text.pop_back();
  return text;
}

}  // namespace kneesim
