#include "FuzzComponents.h"

namespace kneesim::fuzz {

void Body::validate(DiagnosticList& out) const {
  if (!(mass() > 0.0)) out.error(location(), "mass of " + describe() + " must be positive", "");
  if (inertia().size() != 6) out.error(location(), "inertia of " + describe() + " needs 6 numbers", "");
}

void ForwardTool::validate(DiagnosticList& out) const {
  if (!(finalTime() > initialTime())) out.error(location(), "final_time must follow initial_time", "");
}

const Registry& fuzzRegistry() {
  static const Registry registry = [] {
    Registry r;
    r.add<Ground>("ground");
    r.add<Constant>("constant");
    r.add<Body>("body");
    r.add<Coordinate>("coordinate");
    r.add<Joint>("joint");
    r.add<BodySet>("bodies");
    r.add<JointSet>("joints");
    r.add<Model>("model");
    r.add<ForwardTool>("forward tool");
    r.addAlias("CustomJoint", "Joint");
    return r;
  }();
  return registry;
}

}  // namespace kneesim::fuzz
