#pragma once
// What the model benchmarks time the same way: `steps` reporting steps of `dt` with one integrator from state s,
// giving the wall milliseconds per step and a note of the integrator's internal steps and right-hand sides.
#include "simulation/StepIntegrator.h"

#include <chrono>
#include <cstdio>
#include <string>

namespace kneesim::bench {

struct ReportingStepTiming {
  double msPerStep;
  std::string note;
};

inline ReportingStepTiming timeReportingSteps(const SimTK::MultibodySystem& system, const SimTK::State& s, const char* kind,
                                              int steps, double dt = 0.001, double accuracy = 1e-5) {
  simulation::IntegratorSettings settings;
  settings.accuracy = accuracy;
  auto integrator = simulation::makeIntegrator(simulation::parseIntegratorKind(kind), system, settings);
  integrator->initialize(s);
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 1; k <= steps; ++k) integrator->stepTo(k * dt);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  char note[160];
  std::snprintf(note, sizeof note, "%ld internal steps, %ld rhs evals for %d reports of %g ms", integrator->stepsTaken(),
                integrator->rhsEvaluations(), steps, 1000 * dt);
  return {ms / steps, note};
}

}  // namespace kneesim::bench
