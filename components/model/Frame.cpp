#include "model/Frame.h"

#include <algorithm>
#include <cmath>

namespace kneesim {

SimTK::Vec3 toVec3(const Vec3d& v) { return SimTK::Vec3(v[0], v[1], v[2]); }

SimTK::Rotation bodyFixedXYZ(const Vec3d& a) {
  return SimTK::Rotation(SimTK::BodyRotationSequence, a[0], SimTK::XAxis, a[1], SimTK::YAxis, a[2], SimTK::ZAxis);
}

SimTK::MassProperties Body::massProperties() const {
  const auto& I = inertia();
  const SimTK::Inertia I_Bcom(SimTK::Vec3(I[0], I[1], I[2]), SimTK::Vec3(I[3], I[4], I[5]));
  const SimTK::Vec3 com = toVec3(massCenter());
  // Simbody wants the inertia about the body origin.
  return SimTK::MassProperties(mass(), com, I_Bcom.shiftFromMassCenter(com, mass()));
}

void Body::validate(DiagnosticList& out) const {
  const SourceLocation& at = locationOf(mass);
  if (!std::isfinite(mass())) out.error(at, describe() + ": mass " + mass.text() + " is not a finite number", "give a mass >= 0 kg");
  else if (mass() < 0) out.error(at, describe() + ": mass " + mass.text() + " kg is negative", "give a mass >= 0 kg");
  if (inertia().size() != 6) {
    out.error(locationOf(inertia),
              describe() + ": inertia needs 6 numbers (Ixx Iyy Izz Ixy Ixz Iyz), got " + std::to_string(inertia().size()),
              "list the 3 moments then the 3 products of inertia");
    return;
  }
  const auto& I = inertia();
  for (double v : I)
    if (!std::isfinite(v)) {
      out.error(locationOf(inertia), describe() + ": inertia " + inertia.text() + " has a non-finite value",
                "give 6 finite numbers [kg m^2]");
      return;
    }
  // A massless point has no rotational inertia either: Simbody rejects the pair (with an "internal bug" message).
  if (mass() == 0 && std::any_of(I.begin(), I.end(), [](double v) { return v != 0; }))
    out.error(inertia.location().known() ? inertia.location() : at,
              describe() + ": mass is 0 kg but the inertia (" + inertia.text() + ") is not zero",
              "give the body its mass, or set the inertia to 0 0 0 0 0 0");
  const bool triangle = I[0] + I[1] >= I[2] - 1e-12 && I[1] + I[2] >= I[0] - 1e-12 && I[0] + I[2] >= I[1] - 1e-12;
  if (I[0] < 0 || I[1] < 0 || I[2] < 0 || !triangle)
    out.error(locationOf(inertia),
              describe() + ": inertia moments violate the triangle inequality or are negative",
              "check the units (kg m^2) and the order Ixx Iyy Izz Ixy Ixz Iyz");
}

const PhysicalFrame& PhysicalOffsetFrame::baseFrame() const { return parentFrame.get().baseFrame(); }

SimTK::Transform PhysicalOffsetFrame::X_PF() const {
  return SimTK::Transform(bodyFixedXYZ(orientation()), toVec3(translation()));
}

SimTK::Transform PhysicalOffsetFrame::X_BF() const { return parentFrame.get().X_BF() * X_PF(); }

void PhysicalOffsetFrame::validate(DiagnosticList& out) const {
  // An offset frame must not (through its parents) be offset from itself.
  const PhysicalFrame* at = this;
  for (int depth = 0; depth < 64; ++depth) {
    auto* offset = dynamic_cast<const PhysicalOffsetFrame*>(at);
    if (!offset) return;
    at = offset->parentFrame.getIfConnected();
    if (!at) return;
    if (at == this) break;
  }
  out.error(location(), describe() + ": its parent frames form a cycle", "make the chain of socket_parent end at a Body or Ground");
}

}  // namespace kneesim
