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
// Constraints (locked coordinates, couplers, the prescribed coordinates of tools/CMCPrescribedCoordinates.h): a
// potential is the constrained response to the unit force, u'_i = M^-1 tau_i - M^-1 G^T (G M^-1 G^T)^-1 G M^-1 tau_i
// (G the constraint Jacobian at the state; the constraints' bias terms are the same with and without the unit force,
// so they cancel). A prescribed coordinate's potentials are then 0: its acceleration is given, not optimised.
// G M^-1 G^T is factored once per window (rank-revealing QTZ, so redundant constraints are allowed); m + 1 products
// by M^-1 for m constraint equations. Models without constraints take M^-1 tau_i alone, as before.
// 6-dof mode (Settings::zeroAcceleration non-empty, thesis Eq. 8-11, tools/ZeroTranslationPotentials.h): a muscle
// proximal to a 6-dof knee cannot accelerate the segments distal to it instantly, so each potential is taken with the
// secondary coordinates q_x (e.g. the knee's translations) held at zero acceleration: on the window's state at t+T
//   S_x = d(u')/d(q_x)   by central differences of the model's accelerations (every contact, ligament, muscle and
//                        load evaluated at q_x +- h, the speeds, controls and muscle states held; h = 1 um for a
//                        translation, 1e-5 rad for a rotation: below 1 % of a loaded knee's 0.1-1 mm cartilage
//                        penetration, so both sides stay in one contact configuration, and far above the step at
//                        which the accelerations' rounding dominates; ZeroTranslationPotentials.h says more),
//   u'^_i = u'_i + S_x dq_x,i  with  (u'^_i)_x = 0  (the k x k block of S_x on the q_x rows factored once per window),
// and steps 2-5 go on with u'^_i as the potentials. The present accelerations q''_cur of Eq. 12 are projected the
// same way (Eq. 10-11 applied to the sum of the present forces, as to each unit force): the accelerations are then
// one linear model, all with q_x held. Unprojected, q''_cur carries the knee translations' own instantaneous
// acceleration (a 4 kg shank on a 1e5 N/m knee that starts 0.4 mm off its sag: 11 m/s^2 of free fall), which
// oscillates about zero at the knee's natural frequency within a window; on the test leg under gravity (tests/tools/
// zero_translation_potentials_test.cpp) it asked 54 N m of the knee where the pin knee needs -4.5, and the next
// window was infeasible. Projected, the window's problem is the pin knee's to O(m g / k).
// The window's plan (forcesAfterWindow's kinematics, and the state at t+T where the potentials are taken) moves the
// untracked coordinates with their accelerations at s projected the same way (so S_x is also taken at s): a
// patella pressed into its groove at a state out of equilibrium accelerates at ~600 m/s^2, which extrapolated over
// 0.01 s put it 30 mm off the groove at t+T (the generated knee's first window asked 1600 rad/s^2 of the muscles).
// The free coordinates (Settings::free) are planned unaccelerated, at their speed at t: a free coordinate held by
// contact or ligaments swings about its equilibrium at the knee's natural frequency (~100 Hz and more: the implant's
// contact stiffness on a shank or a patella), so its acceleration at t says nothing of where it is at t+T, and
// extrapolated it leaves the joint: on DM og1 (examples/dm_gait_cmc/README.md) the projected accelerations at a
// settled start, with q_x the translations and pf_ty_r alone, were 129 rad/s^2 of knee_add_r and 1700 of pf_flex_r
// (the projection moves what q_x may not onto the free rotations), which over the initial-state window put the plan's
// state at t+T 0.8 rad off the patellar groove, 3857 N of tibiofemoral contact against 314 N at t, accelerations of
// 1e4-1e7 there, and the hip reserves at -3000 N m (then -3e5 N m); the run dislocated the knee in its first window.
// Unaccelerated, the plan still holds them at their pose of t while the tracked flexion moves: the implant's contact at
// the plan's t+T then missed the true one by 1-3 kN (og1). Settings::settleFreeInPlan instead plans each free coordinate
// with the constant acceleration that takes it from q, u at t to its quasi-static equilibrium on the plan's pose at t+T
// (tools/CMCInitialSettle.h: every force, the muscles at their present activations, fibre lengths in equilibrium; a
// mode far faster than the window is at its equilibrium): og1's first three windows tracked the knee 3x closer
// (examples/dm_gait_cmc/README.md). Cost: one settle per window, 85-1062 residual evaluations (0.4-7 s on og1, loaded).
// Cost per window: 4 k realizations to Acceleration (k = number of q_x; S_x at s and at t+T; each realization one
// evaluation of the contacts and ligaments), against ~500 for the window's force predictions (forcesAfterWindow:
// 40 RK4 steps, at least 3 times, when measured; they now realize the muscles alone, to Velocity): about 3 % for the
// thesis' k = 4. Secondary coordinates that meet no stiffness
// at a window (no contact, slack ligaments) make the block singular: the window fails, and WindowReport::diagnosis
// names the time and coordinates (at initial_time CMCTool makes it an input error). Stiffness means the slope of the
// forces: a Blankevoort ligament at zero strain has none (its toe region starts flat), so on the generated knee,
// whose patellar ligament is at zero strain at the reference pose, the quadriceps have no potential to extend the
// knee until the ligament is stretched.
// Settings::planHeldAtEquilibrium plans the q_x instead along their quasi-static equilibrium as the tracked coordinates
// move on their plan, with their own offsets of t held as the tracked coordinates' are (below):
//   q_x(t') = q_x(t) + J (q_exp(t') - q_exp(t)),  u_x(t') = u_x(t) + J (u_exp(t') - u_exp(t)),
// J = dq_x,eq/dq_t = -(S_x,xx)^-1 (du'/dq_t)_x (the projection's shift of the tracked coordinates' own acceleration
// sensitivities: 2 more realizations per tracked coordinate and window). Why: a patella travels with the knee, at its
// acceleration, and the vasti insert on it; planned unaccelerated, the plan gave them a fibre velocity at t+T off by
// ~0.03 v_max l_M0 on the generated knee flexing 0-30-0 deg in 0.4 s (~10 % of force on the force-velocity slope), and
// the knee tracked to 1.03 deg RMS; at equilibrium with q''_x = J q''_des (session 24) 0.41 deg, and along the plan's
// own increments as above 0.30 deg (tests/tools/knee_flexion_tracking_test.cpp). Velocity terms of the coupling
// (dJ/dt q'_t) are left out.
// The tracked and the prescribed coordinates are planned as OpenSim's CMC predictor plans them (CMCActuatorSubsystem,
// its corrections set in CMC::computeControls): the desired trajectory with the errors of t held,
//   q(t') = q_exp(t') + (q - q_exp)(t),  u(t') = u_exp(t') + (u - u_exp)(t)
// (a prescribed coordinate's errors are its constraint's, ~0), in both modes (setPlannedKinematics says what it
// changed).
// Diagnostics: Settings::trace (CMCTool's trace_coordinates, a regex) prints, per window to stderr, the coordinates matching it at s and on the plan at
// t+T, the previous plan against the state reached, the knee_contact force at both, the desired accelerations, the
// non-muscle levels above 20 and the muscles the force solve misses by over 1 N (examples/dm_gait_cmc/README.md).
// Free prediction (Settings::predictionFree, CMCTool's prediction_free_coordinates; empty: off, the behaviour above
// to the last digit). Step 5 predicts each muscle's force at t+T on the plan's kinematics; for a light segment on its
// muscles' tendons (the foot on the calf tendons: ~600 N m/rad against ~0.01 kg m^2, a mode at ~40 Hz, omega T ~ 2.5
// at T = 10 ms, examples/dm_gait_cmc/README.md) the true motion inside the window leaves the plan. Listed coordinates
// are integrated in the prediction under the model's forces instead (forcesAfterFreeWindow: the muscles, the actuators'
// ramped controls, the other forces that act on them, i.e. the loads on the bodies distal to them; every other
// coordinate on the plan), and the muscles that act on them (coupled_) are solved again jointly on that prediction
// (solveCoupledExcitations), from the excitations step 5 found on the plan, by least squares over the rows
//   f_i(t+T) - f_i,optimal                                    per coupled muscle [N],
//   w (q_f(t+T) - q_f,plan(t+T)),  w T (u_f(t+T) - u_f,plan(t+T))   per free coordinate (w = predictionEndStateWeight),
// Gauss-Newton on a forward-difference Jacobian (one free window per coupled muscle) with Broyden's update per step.
// Why the end state and not the forces alone (w = 0, also available): on the plan, a muscle's force at t+T is met at
// the planned pose, so where the true foot leaves that pose the tendon's stiffness pushes it back within the window;
// met on the free motion instead, the forces no longer depend on where the foot goes and nothing but the window-rate
// feedback (kp, kv) steers it: gait2354's right ankle tracked to 8.5 deg RMS (0.51 on the plan), with w = 1e4 N/rad to
// 0.05 deg (examples/cmc_gait2354/README.md, "Session 25, H3"; on the plan before OpenSim's, which alone now tracks it to
// 0.027 deg, and with the foot free to 0.21: "Session 26, H2"). w = 1e4 N/rad: the order of a calf muscle's force per
// radian of ankle through its tendon (250 kN/m at ~5 cm: 12 kN/rad; gait2354's are softer), so a position miss weighs
// as the force it would make; the speed row times T weighs a speed miss as the position it makes over the next window.
// The optimisation (steps 2-3, the force lines at the bounds included) stays on the plan. Cost: the coupled muscles'
// Jacobian and up to 20 Gauss-Newton steps per window, each one window integration (gait2354's right foot, 4 muscles:
// 12.8 integrations a window on average, 2.4x the run's CPU time; DM og1's ankle, 12 muscles: 13-33, ~25x the
// excitations' time, and worse tracking over early stance, examples/dm_gait_cmc/README.md). What differs from OpenSim's CMC: its predictor (CMCActuatorSubsystem) prescribes every
// coordinate and its root solve meets each muscle's force at t+T; here chosen coordinates move in the prediction, and
// their muscles trade their forces at t+T against the free coordinates' end state.
#include "model/Model.h"
#include "model/ModelBuildContext.h"
#include "simulation/StepIntegrator.h"
#include "tools/AuxiliaryStateDynamics.h"
#include "tools/CoordinateTrajectory.h"
#include "tools/ZeroTranslationPotentials.h"

