#pragma once
// What the auxiliary (muscle) states' derivatives need of a model, and a switch that turns the rest off in a State.
//
// Computed muscle control integrates the muscle states alone over each window with the kinematics prescribed by the
// window's plan (KneeCMCController::forcesAfterWindow, 5-10 integrations per window, ~50 right-hand sides each): z'
// depends on the excitations, the activations and the muscles' own paths at the planned pose (q and u are set by
// the plan), never on the ligaments, the contacts, the springs, the external loads or the constraints, yet realizing
// Stage::Acceleration evaluates every force and solves the constrained multibody accelerations. On DM og1's CMC
// (perf, session 24, bench/README.md "DM forward dynamics") that integration was half of the run: the constraint
// solve (Simbody's G M^-1 G^T, one column per constraint: the 37 prescribed and the locked coordinates) 44 % of
// the run, the ligaments' paths most of the rest. Simbody skips a disabled force or constraint in every stage, and
// KneeSim's paths and contact geometry are lazy cache entries computed by their force, so none of them is evaluated.
//
// Kept on: every actuator's element (muscles and ideal actuators: the window reads their forces at t+T) and every
// element that owns auxiliary states. Off: every other element of the model's force subsystem (ligaments, contacts,
// external loads, and Simbody's own: gravity, SpringGeneralizedForce's linear spring and damper) and every
// constraint (locked and prescribed coordinates, couplers, welds).
// What changes in a State so switched: its multibody accelerations (they miss those forces and constraints: don't
// use them) and nothing that z' reads.
// z' itself can then be had without realizing Dynamics and Acceleration (rates()): each element's states' derivatives
// from the element (AuxiliaryStateElement::auxiliaryStateRate, the values its realizeAcceleration writes). On gait2354's
// CMC (session 26, bench/README.md) the two stages were ~40 % of the window integration: the tree's forward dynamics
// and the muscles' body forces along their paths, none of which z' reads.
#include "model/Model.h"

#include <Simbody.h>

#include <vector>

namespace kneesim {

// The element behind a Simbody Force::Custom handle (Simbody keeps getImplementation() protected): how a Simbody force
// is traced back to the KneeSim component that added it.
const SimTK::Force::Custom::Implementation& customForceImplementation(const SimTK::Force::Custom& force);

class AuxiliaryStateDynamics {
 public:
  // `model` must be built, and outlive this object.
  explicit AuxiliaryStateDynamics(const Model& model);

  // Disables the other forces and every constraint in `s` (Stage::Instance is invalidated: the next realize starts
  // there).
  void disableOthers(SimTK::State& s) const;
  // Of the forces disableOthers() turns off, those whose generalized force at `s` (realized to Velocity, every force
  // enabled) has a component on one of the mobilities `u`: what a prediction that integrates those mobilities under
  // the model's forces must keep (KneeCMCController::forcesAfterFreeWindow). A force on bodies inboard of them has
  // none, exactly (the tree's Jacobian transpose), so a knee's contact and ligaments are not kept for a free ankle.
  std::vector<SimTK::ForceIndex> othersActingOn(const SimTK::State& s, const std::vector<SimTK::UIndex>& u) const;
  // Turns `forces` back on in `s` after disableOthers().
  void enable(SimTK::State& s, const std::vector<SimTK::ForceIndex>& forces) const;
  // z' at `s`, realized to Velocity, into `zdot` (resized to the State's Z), as realizing Stage::Acceleration would give
  // it, to the bit. False (zdot untouched) when some Z variable belongs to no AuxiliaryStateElement (a Simbody element
  // of its own): then realize Acceleration and read State::getZDot(). With the model's workers (Model::workers) the
  // elements are evaluated side by side, the same values.
  bool rates(const SimTK::State& s, SimTK::Vector& zdot) const;
  // How many force elements and constraints disableOthers() turns off.
  std::size_t otherForcesCount() const { return otherForces_.size(); }
  int constraintsCount() const;

 private:
  const Model& model_;
  std::vector<SimTK::ForceIndex> otherForces_;
  // Every auxiliary state (Model::auxiliaryStates) with its place in the State's Z; complete_: they are all of Z.
  struct Rate {
    const AuxiliaryStateElement* element;
    int index;
    int z;
  };
  std::vector<Rate> rates_;
  std::vector<std::vector<std::size_t>> pieces_;  // rates_ by element, in order (one piece for the model's workers)
  bool complete_ = false;
};

}  // namespace kneesim
