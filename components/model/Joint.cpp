#include "model/Joint.h"

#include <cmath>
#include <stdexcept>

namespace kneesim {

const Joint& Coordinate::joint() const { return *dynamic_cast<const Joint*>(parent()); }

int Coordinate::indexInJoint() const {
  const Joint& j = joint();
  for (std::size_t i = 0; i < j.coordinates.size(); ++i)
    if (&j.coordinates[i] == this) return static_cast<int>(i);
  return -1;
}

void Coordinate::validate(DiagnosticList& out) const {
  if (!dynamic_cast<const Joint*>(parent()))
    out.error(location(), describe() + " is not inside a joint's <coordinates>", "move it into its joint");
  const auto& r = range();
  const SourceLocation& at = locationOf(range);
  if (r.size() != 2) {
    out.error(at, describe() + ": range needs 2 numbers (min max), got " + std::to_string(r.size()), "write <range>min max</range>");
  } else if (r[0] > r[1]) {
    out.error(at, describe() + ": range minimum " + std::to_string(r[0]) + " exceeds maximum " + std::to_string(r[1]),
              "swap the two values");
  }
  if (prescribed() && !prescribedFunction)
    out.error(locationOf(prescribed),
              describe() + " is prescribed but has no prescribed_function", "add a function of time or set prescribed to false");
  if (locked() && prescribed())
    out.error(location(), describe() + " is both locked and prescribed", "choose one");
}

void Joint::validate(DiagnosticList& out) const {
  const int n = requiredCoordinateCount();
  if (n >= 0 && static_cast<int>(coordinates.size()) != n)
    out.error(location(), describe() + " needs " + std::to_string(n) + " coordinate(s), has " + std::to_string(coordinates.size()),
              "list exactly " + std::to_string(n) + " <Coordinate> in <coordinates>");
  auto* p = parentFrame.getIfConnected();
  auto* c = childFrame.getIfConnected();
  bool sameBody = false;
  try {
    sameBody = p && c && &p->baseFrame() == &c->baseFrame();
  } catch (const std::logic_error&) {
    // A frame further up is unconnected; that error is already reported.
  }
  if (sameBody)
    out.error(location(), describe() + ": parent and child frames are on the same body", "connect two different bodies");
}

}  // namespace kneesim
