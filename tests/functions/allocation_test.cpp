// Evaluation runs in the integrator's inner loop: value() and derivative()
// must not touch the heap. Counted by the tests' allocation counter (support/AllocationCounter.h).
#include "AllocationCounter.h"

#include <catch2/catch.hpp>

#include <memory>
#include <vector>

#include "functions/ConstantFunction.h"
#include "functions/LinearFunction.h"
#include "functions/MultiplierFunction.h"
#include "functions/NaturalCubicSpline.h"
#include "functions/PiecewiseLinearFunction.h"
#include "functions/PolynomialFunction.h"
#include "functions/SimmSpline.h"
#include "functions/StepFunction.h"

using namespace kneesim::functions;

TEST_CASE("value and derivative evaluation does not allocate") {
  if (!kneesim::test::allocationCountingWorks()) WARN("allocation counting is off under AddressSanitizer");
  const std::vector<double> kx = {-2.0944, -1.22173, -0.523599, -0.349066,
                                  -0.174533, 0.159149, 2.0944};
  const std::vector<double> ky = {-0.4226, -0.4082, -0.399, -0.3976, -0.3966, -0.395264, -0.396};
  std::vector<std::unique_ptr<ScalarFunction>> fs;
  fs.push_back(std::make_unique<ConstantFunction>(1.0));
  fs.push_back(std::make_unique<LinearFunction>(2.0, 1.0));
  fs.push_back(std::make_unique<PolynomialFunction>(std::vector<double>{1.0, 2.0, 3.0}));
  fs.push_back(std::make_unique<PiecewiseLinearFunction>(kx, ky));
  fs.push_back(std::make_unique<NaturalCubicSpline>(kx, ky));
  fs.push_back(std::make_unique<SimmSpline>(kx, ky));
  fs.push_back(std::make_unique<MultiplierFunction>(SimmSpline(kx, ky), 1.1));
  fs.push_back(std::make_unique<StepFunction>(-1.0, 1.0, 0.0, 1.0));
  const std::vector<int> d1 = {0}, d2 = {0, 0};
  const int c2[2] = {0, 0};

  double sink = 0.0;
  kneesim::test::AllocationScope scope;
  for (const auto& f : fs)
    for (double x = -3.0; x <= 3.0; x += 0.01) {
      sink += f->value(&x);
      sink += f->derivative(d1, &x);
      sink += f->derivative(d2, &x);
      sink += f->derivative(c2, 2, &x);
      sink += f->valueAt(x) + f->derivativeAt(x, 1);
    }
  const long during = scope.count();
  CHECK(during == 0);
  CHECK(sink == sink);  // keep the loop alive

  // Positive control: the counter does see heap allocations.
  std::vector<double>* volatile probe = new std::vector<double>(16, 1.0);
  if (kneesim::test::allocationCountingWorks()) CHECK(scope.count() > during);
  delete probe;
}
