#include "tools/AuxiliaryStateDynamics.h"

#include "framework/WorkerPool.h"

#include "model/AuxiliaryStates.h"
#include "model/Force.h"
#include "model/ModelBuildContext.h"

#include <algorithm>
#include <map>
#include <set>

namespace kneesim {

namespace {

// A pointer to the protected member, named through a derived class, may be applied to any Force::Custom.
struct CustomForceAccess : SimTK::Force::Custom {
  static const Implementation& of(const SimTK::Force::Custom& force) {
    const Implementation& (SimTK::Force::Custom::*get)() const = &CustomForceAccess::getImplementation;
    return (force.*get)();
  }
};

}  // namespace

const SimTK::Force::Custom::Implementation& customForceImplementation(const SimTK::Force::Custom& force) { return CustomForceAccess::of(force); }

AuxiliaryStateDynamics::AuxiliaryStateDynamics(const Model& model) : model_(model) {
  std::set<const SimTK::Force::Custom::Implementation*> kept;
  for (const Actuator* a : model.actuators())
    if (const auto* element = dynamic_cast<const SimTK::Force::Custom::Implementation*>(model.elementOf(*a))) kept.insert(element);
  for (const AuxiliaryState& z : model.auxiliaryStates()) {
    if (const auto* element = dynamic_cast<const SimTK::Force::Custom::Implementation*>(z.element)) kept.insert(element);
    if (z.component)
      if (const auto* element = dynamic_cast<const SimTK::Force::Custom::Implementation*>(model.elementOf(*z.component))) kept.insert(element);
  }
  const SimTK::GeneralForceSubsystem& forces = model.buildContext().forces;
  for (int i = 0; i < forces.getNumForces(); ++i) {
    const SimTK::ForceIndex index(i);
    const SimTK::Force& f = forces.getForce(index);
    // Simbody's own elements (gravity, the linear springs and dampers of SpringGeneralizedForce) are never a muscle's.
    if (!SimTK::Force::Custom::isInstanceOf(f) || !kept.count(&customForceImplementation(SimTK::Force::Custom::downcast(f)))) otherForces_.push_back(index);
  }
  // The Z layout is the system's (allocated at topology), the same in every State of it.
  const SimTK::State& layout = model.system().getDefaultState();
  std::vector<bool> covered(layout.getNZ(), false);
  for (const AuxiliaryState& z : model.auxiliaryStates()) {
    const int at = z.element->auxiliaryStateZIndex(layout, z.index);
    rates_.push_back({z.element, z.index, at});
    if (at >= 0 && at < layout.getNZ()) covered[at] = true;
  }
  complete_ = std::all_of(covered.begin(), covered.end(), [](bool c) { return c; });
  // One piece per element for the model's workers: an element's states share its cache entries (a muscle's dynamics
  // give both its activation's and its fibre length's rates), which one thread must fill.
  std::map<const AuxiliaryStateElement*, std::size_t> pieceOf;
  for (std::size_t i = 0; i < rates_.size(); ++i) {
    const auto [it, added] = pieceOf.emplace(rates_[i].element, pieces_.size());
    if (added) pieces_.emplace_back();
    pieces_[it->second].push_back(i);
  }
}

bool AuxiliaryStateDynamics::rates(const SimTK::State& s, SimTK::Vector& zdot) const {
  if (!complete_) return false;
  zdot.resize(s.getNZ());
  WorkerPool* workers = model_.workers();
  if (!workers) {
    for (const Rate& r : rates_) zdot[r.z] = r.element->auxiliaryStateRate(s, r.index);
    return true;
  }
  // Each element's rates on one of the model's threads (its path and its law, independent of the other elements'):
  // each writes its own entries of zdot, so the values are the serial loop's.
  workers->run(static_cast<int>(pieces_.size()), [&](int p) {
    for (std::size_t i : pieces_[static_cast<std::size_t>(p)]) zdot[rates_[i].z] = rates_[i].element->auxiliaryStateRate(s, rates_[i].index);
  });
  return true;
}

void AuxiliaryStateDynamics::disableOthers(SimTK::State& s) const {
  const SimTK::GeneralForceSubsystem& forces = model_.buildContext().forces;
  for (SimTK::ForceIndex i : otherForces_) forces.setForceIsDisabled(s, i, true);
  const SimTK::SimbodyMatterSubsystem& matter = model_.matter();
  for (int i = 0; i < matter.getNumConstraints(); ++i) matter.getConstraint(SimTK::ConstraintIndex(i)).disable(s);
}

std::vector<SimTK::ForceIndex> AuxiliaryStateDynamics::othersActingOn(const SimTK::State& s, const std::vector<SimTK::UIndex>& u) const {
  const SimTK::GeneralForceSubsystem& forces = model_.buildContext().forces;
  const SimTK::SimbodyMatterSubsystem& matter = model_.matter();
  SimTK::Vector_<SimTK::SpatialVec> bodyForces;
  SimTK::Vector_<SimTK::Vec3> particleForces;
  SimTK::Vector mobilityForces, generalized;
  std::vector<SimTK::ForceIndex> acting;
  for (SimTK::ForceIndex i : otherForces_) {
    forces.getForce(i).calcForceContribution(s, bodyForces, particleForces, mobilityForces);
    matter.multiplyBySystemJacobianTranspose(s, bodyForces, generalized);
    generalized += mobilityForces;
    if (std::any_of(u.begin(), u.end(), [&](SimTK::UIndex k) { return generalized[k] != 0; })) acting.push_back(i);
  }
  return acting;
}

void AuxiliaryStateDynamics::enable(SimTK::State& s, const std::vector<SimTK::ForceIndex>& list) const {
  const SimTK::GeneralForceSubsystem& forces = model_.buildContext().forces;
  for (SimTK::ForceIndex i : list) forces.setForceIsDisabled(s, i, false);
}

int AuxiliaryStateDynamics::constraintsCount() const { return model_.matter().getNumConstraints(); }

}  // namespace kneesim
