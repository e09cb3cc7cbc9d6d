#include "tools/KneeCMCController.h"

#include "framework/Diagnostics.h"
#include "tools/CMCControlBounds.h"
#include "tools/CMCInitialSettle.h"
#include "tools/TibiofemoralForceReplay.h"

#include <Simbody.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <regex>
#include <stdexcept>
#include <string>

namespace kneesim {

namespace {

// RK4 steps over one window for the activation dynamics: with T = 0.01 s and the fastest time constant
// of Thelen 2003 (ta (0.5 + 1.5 a) >= 5 ms at ta = 10 ms) a step is <= 0.1 tau, whose RK4 error
// (~(h/tau)^5 / 120 ~ 1e-7 per step) is below the 1e-6 the excitation must reach.
constexpr int kSubsteps = 20;
// Bisection stops when a(t+T) is this close to the target (the brief's 1e-6, with margin).
constexpr double kActivationTolerance = 1e-7;
// Step 5 stops when every muscle force at t+T is this close to its optimal force, relative to its force
// line's gain (~F_max f_L f_V; 1e-6 of it is ~1e-4 N on the block's 100 N muscle), or after kForceIterations Newton steps.
constexpr double kForceTolerance = 1e-6;
// ... but no tighter than this [N]: OpenSim's CMC root solve for the excitations stops at 4e-3 N (CMC.cpp,
// computeControls); the window integration's own error moves the forces at t+T by ~1e-3 N. (On gait2354 the
// tracking is the same as with no floor, 0.01 deg or less per coordinate, with 6 % fewer force iterations.)
constexpr double kForceFloor = 4e-3;
double forceTolerance(double gain) { return std::max(kForceFloor, kForceTolerance * std::abs(gain)); }
constexpr int kForceIterations = 20;
// Excitation step of the finite-difference slope dF(t+T)/du.
constexpr double kExcitationStep = 1e-4;
// ... and of the free prediction's Jacobian (solveCoupledExcitations): 1e-3 of excitation moves a gait muscle's force at
// t+T by ~0.1-3 N, far above the prediction's integration error (~1e-3 N, kZAbsolute), and the activation dynamics are
// close to linear over it.
constexpr double kJacobianStep = 1e-3;
// The least-squares solve (Settings::predictionEndStateWeight > 0) stops when no excitation moves by more than this: 1e-5
// of excitation is ~0.01-0.03 N of a gait muscle's force at t+T, below OpenSim's 4e-3 N x the few muscles it couples.
constexpr double kLeastSquaresStep = 1e-5;
// RK4 steps per window T of the muscle states in followDesiredKinematics, and the first step (T / kWindowSteps)
// that forcesAfterWindow's Dormand-Prince integration tries: 0.25 ms at T = 10 ms, below the fastest activation
// time constant (5 ms, as kSubsteps) and the fibre-length time constants of gait2354's Thelen muscles. (RK4 with a
// fixed step in forcesAfterWindow too, as before: 20 steps did not converge at low activation, glut_max3_l's force at
// t+T jumping 0.76 N within 1e-7 of excitation; at 40 steps gait2354's left knee tracked to 0.16 deg RMS, at 80 to
// 0.08 deg in twice the time: the error control below gives 0.07 deg in less time than 40 steps.)
constexpr int kWindowSteps = 40;

// The tracked accelerations as an affine function of the levels: q''(a) = B a + c, B_ki = A_ki gain_i,
// c_k = sum_i A_ki bias_i - rhs_k + q''_des,k; so q''(a) - q''_des = B a + c - q''_des = B a + d, d = c - q''_des.
struct AffineAccelerations {
  SimTK::Matrix B;  // m x n
  SimTK::Vector d;  // m: q''(0) - q''_des
  explicit AffineAccelerations(const KneeCMCController::WindowProblem& p) : B(static_cast<int>(p.rhs.size()), static_cast<int>(p.gain.size())),
                                                                            d(static_cast<int>(p.rhs.size())) {
    for (int k = 0; k < B.nrow(); ++k) {
      double c = -p.rhs[k];
      for (int i = 0; i < B.ncol(); ++i) {
        B(k, i) = p.A[k][i] * p.gain[i];
        c += p.A[k][i] * p.bias[i];
      }
      d[k] = c;
    }
  }
};

// The fast target: min sum w_i a_i^2 s.t. q''(a) = q''_des (equality constraints, exact derivatives).
class FastTarget : public SimTK::OptimizerSystem {
 public:
  FastTarget(const std::vector<double>& w, const AffineAccelerations& acc)
      : SimTK::OptimizerSystem(static_cast<int>(w.size())), w_(w), acc_(acc) {
    setNumEqualityConstraints(acc.d.size());
  }
  int objectiveFunc(const SimTK::Vector& a, bool, SimTK::Real& f) const override {
    f = 0;
    for (int i = 0; i < a.size(); ++i) f += w_[i] * a[i] * a[i];
    return 0;
  }
  int gradientFunc(const SimTK::Vector& a, bool, SimTK::Vector& g) const override {
    ++gradients;
    for (int i = 0; i < a.size(); ++i) g[i] = 2 * w_[i] * a[i];
    return 0;
  }
  int constraintFunc(const SimTK::Vector& a, bool, SimTK::Vector& c) const override {
    c = acc_.B * a + acc_.d;
    return 0;
  }
  int constraintJacobian(const SimTK::Vector&, bool, SimTK::Matrix& J) const override {
    J = acc_.B;
    return 0;
  }
  mutable int gradients = 0;  // one per IPOPT iteration (its line search asks the objective only)

 private:
  const std::vector<double>& w_;
  const AffineAccelerations& acc_;
};

// The slow target (OpenSim's use_fast_optimization_target = false, its ActuatorForceTarget): no constraints;
// min sum w_i a_i^2 + sum_k W_k (q''_k(a) - q''_des,k)^2, W_k the task weights.
class SlowTarget : public SimTK::OptimizerSystem {
 public:
  SlowTarget(const std::vector<double>& w, const std::vector<double>& taskWeights, const AffineAccelerations& acc)
      : SimTK::OptimizerSystem(static_cast<int>(w.size())), w_(w), W_(taskWeights), acc_(acc) {}
  int objectiveFunc(const SimTK::Vector& a, bool, SimTK::Real& f) const override {
    f = 0;
    for (int i = 0; i < a.size(); ++i) f += w_[i] * a[i] * a[i];
    const SimTK::Vector r = acc_.B * a + acc_.d;
    for (int k = 0; k < r.size(); ++k) f += W_[k] * r[k] * r[k];
    return 0;
  }
  int gradientFunc(const SimTK::Vector& a, bool, SimTK::Vector& g) const override {
    ++gradients;
    SimTK::Vector r = acc_.B * a + acc_.d;
    for (int k = 0; k < r.size(); ++k) r[k] *= 2 * W_[k];
    g = ~acc_.B * r;
    for (int i = 0; i < a.size(); ++i) g[i] += 2 * w_[i] * a[i];
    return 0;
  }
  mutable int gradients = 0;

 private:
  const std::vector<double>& w_;
  const std::vector<double>& W_;
  const AffineAccelerations& acc_;
};

// The accelerations a generalized force causes with the model's constraints acting (the header):
//   u' = y - M^-1 G^T (G M^-1 G^T)^-1 G y,  y = M^-1 tau.
class ConstrainedResponse {
 public:
  ConstrainedResponse(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s) {
    matter.calcG(s, G_);
    const int m = G_.nrow(), nu = G_.ncol();
    MInvGt_.resize(nu, m);
    SimTK::Vector column(nu), out;
    for (int c = 0; c < m; ++c) {
      column = ~G_[c];
      matter.multiplyByMInv(s, column, out);
      MInvGt_(c) = out;
    }
    const SimTK::Matrix W = G_ * MInvGt_;
    factor_.factor(W);  // in place: Simbody 3.7's FactorQTZ assignment leaks (as FactorLU's, ZeroTranslationPotentials.cpp)
  }
  void apply(SimTK::Vector& udot) const {
    if (G_.nrow() == 0) return;
    const SimTK::Vector violation = G_ * udot;
    SimTK::Vector lambda;
    factor_.solve(violation, lambda);
    udot -= MInvGt_ * lambda;
  }

