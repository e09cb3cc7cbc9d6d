// CVODE's counters (CvodeStepIntegrator::statistics), its Jacobian reuse (IntegratorSettings::jacobianReuseSteps), its
// largest BDF order (maxOrder) and its stability-limit detection (stabilityLimitDetection).
#include "PendulumModels.h"
#include "simulation/CvodeStepIntegrator.h"
#include "simulation/StepIntegrator.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <numeric>

using namespace kneesim::simulation;
using kneesim::simulation::test::Pendulum;

namespace {

CvodeStatistics swing(const Pendulum& pendulum, IntegratorSettings settings, double* finalAngle) {
  settings.accuracy = 1e-8;
  CvodeStepIntegrator cvode(pendulum.system(), settings);
  cvode.initialize(pendulum.makeState(1.0));
  for (int k = 1; k <= 200; ++k) cvode.stepTo(0.01 * k);
  *finalAngle = pendulum.angle(cvode.getState());
  return cvode.statistics();
}

CvodeStatistics swing(const Pendulum& pendulum, long jacobianReuseSteps, double* finalAngle) {
  IntegratorSettings settings;
  settings.jacobianReuseSteps = jacobianReuseSteps;
  return swing(pendulum, settings, finalAngle);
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

TEST_CASE("ABdfOrderCapKeepsCvodeAtThatOrderOrBelowAtTheSameAccuracy", "[simulation][cvode]") {
  Pendulum pendulum;
  IntegratorSettings capped;
  capped.maxOrder = 2;
  double angleFree = 0, angleCapped = 0;
  const CvodeStatistics free = swing(pendulum, IntegratorSettings{}, &angleFree);
  const CvodeStatistics c = swing(pendulum, capped, &angleCapped);
  CHECK(free.lastOrder > 2);  // the smooth swing runs at high order when it may
  CHECK(c.lastOrder <= 2);
  CHECK(c.steps > free.steps);  // a lower order needs shorter steps for the same local error
  CHECK(std::abs(angleCapped - angleFree) < 1e-5);
}

TEST_CASE("StabilityLimitDetectionLeavesAnUndampedSwingAsAccurate", "[simulation][cvode]") {
  // The pendulum is undamped: its linearised modes lie on the imaginary axis, where the detection looks for BDF's
  // stability limit (orders 3-5). It may lower the order; the error test, and so the accuracy, is unchanged.
  Pendulum pendulum;
  IntegratorSettings detecting;
  detecting.stabilityLimitDetection = true;
  double angleOff = 0, angleOn = 0;
  swing(pendulum, IntegratorSettings{}, &angleOff);
  const CvodeStatistics c = swing(pendulum, detecting, &angleOn);
  CHECK(c.stabilityOrderReductions >= 0);
  CHECK(std::abs(angleOn - angleOff) < 1e-5);
}

TEST_CASE("AMaximumOrderOutsideBdfsOneToFiveIsRejected", "[simulation][cvode]") {
  IntegratorSettings settings;
  settings.maxOrder = 6;
  CHECK_THROWS_AS(validate(settings), std::invalid_argument);
  settings.maxOrder = -1;
  CHECK_THROWS_AS(validate(settings), std::invalid_argument);
  settings.maxOrder = 0;  // CVODE's own 5
  CHECK_NOTHROW(validate(settings));
}

TEST_CASE("AContinuedRunStartsFromThePreviousRunsJacobianAtTheSameAccuracy", "[simulation][cvode]") {
  // Computed muscle control's windows: the integrator is initialized again at the time it reached (new controls).
  Pendulum pendulum;
  auto run = [&](bool reuse, CvodeStatistics* second) {
    IntegratorSettings settings;
    settings.accuracy = 1e-8;
    settings.reuseJacobianAcrossRestarts = reuse;
    CvodeStepIntegrator cvode(pendulum.system(), settings);
    cvode.initialize(pendulum.makeState(1.0));
    for (int k = 1; k <= 100; ++k) cvode.stepTo(0.01 * k);
    const SimTK::State half = cvode.getState();
    cvode.initialize(half);  // at t = 1 s, where the first run ended
    for (int k = 101; k <= 200; ++k) cvode.stepTo(0.01 * k);
    *second = cvode.statistics();
    return pendulum.angle(cvode.getState());
  };
  CvodeStatistics reused, fresh;
  const double angleReused = run(true, &reused), angleFresh = run(false, &fresh);
  CHECK(reused.jacobiansReused == 1);
  CHECK(fresh.jacobiansReused == 0);
  CHECK(reused.jacobianEvaluations < fresh.jacobianEvaluations);
  CHECK(reused.rhsForJacobians == 2 * reused.jacobianEvaluations);
  CHECK(std::abs(angleReused - angleFresh) < 1e-5);
}
