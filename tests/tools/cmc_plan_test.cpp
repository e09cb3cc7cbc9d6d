// The window's plan of computed muscle control (KneeCMCController::plannedState): the kinematics its force prediction
// prescribes and where its optimisation is posed, against OpenSim's CMC predictor (CMCActuatorSubsystem with the
// corrections CMC::computeControls sets).
#include "TestSupport.h"
#include "io/StorageTable.h"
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