 private:
  SimTK::Matrix G_, MInvGt_;
  SimTK::FactorQTZ factor_;
};

// Dormand-Prince 5(4) with error control (Dormand & Prince 1980, J Comput Appl Math 6:19; Hairer, Norsett & Wanner,
// Solving ODEs I, II.5): z' = rate(tau, z) from tau = 0 to T; `h` is the first step tried and comes back as the last
// full step accepted. Each component's error is held below kZAbsolute + kZRelative |z|.
// kZAbsolute: 1e-8 (of a fibre length in m, ~4e-4 N through the ~40 kN/m of an active fibre with its tendon; of an
// activation, 1e-8 F_max); kZRelative 1e-6. Measured on gait2354 (examples/cmc_gait2354/README.md): the tracking of
// RK4 at 80 steps; 10x tighter changes no coordinate's RMS by more than 0.01 deg; 10x looser leaves the force solve
// unconverged by up to 2.3 N (its F(u) is no longer smooth at that tolerance) and takes longer.
constexpr double kZAbsolute = 1e-8, kZRelative = 1e-6;
template <class Rate>
int integrateDormandPrince(const Rate& rate, SimTK::Vector& z, double T, double& h) {
  static constexpr double a21 = 1.0 / 5, a31 = 3.0 / 40, a32 = 9.0 / 40, a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9,
                          a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561, a54 = -212.0 / 729,
                          a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176, a65 = -5103.0 / 18656,
                          b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784, b6 = 11.0 / 84,
                          e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200, e6 = 22.0 / 525, e7 = -1.0 / 40;
  SimTK::Vector k1, k2, k3, k4, k5, k6, k7, zNew;
  double tau = 0;
  int evaluations = 1;
  rate(0.0, z, k1);
  while (tau < T * (1 - 1e-12)) {
    const double step = std::min(h, T - tau);
    rate(tau + step / 5, z + (step * a21) * k1, k2);
    rate(tau + 0.3 * step, z + step * (a31 * k1 + a32 * k2), k3);
    rate(tau + 0.8 * step, z + step * (a41 * k1 + a42 * k2 + a43 * k3), k4);
    rate(tau + step * 8 / 9, z + step * (a51 * k1 + a52 * k2 + a53 * k3 + a54 * k4), k5);
    rate(tau + step, z + step * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5), k6);
    zNew = z + step * (b1 * k1 + b3 * k3 + b4 * k4 + b5 * k5 + b6 * k6);
    rate(tau + step, zNew, k7);
    evaluations += 6;
    double norm = 0;
    for (int i = 0; i < z.size(); ++i) {
      const double e = step * (e1 * k1[i] + e3 * k3[i] + e4 * k4[i] + e5 * k5[i] + e6 * k6[i] + e7 * k7[i]);
      norm = std::max(norm, std::abs(e) / (kZAbsolute + kZRelative * std::max(std::abs(z[i]), std::abs(zNew[i]))));
    }
    const double grow = std::clamp(0.9 * std::pow(std::max(norm, 1e-10), -0.2), 0.2, 5.0);
    if (norm <= 1) {
      tau += step;
      z = zNew;
      k1 = k7;  // first same as last
      if (step == h) h *= grow;  // a step cut to land on T says nothing about the next one
    } else {
      h = step * grow;
    }
  }
  return evaluations;
}

double contactTotal(const Model& model, const SimTK::State& s) {
  try {
    static thread_local const Model* cached = nullptr;
    static thread_local std::unique_ptr<TibiofemoralForceProbe> probe;
    if (cached != &model) probe = std::make_unique<TibiofemoralForceProbe>(model, "knee_contact"), cached = &model;
    model.system().realize(s, SimTK::Stage::Dynamics);
    return probe->at(s).total;
  } catch (...) {
    return SimTK::NaN;
  }
}

// Diagnostics (trace_coordinates): each force group's share of the accelerations at s, the accelerations with every
// force less those with the group's Simbody forces disabled; a group is a contact (by its name) or a component type
// (the ligaments, the muscles, ...), and "other" the Simbody forces of no component (gravity). `project` maps a share
// as the window's problem sees it (the 6-dof mode's projection; identity otherwise). The shares sum to the total.
std::vector<std::pair<std::string, SimTK::Vector>> forceShares(const Model& model, const SimTK::State& s,
                                                              const std::function<SimTK::Vector(const SimTK::Vector&)>& project) {
  const SimTK::GeneralForceSubsystem& forces = model.buildContext().forces;
  std::map<const ModelElement*, std::string> groupOf;
  model.forEach([&](const Component& c) {
    if (!dynamic_cast<const Force*>(&c)) return;
    if (const ModelElement* e = model.elementOf(c))
      groupOf[e] = c.typeName().find("Contact") != std::string::npos ? c.name() : c.typeName();
  });
  std::map<std::string, std::vector<SimTK::ForceIndex>> members;
  for (int i = 0; i < forces.getNumForces(); ++i) {
    const SimTK::Force& f = forces.getForce(SimTK::ForceIndex(i));
    std::string group = "other";
    if (SimTK::Force::Custom::isInstanceOf(f)) {
      const auto* e = dynamic_cast<const ModelElement*>(&customForceImplementation(SimTK::Force::Custom::downcast(f)));
      if (auto it = groupOf.find(e); it != groupOf.end()) group = it->second;
    }
    members[group].push_back(SimTK::ForceIndex(i));
  }
  SimTK::State all = s;
  model.system().realize(all, SimTK::Stage::Acceleration);
  const SimTK::Vector total = all.getUDot();
  std::vector<std::pair<std::string, SimTK::Vector>> out;
  for (const auto& [group, indices] : members) {
    SimTK::State without = s;
    for (SimTK::ForceIndex i : indices) forces.setForceIsDisabled(without, i, true);
    model.system().realize(without, SimTK::Stage::Acceleration);
    out.emplace_back(group, project(total - without.getUDot()));
  }
  return out;
}

}  // namespace

KneeCMCController::KneeCMCController(const Model& model, const CoordinateTrajectory& desired, std::vector<Task> tasks, Settings settings)
    : model_(model), desired_(desired), tasks_(std::move(tasks)), settings_(settings), actuators_(model.actuators()) {
  if (tasks_.empty()) throw InputError("computed muscle control: no task is tracked; give CMC_Joint tasks with <on>true</on> and <active>true ...");
  // Weights: muscle volumes over their mean, 1 for the other actuators (the header).
  const SimTK::State s0 = model.initialState();
  double volumeSum = 0;
  int muscles = 0;
  std::vector<double> volume(actuators_.size(), 0.0);
  weights_.assign(actuators_.size(), 1.0);
  SimTK::State s = s0;
  model.system().realize(s, SimTK::Stage::Velocity);
  for (std::size_t i = 0; i < actuators_.size(); ++i) {
    if (excluded(i)) continue;  // not driven by CMC: its type need not support it
    volume[i] = actuators_[i]->forceLine(s).volume;
    if (actuators_[i]->isMuscle()) volumeSum += volume[i], ++muscles;
  }
  for (std::size_t i = 0; i < actuators_.size(); ++i)
    if (actuators_[i]->isMuscle() && volumeSum > 0) weights_[i] = volume[i] / (volumeSum / muscles);
  controls_.assign(actuators_.size(), 0.0);
  levels_.assign(actuators_.size(), 0.0);
  windowIntegrator_ = simulation::makeIntegrator(settings.integrator, model.system(), settings.integratorSettings);
  const auto coords = model.coordinates();
  for (const Coordinate* c : coords) {
    const CoordinateAddress address = model.buildContext().address(*c);
    coordinateU_.push_back(SimTK::UIndex(model.matter().getMobilizedBody(address.mobod).getFirstUIndex(s) + address.u));
    coordinateQ_.push_back(SimTK::QIndex(model.matter().getMobilizedBody(address.mobod).getFirstQIndex(s) + address.q));
  }
  initialNQ_ = s.getNQ();
  // The coordinates the plan moves on their desired trajectory: the prescribed ones and the tracked ones.
  for (const Coordinate* c : coords) plannedOnDesired_.push_back(c->prescribed());
  for (const Task& task : tasks_) plannedOnDesired_[task.coordinate] = true;
  planValueAt_.assign(coords.size(), 0.0);
  planSpeedAt_.assign(coords.size(), 0.0);
  for (const Task& task : tasks_) uIndex_.push_back(coordinateU_[task.coordinate]);
  if (!settings_.predictionFree.empty()) {
    // The prediction integrates these coordinates unconstrained (calcResidualForceIgnoringConstraints): one that a
    // constraint moves (locked, prescribed, coupled) would be integrated off its constraint.
    SimTK::Matrix G;
    model.matter().calcG(s, G);
    for (const std::string& name : settings_.predictionFree) {
      const Coordinate* c = model.findCoordinate(name);
      if (!c) throw InputError(model.describe() + " has no coordinate '" + name + "' (prediction_free_coordinates); name one of its coordinates");
      const auto j = static_cast<std::size_t>(std::find(coords.begin(), coords.end(), c) - coords.begin());
      bool constrained = c->locked();
      for (int r = 0; r < G.nrow(); ++r) constrained = constrained || G(r, coordinateU_[j]) != 0;
      if (constrained)
        throw InputError("prediction_free_coordinates: " + name + " is locked or moved by a constraint (prescribed, coupled) in " + model.describe() +
                         "; the force prediction integrates its coordinates unconstrained: list only coordinates no constraint acts on");
      predictionFree_.push_back(j);
      predictionFreeU_.push_back(coordinateU_[j]);
    }
    // The muscles whose unit force has a component on a free coordinate: their forces at t+T couple through its motion.
    SimTK::Vector tau(s.getNU());
    for (std::size_t i = 0; i < actuators_.size(); ++i) {
      if (!actuators_[i]->hasActivationDynamics() || excluded(i)) continue;
      tau = 0;
      actuators_[i]->addUnitGeneralizedForces(s, tau);
      if (std::any_of(predictionFreeU_.begin(), predictionFreeU_.end(), [&](SimTK::UIndex u) { return tau[u] != 0; })) coupled_.push_back(i);
    }
  }
  for (std::size_t i = 0; i < actuators_.size(); ++i) {
    levels_[i] = actuators_[i]->activationLevel(s);
    controls_[i] = levels_[i];
    ramped_.push_back(!actuators_[i]->isMuscle());
  }
  if (!settings_.zeroAcceleration.empty()) secondary_ = cmc::secondaryCoordinates(model, s, settings_.zeroAcceleration);
  rampFrom_ = controls_;
  if (!settings_.trace.empty()) {
    try {
      trace_ = std::make_unique<std::regex>(settings_.trace);
    } catch (const std::regex_error& e) {
      throw InputError("computed muscle control: trace_coordinates '" + settings_.trace + "' is not a regular expression (" + e.what() +
                       "); give an ECMAScript regex of coordinate names, e.g. knee_.*_r|pf_.*_r, or leave it empty");
    }
  }
}