#include <functional>
#include <memory>
#include <regex>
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
    // The 6-dof mode's q_x (coordinate names; empty: off): held at zero acceleration in the potentials (the header).
    std::vector<std::string> zeroAcceleration;
    // The free coordinates (neither tracked nor prescribed; names): the window's plan moves them at their speed at t,
    // unaccelerated (the header says why). Empty: every untracked coordinate keeps its acceleration at s, as before.
    std::vector<std::string> free;
    // Plan the free coordinates to reach their quasi-static equilibrium at t+T instead (the header says why and what
    // it costs).
    bool settleFreeInPlan = false;
    // 6-dof mode: plan each q_x coordinate along its quasi-static equilibrium as the tracked coordinates move on their
    // plan, q_x(t) + (dq_x,eq/dq_t) (q_exp(t') - q_exp(t)) (the header says why), instead of unaccelerated.
    bool planHeldAtEquilibrium = false;
    // Diagnostics (CMCTool's trace_coordinates; empty: off): an ECMAScript regex of coordinate names; per window, to
    // stderr, the matching coordinates at s and on the plan at t+T (raw and planned accelerations), the previous plan
    // against the state reached, the knee_contact force at both, each task's desired acceleration and own-reserve
    // potential, each force group's share of the tracked accelerations at t+T (contacts by name, the rest by type), the
    // muscles asked above 100 N with their potentials, the non-muscle levels above 20, the muscles the force solve
    // misses by over 1 N, and the window's true path against its plan (traceWindowPath: one more integration of it).
    std::string trace;
    // The coordinates the force solve's prediction integrates under the model's forces instead of prescribing them
    // (CMCTool's prediction_free_coordinates; empty: none, every coordinate on the plan). Step 5 then meets the
    // optimal forces at t+T on the motion these coordinates will have (the header, "Free prediction").
    std::vector<std::string> predictionFree;
    // ... and the weight [N per rad or m; N s per rad or m per T] of their state at t+T against the plan's in that solve
    // (the header): 0, the coupled muscles' forces at t+T alone.
    double predictionEndStateWeight = 1e4;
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
    int sensitivityRealizations = 0;  // 6-dof mode: realizations to Acceleration for S_x (4 per q_x: at s and at t+T)
    bool unheldSecondary = false;     // 6-dof mode: failed because q_x met no stiffness (diagnosis: when and which)
    bool planSettleConverged = true;  // Settings::settleFreeInPlan: the settle at t+T converged (else its least residual pose)
    int planSettleEvaluations = 0;    // ... its residual evaluations
    int coupledIterations = 0;        // Settings::predictionFree: the joint solve's free-window integrations (Jacobian columns included)
    double coupledResidual = 0;       // ... its largest |f(t+T) - f_optimal| over the coupled muscles [N]
  };

  // Throws InputError for a model CMC cannot drive yet (actuator types without forceLine), or q_x that the model lacks
  // or locks (ZeroTranslationPotentials.h).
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
  // kinematics prescribed by the window's plan (plannedState).
  std::vector<double> forcesAfterWindow(const SimTK::State& s, const std::vector<double>& controls);
  // The window's plan at t + dt from s (after computeControls(s)): s with the coordinates and speeds moved as the force
  // prediction prescribes them (setPlannedKinematics): a tracked or prescribed coordinate along its desired trajectory
  // with the errors of t held (OpenSim's CMC predictor), a q_x planned at equilibrium along the tracked coordinates'
  // increments, any other from q, u of t at its planned acceleration.
  SimTK::State plannedState(const SimTK::State& s, double dt) const {
    SimTK::State w = s;
    setPlannedKinematics(w, s, dt);
    return w;
  }
  // The same with Settings::predictionFree integrated under the model's forces, the other coordinates on the plan
  // (the header, "Free prediction"); `end` (if given) receives those coordinates' q, then u, at t+T, in their order.
  std::vector<double> forcesAfterFreeWindow(const SimTK::State& s, const std::vector<double>& controls, std::vector<double>* end = nullptr);
  // Of the last window: the desired accelerations and the optimal levels (activations / controls).
  const std::vector<double>& desiredAccelerations() const { return desired_qdd_; }
  // The same from the whole model integrated over the window (the actual motion).
  std::vector<double> forwardForcesAfterWindow(const SimTK::State& s, const std::vector<double>& controls);
  const std::vector<double>& levels() const { return levels_; }
  // s carried to time t1 with the present controls held: the auxiliary (muscle) states integrated, the coordinates on the
  // desired kinematics (OpenSim's CMC actuator subsystem with zero corrections), the free coordinates (Settings::free) held
  // where s has them, at rest; s ends at t1 on the desired q, q' (the free coordinates as held).
  void followDesiredKinematics(SimTK::State& s, double t1);
  // Diagnostics (Settings::trace; nothing without it): the window from s integrated on a copy with the present
  // controls, stopping at T/4, T/2, 3T/4 and T, and per traced coordinate the state reached against the window's plan
  // there (q, u and the acceleration): where inside the window the true motion leaves the plan. The run is not changed.
  void traceWindowPath(const SimTK::State& s);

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
  // Per coordinate: tracked or prescribed (CMCPrescribedCoordinates.h): the plan follows its desired trajectory.
  std::vector<bool> plannedOnDesired_;
  mutable std::vector<double> planValueAt_, planSpeedAt_;  // setPlannedKinematics' work: the desired trajectory at t + dt
  // Per coordinate, the q_x planned at their equilibrium (Settings::planHeldAtEquilibrium): (tracked coordinate,
  // dq_x,eq/dq_t) pairs, this window's; empty for every other coordinate.
  std::vector<std::vector<std::pair<std::size_t, double>>> plannedFollow_;
  SimTK::State windowState_;                 // forcesAfterWindow's work state
  std::unique_ptr<AuxiliaryStateDynamics> windowForces_;  // ... with only what z' needs on (AuxiliaryStateDynamics.h)
  double windowStep_ = 0;                    // ... and its last step [s] (the next window's first guess)
  bool excluded(std::size_t i) const { return !settings_.excluded.empty() && settings_.excluded[i]; }
  void setPlannedKinematics(SimTK::State& w, const SimTK::State& s, double dt) const;
  // The plan's acceleration of coordinate j at t + dt (t the window's start).
  double plannedAccelerationAt(std::size_t j, double t, double dt) const;
  // Step 5 for the muscles that act on Settings::predictionFree: their excitations solved jointly on the free
  // prediction (the header: least squares of their force misses and the free coordinates' end state), from the
  // excitations found on the plan. Returns the forces at t+T of the free prediction at the excitations found.
  std::vector<double> solveCoupledExcitations(const SimTK::State& s, const WindowProblem& problem, const std::vector<double>& forceTarget,
                                              WindowReport& report);
  std::vector<std::size_t> predictionFree_;     // Settings::predictionFree as indices in model.coordinates()
  std::vector<SimTK::UIndex> predictionFreeU_;  // ... and their mobilities
  std::vector<SimTK::UIndex> coordinateU_;      // every coordinate's mobility
  std::vector<SimTK::QIndex> coordinateQ_;      // ... and its q in the State
  int initialNQ_ = 0;                           // ... whose layout (Model::initialState's) has this many q
  // The desired trajectory of every coordinate at a window's start t (value, speed), as setPlannedKinematics reads
  // them at every call (windowDesiredAt computes them once per t).
  struct WindowDesired {
    double time = SimTK::NaN;
    std::vector<double> value, speed;
  };
  mutable WindowDesired windowDesired_;
  const WindowDesired& windowDesiredAt(double t) const;
  std::vector<std::size_t> coupled_;            // the muscles that act on predictionFree_ (their unit forces at the initial state)
  std::vector<SimTK::ForceIndex> freeChainForces_;  // the other forces acting on predictionFree_ (AuxiliaryStateDynamics::othersActingOn)
  double freeChainForcesTime_ = SimTK::NaN;         // ... found for the window starting then
  std::unique_ptr<simulation::StepIntegrator> windowIntegrator_;
  cmc::SecondaryCoordinates secondary_;  // the 6-dof mode's q_x (empty: off)
  std::unique_ptr<std::regex> trace_;    // Settings::trace compiled (null: off)
  std::vector<double> tracePreviousPlanQ_;  // ... the last window's plan at its t+T, to compare with the state reached
  double tracePreviousPlanTime_ = SimTK::NaN;
};

}  // namespace kneesim
