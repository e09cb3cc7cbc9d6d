#include "tools/InverseDynamicsSolver.h"

namespace kneesim {

InverseDynamicsSolver::InverseDynamicsSolver(const Model& model) : model_(model), coordinates_(model.coordinates()) {
  const SimTK::State s = model.initialState();
  for (Coordinate* c : coordinates_) {
    const CoordinateAddress a = model.buildContext().address(*c);
    const SimTK::MobilizedBody& mobod = model.matter().getMobilizedBody(a.mobod);
    uIndex_.push_back(SimTK::UIndex(mobod.getFirstUIndex(s) + static_cast<int>(a.u)));
  }
}

void InverseDynamicsSolver::solve(SimTK::State& state, double t, const std::vector<double>& q, const std::vector<double>& u,
                                  const std::vector<double>& udot, std::vector<double>& tau) const {
  const SimTK::MultibodySystem& system = model_.system();
  // 1. Pose and speeds at t.
  state.setTime(t);
  for (std::size_t i = 0; i < coordinates_.size(); ++i) {
    model_.setCoordinateValue(state, *coordinates_[i], q[i]);
    model_.setCoordinateSpeed(state, *coordinates_[i], u[i]);
  }
  // 2. Every included force at this state: gravity, external loads, other force elements.
  system.realize(state, SimTK::Stage::Dynamics);
  const SimTK::Vector& appliedMobility = system.getMobilityForces(state, SimTK::Stage::Dynamics);
  const SimTK::Vector_<SimTK::SpatialVec>& appliedBody = system.getRigidBodyForces(state, SimTK::Stage::Dynamics);
  // 3. The known accelerations, and the mobility forces that produce them: M udot + C - applied.
  SimTK::Vector knownUdot(state.getNU(), 0.0), residual;
  for (std::size_t i = 0; i < coordinates_.size(); ++i) knownUdot[uIndex_[i]] = udot[i];
  model_.matter().calcResidualForceIgnoringConstraints(state, appliedMobility, appliedBody, knownUdot, residual);
  tau.resize(coordinates_.size());
  for (std::size_t i = 0; i < coordinates_.size(); ++i) tau[i] = residual[uIndex_[i]];
}

}  // namespace kneesim
