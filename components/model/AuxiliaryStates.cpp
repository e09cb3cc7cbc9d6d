#include "model/AuxiliaryStates.h"

#include "model/Model.h"

namespace kneesim {

std::vector<AuxiliaryState> Model::auxiliaryStates() const {
  std::vector<AuxiliaryState> out;
  if (!isBuilt()) return out;
  // The whole tree, in force order first (forces added by tools live in the component set).
  forEach([&](const Component& c) {
    const auto* element = dynamic_cast<const AuxiliaryStateElement*>(elementOf(c));
    if (!element) return;
    for (int i = 0; i < element->numAuxiliaryStates(); ++i)
      out.push_back({&c, element, i, c.path() + "/" + element->auxiliaryStateName(i)});
  });
  return out;
}

void Model::equilibrateAuxiliaryStates(SimTK::State& state) const {
  system().realize(state, SimTK::Stage::Velocity);
  forEach([&](const Component& c) {
    const auto* element = dynamic_cast<const AuxiliaryStateElement*>(elementOf(c));
    if (!element || element->numAuxiliaryStates() == 0) return;
    try {
      element->equilibrate(state);
    } catch (const std::runtime_error& e) {
      throw InputError(c.location().str() + ": " + c.describe() + ": no equilibrium of its states at t = " +
                       std::to_string(state.getTime()) + " s: " + e.what());
    }
  });
}

}  // namespace kneesim
