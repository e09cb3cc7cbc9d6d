#pragma once
// The integrator layer of the forward simulation: advances a SimTK::State of a
// SimTK::MultibodySystem from one reporting time to the next.
//
// Three implementations sit behind one interface:
//   RungeKuttaMerson  Simbody's explicit, error-controlled RK 4(5)   (SimbodyStepIntegrator)
//   CPodes            Simbody's wrapper of CPODES, BDF + Newton        (SimbodyStepIntegrator)
//   CVODE             SUNDIALS CVODE 6, BDF + Newton + dense LU        (CvodeStepIntegrator)
//
// Usage:
//   auto integ = makeIntegrator(IntegratorKind::CVODE, system, settings);
//   integ->initialize(state);
//   for (double t = dt; t <= tEnd; t += dt) { integ->stepTo(t); report(integ->getState()); }
#include "simulation/IntegrationFailure.h"
#include "simulation/IntegratorKind.h"

#include <Simbody.h>

#include <memory>
#include <string>
#include <vector>

namespace kneesim::simulation {

struct IntegratorSettings {
  // Local error tolerance per step, in Simbody's sense: the weighted RMS norm of
  // the estimated local error of [q;u;z] must stay below it (relative for large
  // values, absolute, in units of the variable's unit scale, for small ones).
  double accuracy = 1e-5;
  double minStep = 1e-8;            // [s]; 0 = the integrator's own default
  double maxStep = 0;               // [s]; 0 = unlimited
  int maxSteps = 100000;            // internal steps allowed within one stepTo() call
  bool projectConstraints = true;   // keep reported states on the constraint manifold
  double constraintTolerance = 1e-8;  // weighted RMS of position/velocity constraint errors
  // CVODE only: internal steps between Jacobian evaluations (CVodeSetJacEvalFrequency; CVODE also refreshes it
  // after a Newton convergence failure, so a stale Jacobian costs iterations, never accuracy); 0: CVODE's own 51.
  // 300: on DM (192 states, one right-hand side per Jacobian column) CVODE's 51 spent 68 % of the right-hand sides
  // on Jacobians and 300 cut the run's CPU time by a quarter with no more Newton failures (bench/README.md, dm_gait).
  long jacobianReuseSteps = 300;
  // CVODE only: the largest BDF order (CVodeSetMaxOrd), 1..5; 0: CVODE's own 5. BDF of orders 3-5 is not stable
  // near the imaginary axis (SUNDIALS' CVODE guide, "BDF stability limit detection"): a lightly damped stiff mode
  // (DM's patella on its implant contact) then caps the step or fails the error test at orders above 2.
  int maxOrder = 0;
  // CVODE only: BDF stability-limit detection (CVodeSetStabLimDet; the guide recommends it for problems with
  // oscillatory modes whose eigenvalues lie near the imaginary axis): CVODE lowers the order when it detects that
  // the step sits on the method's stability limit instead of failing the error test there.
  bool stabilityLimitDetection = false;
  // CVODE only: keep the last Jacobian across initialize() when the run continues from the time the previous one
  // reached (CvodeStepIntegrator.h). A stale Jacobian costs Newton iterations, never accuracy (CVODE computes a
  // fresh one after a Newton failure). Computed muscle control restarts the integrator every window (new controls),
  // so without it every window paid one more Jacobian: one right-hand side per state variable (192 on DM).
  bool reuseJacobianAcrossRestarts = true;
};

// Throws std::invalid_argument if a value is out of range (accuracy <= 0,
// negative steps, minStep > maxStep > 0, maxSteps < 1, constraintTolerance <= 0).
void validate(const IntegratorSettings& settings);

class StepIntegrator {
 public:
  virtual ~StepIntegrator();

  // Copies s0 (which must belong to the system given at construction and be
  // realized at least to Stage::Topology), realizes it, applies prescribed
  // motion and, if settings.projectConstraints, projects it onto the constraint
  // manifold. Resets the statistics. May be called again to restart.
  // Throws IntegrationFailure if the initial state cannot be realized or projected.
  virtual void initialize(const SimTK::State& s0) = 0;

  // Advances to exactly tFinal (a reporting time) and makes that state available
  // through getState(). tFinal == current time is a no-op. Throws
  // std::logic_error if not initialized or if a previous call failed (call
  // initialize() again), std::invalid_argument if tFinal is before the current
  // time, and IntegrationFailure if the integration fails; getState() then
  // returns the last good state reached before the failure.
  virtual void stepTo(double tFinal) = 0;

  // The state at the last reported time (or the last good state after a
  // failure), realized through Stage::Acceleration, so forces, energies and
  // accelerations can be read from it directly. Throws std::logic_error before
  // initialize(). The reference stays valid until the next initialize()/stepTo().
  virtual const SimTK::State& getState() const = 0;

  virtual std::string name() const = 0;
  virtual long stepsTaken() const = 0;       // successful internal steps since initialize()
  virtual long rhsEvaluations() const = 0;   // right-hand-side (realize Acceleration) evaluations
};

// Throws std::invalid_argument for invalid settings. The system must outlive the
// integrator and must have been realizeTopology()'d.
std::unique_ptr<StepIntegrator> makeIntegrator(IntegratorKind kind,
                                               const SimTK::MultibodySystem& system,
                                               const IntegratorSettings& settings);

}  // namespace kneesim::simulation
