// CVODE's counters (CvodeStepIntegrator::statistics) and its Jacobian reuse (IntegratorSettings::jacobianReuseSteps).
#include "PendulumModels.h"
#include "simulation/CvodeStepIntegrator.h"
#include "simulation/StepIntegrator.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <numeric>

using namespace kneesim::simulation;
using kneesim::simulation::test::Pendulum;

namespace {

CvodeStatistics swing(const Pendulum& pendulum, long jacobianReuseSteps, double* finalAngle) {
  IntegratorSettings settings;
  settings.accuracy = 1e-8;
  settings.jacobianReuseSteps = jacobianReuseSteps;
  CvodeStepIntegrator cvode(pendulum.system(), settings);
  cvode.initialize(pendulum.makeState(1.0));
  for (int k = 1; k <= 200; ++k) cvode.stepTo(0.01 * k);
  *finalAngle = pendulum.angle(cvode.getState());
  return cvode.statistics();
}

}  // namespace

TEST_CASE("CvodeCountsEachJacobianAsOneRightHandSidePerVariable", "[simulation][cvode]") {
  Pendulum pendulum;
  double angle = 0;
  const CvodeStatistics c = swing(pendulum, 0, &angle);
  CHECK(c.steps > 0);
  CHECK(c.jacobianEvaluations > 0);
  CHECK(c.rhsForJacobians == 2 * c.jacobianEvaluations);  // y = [q; u]: two variables
  CHECK(c.rhsEvaluations >= c.rhsForJacobians + c.newtonIterations);
  CHECK(c.rhsWithNewPositions <= c.rhsEvaluations);
  // The variable with the largest error estimate is counted once per report.
  REQUIRE(c.largestErrorCounts.size() == 2);
  CHECK(std::accumulate(c.largestErrorCounts.begin(), c.largestErrorCounts.end(), 0L) == 200);
}

TEST_CASE("ReusingTheJacobianLongerEvaluatesItLessOftenAtTheSameAccuracy", "[simulation][cvode]") {
  Pendulum pendulum;
  double angleDefault = 0, angleLong = 0;
  const CvodeStatistics cvodeDefault = swing(pendulum, 0, &angleDefault);  // CVODE's own 51 steps
  const CvodeStatistics reused = swing(pendulum, 100000, &angleLong);
  CHECK(reused.jacobianEvaluations < cvodeDefault.jacobianEvaluations);
  // A stale Jacobian only slows the Newton iteration; the error test is the same (1e-8 per step, 200 reports).
  CHECK(std::abs(angleLong - angleDefault) < 1e-5);
}

TEST_CASE("NegativeJacobianReuseIsRejected", "[simulation][cvode]") {
  IntegratorSettings settings;
  settings.jacobianReuseSteps = -1;
  CHECK_THROWS_AS(validate(settings), std::invalid_argument);
}
