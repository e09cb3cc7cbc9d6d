#include "FuzzComponents.h"

namespace kneesim::fuzz {

void Body::validate(DiagnosticList& out) const {
  if (!(mass() > 0.0)) out.error(location(), "mass of " + describe() + " must be positive", "");
  if (inertia().size() != 6) out.error(location(), "inertia of " + describe() + " needs 6 numbers", "");
}

void ForwardTool::validate(DiagnosticList& out) const {
  if (!(finalTime() > initialTime())) out.error(location(), "final_time must follow initial_time", "");
}

namespace {
template <class... T>
void addStandIns(Registry& r) {
  (r.add<T>(std::string("stand-in ") + T::ClassTypeName), ...);
}
}  // namespace

const Registry& fuzzRegistry() {
  static const Registry registry = [] {
    Registry r;
    addStandIns<Ground, Constant, Body, Coordinate, Joint, BodySet, JointSet, Model, ForwardTool>(r);
    r.addAlias("CustomJoint", "Joint");
    return r;
  }();
  return registry;
}

}  // namespace kneesim::fuzz