double KneeCMCController::control(int i, const SimTK::State& s) const {
  if (!ramped_[i] || !(s.getTime() < windowStart_ + settings_.window)) return controls_[i];
  const double f = std::max(0.0, (s.getTime() - windowStart_) / settings_.window);
  return rampFrom_[i] + f * (controls_[i] - rampFrom_[i]);
}

double activationAfterWindow(const SimTK::State& s, const Actuator& act, double a0, double u, double window) {
  const double h = window / kSubsteps;
  double a = a0;
  for (int k = 0; k < kSubsteps; ++k) {
    const double k1 = act.activationRate(s, u, a);
    const double k2 = act.activationRate(s, u, a + 0.5 * h * k1);
    const double k3 = act.activationRate(s, u, a + 0.5 * h * k2);
    const double k4 = act.activationRate(s, u, a + h * k3);
    a += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return a;
}

double excitationForActivation(const SimTK::State& s, const Actuator& act, double a0, double target, double window, bool& atBound) {
  return excitationForActivation(s, act, a0, target, window, act.minControl(), act.maxControl(), atBound);
}

double excitationForActivation(const SimTK::State& s, const Actuator& act, double a0, double target, double window, double lo, double hi,
                               bool& atBound) {
  atBound = false;
  if (!act.hasActivationDynamics()) {
    atBound = target < lo || target > hi;
    return std::clamp(target, lo, hi);
  }
  if (activationAfterWindow(s, act, a0, lo, window) >= target) return atBound = true, lo;
  if (activationAfterWindow(s, act, a0, hi, window) <= target) return atBound = true, hi;
  for (int it = 0; it < 100 && hi - lo > 1e-14; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double a = activationAfterWindow(s, act, a0, mid, window);
    if (std::abs(a - target) < kActivationTolerance) return mid;
    (a < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

std::vector<double> KneeCMCController::desiredAccelerations(const SimTK::State& s) const {
  const double t = s.getTime(), T = settings_.window;
  const auto coords = model_.coordinates();
  std::vector<double> qdd(tasks_.size());
  for (std::size_t k = 0; k < tasks_.size(); ++k) {
    const Task& task = tasks_[k];
    const Coordinate& c = *coords[task.coordinate];
    qdd[k] = task.ka * desired_.acceleration(task.coordinate, t + T) + task.kv * (desired_.speed(task.coordinate, t) - model_.coordinateSpeed(s, c)) +
             task.kp * (desired_.value(task.coordinate, t) - model_.coordinateValue(s, c));
  }
  return qdd;
}

KneeCMCController::WindowProblem KneeCMCController::potentials(const SimTK::State& s, const std::vector<double>& qddDesired) {
  const SimTK::SimbodyMatterSubsystem& matter = model_.matter();
  const std::size_t m = tasks_.size(), n = actuators_.size();
  WindowProblem p;
  p.rhs.resize(m);
  p.gain.resize(n);
  p.bias.resize(n);
  p.lower.resize(n);
  p.upper.resize(n);
  p.A.assign(m, std::vector<double>(n));
  // The accelerations are asked of the forces at t+T (OpenSim's fast target is prepared on the predictor's state at
  // the window's end): the potentials and the other forces (ground reactions, gravity, velocity terms, passive
  // forces) at t+T, the kinematics of the plan there; each actuator's present force is taken out below.
  // (Posed at t, as before, the run of examples/cmc_gait2354 tracked the right ankle to 109 deg RMS, the pelvis to
  // 3.2 mm; posed at t+T: 5.5 deg, 0.35 mm; the ground reactions change within a window by as much as the light
  // foot and toes can carry.)
  SimTK::State e = s;
  setPlannedKinematics(e, s, settings_.window);
  model_.system().realize(e, SimTK::Stage::Acceleration);
  // 6-dof mode: the projection that holds q_x at zero acceleration (the header), applied to the present
  // accelerations as to each potential.
  std::unique_ptr<cmc::ZeroTranslationProjection> zeroTranslation;
  if (secondary_.size() > 0)
    zeroTranslation = std::make_unique<cmc::ZeroTranslationProjection>(cmc::accelerationSensitivity(model_, e, secondary_), secondary_, s.getTime());
  const SimTK::Vector udotNow = zeroTranslation ? zeroTranslation->project(e.getUDot()) : e.getUDot();
  for (std::size_t k = 0; k < m; ++k) p.rhs[k] = qddDesired[k] - udotNow[uIndex_[k]];
  // The window's control bounds (constraints_file), at its start t; an excluded actuator's control is 0.
  p.controlMin.resize(n);
  p.controlMax.resize(n);
  for (std::size_t i = 0; i < n; ++i) p.controlMin[i] = actuators_[i]->minControl(), p.controlMax[i] = actuators_[i]->maxControl();
  if (settings_.bounds) settings_.bounds(s.getTime(), p.controlMin, p.controlMax);
  // The potentials' constrained response (models with constraints) and the 6-dof mode's projection (the header).
  std::unique_ptr<ConstrainedResponse> constrained;
  if (matter.getNumConstraints() > 0) constrained = std::make_unique<ConstrainedResponse>(matter, e);
  SimTK::Vector tau(s.getNU()), udot;
  for (std::size_t i = 0; i < n; ++i) {
    if (excluded(i)) {
      p.controlMin[i] = p.controlMax[i] = 0;
      continue;  // its present force stays in q''_cur; A, gain, bias and its levels 0
    }
    const Actuator& act = *actuators_[i];
    tau = 0;
    act.addUnitGeneralizedForces(e, tau);
    matter.multiplyByMInv(e, tau, udot);
    if (constrained) constrained->apply(udot);
    if (zeroTranslation) udot = zeroTranslation->project(udot);
    const Actuator::ForceLine line = act.forceLine(s);
    p.gain[i] = line.gain;
    p.bias[i] = line.bias;
    const double fNow = act.actuation(e);
    for (std::size_t k = 0; k < m; ++k) {
      p.A[k][i] = udot[uIndex_[k]];
      p.rhs[k] += p.A[k][i] * fNow;  // q''_cur without this actuator's present force
    }
    // The levels reachable at t+T: a muscle's activation moves at most as far as its excitation bounds drive it over
    // T (OpenSim's CMC bounds the forces by those at t+T with the controls at their bounds); an ideal actuator's
    // control is its level.
    if (act.hasActivationDynamics()) {
      const double a0 = act.activationLevel(s);
      p.lower[i] = activationAfterWindow(s, act, a0, p.controlMin[i], settings_.window);
      p.upper[i] = activationAfterWindow(s, act, a0, p.controlMax[i], settings_.window);
    } else {
      p.lower[i] = p.controlMin[i];
      p.upper[i] = p.controlMax[i];
    }
  }
  // The muscles' force lines through their forces at t+T with every excitation at its bound (the window integrated
  // twice, as OpenSim's CMC bounds the forces): the line at s holds the fibre velocity, which a compliant tendon
  // changes within T (on gait2354 by up to half the force: a muscle asked to drop 1105 N kept 1333 N at the lowest
  // excitation), so its targets were out of reach and the tracking drifted by degrees per window.
  std::vector<std::size_t> muscles;
  for (std::size_t i = 0; i < n; ++i)
    if (actuators_[i]->hasActivationDynamics() && !excluded(i)) muscles.push_back(i);
  if (!muscles.empty() && settings_.refineForces) {
    std::vector<double> uMin = controls_, uMax = controls_;
    for (std::size_t i : muscles) uMin[i] = p.controlMin[i], uMax[i] = p.controlMax[i];
    p.forceAtMin = forcesAfterWindow(s, uMin);
    p.forceAtMax = forcesAfterWindow(s, uMax);
    for (std::size_t i : muscles) {
      const double da = p.upper[i] - p.lower[i];
      if (!(da > 1e-9)) {
        // No reach over T (an activation floor at both bounds): the level is held at its one value.
        p.gain[i] = 0, p.bias[i] = p.forceAtMin[i];
        continue;
      }
      if (std::abs(p.forceAtMax[i] - p.forceAtMin[i]) <= forceTolerance(p.gain[i])) {
        // The same force at both bounds: the muscle cannot change its force over the window on the plan (slack: DM
        // og1's soleus_r at 2.4167 s gave 0 N at both, and the line at s asked 222 N of it, which the force solve
        // could not reach, 20 iterations). Its level is held at that force.
        p.gain[i] = 0, p.bias[i] = p.forceAtMin[i];
        continue;
      }
      if (!(p.forceAtMax[i] > p.forceAtMin[i])) continue;  // a prediction that is not increasing in the excitation
      // (fibre lengths far from equilibrium, e.g. the defaults of the first initial-state pass: the hanging twins'
      // forces at t+T came out 12995 N at the lowest excitation, 54 N at the highest) keeps the force line at s.

      p.gain[i] = (p.forceAtMax[i] - p.forceAtMin[i]) / da;
      p.bias[i] = p.forceAtMin[i] - p.gain[i] * p.lower[i];
    }
  }
  return p;
}

bool KneeCMCController::optimise(const WindowProblem& p, std::vector<double>& levels, WindowReport& report) const {
  const int n = static_cast<int>(p.gain.size());
  const AffineAccelerations acc(p);
  SimTK::Vector lower(n), upper(n), x(n);
  for (int i = 0; i < n; ++i) {
    lower[i] = p.lower[i];
    upper[i] = p.upper[i];
    x[i] = std::clamp(levels[i], lower[i], upper[i]);
  }
  std::vector<double> taskWeights(tasks_.size());
  for (std::size_t k = 0; k < tasks_.size(); ++k) taskWeights[k] = tasks_[k].weight;
  FastTarget fast(weights_, acc);
  SlowTarget slow(weights_, taskWeights, acc);
  SimTK::OptimizerSystem& target = settings_.fastTarget ? static_cast<SimTK::OptimizerSystem&>(fast) : slow;
  target.setParameterLimits(lower, upper);
  try {
    SimTK::Optimizer optimizer(target, SimTK::InteriorPoint);
    optimizer.setConvergenceTolerance(settings_.tolerance);
    optimizer.setConstraintTolerance(1e-10);  // the fast target meets the accelerations exactly (linear constraints)
    optimizer.setMaxIterations(settings_.maxIterations);
    optimizer.useNumericalGradient(false);
    optimizer.useNumericalJacobian(false);
    optimizer.setDiagnosticsLevel(0);
    optimizer.optimize(x);
    report.status = "ok";
  } catch (const std::exception& e) {
    report.converged = false;
    report.status = e.what();
    report.optimiserIterations = settings_.fastTarget ? fast.gradients : slow.gradients;
    // Which tracked coordinate is out of reach on its own within the levels' bounds (named by the control bounds
    // that limit them: a muscle's reachable levels are those of its excitation bounds held over T).
    std::vector<std::string> coordinateNames, actuatorNames;
    for (const Task& task : tasks_) coordinateNames.push_back(task.name);
    for (const Actuator* act : actuators_) actuatorNames.push_back(act->name());
    std::vector<double> qddDesired(p.rhs.size());
    for (std::size_t k = 0; k < qddDesired.size(); ++k) qddDesired[k] = k < desired_qdd_.size() ? desired_qdd_[k] : SimTK::NaN;
    report.diagnosis = diagnoseUnreachableAccelerations(coordinateNames, qddDesired, p.A, p.gain, p.bias, p.rhs, p.lower, p.upper, actuatorNames,
                                                        p.controlMin, p.controlMax);
    return false;
  }
  report.optimiserIterations = settings_.fastTarget ? fast.gradients : slow.gradients;
  for (int i = 0; i < n; ++i) levels[i] = x[i];
  const SimTK::Vector r = acc.B * x + acc.d;
  report.accelerationResidual = 0;
  for (int k = 0; k < r.size(); ++k) report.accelerationResidual = std::max(report.accelerationResidual, std::abs(r[k]));
  return true;
}

KneeCMCController::WindowReport KneeCMCController::computeControls(const SimTK::State& state) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  WindowReport report;
  report.time = state.getTime();
  // The previous window's controls, at t (its end), start this window's ramps; until this window's controls are set,
  // control() still returns them at every time (the potentials' state at t+T included).
  rampFrom_ = controls_;
  windowStart_ = state.getTime();
  SimTK::State s = state;
  model_.system().realize(s, SimTK::Stage::Acceleration);

  // 1. Desired accelerations (Eq. 7), and the plan of every coordinate over the window (forcesAfterWindow): the
  // untracked ones at their accelerations at s, in the 6-dof mode with q_x held (the header).
  desired_qdd_ = desiredAccelerations(s);
  plannedAcceleration_.resize(model_.coordinates().size());
  WindowProblem problem;
  try {
    SimTK::Vector udotPlan = s.getUDot();
    std::unique_ptr<cmc::ZeroTranslationProjection> planProjection;
    if (secondary_.size() > 0) {
      planProjection = std::make_unique<cmc::ZeroTranslationProjection>(cmc::accelerationSensitivity(model_, s, secondary_), secondary_, s.getTime());
      udotPlan = planProjection->project(udotPlan);
    }
    const auto coords = model_.coordinates();
    for (std::size_t j = 0; j < coords.size(); ++j) plannedAcceleration_[j] = udotPlan[coordinateU_[j]];
    for (const std::string& name : settings_.free) {  // unaccelerated (the header says why)
      const Coordinate* c = model_.findCoordinate(name);
      if (!c) throw InputError(model_.describe() + " has no free coordinate '" + name + "'; name one of its coordinates");
      plannedAcceleration_[static_cast<std::size_t>(std::find(coords.begin(), coords.end(), c) - coords.begin())] = 0;
    }
    plannedFollow_.assign(coords.size(), {});
    if (settings_.planHeldAtEquilibrium && planProjection) {
      // q_x planned along its quasi-static equilibrium as the tracked coordinates move (the header says why):
      // dq_x,eq / dq_t = -(S_x,xx)^-1 (du'/dq_t)_x, by the same central differences as S_x.
      std::vector<std::string> trackedNames;
      for (const Task& task : tasks_) trackedNames.push_back(coords[task.coordinate]->name());
      const SimTK::Matrix St = cmc::accelerationSensitivity(model_, s, cmc::secondaryCoordinates(model_, s, trackedNames));
      std::vector<std::size_t> planIndex;  // each q_x coordinate's place among the model's coordinates
      for (std::size_t i = 0; i < secondary_.size(); ++i) {
        const Coordinate* c = model_.findCoordinate(secondary_.names[i]);
        planIndex.push_back(static_cast<std::size_t>(std::find(coords.begin(), coords.end(), c) - coords.begin()));
      }
      for (std::size_t k = 0; k < tasks_.size(); ++k) {
        const SimTK::Vector dq = planProjection->shift(St.col(static_cast<int>(k)));
        for (std::size_t i = 0; i < secondary_.size(); ++i) plannedFollow_[planIndex[i]].emplace_back(tasks_[k].coordinate, dq[static_cast<int>(i)]);
      }
      report.sensitivityRealizations += 2 * static_cast<int>(tasks_.size());
    }
    for (std::size_t k = 0; k < tasks_.size(); ++k) plannedAcceleration_[tasks_[k].coordinate] = desired_qdd_[k];
    if (settings_.settleFreeInPlan && !settings_.free.empty()) {
      // The free coordinates planned to reach, at t+T, their quasi-static equilibrium on the plan's pose there (the
      // header says why): a constant acceleration from q, u at t to q_eq at t+T.
      std::vector<std::size_t> freeIndex;
      for (const std::string& name : settings_.free)
        freeIndex.push_back(static_cast<std::size_t>(std::find(coords.begin(), coords.end(), model_.findCoordinate(name)) - coords.begin()));
      SimTK::State e = s;
      setPlannedKinematics(e, s, settings_.window);
      const InitialSettleReport settled = settleInitialFreeCoordinates(model_, e, freeIndex);
      const double T = settings_.window;
      for (std::size_t j : freeIndex) {
        const double q = model_.coordinateValue(s, *coords[j]), u = model_.coordinateSpeed(s, *coords[j]);
        plannedAcceleration_[j] = 2 * (model_.coordinateValue(e, *coords[j]) - q - u * T) / (T * T);
      }
      report.planSettleConverged = settled.result.converged;
      report.planSettleEvaluations = settled.result.residualEvaluations;
    }
    // 2. Unit-force accelerations, the accelerations of the other forces, the reachable levels (Eq. 6 and 12).
    problem = potentials(s, desired_qdd_);
  } catch (const InputError& e) {
    // The 6-dof mode's q_x met no stiffness at this window (ZeroTranslationProjection): a failed window that says
    // when and which coordinates; the previous controls are kept.
    report.converged = false;
    report.status = e.what();
    report.diagnosis = e.what();
    report.unheldSecondary = true;
    report.seconds = report.optimiseSeconds = since(start);
    return report;
  }
  report.sensitivityRealizations = 4 * static_cast<int>(secondary_.size());  // S_x at s (the plan) and at t+T
  if (trace_) {
    std::vector<double>& previousPlanQ = tracePreviousPlanQ_;
    double& previousPlanTime = tracePreviousPlanTime_;
    const std::regex& filter = *trace_;
    const auto coords = model_.coordinates();
    SimTK::State e = s;
    setPlannedKinematics(e, s, settings_.window);
    model_.system().realize(e, SimTK::Stage::Acceleration);
    const bool reached = std::abs(previousPlanTime - s.getTime()) < 1e-9 && previousPlanQ.size() == coords.size();
    std::fprintf(stderr, "TRACE t=%.6f contact(s)=%.1f N contact(plan t+T)=%.1f N\n", s.getTime(), contactTotal(model_, s), contactTotal(model_, e));
    for (std::size_t j = 0; j < coords.size(); ++j) {
      const Coordinate& c = *coords[j];
      if (!std::regex_match(c.name(), filter)) continue;
      const SimTK::UIndex u = coordinateU_[j];
      std::fprintf(stderr, "TRACE   %-12s q=%+.6f u=%+.5f udot(s)=%+.4e plan=%+.4e | plan t+T: q=%+.6f udot=%+.4e%s",
                   c.name().c_str(), model_.coordinateValue(s, c), model_.coordinateSpeed(s, c), s.getUDot()[u], plannedAcceleration_[j],
                   model_.coordinateValue(e, c), e.getUDot()[u], reached ? "" : "\n");
      if (reached) std::fprintf(stderr, " | last plan q=%+.6f (miss %+.3e)\n", previousPlanQ[j], model_.coordinateValue(s, c) - previousPlanQ[j]);
    }
    {
      // The force groups' shares of the tracked accelerations on the plan at t+T, as the window's problem takes them.
      std::unique_ptr<cmc::ZeroTranslationProjection> projection;
      if (secondary_.size() > 0)
        projection = std::make_unique<cmc::ZeroTranslationProjection>(cmc::accelerationSensitivity(model_, e, secondary_), secondary_, s.getTime());
      const auto shares = forceShares(model_, e, [&](const SimTK::Vector& v) { return projection ? projection->project(v) : v; });
      for (std::size_t k = 0; k < tasks_.size(); ++k) {
        std::fprintf(stderr, "TRACE   shares of %s's acceleration at t+T [rad/s^2]:", tasks_[k].name.c_str());
        for (const auto& [group, udot] : shares)
          if (std::abs(udot[uIndex_[k]]) > 1) std::fprintf(stderr, " %s %+.1f", group.c_str(), udot[uIndex_[k]]);
        std::fprintf(stderr, "\n");
      }
    }
    for (std::size_t k = 0; k < tasks_.size(); ++k) {
      std::fprintf(stderr, "TRACE   task %-12s qdd_des=%+.4e udot(s)=%+.4e rhs=%+.4e", tasks_[k].name.c_str(), desired_qdd_[k], s.getUDot()[uIndex_[k]],
                   problem.rhs[k]);
      for (std::size_t i = 0; i < actuators_.size(); ++i) {
        if (actuators_[i]->name() != tasks_[k].name + "_reserve") continue;
        SimTK::Vector tau(s.getNU()), udot;
        tau = 0;
        actuators_[i]->addUnitGeneralizedForces(e, tau);
        model_.matter().multiplyByMInv(e, tau, udot);
        if (model_.matter().getNumConstraints() > 0) ConstrainedResponse(model_.matter(), e).apply(udot);
        std::fprintf(stderr, " own reserve potential: constrained %+.4e, projected %+.4e", udot[uIndex_[k]], problem.A[k][i]);
      }
      std::fprintf(stderr, "\n");
    }
    previousPlanQ.resize(coords.size());
    for (std::size_t j = 0; j < coords.size(); ++j) previousPlanQ[j] = model_.coordinateValue(e, *coords[j]);
    previousPlanTime = e.getTime();
  }
  // 3. Static optimisation (Eq. 13), fast or slow target.
  const bool ok = optimise(problem, levels_, report);
  report.optimiseSeconds = since(start);
  if (trace_) {
    for (std::size_t i = 0; i < actuators_.size(); ++i)
      if (!actuators_[i]->isMuscle() && std::abs(levels_[i]) > 20) std::fprintf(stderr, "TRACE   level %s = %.1f\n", actuators_[i]->name().c_str(), levels_[i]);
    // The muscles the optimum asks above 100 N at t+T: level, force at s and asked, and the potentials (per kN) on the
    // tracked coordinates as the window uses them (projected in the 6-dof mode) and unprojected (constrained only).
    SimTK::State e = s;
    setPlannedKinematics(e, s, settings_.window);
    model_.system().realize(e, SimTK::Stage::Acceleration);
    std::unique_ptr<ConstrainedResponse> constrained;
    if (model_.matter().getNumConstraints() > 0) constrained = std::make_unique<ConstrainedResponse>(model_.matter(), e);
    for (std::size_t i = 0; i < actuators_.size(); ++i) {
      if (!actuators_[i]->isMuscle()) continue;
      const double asked = problem.gain[i] * levels_[i] + problem.bias[i];
      if (std::abs(asked) < 100) continue;
      SimTK::Vector tau(s.getNU()), udot;
      tau = 0;
      actuators_[i]->addUnitGeneralizedForces(e, tau);
      model_.matter().multiplyByMInv(e, tau, udot);
      if (constrained) constrained->apply(udot);
      std::fprintf(stderr, "TRACE   muscle %-10s level %.4f in [%.4f, %.4f] force(s) %.1f asked %.1f N | per kN:", actuators_[i]->name().c_str(), levels_[i],
                   problem.lower[i], problem.upper[i], actuators_[i]->actuation(s), asked);
      for (std::size_t k = 0; k < tasks_.size(); ++k)
        std::fprintf(stderr, " %s %+.1f (unprojected %+.1f)", tasks_[k].name.c_str(), 1e3 * problem.A[k][i], 1e3 * udot[uIndex_[k]]);
      std::fprintf(stderr, "\n");
    }
  }
  if (!ok) {
    report.seconds = since(start);
    return report;  // previous controls kept
  }
  // 4 and 5. Excitations.
  const auto excitationStart = Clock::now();
  excitations(s, problem, report);
  report.excitationSeconds = since(excitationStart);
  report.seconds = since(start);
  return report;
}

void KneeCMCController::excitations(const SimTK::State& s, const WindowProblem& problem, WindowReport& report) {
  const std::size_t n = actuators_.size();
  const double T = settings_.window;
  const std::vector<double>& gain = problem.gain;
  // 4. Excitations through the activation dynamics over T.
  std::vector<bool> stepFourAtBound(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    bool atBound = false;
    if (excluded(i)) {
      controls_[i] = 0;
      continue;
    }
    controls_[i] = excitationForActivation(s, *actuators_[i], actuators_[i]->activationLevel(s), levels_[i], T, problem.controlMin[i],
                                           problem.controlMax[i], atBound);
    stepFourAtBound[i] = atBound;
    report.excitationsAtBound += atBound;
  }
  if (!settings_.refineForces) return;

  // 5. Excitations refined to the optimal forces at t+T (the header says why).
  std::vector<std::size_t> muscles;
  std::vector<double> forceTarget(n);
  for (std::size_t i = 0; i < n; ++i) {
    forceTarget[i] = gain[i] * levels_[i] + problem.bias[i];
    if (actuators_[i]->hasActivationDynamics() && !excluded(i)) muscles.push_back(i);
  }
  if (!muscles.empty()) {
    // Regula falsi per muscle on [lo, hi], which brackets the excitation: the force at t+T increases with u, and
    // step 2 integrated the window at both bounds (fLo, fHi). One window integration per iteration, every muscle
    // at once; a secant point outside the bracket (or a flat one: excitation below the law's floor, e.g.
    // Thelen's minimum activation) bisects instead; a side kept twice halves its force (Illinois), so the
    // bracket shrinks from both ends.
    std::vector<double> lo(n), hi(n), fLo(problem.forceAtMin), fHi(problem.forceAtMax);
    std::vector<int> side(n, 0);
    for (std::size_t i : muscles) lo[i] = problem.controlMin[i], hi[i] = problem.controlMax[i];
    std::vector<double> f = forcesAfterWindow(s, controls_);
    for (int it = 0; it < kForceIterations; ++it) {
      bool done = true;
      report.forceResidual = 0;
      for (std::size_t i : muscles) {
        const double r = f[i] - forceTarget[i];
        report.forceResidual = std::max(report.forceResidual, std::abs(r));
        if (r < 0) {
          lo[i] = controls_[i], fLo[i] = f[i];
          if (side[i] == -1) fHi[i] = forceTarget[i] + 0.5 * (fHi[i] - forceTarget[i]);
          side[i] = -1;
        } else {
          hi[i] = controls_[i], fHi[i] = f[i];
          if (side[i] == 1) fLo[i] = forceTarget[i] + 0.5 * (fLo[i] - forceTarget[i]);
          side[i] = 1;
        }
        const bool stuck = hi[i] - lo[i] < 1e-9;  // at a bound the target is out of reach
        if (std::abs(r) > forceTolerance(gain[i]) && !stuck) done = false;
      }
      if (done) break;
      ++report.forceIterations;
      for (std::size_t i : muscles) {
        if (std::abs(f[i] - forceTarget[i]) <= forceTolerance(gain[i])) continue;
        const double secant = fHi[i] > fLo[i] ? lo[i] + (forceTarget[i] - fLo[i]) * (hi[i] - lo[i]) / (fHi[i] - fLo[i]) : SimTK::NaN;
        controls_[i] = (secant > lo[i] && secant < hi[i]) ? secant : 0.5 * (lo[i] + hi[i]);
      }
      f = forcesAfterWindow(s, controls_);
    }
    // 5a. The muscles that act on the free coordinates, solved again jointly on the free prediction (the header,
    // "Free prediction"), from the excitations just found on the plan.
    if (!coupled_.empty()) {
      const std::vector<double> fFree = solveCoupledExcitations(s, problem, forceTarget, report);
      for (std::size_t i : coupled_) f[i] = fFree[i];
    }
    // 5b. Corrections on the whole model integrated over the window: the actual motion leaves the plan (a muscle's
    // force at t+T is as stiff in the path length as its tendon: 1 mm of vastus path is ~400 N), so the excitations
    // are corrected by the force missed there over the slope dF(t+T)/du of the plan's prediction.
    if (settings_.forwardCorrections > 0) {
      std::vector<double> up = controls_, slope(n, 0.0);
      for (std::size_t i : muscles) up[i] = std::min(controls_[i] + kExcitationStep, problem.controlMax[i]);
      const std::vector<double> fUp = forcesAfterWindow(s, up);
      for (std::size_t i : muscles) slope[i] = up[i] > controls_[i] ? (fUp[i] - f[i]) / (up[i] - controls_[i]) : 0.0;
      for (int c = 0; c < settings_.forwardCorrections; ++c) {
        f = forwardForcesAfterWindow(s, controls_);
        bool done = true;
        for (std::size_t i : muscles) {
          const double miss = forceTarget[i] - f[i];
          if (std::abs(miss) <= forceTolerance(gain[i]) || !(slope[i] > 0)) continue;
          done = false;
          controls_[i] = std::clamp(controls_[i] + miss / slope[i], problem.controlMin[i], problem.controlMax[i]);
        }
        ++report.forwardCorrections;
        if (done) break;
      }
    }
    report.forceResidual = 0;
    for (std::size_t i : muscles) {
      report.forceResidual = std::max(report.forceResidual, std::abs(f[i] - forceTarget[i]));
      // Step 4's bound counts only as a first guess for a muscle; the bound that stays is the one of step 5.
      const bool atBound = controls_[i] <= problem.controlMin[i] || controls_[i] >= problem.controlMax[i];
      if (stepFourAtBound[i]) --report.excitationsAtBound;
      if (atBound && std::abs(f[i] - forceTarget[i]) > forceTolerance(gain[i])) ++report.excitationsAtBound;
      if (trace_ && std::abs(f[i] - forceTarget[i]) > 1)
        std::fprintf(stderr, "TRACE   force solve %s: target %.2f N, reached %.2f N at u = %.6f in [%g, %g]; plan's forces at the bounds %.2f, %.2f N; level %.5f in [%.5f, %.5f]\n",
                     actuators_[i]->name().c_str(), forceTarget[i], f[i], controls_[i], problem.controlMin[i], problem.controlMax[i], problem.forceAtMin[i],
                     problem.forceAtMax[i], levels_[i], problem.lower[i], problem.upper[i]);
    }
  }
}

std::vector<double> KneeCMCController::solveCoupledExcitations(const SimTK::State& s, const WindowProblem& problem, const std::vector<double>& forceTarget,
                                                               WindowReport& report) {
  // Gauss-Newton on the rows of the header ("Free prediction"; w = 0: the force rows alone, Newton): the Jacobian by
  // forward differences once (one free window per muscle), then Broyden's update per step (Broyden 1965, Math Comp
  // 19:577), one free window each. A muscle whose step would take it beyond an excitation bound is held there and the
  // step solved again without it.
  const int c = static_cast<int>(coupled_.size()), k = static_cast<int>(predictionFree_.size());
  const double wq = settings_.predictionEndStateWeight;
  const int rows = c + (wq > 0 ? 2 * k : 0);
  auto at = [&](int a) { return coupled_[static_cast<std::size_t>(a)]; };
  std::vector<double> planEnd(2 * k);
  {
    SimTK::State e = s;
    setPlannedKinematics(e, s, settings_.window);
    const auto coords = model_.coordinates();
    for (int i = 0; i < k; ++i) {
      planEnd[i] = model_.coordinateValue(e, *coords[predictionFree_[i]]);
      planEnd[k + i] = model_.coordinateSpeed(e, *coords[predictionFree_[i]]);
    }
  }
  std::vector<double> end;
  auto evaluate = [&](const std::vector<double>& u, SimTK::Vector& out) {
    const std::vector<double> forces = forcesAfterFreeWindow(s, u, &end);
    ++report.coupledIterations;
    out.resize(rows);
    for (int a = 0; a < c; ++a) out[a] = forces[at(a)] - forceTarget[at(a)];
    if (wq > 0) {
      for (int i = 0; i < k; ++i) {
        out[c + i] = wq * (end[i] - planEnd[i]);
        out[c + k + i] = wq * settings_.window * (end[k + i] - planEnd[k + i]);
      }
    }
    return forces;
  };
  SimTK::Vector r;
  std::vector<double> f = evaluate(controls_, r);
  auto heldAtBound = [&](int a, const SimTK::Vector& step) {
    const std::size_t i = at(a);
    return (controls_[i] <= problem.controlMin[i] && step[a] < 0) || (controls_[i] >= problem.controlMax[i] && step[a] > 0);
  };
  auto converged = [&] {
    report.coupledResidual = 0;
    bool done = true;
    for (int a = 0; a < c; ++a) {
      report.coupledResidual = std::max(report.coupledResidual, std::abs(r[a]));
      if (std::abs(r[a]) > forceTolerance(problem.gain[at(a)])) done = false;
    }
    return done;
  };
  if (wq == 0 && converged()) return f;
  SimTK::Matrix J(rows, c);
  for (int b = 0; b < c; ++b) {
    std::vector<double> u = controls_;
    const std::size_t i = at(b);
    const double h = controls_[i] + kJacobianStep <= problem.controlMax[i] ? kJacobianStep : -kJacobianStep;
    u[i] += h;
    SimTK::Vector rb;
    evaluate(u, rb);
    for (int a = 0; a < rows; ++a) J(a, b) = (rb[a] - r[a]) / h;
  }
  for (int it = 0; it < kForceIterations; ++it) {
    // The (least-squares) Newton step on every muscle, then again without those it would push beyond a bound.
    std::vector<int> active(c);
    for (int a = 0; a < c; ++a) active[a] = a;
    SimTK::Vector dx;
    for (int pass = 0; pass < 2; ++pass) {
      const int m = static_cast<int>(active.size());
      SimTK::Matrix Ja(rows, m);
      for (int p = 0; p < rows; ++p)
        for (int q = 0; q < m; ++q) Ja(p, q) = J(p, active[q]);
      SimTK::FactorQTZ qtz(Ja);
      SimTK::Vector step;
      const SimTK::Vector minusR = -r;
      qtz.solve(minusR, step);
      dx.resize(c);
      dx = 0;
      for (int q = 0; q < m; ++q) dx[active[q]] = step[q];
      std::vector<int> kept;
      for (int a : active)
        if (!heldAtBound(a, dx)) kept.push_back(a);
      if (kept.size() == active.size() || kept.empty()) break;
      active = kept;
    }
    SimTK::Vector du(c);
    du = 0;
    for (int a = 0; a < c; ++a) {
      const std::size_t i = at(a);
      const double next = std::clamp(controls_[i] + dx[a], problem.controlMin[i], problem.controlMax[i]);
      du[a] = next - controls_[i];
      controls_[i] = next;
    }
    const SimTK::Vector before = r;
    f = evaluate(controls_, r);
    const double dd = ~du * du;
    if (dd > 0) {
      const SimTK::Vector miss = (r - before) - J * du;
      for (int a = 0; a < rows; ++a)
        for (int b = 0; b < c; ++b) J(a, b) += miss[a] * du[b] / dd;
    }
    double largestStep = 0;
    for (int a = 0; a < c; ++a) largestStep = std::max(largestStep, std::abs(du[a]));
    const bool forcesMet = converged();  // also updates report.coupledResidual
    if (wq == 0 ? forcesMet : largestStep < kLeastSquaresStep) break;
  }
  return f;
}

void KneeCMCController::setPlannedKinematics(SimTK::State& w, const SimTK::State& s, double dt) const {
  // A tracked or prescribed coordinate follows the desired trajectory with the errors of t held: q_exp(t') + (q -
  // q_exp)(t) and u_exp(t') + (u - u_exp)(t), OpenSim's CMC predictor (CMCActuatorSubsystem, its coordinate and speed
  // corrections set in CMC::computeControls), whose state at t+T is also where its fast target is prepared. Its q and u
  // are not each other's integral (the speed error is not carried into q), nor does it plan the window's feedback
  // acceleration. Planned from q, u of t with ka q''_exp(t') plus the constant feedback part that reaches q''_des at t+T
  // instead (sessions 23-25), gait2354's right ankle tracked to 0.51 deg RMS, the right mtp to 1.87; on OpenSim's plan to
  // 0.027 and 0.17, every other coordinate closer too (examples/cmc_gait2354/README.md, "Session 26, H2"). The 6-dof
  // mode kept that earlier plan until session 27 (on OpenSim's, with its q_x still planned at q''_x = J q''_des, the
  // generated knee's flexion tracked to 0.54 deg, not 0.41); with the q_x planned along the same increments (below), it
  // tracks to 0.30 deg, and DM og1's tracked coordinates closer (examples/dm_gait_cmc/README.md, "Session 27").
  // A prescribed coordinate's constraint moves it on its function of time, so its plan is that function (its errors of
  // t are the constraint's, ~0); moved with its acceleration at t, it missed by the jerk's T^3/6.
  // A q_x coordinate planned at equilibrium (Settings::planHeldAtEquilibrium) follows the tracked coordinates'
  // increments, q_x(t) + J (q_exp(t') - q_exp(t)), u_x(t) + J (u_exp(t') - u_exp(t)), its own offsets held likewise.
  // Any other coordinate moves from q, u of t with its planned acceleration (at s, or as Settings::free and the 6-dof
  // mode plan it).
  // (The force solve asks this ~10^3 times per window: the coordinates are written straight into the state by their
  // indices, and the desired trajectory's values at t are taken once per window, windowDesiredAt.)
  const double t = s.getTime();
  const WindowDesired& desired = windowDesiredAt(t);
  w.setTime(t + dt);
  const SimTK::Vector &q0 = s.getQ(), &u0 = s.getU();
  // The indices are those of Model::initialState()'s layout (Euler angles); a State with quaternions has more q.
  if (s.getNQ() != w.getNQ() || s.getNQ() != initialNQ_)
    throw std::logic_error("KneeCMCController: a state whose q layout is not Model::initialState()'s (" + std::to_string(s.getNQ()) + " q, expected " +
                           std::to_string(initialNQ_) + "); start from model.initialState()");
  SimTK::Vector& qw = w.updQ();
  SimTK::Vector& uw = w.updU();
  // The desired trajectory at t + dt, once per coordinate that follows it (the q_x planned at equilibrium read the
  // tracked coordinates' from here).
  for (std::size_t j = 0; j < coordinateQ_.size(); ++j) {
    if (!plannedOnDesired_[j]) continue;
    planValueAt_[j] = desired_.value(j, t + dt);
    planSpeedAt_[j] = desired_.speed(j, t + dt);
  }
  for (std::size_t j = 0; j < coordinateQ_.size(); ++j) {
    const double q = q0[coordinateQ_[j]], u = u0[coordinateU_[j]];
    if (plannedOnDesired_[j]) {
      qw[coordinateQ_[j]] = q + planValueAt_[j] - desired.value[j];
      uw[coordinateU_[j]] = u + planSpeedAt_[j] - desired.speed[j];
    } else if (!plannedFollow_[j].empty()) {
      double dq = 0, du = 0;
      for (const auto& [k, gain] : plannedFollow_[j]) {
        dq += gain * (planValueAt_[k] - desired.value[k]);
        du += gain * (planSpeedAt_[k] - desired.speed[k]);
      }
      qw[coordinateQ_[j]] = q + dq;
      uw[coordinateU_[j]] = u + du;
    } else {
      const double a = plannedAcceleration_[j];
      qw[coordinateQ_[j]] = q + dt * (u + 0.5 * dt * a);
      uw[coordinateU_[j]] = u + dt * a;
    }
  }
}

const KneeCMCController::WindowDesired& KneeCMCController::windowDesiredAt(double t) const {
  WindowDesired& d = windowDesired_;
  if (d.time == t) return d;  // NaN at first: never equal
  const std::size_t n = coordinateQ_.size();
  d.value.resize(n);
  d.speed.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    d.value[j] = desired_.value(j, t);
    d.speed[j] = desired_.speed(j, t);
  }
  d.time = t;
  return d;
}

double KneeCMCController::plannedAccelerationAt(std::size_t j, double t, double dt) const {
  // As setPlannedKinematics moves coordinate j: the desired trajectory's if tracked or prescribed, the tracked
  // coordinates' through the equilibrium's slopes if it follows them, else its planned acceleration.
  if (plannedOnDesired_[j]) return desired_.acceleration(j, t + dt);
  double a = plannedFollow_[j].empty() ? plannedAcceleration_[j] : 0.0;
  for (const auto& [k, gain] : plannedFollow_[j]) a += gain * desired_.acceleration(k, t + dt);
  return a;
}

std::vector<double> KneeCMCController::forwardForcesAfterWindow(const SimTK::State& s, const std::vector<double>& controls) {
  const std::vector<double> kept = controls_;
  controls_ = controls;
  SimTK::State w = s;
  w.invalidateAllCacheAtOrAbove(SimTK::Stage::Velocity);  // the controls changed
  windowIntegrator_->initialize(w);
  windowIntegrator_->stepTo(s.getTime() + settings_.window);
  const SimTK::State& end = windowIntegrator_->getState();
  model_.system().realize(end, SimTK::Stage::Dynamics);
  std::vector<double> f(actuators_.size());
  for (std::size_t i = 0; i < actuators_.size(); ++i) f[i] = actuators_[i]->actuation(end);
  controls_ = kept;
  return f;
}

void KneeCMCController::traceWindowPath(const SimTK::State& s) {
  if (!trace_) return;
  const auto coords = model_.coordinates();
  const double t = s.getTime(), T = settings_.window;
  SimTK::State w = s;
  w.invalidateAllCacheAtOrAbove(SimTK::Stage::Velocity);
  windowIntegrator_->initialize(w);
  SimTK::State plan = s;
  for (int quarter = 1; quarter <= 4; ++quarter) {
    const double dt = T * quarter / 4;
    windowIntegrator_->stepTo(t + dt);
    const SimTK::State& x = windowIntegrator_->getState();
    setPlannedKinematics(plan, s, dt);
    std::fprintf(stderr, "TRACE   path t+%.4f:", dt);
    for (std::size_t j = 0; j < coords.size(); ++j) {
      const Coordinate& c = *coords[j];
      if (!std::regex_match(c.name(), *trace_)) continue;
      const SimTK::UIndex u = coordinateU_[j];
      const double planAcc = plannedAccelerationAt(j, t, dt);
      std::fprintf(stderr, " %s dq=%+.2e du=%+.2e udot=%+.3e plan=%+.3e", c.name().c_str(), model_.coordinateValue(x, c) - model_.coordinateValue(plan, c),
                   model_.coordinateSpeed(x, c) - model_.coordinateSpeed(plan, c), x.getUDot()[u], planAcc);
    }
    std::fprintf(stderr, "\n");
  }
}

std::vector<double> KneeCMCController::forcesAfterWindow(const SimTK::State& s, const std::vector<double>& controls) {
  // The muscle states alone are integrated over the window, the kinematics prescribed by the plan (as OpenSim's
  // CMC integrates its actuator subsystem with the coordinates prescribed): each muscle's force at t+T then
  // depends on its own excitation only, monotonically, whatever the others do. Dormand-Prince 5(4) with error control
  // on the auxiliary (Z) states; the multibody accelerations are not needed, so z' is taken at Velocity (below).
  const std::vector<double> kept = controls_;
  controls_ = controls;
  const SimTK::MultibodySystem& system = model_.system();
  const double h = settings_.window / kWindowSteps;
  SimTK::State& w = windowState_;
  w = s;
  // Only the forces z' depends on, no constraints (tools/AuxiliaryStateDynamics.h: on og1 this integration was half
  // of the run, the constraint solve and the ligaments' paths most of it).
  if (!windowForces_) windowForces_ = std::make_unique<AuxiliaryStateDynamics>(model_);
  windowForces_->disableOthers(w);
  const SimTK::Vector z0 = s.getZ();
  SimTK::Vector z = z0;
  double posedAt = SimTK::NaN;  // the dt at which w was last posed on the plan
  auto rate = [&](double dt, const SimTK::Vector& zAt, SimTK::Vector& out) {
    // Dormand-Prince's last stage and the next step's first are at one time: the pose, its kinematics and the paths
    // are kept (a new z invalidates Dynamics only).
    if (dt != posedAt) {
      setPlannedKinematics(w, s, dt);
      posedAt = dt;
    }
    w.updZ() = zAt;
    // z' from the muscles at Velocity, the same to the bit as from Acceleration (AuxiliaryStateDynamics::rates).
    system.realize(w, SimTK::Stage::Velocity);
    if (windowForces_->rates(w, out)) return;
    system.realize(w, SimTK::Stage::Acceleration);
    out = w.getZDot();
  };
  if (!(windowStep_ > 0)) windowStep_ = h;
  integrateDormandPrince(rate, z, settings_.window, windowStep_);
  setPlannedKinematics(w, s, settings_.window);
  w.updZ() = z;
  system.realize(w, SimTK::Stage::Dynamics);
  std::vector<double> f(actuators_.size());
  for (std::size_t i = 0; i < actuators_.size(); ++i) f[i] = actuators_[i]->actuation(w);
  controls_ = kept;
  return f;
}

std::vector<double> KneeCMCController::forcesAfterFreeWindow(const SimTK::State& s, const std::vector<double>& controls, std::vector<double>* end) {
  // As forcesAfterWindow, with the free coordinates' q and u integrated beside the muscle states: at each evaluation the
  // other coordinates are on the plan (q, u and their accelerations), and the free ones accelerate as the model's forces
  // at that state make them, M_ff u'_f = -r_f, r = M u'_known + c - tau_applied with u'_f = 0 in u'_known (Simbody's
  // inverse dynamics, constraints ignored: none acts on a free coordinate, the constructor checks). The forces on: the
  // actuators, the auxiliary states' elements, and the other forces that act on the free coordinates (found once per
  // window at s and on the plan at t+T: the ground reactions, gravity; AuxiliaryStateDynamics::othersActingOn).
  const std::vector<double> kept = controls_;
  controls_ = controls;
  const SimTK::MultibodySystem& system = model_.system();
  const SimTK::SimbodyMatterSubsystem& matter = model_.matter();
  const auto coords = model_.coordinates();
  const double t = s.getTime(), T = settings_.window;
  if (!windowForces_) windowForces_ = std::make_unique<AuxiliaryStateDynamics>(model_);
  if (freeChainForcesTime_ != t) {
    SimTK::State e = s;
    setPlannedKinematics(e, s, T);
    system.realize(e, SimTK::Stage::Velocity);
    system.realize(s, SimTK::Stage::Velocity);
    freeChainForces_ = windowForces_->othersActingOn(s, predictionFreeU_);
    for (SimTK::ForceIndex i : windowForces_->othersActingOn(e, predictionFreeU_))
      if (std::find(freeChainForces_.begin(), freeChainForces_.end(), i) == freeChainForces_.end()) freeChainForces_.push_back(i);
    freeChainForcesTime_ = t;
  }
  SimTK::State& w = windowState_;
  w = s;
  windowForces_->disableOthers(w);
  windowForces_->enable(w, freeChainForces_);
  const int nz = s.getNZ(), k = static_cast<int>(predictionFree_.size());
  SimTK::Vector y(nz + 2 * k);
  y(0, nz) = s.getZ();
  for (int i = 0; i < k; ++i) {
    y[nz + i] = model_.coordinateValue(s, *coords[predictionFree_[i]]);
    y[nz + k + i] = model_.coordinateSpeed(s, *coords[predictionFree_[i]]);
  }
  SimTK::Vector known(s.getNU()), residual, unit(s.getNU()), column, r(k), udotFree(k);
  SimTK::Matrix Mff(k, k);
  // w at t + dt: the plan, the free coordinates and the muscle states of y.
  auto pose = [&](double dt, const SimTK::Vector& yAt) {
    setPlannedKinematics(w, s, dt);
    for (int i = 0; i < k; ++i) {
      w.updQ()[coordinateQ_[predictionFree_[i]]] = yAt[nz + i];
      w.updU()[predictionFreeU_[i]] = yAt[nz + k + i];
    }
    w.updZ() = yAt(0, nz);
  };
  auto rate = [&](double dt, const SimTK::Vector& yAt, SimTK::Vector& out) {
    pose(dt, yAt);
    system.realize(w, SimTK::Stage::Acceleration);
    known = 0;
    for (std::size_t j = 0; j < coords.size(); ++j) known[coordinateU_[j]] = plannedAccelerationAt(j, t, dt);
    for (int i = 0; i < k; ++i) known[predictionFreeU_[i]] = 0;
    matter.calcResidualForceIgnoringConstraints(w, system.getMobilityForces(w, SimTK::Stage::Dynamics), system.getRigidBodyForces(w, SimTK::Stage::Dynamics),
                                                known, residual);
    for (int a = 0; a < k; ++a) {
      unit = 0;
      unit[predictionFreeU_[a]] = 1;
      matter.multiplyByM(w, unit, column);
      for (int b = 0; b < k; ++b) Mff(b, a) = column[predictionFreeU_[b]];
      r[a] = -residual[predictionFreeU_[a]];
    }
    SimTK::FactorLU lu(Mff);
    lu.solve(r, udotFree);
    out.resize(nz + 2 * k);
    out(0, nz) = w.getZDot();
    for (int i = 0; i < k; ++i) {
      out[nz + i] = yAt[nz + k + i];
      out[nz + k + i] = udotFree[i];
    }
  };
  if (!(windowStep_ > 0)) windowStep_ = T / kWindowSteps;
  integrateDormandPrince(rate, y, T, windowStep_);
  pose(T, y);
  system.realize(w, SimTK::Stage::Dynamics);
  std::vector<double> f(actuators_.size());
  for (std::size_t i = 0; i < actuators_.size(); ++i) f[i] = actuators_[i]->actuation(w);
  if (end) {
    end->clear();
    for (int i = 0; i < k; ++i) end->push_back(y[nz + i]);
    for (int i = 0; i < k; ++i) end->push_back(y[nz + k + i]);
  }
  controls_ = kept;
  return f;
}

void KneeCMCController::followDesiredKinematics(SimTK::State& s, double t1) {
  // RK4 on the Z states as forcesAfterWindow, at its step (T / kWindowSteps) or shorter.
  const auto coords = model_.coordinates();
  const double t0 = s.getTime();
  const int steps = std::max(1, static_cast<int>(std::ceil((t1 - t0) / settings_.window * kWindowSteps - 1e-9)));
  const double h = (t1 - t0) / steps;
  // The free coordinates (Settings::free) stay where s has them, at rest: their desired values are those of an IK
  // that held them (DM og1: the patella's pf_ty_r 8.2 mm there, -1.5 mm settled), and the muscles crossing the knee
  // would otherwise integrate their fibre lengths along paths of a pose the run never has.
  std::vector<bool> held(coords.size(), false);
  std::vector<double> heldValue(coords.size(), 0.0);
  for (const std::string& name : settings_.free) {
    const auto j = static_cast<std::size_t>(std::find(coords.begin(), coords.end(), model_.findCoordinate(name)) - coords.begin());
    if (j < coords.size()) held[j] = true, heldValue[j] = model_.coordinateValue(s, *coords[j]);
  }
  auto pose = [&](double t) {
    s.setTime(t);
    for (std::size_t j = 0; j < coords.size(); ++j) {
      model_.setCoordinateValue(s, *coords[j], held[j] ? heldValue[j] : desired_.value(j, t));
      model_.setCoordinateSpeed(s, *coords[j], held[j] ? 0.0 : desired_.speed(j, t));
    }
  };
  SimTK::Vector z = s.getZ(), k1, k2, k3, k4;
  auto rate = [&](double t, const SimTK::Vector& zAt, SimTK::Vector& out) {
    pose(t);
    s.updZ() = zAt;
    model_.system().realize(s, SimTK::Stage::Acceleration);
    out = s.getZDot();
  };
  for (int k = 0; k < steps; ++k) {
    const double t = t0 + k * h;
    rate(t, z, k1);
    rate(t + 0.5 * h, z + (0.5 * h) * k1, k2);
    rate(t + 0.5 * h, z + (0.5 * h) * k2, k3);
    rate(t + h, z + h * k3, k4);
    z += (h / 6) * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  pose(t1);
  s.updZ() = z;
}

}  // namespace kneesim
