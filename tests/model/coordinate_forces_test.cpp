// Forces along one coordinate: spring period, damping dissipates, actuator follows its control.
#include "TestSupport.h"
#include "simulation/StepIntegrator.h"
#include "tools/PrescribedControls.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace kneesim;

namespace {

std::string blockOnRail(double mass, const std::string& forces) {
  return R"(<OpenSimDocument Version="40000"><Model name="rail">
<gravity>0 0 0</gravity>
<Ground name="ground"/>
<BodySet name="bodyset"><objects><Body name="block"><mass>)" + std::to_string(mass) +
         R"(</mass><inertia>1 1 1 0 0 0</inertia></Body></objects></BodySet>
<JointSet name="jointset"><objects><SliderJoint name="rail">
<socket_parent_frame>/ground</socket_parent_frame><socket_child_frame>/bodyset/block</socket_child_frame>
<coordinates><Coordinate name="x"><default_value>0.1</default_value></Coordinate></coordinates></SliderJoint></objects></JointSet>
<ForceSet name="forceset"><objects>)" + forces + R"(</objects></ForceSet></Model></OpenSimDocument>)";
}

std::unique_ptr<simulation::StepIntegrator> start(Model& model, double accuracy = 1e-8) {
  model.build();
  simulation::IntegratorSettings settings;
  settings.accuracy = accuracy;
  auto integrator = simulation::makeIntegrator(simulation::IntegratorKind::RungeKuttaMerson, model.system(), settings);
  integrator->initialize(model.initialState());
  return integrator;
}

}  // namespace

TEST_CASE("SpringGeneralizedForceGivesTheMassSpringMotion") {
  const double m = 2.0, k = 50.0;
  auto model = test::modelFromXml(blockOnRail(m, "<SpringGeneralizedForce name=\"spring\"><coordinate>x</coordinate><stiffness>50</stiffness><rest_length>0</rest_length></SpringGeneralizedForce>"));
  auto integrator = start(*model);
  const Coordinate& x = *model->findCoordinate("x");
  const double w = std::sqrt(k / m);
  for (double t : {0.1, 0.37, 1.0, 2.5}) {
    integrator->stepTo(t);
    CHECK(model->coordinateValue(integrator->getState(), x) == Approx(0.1 * std::cos(w * t)).margin(1e-7));
  }
  // The spring's potential energy is part of the system energy: it is conserved.
  const double e = model->system().calcEnergy(integrator->getState());
  CHECK(e == Approx(0.5 * k * 0.01).epsilon(1e-7));
}

TEST_CASE("ViscosityOfSpringGeneralizedForceOnlyDissipatesEnergy") {
  auto model = test::modelFromXml(blockOnRail(1.0, "<SpringGeneralizedForce name=\"spring\"><coordinate>x</coordinate><stiffness>20</stiffness><viscosity>0.5</viscosity></SpringGeneralizedForce>"));
  auto integrator = start(*model);
  double previous = model->system().calcEnergy(integrator->getState());
  for (int i = 1; i <= 50; ++i) {
    integrator->stepTo(0.05 * i);
    const double e = model->system().calcEnergy(integrator->getState());
    CHECK(e <= previous + 1e-10);
    previous = e;
  }
  CHECK(previous < 0.5 * 20 * 0.01 * 0.5);
}

TEST_CASE("CoordinateActuatorPushesWithOptimalForceTimesControl") {
  auto model = test::modelFromXml(blockOnRail(4.0, "<CoordinateActuator name=\"motor\"><coordinate>x</coordinate><optimal_force>10</optimal_force></CoordinateActuator>"));
  const std::string dir = test::tempDirectory("controls");
  test::writeFile(dir + "/controls.sto", "controls\nversion=1\nnRows=2\nnColumns=2\ninDegrees=no\nendheader\ntime\tmotor\n0\t0.5\n10\t0.5\n");
  model->setControlSource(std::make_shared<PrescribedControls>(dir + "/controls.sto", model->actuators()));
  auto integrator = start(*model);
  integrator->stepTo(2.0);
  // a = 10 * 0.5 / 4 = 1.25 m/s^2; x = 0.1 + a t^2 / 2.
  CHECK(model->coordinateValue(integrator->getState(), *model->findCoordinate("x")) == Approx(0.1 + 0.5 * 1.25 * 4).epsilon(1e-9));
}

