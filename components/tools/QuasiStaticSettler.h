#pragma once
// Quasi-static equilibrium of a model's free ("secondary") coordinates while the others are held.
//
// Residual: the generalized forces on the free coordinates at zero speed,
//   r(q) = [ f_mobility + J(q)^T (F_bodies + F_applied) ]_free
// where F_bodies are the system's body forces realized at Dynamics (contact, ligaments, gravity),
// f_mobility its mobility forces (every force of the model: external loads too) and F_applied the loads the caller adds (quadriceps tension, drawer
// force, moments). Equilibrium is r = 0.
//
// Solver: Levenberg-Marquardt on the scaled residual with a forward-difference Jacobian. Rotations
// are scaled by a characteristic length L_c (moments / L_c in N, angles * L_c in m) so that every row
// and column has force / length units. Converged when every translational residual is below
// forceTolerance [N] and every rotational residual below momentTolerance [N m]. Non-convergence is
// reported in the result (never silently): the caller decides what to do with the frame.
#include <Simbody.h>

#include <functional>
#include <string>
#include <vector>

namespace kneesim {

class Model;
class Coordinate;

struct SettlerOptions {
  double forceTolerance = 0.01;    // [N]
  double momentTolerance = 0.001;  // [N m]
  int maxIterations = 200;
  double characteristicLength = 0.02;  // L_c [m]
  double maxStep = 0.002;              // largest change per iteration of a scaled variable [m]
  double differenceStep = 1e-7;        // forward-difference step of a scaled variable [m]
};

struct SettleResult {
  bool converged = false;
  int iterations = 0;
  int residualEvaluations = 0;
  double maxForceResidual = 0;   // [N]
  double maxMomentResidual = 0;  // [N m]
  std::string message;           // why it stopped, when not converged
};

// Brings a state's other states into line with a trial pose, before its forces are computed (e.g. the muscles'
// fibre lengths into equilibrium with their paths: tools/CMCInitialSettle.h). Called with q set and u = 0.
using PoseHook = std::function<void(SimTK::State&)>;

// Adds loads to the body forces (indexed by MobilizedBodyIndex, in ground, about body origins) at a
// state realized to Position.
using LoadFunction = std::function<void(const SimTK::State&, SimTK::Vector_<SimTK::SpatialVec>&)>;

class QuasiStaticSettler {
 public:
  QuasiStaticSettler(const Model& model, std::vector<const Coordinate*> free, SettlerOptions options = {});
  // Moves the free coordinates of `state` to equilibrium, starting from their current values.
  SettleResult settle(SimTK::State& state, const LoadFunction& loads) const;
  const SettlerOptions& options() const { return options_; }
  // The residual generalized forces on the free coordinates (unscaled: N or N m).
  std::vector<double> residual(SimTK::State& state, const LoadFunction& loads) const;
  const std::vector<const Coordinate*>& freeCoordinates() const { return free_; }
  // Called at every trial pose before its forces (none by default).
  void setPoseHook(PoseHook hook) { poseHook_ = std::move(hook); }

 private:
  const Model& model_;
  std::vector<const Coordinate*> free_;
  std::vector<bool> rotational_;
  SettlerOptions options_;
  PoseHook poseHook_;
};

}  // namespace kneesim
