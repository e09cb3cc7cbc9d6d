#pragma once
// What a component makes when its model is built: the Simbody force element (its
// SimTK::Force::Custom::Implementation) together with everything resolved at topology time
// (body indices, mesh poses X_BM, resolved path points, a contact evaluator, cache entry
// indices). Components hold declarations only; they find their element at a state through the
// model they belong to (Model::elementOf, elementOf<T>(component)), so a model built twice, or
// two States of one model, never share a value.
//
// A component's addToSystem() creates the element, registers it with
// ModelBuildContext::addElement (the element stays owned by Simbody's force subsystem, or by
// another element), then hands it to Simbody.
#include <SimTKcommon.h>

namespace kneesim {

class ModelElement {
 public:
  virtual ~ModelElement() = default;
  // Whether the element wants atDefaultState() after the system is built.
  virtual bool needsDefaultState() const { return false; }
  // Called once by Model::build() after the topology is realized, with the model's initial
  // state (default coordinates, constraints satisfied) realized to Velocity: for values fixed at
  // the default pose, such as a ligament's slack length from its reference strain.
  virtual void atDefaultState(const SimTK::State& defaultState) {}
  // Per-state values the element computes lazily (a path's geometry) that can be computed ahead, on another thread,
  // once the state's kinematics are known (ModelBuildContext::addAheadWork, Model.h: ModelBuildOptions::threads). It
  // may read the state, realized to Velocity in the matter subsystem, and fill only its own cache entries of Stage::
  // Position, as its lazy evaluation would.
  virtual void computeAhead(const SimTK::State&) const {}
};

}  // namespace kneesim