TEST_CASE("ControlsOutsideTheActuatorBoundsAreClamped") {
  auto model = test::modelFromXml(blockOnRail(1.0, "<CoordinateActuator name=\"motor\"><coordinate>x</coordinate><optimal_force>1</optimal_force><max_control>0.2</max_control></CoordinateActuator>"));
  const std::string dir = test::tempDirectory("controls-clamp");
  test::writeFile(dir + "/c.sto", "c\nversion=1\nnRows=2\nnColumns=2\nendheader\ntime\tmotor\n0\t3\n10\t3\n");
  model->setControlSource(std::make_shared<PrescribedControls>(dir + "/c.sto", model->actuators()));
  auto integrator = start(*model);
  integrator->stepTo(1.0);
  CHECK(model->coordinateValue(integrator->getState(), *model->findCoordinate("x")) == Approx(0.1 + 0.5 * 0.2).epsilon(1e-9));
}

namespace {

std::unique_ptr<Model> rampedMotor(const std::string& dir) {
  auto model = test::modelFromXml(blockOnRail(2.0, "<CoordinateActuator name=\"motor\"><coordinate>x</coordinate><optimal_force>10</optimal_force></CoordinateActuator>"));
  model->setControlSource(std::make_shared<PrescribedControls>(dir + "/ramp.sto", model->actuators()));
  model->build();
  return model;
}

SimTK::State railState(const Model& m, double t, double x) {
  SimTK::State s = m.initialState();
  s.setTime(t);
  m.setCoordinateValue(s, *m.findCoordinate("x"), x);
  return s;
}

}  // namespace

TEST_CASE("TwoStatesOfOneActuatedModelEachSeeTheirOwnControl") {
  const std::string dir = test::tempDirectory("controls-ramp");
  test::writeFile(dir + "/ramp.sto", "ramp\nversion=1\nnRows=2\nnColumns=2\ninDegrees=no\nendheader\ntime\tmotor\n0\t0\n10\t1\n");
  auto alone1 = rampedMotor(dir), alone2 = rampedMotor(dir);
  const std::vector<double> ref1 = test::stateSnapshot(*alone1, railState(*alone1, 2.0, 0.1));
  const std::vector<double> ref2 = test::stateSnapshot(*alone2, railState(*alone2, 7.0, -0.3));
  CHECK(ref1[0] == Approx(10 * 0.2).epsilon(1e-12));
  CHECK(ref2[0] == Approx(10 * 0.7).epsilon(1e-12));
  auto m = rampedMotor(dir);
  SimTK::State s1 = railState(*m, 2.0, 0.1), s2 = railState(*m, 7.0, -0.3);
  const auto got = test::interleavedSnapshots(*m, s1, s2);
  CHECK(got[0] == ref1);
  CHECK(got[1] == ref2);
  CHECK(got[2] == ref1);
}

TEST_CASE("AnActuatedModelReadAndBuiltTwiceGivesBitwiseTheSameForce") {
  const std::string dir = test::tempDirectory("controls-ramp-twice");
  test::writeFile(dir + "/ramp.sto", "ramp\nversion=1\nnRows=2\nnColumns=2\ninDegrees=no\nendheader\ntime\tmotor\n0\t0\n10\t1\n");
  auto first = rampedMotor(dir), second = rampedMotor(dir);
  const std::vector<double> a = test::stateSnapshot(*first, railState(*first, 3.3, 0.05));
  CHECK(a[0] != 0);
  CHECK(test::stateSnapshot(*second, railState(*second, 3.3, 0.05)) == a);
}
