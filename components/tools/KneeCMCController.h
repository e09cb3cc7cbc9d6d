#pragma once
// Computed muscle control (Thelen, Anderson & Delp 2003; Thelen & Anderson 2006; thesis ch. 5): every
// window T the controls are computed once, then held while the model is integrated over [t, t+T].
// One window, at the state s(t):
//   1. desired accelerations of the tracked coordinates (thesis Eq. 7, Thelen 2003 Eq. 2):
//        q''_des = ka q''_exp(t+T) + kv (q'_exp(t) - q'(t)) + kp (q_exp(t) - q(t));
//   2. each actuator's potential: the accelerations of a unit force, q''_i = M^-1 tau_i (Eq. 6), and the
//      accelerations q''_cur of the current forces; with f_i the actuator forces (Eq. 12)
//        q'' = q''_cur + sum_i (f_i - f_i,cur) q''_i,
//      all on the plan's state at t+T, where q''_des is asked (as OpenSim prepares its fast target on the state
//      its force predictor reaches at the window's end; the ground reactions of t+T, not of t);
//   3. the fast target's static optimisation (Eq. 13): minimise J = sum_i V_i a_i^2 over the levels a_i
//      (activations of muscles, controls of ideal actuators) within [min_control, max_control], subject to
//      q''(f(a)) = q''_des for every tracked coordinate, f_i = gain_i a_i + bias_i (Actuator::forceLine);
//      V_i: muscle volume F_max l_M0 over the mean of the model's muscles, 1 for non-muscle actuators
//      (OpenSim's fast target weights them alike); SimTK::Optimizer, InteriorPoint (IPOPT, as OpenSim);
//   4. excitations: per muscle, first the constant u in [min_control, max_control] whose activation
//      dynamics, integrated over T from a(t), reach the desired activation at t+T within 1e-6 (bisection on
//      u, the activation at t+T being increasing in u; RK4 with T/kSubsteps steps; u at a bound when the
//      target is out of reach);
//   5. then, as OpenSim's CMC does (its VectorFunctionForActuators and root solver), u refined so that the
//      muscle force at t+T, from the model integrated over the window with the held excitations, is the
//      optimal force f_i = gain_i a_i + bias_i (Newton on u with a finite-difference slope, every muscle at
//      once, to within kForceTolerance x the force line's gain). Why: step 3's force line holds the fibre velocity, but the
//      fibre velocity changes when the activation does (tendon compliance): on the hanging block the force
//      at t+T missed the optimal one by up to 4 % (0.4 N of 10.6 N) and the block drifted 2.6 mm from its
//      trajectory; with step 5 it tracks to well below 0.1 mm (tests/tools/cmc_tool_test.cpp).
// The slow target (use_fast_optimization_target = false, OpenSim's ActuatorForceTarget) drops step 3's
// constraints for penalties: minimise J = sum_i V_i a_i^2 + sum_k W_k (q''_k - q''_des,k)^2, W_k the task weights.
// The bounds of steps 3 to 5 are the window's (Settings::bounds: constraints_file, tools/CMCControlBounds.h);
// excluded actuators (Settings::excluded) are not optimised. A failed optimisation says which tracked
// coordinate's acceleration is out of reach within the bounds (WindowReport::diagnosis).
// Limitations: models with constraints (the unit-force map would need the constrained accelerations).
#include "model/Model.h"
#include "model/ModelBuildContext.h"
#include "simulation/StepIntegrator.h"
#include "tools/CoordinateTrajectory.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace kneesim {

// Step 4 for one actuator at s: its activation after `window` seconds at constant excitation u from a0,
// and the excitation in [min_control, max_control] that reaches `target` (atBound: out of reach, u at
// the bound). Without activation dynamics the excitation is the target, clamped.
double activationAfterWindow(const SimTK::State& s, const Actuator& actuator, double a0, double u, double window);
double excitationForActivation(const SimTK::State& s, const Actuator& actuator, double a0, double target, double window, bool& atBound);
// The same within [lo, hi] (the window's control bounds, tools/CMCControlBounds.h).
double excitationForActivation(const SimTK::State& s, const Actuator& actuator, double a0, double target, double window, double lo, double hi,
                               bool& atBound);

