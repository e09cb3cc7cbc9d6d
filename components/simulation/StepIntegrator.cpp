#include "simulation/StepIntegrator.h"

#include "simulation/CvodeStepIntegrator.h"
#include "simulation/SimbodyStepIntegrator.h"

#include <cmath>
#include <stdexcept>

namespace kneesim::simulation {

StepIntegrator::~StepIntegrator() = default;

void validate(const IntegratorSettings& s) {
  auto bad = [](const std::string& what) {
    throw std::invalid_argument("invalid integrator settings: " + what);
  };
  if (!(s.accuracy > 0) || !std::isfinite(s.accuracy)) bad("accuracy must be > 0");
  if (!(s.minStep >= 0) || !std::isfinite(s.minStep)) bad("minStep must be >= 0");
  if (!(s.maxStep >= 0) || !std::isfinite(s.maxStep)) bad("maxStep must be >= 0 (0 = unlimited)");
  if (s.maxStep > 0 && s.minStep > s.maxStep) bad("minStep must not exceed maxStep");
  if (s.maxSteps < 1) bad("maxSteps must be >= 1");
  if (!(s.constraintTolerance > 0) || !std::isfinite(s.constraintTolerance))
    bad("constraintTolerance must be > 0");
  if (s.jacobianReuseSteps < 0) bad("jacobianReuseSteps must be >= 0 (0 = CVODE's default)");
  if (s.maxOrder < 0 || s.maxOrder > 5) bad("maxOrder must be 1..5 (BDF's orders), or 0 for CVODE's default 5");
}

std::unique_ptr<StepIntegrator> makeIntegrator(IntegratorKind kind,
                                               const SimTK::MultibodySystem& system,
                                               const IntegratorSettings& settings) {
  switch (kind) {
    case IntegratorKind::RungeKuttaMerson:
      return std::make_unique<SimbodyStepIntegrator>(SimbodyStepIntegrator::Method::RungeKuttaMerson,
                                                     system, settings);
    case IntegratorKind::CPodes:
      return std::make_unique<SimbodyStepIntegrator>(SimbodyStepIntegrator::Method::CPodes, system,
                                                     settings);
    case IntegratorKind::CVODE:
      return std::make_unique<CvodeStepIntegrator>(system, settings);
  }
  throw std::invalid_argument("makeIntegrator: unknown IntegratorKind");
}

}  // namespace kneesim::simulation
