#pragma once
// The base of an actuator's Simbody element: it stores no energy, depends on the control (so not
// on positions alone) and reads the control through the ActuatorControl made at build.
#include "model/Force.h"

#include <Simbody.h>

namespace kneesim {

class ActuatorForceElement : public SimTK::Force::Custom::Implementation {
 public:
  explicit ActuatorForceElement(ActuatorControl control) : control_(control) {}
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
  bool dependsOnlyOnPositions() const override { return false; }

 protected:
  const ActuatorControl control_;
};

}  // namespace kneesim
