// Joint and constraint types map onto Simbody with OpenSim's conventions.
#include "TestSupport.h"
#include "functions/SimmSpline.h"
#include "simulation/StepIntegrator.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace kneesim;

namespace {

std::string twoBodies(const std::string& joint2, const std::string& constraints = "") {
  return R"(<OpenSimDocument Version="40000"><Model name="m">
<gravity>0 -9.80665 0</gravity>
<Ground name="ground"/>
<BodySet name="bodyset"><objects>
<Body name="a"><mass>1</mass><inertia>0.1 0.1 0.1 0 0 0</inertia></Body>
<Body name="b"><mass>1</mass><mass_center>0 -0.2 0</mass_center><inertia>0.1 0.1 0.1 0 0 0</inertia></Body>
</objects></BodySet>
<JointSet name="jointset"><objects>
<PinJoint name="j1"><socket_parent_frame>/ground</socket_parent_frame><socket_child_frame>/bodyset/a</socket_child_frame>
<coordinates><Coordinate name="q1"><default_value>0.3</default_value></Coordinate></coordinates></PinJoint>
)" + joint2 + R"(
</objects></JointSet>
<ConstraintSet name="constraintset"><objects>)" + constraints + R"(</objects></ConstraintSet>
</Model></OpenSimDocument>)";
}

}  // namespace

