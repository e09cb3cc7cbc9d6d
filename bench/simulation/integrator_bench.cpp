// integrator_bench: the cost per reporting step of each integrator on the pendulum models of the simulation
// tests, what a report costs beyond the integration, and the failure messages each integrator produces, for the
// documentation. Measurements, not checks (was the hidden test IntegratorCostPerReportingStep). Figures:
// bench/README.md.
#include "PendulumModels.h"
#include "simulation/CvodeStepIntegrator.h"
#include "simulation/StepIntegrator.h"

#include <chrono>
#include <cstdio>

using namespace kneesim::simulation;
using kneesim::simulation::test::CoupledDoublePendulum;
using kneesim::simulation::test::Pendulum;

namespace {

template <class Model>
void timeOne(const Model& model, const SimTK::State& s0, IntegratorKind kind, double accuracy) {
  IntegratorSettings settings;
  settings.accuracy = accuracy;
  const double dt = 0.01;
  const int reports = 1000;  // 10 s
  double best = 1e300;
  long steps = 0, rhs = 0;
  for (int rep = 0; rep < 5; ++rep) {
    auto integ = makeIntegrator(kind, model.system(), settings);
    integ->initialize(s0);
    const auto start = std::chrono::steady_clock::now();
    for (int i = 1; i <= reports; ++i) integ->stepTo(i * dt);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    best = std::min(best, seconds);
    steps = integ->stepsTaken();
    rhs = integ->rhsEvaluations();
  }
  std::printf("  %-17s accuracy %.0e: %7.2f us/report, %6ld steps, %7ld rhs evals (%.2f us/rhs)\n",
              toString(kind).c_str(), accuracy, 1e6 * best / reports, steps, rhs, 1e6 * best / rhs);
}

}  // namespace

int main() {
  const auto kinds = {IntegratorKind::RungeKuttaMerson, IntegratorKind::CPodes, IntegratorKind::CVODE};
  Pendulum p;
  std::printf("pendulum, 1 rad, 10 s reported every 10 ms (best of 5):\n");
  for (double acc : {1e-5, 1e-8})
    for (IntegratorKind kind : kinds) timeOne(p, p.makeState(1.0), kind, acc);

  {
    // What a report costs us beyond the integration: copying and realizing a State.
    SimTK::State s = p.makeState(1.0);
    p.system().realize(s, SimTK::Stage::Acceleration);
    const int n = 2000;
    auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < n; ++i) {
      SimTK::State c = s;
      (void)c;
    }
    auto t1 = std::chrono::steady_clock::now();
    for (int i = 0; i < n; ++i) {
      s.updTime() = 1e-3 * i;
      s.updQ()[0] = 1.0 - 1e-6 * i;
      p.system().realize(s, SimTK::Stage::Acceleration);
    }
    auto t2 = std::chrono::steady_clock::now();
    std::printf("  State copy %.2f us, set y + realize(Acceleration) %.2f us\n",
                1e6 * std::chrono::duration<double>(t1 - t0).count() / n,
                1e6 * std::chrono::duration<double>(t2 - t1).count() / n);
  }

  CoupledDoublePendulum coupled;
  std::printf("coupled double pendulum (CoordinateCoupler), 10 s reported every 10 ms:\n");
  for (IntegratorKind kind : kinds) timeOne(coupled, coupled.makeState(0.8), kind, 1e-5);
  for (double dt : {0.001, 0.01, 0.1}) {
    CvodeStepIntegrator cvode(coupled.system(), IntegratorSettings{});
    cvode.initialize(coupled.makeState(0.8));
    const int n = static_cast<int>(10.0 / dt + 0.5);
    for (int i = 1; i <= n; ++i) cvode.stepTo(i * dt);
    std::printf("  CVODE report every %g s: %ld restarts in %d reports, %ld steps\n", dt,
                cvode.reinitializations(), n, cvode.stepsTaken());
  }

  std::printf("failure messages:\n");
  for (IntegratorKind kind : kinds) {
    Pendulum bad;
    bad.addNaNTorqueAfter(0.5);
    auto integ = makeIntegrator(kind, bad.system(), IntegratorSettings{});
    integ->initialize(bad.makeState(0.3));
    try {
      for (int i = 1; i <= 20; ++i) integ->stepTo(0.1 * i);
    } catch (const IntegrationFailure& e) {
      std::printf("  NaN: %s\n    getState().getTime() = %.9g\n", e.what(), integ->getState().getTime());
    }
    IntegratorSettings few;
    few.maxSteps = 5;
    auto limited = makeIntegrator(kind, p.system(), few);
    limited->initialize(p.makeState(1.0));
    try {
      limited->stepTo(2.0);
    } catch (const IntegrationFailure& e) {
      std::printf("  maxSteps: %s\n", e.what());
    }
  }
  return 0;
}