class KneeCMCController : public ControlSource {
 public:
  struct Task {
    std::size_t coordinate = 0;  // index in model.coordinates()
    double kp = 0, kv = 0, ka = 1;
    std::string name;
    double weight = 1;  // of the task's acceleration penalty (slow target)
  };
  struct Settings {
    double window = 0.01;        // T [s]
    int maxIterations = 1000;    // optimizer_max_iterations
    double tolerance = 1e-3;     // optimizer_convergence_criterion (optimization_convergence_tolerance)
    simulation::IntegratorKind integrator = simulation::IntegratorKind::RungeKuttaMerson;  // step 5's window integration
    simulation::IntegratorSettings integratorSettings;
    bool fastTarget = true;      // use_fast_optimization_target: accelerations as constraints (else weighted penalties)
    bool refineForces = true;    // step 5 (the header says why)
    int forwardCorrections = 0;  // step 5b: corrections on the whole model integrated over the window (off: tried
                                 // on gait2354 with 2 and 6, they do not converge: the muscles couple through the motion)
    // Per window, at its start t: each actuator's control bounds (tools/CMCControlBounds.h); unset:
    // [min_control, max_control]. Steps 3 to 5 keep the levels and excitations within them.
    std::function<void(double t, std::vector<double>& min, std::vector<double>& max)> bounds;
    // Per actuator (empty: none): excluded from CMC (actuators_to_exclude): not optimised, control 0,
    // its force counted with the model's other forces.
    std::vector<bool> excluded;
  };
  // One window's static optimisation problem at s (steps 2 and 3): the tracked accelerations are
  //   q''_k = rhs_k + sum_i A_ki f_i  ... written as  q''_k(a) - q''_des,k = sum_i A_ki (gain_i a_i + bias_i) - rhs_k,
  // A_ki the acceleration of tracked coordinate k per newton of actuator i (Eq. 6), rhs_k = q''_des,k minus the
  // accelerations of every other force; the levels a_i within [lower_i, upper_i], the levels reachable at t+T.
  struct WindowProblem {
    std::vector<std::vector<double>> A;  // m x n [1/(kg s^2) ...: coordinate acceleration per N or N m]
    std::vector<double> rhs;             // m
    std::vector<double> gain, bias;      // n: the force lines (Actuator::ForceLine)
    std::vector<double> lower, upper;    // n: the reachable levels
    std::vector<double> controlMin, controlMax;  // n: the window's control bounds (Settings::bounds; excluded: 0, 0)
    std::vector<double> forceAtMin, forceAtMax;  // n: muscles' forces at t+T with every excitation at its lower / upper bound
  };
  struct WindowReport {
    double time = 0;
    bool converged = true;
    std::string status;          // the optimiser's message when it failed; "ok" otherwise
    std::string diagnosis;       // when it failed: the tracked coordinates out of reach within the bounds, or ""
    double seconds = 0;          // wall time of the window's computation
    int excitationsAtBound = 0;  // muscles whose target activation was out of reach over T
    double accelerationResidual = 0;  // step 3's largest |q''(f) - q''_des| [m/s^2 or rad/s^2]
    int forceIterations = 0;     // step 5's Newton iterations
    double forceResidual = 0;    // step 5's largest |f(t+T) - f_optimal| [N]
    int forwardCorrections = 0;  // step 5b's whole-model integrations
    int optimiserIterations = 0; // step 3's IPOPT iterations (its gradient evaluations)
    double optimiseSeconds = 0;  // steps 1-3
    double excitationSeconds = 0;  // steps 4-5
  };

  // Throws InputError for a model CMC cannot drive yet (constraints, actuator types without forceLine).
  KneeCMCController(const Model& model, const CoordinateTrajectory& desired, std::vector<Task> tasks, Settings settings);

