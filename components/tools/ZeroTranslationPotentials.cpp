#include "tools/ZeroTranslationPotentials.h"

#include "framework/Diagnostics.h"
#include "model/ModelBuildContext.h"

#include <Simbody.h>

#include <cmath>
#include <sstream>

namespace kneesim::cmc {

SecondaryCoordinates secondaryCoordinates(const Model& model, const SimTK::State& s, const std::vector<std::string>& names) {
  SecondaryCoordinates x;
  const SimTK::SimbodyMatterSubsystem& matter = model.matter();
  for (const std::string& name : names) {
    const Coordinate* c = model.findCoordinate(name);
    if (!c) throw InputError(model.describe() + " has no coordinate '" + name + "' to hold as a secondary (q_x) coordinate; name one of its coordinates");
    if (c->locked()) throw InputError(c->describe() + " is locked: a secondary (q_x) coordinate must be free; unlock it or leave it out of the list");
    const CoordinateAddress a = model.buildContext().address(*c);
    const SimTK::MobilizedBody& mobod = matter.getMobilizedBody(a.mobod);
    x.names.push_back(name);
    x.q.push_back(SimTK::QIndex(mobod.getFirstQIndex(s) + a.q));
    x.u.push_back(SimTK::UIndex(mobod.getFirstUIndex(s) + a.u));
    x.steps.push_back(c->motionType() == Coordinate::MotionType::Translational ? kTranslationStep : kRotationStep);
  }
  return x;
}

SimTK::Matrix accelerationSensitivity(const Model& model, const SimTK::State& s, const SecondaryCoordinates& x) {
  const int nu = s.getNU(), k = static_cast<int>(x.size());
  SimTK::Matrix S(nu, k);
  SimTK::State shifted = s;
  for (int j = 0; j < k; ++j) {
    const double h = x.steps[j], q0 = s.getQ()[x.q[j]];
    shifted.updQ()[x.q[j]] = q0 + h;
    model.system().realize(shifted, SimTK::Stage::Acceleration);
    const SimTK::Vector plus = shifted.getUDot();
    shifted.updQ()[x.q[j]] = q0 - h;
    model.system().realize(shifted, SimTK::Stage::Acceleration);
    S(j) = (plus - shifted.getUDot()) / (2 * h);
    shifted.updQ()[x.q[j]] = q0;
  }
  return S;
}

ZeroTranslationProjection::ZeroTranslationProjection(const SimTK::Matrix& sensitivity, const SecondaryCoordinates& x, double time)
    : sensitivity_(sensitivity), u_(x.u) {
  const int k = static_cast<int>(x.size());
  SimTK::Matrix block(k, k);
  double largest = 0;
  for (int r = 0; r < k; ++r)
    for (int c = 0; c < k; ++c) block(r, c) = sensitivity(u_[r], c), largest = std::max(largest, std::abs(block(r, c)));
  // factor() in place: Simbody 3.7's FactorLU assignment leaks the default-constructed factorization (LeakSanitizer).
  block_.factor(block);
  // Singular when the translations meet no stiffness; 1e-12 of the largest entry is rounding.
  bool singular = largest == 0 || block_.isSingular();
  if (!singular) {
    SimTK::Matrix inverse;
    block_.inverse(inverse);
    double worst = 0;
    for (int r = 0; r < k; ++r)
      for (int c = 0; c < k; ++c) worst = std::max(worst, std::abs(inverse(r, c)));
    singular = worst * largest > 1e12;
  }
  if (singular) {
    std::ostringstream m;
    m << "6-dof CMC at t = " << time << " s: the secondary coordinates (";
    for (std::size_t i = 0; i < x.names.size(); ++i) m << (i ? ", " : "") << x.names[i];
    m << ") meet no stiffness (their accelerations do not change with them): no contact or ligament holds them at this "
         "state; check that the contact surfaces touch at the start, or track these coordinates instead";
    throw InputError(m.str());
  }
}

SimTK::Vector ZeroTranslationProjection::shift(const SimTK::Vector& udot) const {
  const int k = static_cast<int>(u_.size());
  SimTK::Vector ux(k), dq(k);
  for (int r = 0; r < k; ++r) ux[r] = -udot[u_[r]];
  block_.solve(ux, dq);
  return dq;
}

SimTK::Vector ZeroTranslationProjection::project(const SimTK::Vector& udot) const {
  return udot + sensitivity_ * shift(udot);
}

}  // namespace kneesim::cmc
