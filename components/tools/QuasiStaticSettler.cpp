#include "tools/QuasiStaticSettler.h"

#include "model/Model.h"

#include <algorithm>
#include <cmath>

namespace kneesim {

QuasiStaticSettler::QuasiStaticSettler(const Model& model, std::vector<const Coordinate*> free, SettlerOptions options)
    : model_(model), free_(std::move(free)), options_(options) {
  for (const Coordinate* c : free_) rotational_.push_back(c->motionType() != Coordinate::MotionType::Translational);
}

std::vector<double> QuasiStaticSettler::residual(SimTK::State& s, const LoadFunction& loads) const {
  const SimTK::MultibodySystem& system = model_.system();
  const SimTK::SimbodyMatterSubsystem& matter = model_.matter();
  // Zero speeds: the quasi-static residual has no damping or inertial part.
  s.updU() = 0;
  if (poseHook_) poseHook_(s);
  system.realize(s, SimTK::Stage::Dynamics);
  SimTK::Vector_<SimTK::SpatialVec> bodyForces = system.getRigidBodyForces(s, SimTK::Stage::Dynamics);
  if (loads) loads(s, bodyForces);
  SimTK::Vector generalized;
  matter.multiplyBySystemJacobianTranspose(s, bodyForces, generalized);
  generalized += system.getMobilityForces(s, SimTK::Stage::Dynamics);
  std::vector<double> r(free_.size());
  const ModelBuildContext& ctx = model_.buildContext();
  for (std::size_t i = 0; i < free_.size(); ++i) {
    const CoordinateAddress a = ctx.address(*free_[i]);
    const SimTK::MobilizedBody& mobod = matter.getMobilizedBody(a.mobod);
    r[i] = generalized[static_cast<int>(mobod.getFirstUIndex(s)) + static_cast<int>(a.u)];
  }
  return r;
}

SettleResult QuasiStaticSettler::settle(SimTK::State& s, const LoadFunction& loads) const {
  const int n = static_cast<int>(free_.size());
  SettleResult out;
  const double Lc = options_.characteristicLength;
  std::vector<double> scale(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) scale[static_cast<std::size_t>(i)] = rotational_[static_cast<std::size_t>(i)] ? Lc : 1.0;

  // Scaled variables y = q * scale and residual rs = r / scale.
  auto setY = [&](const SimTK::Vector& y) {
    for (int i = 0; i < n; ++i) {
      const Coordinate& c = *free_[static_cast<std::size_t>(i)];
      double q = y[i] / scale[static_cast<std::size_t>(i)];
      const auto& range = c.range();
      if (range.size() == 2) q = std::clamp(q, range[0], range[1]);
      model_.setCoordinateValue(s, c, q);
    }
  };
  auto eval = [&](SimTK::Vector& rs) {
    const std::vector<double> r = residual(s, loads);
    ++out.residualEvaluations;
    rs.resize(n);
    for (int i = 0; i < n; ++i) rs[i] = r[static_cast<std::size_t>(i)] / scale[static_cast<std::size_t>(i)];
  };
  auto measure = [&](const SimTK::Vector& rs) {
    out.maxForceResidual = out.maxMomentResidual = 0;
    for (int i = 0; i < n; ++i) {
      const double r = std::abs(rs[i] * scale[static_cast<std::size_t>(i)]);
      if (rotational_[static_cast<std::size_t>(i)]) out.maxMomentResidual = std::max(out.maxMomentResidual, r);
      else out.maxForceResidual = std::max(out.maxForceResidual, r);
    }
    return out.maxForceResidual <= options_.forceTolerance && out.maxMomentResidual <= options_.momentTolerance;
  };

  SimTK::Vector y(n);
  for (int i = 0; i < n; ++i) y[i] = model_.coordinateValue(s, *free_[static_cast<std::size_t>(i)]) * scale[static_cast<std::size_t>(i)];
  SimTK::Vector r0, r1, rj;
  setY(y);
  eval(r0);
  double lambda = 1e-3;
  SimTK::Matrix J(n, n);
  // A larger difference step smooths the Jacobian over mesh facets; used after a stall.
  double h = options_.differenceStep;
  for (out.iterations = 0; out.iterations < options_.maxIterations; ++out.iterations) {
    if (measure(r0)) {
      out.converged = true;
      return out;
    }
    // Forward-difference Jacobian d rs / d y.
    for (int j = 0; j < n; ++j) {
      SimTK::Vector yj = y;
      yj[j] += h;
      setY(yj);
      eval(rj);
      for (int i = 0; i < n; ++i) J(i, j) = (rj[i] - r0[i]) / h;
    }
    const SimTK::Matrix JtJ = ~J * J;
    const SimTK::Vector g = ~J * r0;
    double maxDiag = 0;
    for (int i = 0; i < n; ++i) maxDiag = std::max(maxDiag, JtJ(i, i));
    const double norm0 = r0.normSqr();
    bool accepted = false;
    for (int attempt = 0; attempt < 12 && !accepted; ++attempt) {
      SimTK::Matrix A = JtJ;
      for (int i = 0; i < n; ++i) A(i, i) += lambda * (JtJ(i, i) + 1e-9 * maxDiag + 1e-12);
      SimTK::Vector rhs(n), step(n);
      for (int i = 0; i < n; ++i) rhs[i] = -g[i];
      SimTK::FactorLU(A).solve(rhs, step);
      const double big = step.normInf();
      if (!(big == big)) {
        lambda *= 10;
        continue;
      }
      if (big > options_.maxStep) step *= options_.maxStep / big;
      const SimTK::Vector yTrial = y + step;
      setY(yTrial);
      eval(r1);
      if (r1.normSqr() < norm0) {
        y = yTrial;
        r0 = r1;
        lambda = std::max(lambda / 4, 1e-10);
        accepted = true;
      } else {
        lambda = std::min(lambda * 8, 1e12);
      }
    }
    if (!accepted && h < 1e3 * options_.differenceStep) {
      h *= 10;
      lambda = 1e-3;
      setY(y);
      eval(r0);
      continue;
    }
    if (!accepted) {
      setY(y);
      eval(r0);
      measure(r0);
      out.message = "no step reduces the residual (stalled at a non-smooth point or a local minimum of |r|)";
      return out;
    }
  }
  setY(y);
  eval(r0);
  out.converged = measure(r0);
  if (!out.converged) out.message = "iteration limit reached";
  return out;
}

}  // namespace kneesim
