#pragma once
// The generalized forces that produce given accelerations, per frame (Newton-Euler inverse dynamics):
//   tau = M(q) q'' + C(q, q') - G(q) - (external and other included forces)
// computed as OpenSim's InverseDynamicsSolver does: the state is realized to Dynamics so that every force
// element of the model (gravity, external loads, springs, actuators at their controls) adds its body and
// mobility forces, and Simbody's SimbodyMatterSubsystem::calcResidualForceIgnoringConstraints gives the
// mobility forces still needed for the known q''. Constraints are ignored (no Lagrange multipliers), as in
// OpenSim: for a locked coordinate the reported force is the one its constraint would carry.
// A coupled joint (gait2354's knee: tibia translations SimmSpline functions of knee_angle inside one
// CustomJoint) is one mobility, so its one generalized force already holds the coupled translations' work.
// Units: N m for rotational coordinates, N for translational ones. For ball/free joints (Euler angles),
// q'' is taken as the mobility's u-dot, as OpenSim does.
#include "model/Model.h"

#include <vector>

namespace kneesim {

class InverseDynamicsSolver {
 public:
  explicit InverseDynamicsSolver(const Model& model);

  // For model.coordinates() (values, speeds and accelerations in that order, rad or m and their rates) at
  // time t: the generalized forces into `tau` (resized). `state` is a state of the model (e.g. its
  // initialState()); its time, q and u are overwritten.
  void solve(SimTK::State& state, double t, const std::vector<double>& q, const std::vector<double>& u,
             const std::vector<double>& udot, std::vector<double>& tau) const;

 private:
  const Model& model_;
  std::vector<Coordinate*> coordinates_;
  std::vector<SimTK::UIndex> uIndex_;  // system u index of each coordinate
};

}  // namespace kneesim
