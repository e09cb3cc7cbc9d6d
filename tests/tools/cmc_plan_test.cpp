// The window's plan of computed muscle control (KneeCMCController::plannedState): the kinematics its force prediction
// prescribes and where its optimisation is posed, against OpenSim's CMC predictor (CMCActuatorSubsystem with the
// corrections CMC::computeControls sets).
#include "TestSupport.h"
#include "io/StorageTable.h"
#include "tools/CMCPrescribedCoordinates.h"
#include "tools/CoordinateTrajectory.h"
#include "tools/KneeCMCController.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

using namespace kneesim;

TEST_CASE("TheWindowsPlanIsTheDesiredTrajectoryWithTheErrorsOfItsStartHeldAsInOpenSimsPredictor") {
  const std::string file = test::realData("opensim-core-tests/block_hanging_from_muscle.osim");
  if (file.empty()) return;
  test::loadMusclePlugins();
  auto model = test::modelFromXml(test::readFileText(file), file);
  model->build();
  // A desired block height that accelerates and jerks through the window (a plan at constant acceleration, or one
  // that integrates the speed error into the height, misses it by more than the tolerances below).
  const auto height = [](double t) { return -0.45 + 0.02 * std::sin(2 * SimTK::Pi * t) + 0.01 * t * t * t; };
  io::StorageTable table;
  table.labels = {"time", "block_ty"};
  for (int k = 0; k <= 100; ++k) table.rows.push_back({0.01 * k, height(0.01 * k)});
  const CoordinateTrajectory desired(table, *model, -1, [](const std::string&) {});
  KneeCMCController::Task task;
  task.coordinate = 0;
  task.kp = 100, task.kv = 20, task.ka = 1;  // the block's task file
  task.name = "block_ty";
  auto controller = std::make_shared<KneeCMCController>(*model, desired, std::vector<KneeCMCController::Task>{task}, KneeCMCController::Settings{});
  model->setControlSource(controller);

  // The window's start off the desired trajectory in height and speed.
  const double t = 0.3, T = KneeCMCController::Settings{}.window, eq = 1e-3, eu = 0.05;
  SimTK::State s = model->initialState();
  const Coordinate& c = *model->coordinates().front();
  s.setTime(t);
  model->setCoordinateValue(s, c, desired.value(0, t) + eq);
  model->setCoordinateSpeed(s, c, desired.speed(0, t) + eu);
  model->system().realize(s, SimTK::Stage::Velocity);
  model->equilibrateAuxiliaryStates(s);
  model->system().realize(s, SimTK::Stage::Acceleration);
  controller->computeControls(s);

  for (const double dt : {0.25 * T, 0.5 * T, T}) {
    const SimTK::State w = controller->plannedState(s, dt);
    INFO("t + " << dt);
    CHECK(w.getTime() == Approx(t + dt).epsilon(1e-15));
    // q_exp(t') + (q - q_exp)(t) and u_exp(t') + (u - u_exp)(t): the speed error is not carried into the height
    // (it would add eu dt = 5e-4 m at t+T), nor the feedback acceleration (kp eq + kv eu = 1.1 m/s^2: 5.5e-5 m, 0.011 m/s).
    CHECK(model->coordinateValue(w, c) == Approx(desired.value(0, t + dt) + eq).margin(1e-12));
    CHECK(model->coordinateSpeed(w, c) == Approx(desired.speed(0, t + dt) + eu).margin(1e-12));
  }
}

TEST_CASE("APrescribedCoordinateIsPlannedOnItsFunctionOfTimeNotAtItsAccelerationOfTheWindowsStart") {
  // A coordinate prescribed by the desired kinematics (tools/CMCPrescribedCoordinates.h) moves on its function of time
  // over the window, so the plan puts it there (its errors of t held, as a tracked coordinate's); planned at its
  // acceleration of t it would miss by the jerk's T^3/6 and more. The bouncing ball of OpenSim's tests, free joint:
  // ball_tx prescribed on a jerking trajectory, ball_ty tracked by an ideal actuator.
  const std::string file = test::realData("opensim-core-tests/BouncingBallModelEF.osim");
  if (file.empty()) return;
  // Its contact (a plugin's types, and no part of the plan) is cut out of the text, and an actuator on ball_ty put in
  // its ForceSet (the window's optimisation needs one).
  std::string xml = test::readFileText(file);
  for (const std::string tag : {"ForceSet", "ContactGeometrySet"}) {
    const std::size_t from = xml.find("<" + tag), to = xml.find("</" + tag + ">");
    REQUIRE((from != std::string::npos && to != std::string::npos));
    xml.replace(from, to + tag.size() + 3 - from,
                tag == "ForceSet" ? "<ForceSet><objects><CoordinateActuator name=\"ty_reserve\"><coordinate>ball_ty</coordinate>"
                                    "<optimal_force>100</optimal_force></CoordinateActuator></objects></ForceSet>"
                                  : "");
  }
  auto model = test::modelFromXml(xml, file);
  const auto x = [](double t) { return 0.1 * std::sin(2 * SimTK::Pi * t) + 0.2 * t * t * t; };
  io::StorageTable table;
  table.labels = {"time", "ball_rx", "ball_ry", "ball_rz", "ball_tx", "ball_ty", "ball_tz"};
  for (int k = 0; k <= 100; ++k) table.rows.push_back({0.01 * k, 0, 0, 0, x(0.01 * k), 1.0, 0});
  const auto desired = std::make_shared<const CoordinateTrajectory>(table, *model, -1, [](const std::string&) {});
  const std::size_t tx = 3, ty = 4;
  prescribeDesiredKinematics(*model, desired, {tx});
  model->build();
  KneeCMCController::Task task;
  task.coordinate = ty;
  task.kp = 100, task.kv = 20, task.ka = 1;
  task.name = "ball_ty";
  auto controller = std::make_shared<KneeCMCController>(*model, *desired, std::vector<KneeCMCController::Task>{task}, KneeCMCController::Settings{});
  model->setControlSource(controller);

  const double t = 0.3, T = KneeCMCController::Settings{}.window;
  SimTK::State s = model->initialState();
  const Coordinate& c = *model->coordinates()[tx];
  s.setTime(t);
  model->setCoordinateValue(s, *model->coordinates()[ty], 1.0);
  model->setCoordinateValue(s, c, desired->value(tx, t));  // where its constraint holds it (a Constraint::PrescribedMotion)
  model->setCoordinateSpeed(s, c, desired->speed(tx, t));
  model->system().realize(s, SimTK::Stage::Acceleration);
  controller->computeControls(s);
  const double eq = model->coordinateValue(s, c) - desired->value(tx, t), eu = model->coordinateSpeed(s, c) - desired->speed(tx, t);
  for (const double dt : {0.5 * T, T}) {
    const SimTK::State w = controller->plannedState(s, dt);
    INFO("t + " << dt);
    CHECK(model->coordinateValue(w, c) == Approx(desired->value(tx, t + dt) + eq).margin(1e-12));
    CHECK(model->coordinateSpeed(w, c) == Approx(desired->speed(tx, t + dt) + eu).margin(1e-12));
    // ... which its acceleration of t would have missed by more than the check's margin.
    const double atT = desired->acceleration(tx, t);
    const double constantAcceleration = model->coordinateValue(s, c) + dt * (model->coordinateSpeed(s, c) + 0.5 * dt * atT);
    CHECK(std::abs(constantAcceleration - (desired->value(tx, t + dt) + eq)) > 1e-9);
  }
}