  // A muscle's excitation is held over the window; a non-muscle actuator's control runs linearly from the previous
  // window's value at t to its own at t+T (OpenSim's CMC: ControlLinear nodes at each t+T, use_steps for muscles only),
  // so that every actuator's force meets the plan at t+T without jumping at t.
  double control(int actuatorIndex, const SimTK::State& s) const override;
  // The values at the window's end t+T (the control nodes).
  const std::vector<double>& controls() const { return controls_; }
  void setControls(const std::vector<double>& c) { controls_ = c, rampFrom_ = c; }

  // Computes the controls for [t, t+T) at s (time t; the model's current controls are those of the
  // previous window) and keeps them for control(): the steps below, in order.
  WindowReport computeControls(const SimTK::State& s);

  // The steps of one window, separable (s realized to Acceleration with the previous window's controls):
  // 1. q''_des of every task (Eq. 7);
  std::vector<double> desiredAccelerations(const SimTK::State& s) const;
  // 2. the potentials, the force lines and the reachable levels;
  WindowProblem potentials(const SimTK::State& s, const std::vector<double>& qddDesired);
  // 3. the static optimisation from `levels` (the previous window's, as the start); false (report.status says
  //    why) when the optimiser fails, `levels` then unchanged;
  bool optimise(const WindowProblem& problem, std::vector<double>& levels, WindowReport& report) const;
  // 4 and 5. the excitations (controls()) that reach levels() at t+T.
  void excitations(const SimTK::State& s, const WindowProblem& problem, WindowReport& report);


  const std::vector<Task>& tasks() const { return tasks_; }
  // The actuator forces at t+T from s with `controls` held over the window: the muscle states integrated with the
  // kinematics prescribed by the window's plan (q''_des of the tracked coordinates, from computeControls).
  std::vector<double> forcesAfterWindow(const SimTK::State& s, const std::vector<double>& controls);
  // Of the last window: the desired accelerations and the optimal levels (activations / controls).
  const std::vector<double>& desiredAccelerations() const { return desired_qdd_; }
  // The same from the whole model integrated over the window (the actual motion).
  std::vector<double> forwardForcesAfterWindow(const SimTK::State& s, const std::vector<double>& controls);
  const std::vector<double>& levels() const { return levels_; }
  // s carried to time t1 with the present controls held: the auxiliary (muscle) states integrated, the coordinates on the
  // desired kinematics (OpenSim's CMC actuator subsystem with zero corrections); s ends at t1 on the desired q, q'.
  void followDesiredKinematics(SimTK::State& s, double t1);

 private:
  const Model& model_;
  const CoordinateTrajectory& desired_;
  const std::vector<Task> tasks_;
  const Settings settings_;
  std::vector<Actuator*> actuators_;
  std::vector<double> weights_;
  std::vector<double> controls_, levels_, desired_qdd_;
  std::vector<double> rampFrom_;          // the non-muscle controls at the window's start (the previous window's)
  std::vector<bool> ramped_;              // per actuator: not a muscle (control() says why)
  double windowStart_ = SimTK::NaN;       // t of the window computed last
  std::vector<SimTK::UIndex> uIndex_;  // of each task's coordinate
  std::vector<double> plannedAcceleration_;  // of every coordinate over the window (the plan)
  std::vector<double> plannedFeedforward_;   // per coordinate: its task's ka, 0 if untracked
  SimTK::State windowState_;                 // forcesAfterWindow's work state
  double windowStep_ = 0;                    // ... and its last step [s] (the next window's first guess)
  bool excluded(std::size_t i) const { return !settings_.excluded.empty() && settings_.excluded[i]; }
  void setPlannedKinematics(SimTK::State& w, const SimTK::State& s, double dt) const;
  std::unique_ptr<simulation::StepIntegrator> windowIntegrator_;
};

}  // namespace kneesim
