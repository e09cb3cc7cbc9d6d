#include "model/Force.h"

#include "model/Model.h"

#include "framework/Diagnostics.h"

#include <algorithm>

namespace kneesim {

double ActuatorControl::operator()(const SimTK::State& state) const {
  const ControlSource* source = model ? model->controlSource() : nullptr;
  if (!source) return 0.0;
  return std::clamp(source->control(index, state), min, max);
}

ActuatorControl Actuator::controlReader(const ModelBuildContext& context) const {
  return {&context.model, context.actuatorIndex(*this), minControl(), maxControl()};
}

double Actuator::control(const SimTK::State& state) const {
  const auto* model = dynamic_cast<const Model*>(&root());
  if (!model || !model->isBuilt()) return 0.0;
  return controlReader(model->buildContext())(state);
}

namespace {
[[noreturn]] void cmcUnsupported(const Actuator& a) {
  throw InputError(a.location().str() + ": " + a.describe() + ": computed muscle control does not drive a " + a.typeName() +
                   " yet (it drives muscles); exclude it with <actuators_to_exclude> or remove it from the model");
}
}  // namespace

Actuator::ForceLine Actuator::forceLine(const SimTK::State&) const { cmcUnsupported(*this); }
void Actuator::addUnitGeneralizedForces(const SimTK::State&, SimTK::Vector&) const { cmcUnsupported(*this); }
double Actuator::actuation(const SimTK::State&) const { cmcUnsupported(*this); }

}  // namespace kneesim
