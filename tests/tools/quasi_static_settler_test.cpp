// The quasi-static settler finds where generalized forces balance, and says when it cannot.
#include "tools/QuasiStaticSettler.h"
#include "TestSupport.h"

#include <catch2/catch.hpp>

using namespace kneesim;

namespace {

// A block on a slider (x) held by a linear spring on the coordinate: f = -k (x - x0).
std::string sliderSpringModel(double k, double x0) {
  return R"(<OpenSimDocument Version="40000"><Model name="slider"><gravity>0 0 0</gravity><Ground name="ground"/>
  <BodySet><objects><Body name="block"><mass>1</mass><inertia>0.1 0.1 0.1 0 0 0</inertia></Body></objects></BodySet>
  <JointSet><objects><SliderJoint name="slide"><socket_parent_frame>/ground</socket_parent_frame><socket_child_frame>/bodyset/block</socket_child_frame>
  <coordinates><Coordinate name="x"><range>-1 1</range></Coordinate></coordinates></SliderJoint></objects></JointSet>
  <ForceSet><objects><SpringGeneralizedForce name="spring"><coordinate>x</coordinate><stiffness>)" +
         std::to_string(k) + "</stiffness><rest_length>" + std::to_string(x0) + R"(</rest_length><viscosity>0</viscosity></SpringGeneralizedForce></objects></ForceSet>
  </Model></OpenSimDocument>)";
}

}  // namespace

TEST_CASE("SettlerFindsTheSpringEquilibriumUnderAnAppliedForce") {
  const double k = 2000, x0 = 0.01, F = 50;  // equilibrium x = x0 + F / k = 35 mm
  auto model = test::modelFromXml(sliderSpringModel(k, x0));
  model->build();
  const Coordinate* x = model->findCoordinate("x");
  QuasiStaticSettler settler(*model, {x});
  const SimTK::MobilizedBody& block = model->buildContext().mobilizedBody(*model->bodies().front());
  auto push = [&](const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& f) { block.applyForceToBodyPoint(s, SimTK::Vec3(0), SimTK::Vec3(F, 0, 0), f); };
  SimTK::State s = model->initialState();
  const SettleResult r = settler.settle(s, push);
  CHECK(r.converged);
  CHECK(r.maxForceResidual < 0.01);
  CHECK(model->coordinateValue(s, *x) == Approx(x0 + F / k).margin(1e-7));
}

TEST_CASE("SettlerReportsNonConvergenceWhenNoEquilibriumExists") {
  // A constant force with no spring (k = 0): nothing balances it; the settler must say so.
  auto model = test::modelFromXml(sliderSpringModel(0, 0));
  model->build();
  SettlerOptions options;
  options.maxIterations = 20;
  QuasiStaticSettler settler(*model, {model->findCoordinate("x")}, options);
  const SimTK::MobilizedBody& block = model->buildContext().mobilizedBody(*model->bodies().front());
  auto push = [&](const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& f) { block.applyForceToBodyPoint(s, SimTK::Vec3(0), SimTK::Vec3(5, 0, 0), f); };
  SimTK::State s = model->initialState();
  const SettleResult r = settler.settle(s, push);
  CHECK_FALSE(r.converged);
  CHECK(!r.message.empty());
  CHECK(r.maxForceResidual == Approx(5).margin(1e-9));
}