TEST_CASE("FreeJointCoordinatesAreBodyFixedXYZAnglesThenParentTranslations") {
  auto model = test::modelFromXml(twoBodies(R"(<FreeJoint name="j2"><socket_parent_frame>/bodyset/a</socket_parent_frame><socket_child_frame>/bodyset/b</socket_child_frame>
<coordinates><Coordinate name="rx"><default_value>0.1</default_value></Coordinate><Coordinate name="ry"><default_value>-0.2</default_value></Coordinate>
<Coordinate name="rz"><default_value>0.3</default_value></Coordinate><Coordinate name="tx"><default_value>0.01</default_value></Coordinate>
<Coordinate name="ty"><default_value>0.02</default_value></Coordinate><Coordinate name="tz"><default_value>0.03</default_value></Coordinate></coordinates></FreeJoint>)"));
  model->build();
  SimTK::State s = model->initialState();
  model->system().realize(s, SimTK::Stage::Position);
  const auto& A = model->buildContext().mobilizedBody(*model->bodies()[0]);
  const auto& B = model->buildContext().mobilizedBody(*model->bodies()[1]);
  const SimTK::Transform X_AB = ~A.getBodyTransform(s) * B.getBodyTransform(s);
  const SimTK::Vec3 angles = X_AB.R().convertRotationToBodyFixedXYZ();
  CHECK(angles[0] == Approx(0.1).margin(1e-12));
  CHECK(angles[1] == Approx(-0.2).margin(1e-12));
  CHECK(angles[2] == Approx(0.3).margin(1e-12));
  CHECK(X_AB.p()[0] == Approx(0.01).margin(1e-12));
  CHECK(X_AB.p()[2] == Approx(0.03).margin(1e-12));
}

TEST_CASE("CoordinateCouplerHoldsTheDependentCoordinateOnItsFunction") {
  auto model = test::modelFromXml(twoBodies(R"(<PinJoint name="j2"><socket_parent_frame>/bodyset/a</socket_parent_frame><socket_child_frame>/bodyset/b</socket_child_frame>
<coordinates><Coordinate name="q2"/></coordinates></PinJoint>)",
                                            R"(<CoordinateCouplerConstraint name="couple">
<independent_coordinate_names>q1</independent_coordinate_names><dependent_coordinate_name>q2</dependent_coordinate_name>
<coupled_coordinates_function><SimmSpline><x>-1 0 0.5 1</x><y>0.5 0 0.2 0.9</y></SimmSpline></coupled_coordinates_function>
<scale_factor>2</scale_factor></CoordinateCouplerConstraint>)"));
  model->build();
  simulation::IntegratorSettings settings;
  settings.accuracy = 1e-7;
  settings.constraintTolerance = 1e-9;
  auto integrator = simulation::makeIntegrator(simulation::IntegratorKind::RungeKuttaMerson, model->system(), settings);
  integrator->initialize(model->initialState());
  const functions::SimmSpline f({-1, 0, 0.5, 1}, {0.5, 0, 0.2, 0.9});
  for (int i = 1; i <= 10; ++i) {
    integrator->stepTo(0.05 * i);
    const double q1 = model->coordinateValue(integrator->getState(), *model->findCoordinate("q1"));
    const double q2 = model->coordinateValue(integrator->getState(), *model->findCoordinate("q2"));
    CHECK(q2 == Approx(2 * f.valueAt(q1)).margin(1e-7));
  }
}

TEST_CASE("LockedCoordinateStaysAtItsDefaultValue") {
  auto model = test::modelFromXml(twoBodies(R"(<PinJoint name="j2"><socket_parent_frame>/bodyset/a</socket_parent_frame><socket_child_frame>/bodyset/b</socket_child_frame>
<coordinates><Coordinate name="q2"><default_value>0.4</default_value><locked>true</locked></Coordinate></coordinates></PinJoint>)"));
  model->build();
  auto integrator = simulation::makeIntegrator(simulation::IntegratorKind::RungeKuttaMerson, model->system(), {});
  integrator->initialize(model->initialState());
  integrator->stepTo(0.5);
  CHECK(model->coordinateValue(integrator->getState(), *model->findCoordinate("q2")) == Approx(0.4).margin(1e-7));
  CHECK(model->coordinateValue(integrator->getState(), *model->findCoordinate("q1")) != Approx(0.3).margin(1e-3));
}

TEST_CASE("PrescribedCoordinateFollowsItsFunctionOfTime") {
  auto model = test::modelFromXml(twoBodies(R"(<PinJoint name="j2"><socket_parent_frame>/bodyset/a</socket_parent_frame><socket_child_frame>/bodyset/b</socket_child_frame>
<coordinates><Coordinate name="q2"><prescribed>true</prescribed><prescribed_function><LinearFunction><coefficients>0.8 0</coefficients></LinearFunction></prescribed_function></Coordinate></coordinates></PinJoint>)"));
  model->build();
  auto integrator = simulation::makeIntegrator(simulation::IntegratorKind::RungeKuttaMerson, model->system(), {});
  integrator->initialize(model->initialState());
  for (double t : {0.1, 0.3, 0.6}) {
    integrator->stepTo(t);
    CHECK(model->coordinateValue(integrator->getState(), *model->findCoordinate("q2")) == Approx(0.8 * t).margin(1e-6));
  }
}

TEST_CASE("JointWithUnconnectedBodyIsABuildError") {
  const std::string xml = R"(<OpenSimDocument Version="40000"><Model name="m"><Ground name="ground"/>
<BodySet name="bodyset"><objects><Body name="a"><mass>1</mass></Body><Body name="lost"><mass>1</mass></Body></objects></BodySet>
<JointSet name="jointset"><objects><PinJoint name="j1"><socket_parent_frame>/ground</socket_parent_frame><socket_child_frame>/bodyset/a</socket_child_frame>
<coordinates><Coordinate name="q1"/></coordinates></PinJoint></objects></JointSet></Model></OpenSimDocument>)";
  auto model = test::modelFromXml(xml, "lost.osim");
  CHECK_THROWS_WITH(model->build(), Catch::Contains("lost.osim:2") && Catch::Contains("Body 'lost' has no joint"));
}

TEST_CASE("CustomJointMotionTypesFollowOpenSimPureAxisRule") {
  // OpenSim (CustomJoint::constructCoordinates): an axis that is the coordinate itself (LinearFunction, slope
  // +-1) makes it Rotational or Translational; a coordinate that only scales or bends an axis is Coupled. A knee
  // angle that rotates purely and also drives spline translations (gait2354) is therefore Rotational.
  auto axis = [](const std::string& tag, const std::string& coord, const std::string& dir, const std::string& fn) {
    return "<TransformAxis name=\"" + tag + "\"><coordinates>" + coord + "</coordinates><axis>" + dir + "</axis>" + fn + "</TransformAxis>";
  };
  const std::string none = "<Constant><value>0</value></Constant>";
  auto linear = [](const std::string& slope) { return "<LinearFunction><coefficients>" + slope + " 0</coefficients></LinearFunction>"; };
  const std::string spline = "<SimmSpline><x>-2 -1 0 1</x><y>0.01 0.02 0.01 0</y></SimmSpline>";
  const std::string joint = R"(<CustomJoint name="j2"><socket_parent_frame>/bodyset/a</socket_parent_frame><socket_child_frame>/bodyset/b</socket_child_frame>
<coordinates><Coordinate name="flex"/><Coordinate name="scaled"/></coordinates><SpatialTransform>)" +
                            axis("rotation1", "scaled", "1 0 0", linear("0.5")) + axis("rotation2", "", "0 1 0", none) +
                            axis("rotation3", "flex", "0 0 1", linear("1")) + axis("translation1", "flex", "1 0 0", spline) +
                            axis("translation2", "", "0 1 0", none) + axis("translation3", "", "0 0 1", none) +
                            "</SpatialTransform></CustomJoint>";
  auto model = test::modelFromXml(twoBodies(joint));
  model->build();
  CHECK(model->findCoordinate("flex")->motionType() == Coordinate::MotionType::Rotational);
  CHECK(model->findCoordinate("scaled")->motionType() == Coordinate::MotionType::Coupled);
}
