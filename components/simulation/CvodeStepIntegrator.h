#pragma once
// StepIntegrator over SUNDIALS CVODE 6: variable-order BDF (1..5), Newton
// iteration, dense direct linear solver with CVODE's finite-difference Jacobian.
//
// ODE: y = [q; u; z] of the SimTK::State (Simbody's own Y layout). The
// right-hand side writes y into a preallocated scratch state, applies prescribed
// motion, realizes Stage::Acceleration and returns [qdot; udot; zdot]. No heap
// allocation happens in our part of the right-hand side.
//
// Tolerances: reltol = accuracy; abstol_i = accuracy * unit_i, where unit_i is
// Simbody's unit change of the variable (1 for q, 1/Wu_i for u, 1/Wz_i for z,
// from the state's weights). CVODE then requires |e_i| <= accuracy*(|y_i| + unit_i)
// in the weighted RMS sense, within a factor 2 of the weighting that Simbody's
// integrators apply to the same accuracy.
//
// Constraints: CVODE integrates the index-1 (acceleration-level) equations and
// knows nothing of holonomic constraints, so positions and velocities drift off
// the constraint manifold. With projectConstraints, every reported state is
// projected with system.project(state, constraintTolerance) (the reported state
// always meets the tolerance). CVODE's own history is left untouched unless the
// projection moved y by more than CVODE's local error tolerance (weighted RMS
// of the change > 1, using CVODE's current error weights); then CVODE is
// restarted from the projected state with CVodeReInit. Cost: one projection
// (a few Newton iterations on the constraint equations) per report, and each
// restart discards the BDF history, so the next few steps are small and first
// order. Drift below the error tolerance is as accurate as the integration
// itself, so restarting for it would buy nothing. reinitializations() counts restarts.
//
// Events: this adapter does not handle Simbody events; discrete state variables
// keep the values they had in s0. Use the Simbody integrators for models with events.
//
// Jacobian: CVODE's difference quotients, one right-hand side per variable (the positions' columns re-evaluate every
// path and contact; the speeds' and auxiliary states' columns keep them, see setY), refreshed every
// settings.jacobianReuseSteps steps (CVodeSetJacEvalFrequency) and after Newton failures.
// With settings.reuseJacobianAcrossRestarts the difference quotients are ours (the same increments as CVODE's) and
// the last Jacobian is kept: an initialize() at the time the previous run reached (a continuation, as computed
// muscle control restarts every window with new controls) starts from it instead of computing one more.
// statistics() gives CVODE's counters and which variables had the largest error estimate at the reports.
//
// Limits: maxSteps -> CVodeSetMaxNumSteps (per stepTo() call), minStep ->
// CVodeSetMinStep, maxStep -> CVodeSetMaxStep (0 = unlimited). Order: maxOrder -> CVodeSetMaxOrd,
// stabilityLimitDetection -> CVodeSetStabLimDet (see IntegratorSettings).
//
// Failures: every CVODE error flag becomes IntegrationFailure with the time
// reached, the flag name, CVODE's own message (CVODE's printing to stderr is
// silenced) and a suggested fix. A non-finite derivative or an exception in the
// right-hand side is caught there (never crosses the C library) and returned to
// CVODE as recoverable (CVODE retries with a smaller step); an unknown exception
// is unrecoverable. Its message and time are part of the IntegrationFailure.
#include "simulation/StepIntegrator.h"

#include <memory>
#include <vector>

namespace kneesim::simulation {

// CVODE's counters since initialize() (summed over restarts), for benches and logs.
struct CvodeStatistics {
  long steps = 0;
  long rhsEvaluations = 0;          // all, including the Jacobian's
  long rhsWithNewPositions = 0;     // of those, the ones whose q differed from the previous call's (paths, contact re-evaluated)
  long jacobianEvaluations = 0;     // full finite-difference Jacobians
  long rhsForJacobians = 0;         // right-hand sides spent on them
  long jacobiansReused = 0;         // the previous run's last Jacobian taken at initialize() (reuseJacobianAcrossRestarts)
  long linearSetups = 0;            // Newton matrix factorizations
  long newtonIterations = 0;
  long newtonFailures = 0;          // nonlinear convergence failures
  long errorTestFailures = 0;
  long stabilityOrderReductions = 0;  // orders lowered by the stability-limit detection (CVodeGetNumStabLimOrderReds)
  int lastOrder = 0;
  double lastStep = 0;              // [s]
  // What limits the step: per variable of y = [q; u; z], at how many reports it had the largest weighted local error
  // estimate of CVODE's last step (CVodeGetEstLocalErrors times the error weights).
  std::vector<long> largestErrorCounts;
  // Adds the solver's counters (Jacobians, setups, Newton, failures) of `other`: CVodeReInit zeroes CVODE's own.
  void addSolverCounters(const CvodeStatistics& other) {
    jacobianEvaluations += other.jacobianEvaluations;
    rhsForJacobians += other.rhsForJacobians;
    linearSetups += other.linearSetups;
    newtonIterations += other.newtonIterations;
    newtonFailures += other.newtonFailures;
    errorTestFailures += other.errorTestFailures;
    stabilityOrderReductions += other.stabilityOrderReductions;
  }
};

class CvodeStepIntegrator final : public StepIntegrator {
 public:
  // Throws std::invalid_argument for invalid settings, std::runtime_error if the
  // SUNDIALS context cannot be created. The system must outlive this object.
  CvodeStepIntegrator(const SimTK::MultibodySystem& system, const IntegratorSettings& settings);
  ~CvodeStepIntegrator() override;
  CvodeStepIntegrator(const CvodeStepIntegrator&) = delete;
  CvodeStepIntegrator& operator=(const CvodeStepIntegrator&) = delete;

  void initialize(const SimTK::State& s0) override;
  void stepTo(double tFinal) override;
  const SimTK::State& getState() const override;
  std::string name() const override { return "CVODE"; }
  long stepsTaken() const override;      // summed over CVODE restarts
  long rhsEvaluations() const override;  // all calls, including those of the finite-difference Jacobian

  long reinitializations() const;        // CVodeReInit calls after projections since initialize()
  CvodeStatistics statistics() const;

 private:
  struct Impl;  // keeps SUNDIALS types out of this header
  std::unique_ptr<Impl> impl_;
};

}  // namespace kneesim::simulation
