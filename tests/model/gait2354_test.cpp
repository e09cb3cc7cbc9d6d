// gait2354 (a real OpenSim model): mass, coordinates, its spline-coupled knee, energy.
#include "TestSupport.h"
#include "functions/SimmSpline.h"
#include "model/Model.h"
#include "simulation/StepIntegrator.h"
#include "tools/ModelLoading.h"

#include <catch2/catch.hpp>

using namespace kneesim;

namespace {

std::unique_ptr<Model> loadGait2354() {
  const std::string path = test::realData("gait2354/gait2354_simbody.osim");
  if (path.empty()) return nullptr;
  ModelLoadOptions options;
  options.skipTypes = {"Thelen2003Muscle"};
  return loadModel(path, test::registry(), options).model;
}

// Knots of gait2354's knee_r translations (copied from the model file as reference data).
const std::vector<double> kTx_x = {-2.0944, -1.74533, -1.39626, -1.0472, -0.698132, -0.349066, -0.174533, 0.197344, 0.337395, 0.490178, 1.52146, 2.0944};
const std::vector<double> kTx_y = {-0.0032, 0.00179, 0.00411, 0.0041, 0.00212, -0.001, -0.0031, -0.005227, -0.005435, -0.005574, -0.005435, -0.00525};
const std::vector<double> kTy_x = {-2.0944, -1.22173, -0.523599, -0.349066, -0.174533, 0.159149, 2.0944};
const std::vector<double> kTy_y = {-0.4226, -0.4082, -0.399, -0.3976, -0.3966, -0.395264, -0.396};

}  // namespace

TEST_CASE("Gait2354HasTotalMass75_1646kgAnd23Coordinates") {
  auto model = loadGait2354();
  if (!model) return;
  CHECK(model->totalMass() == Approx(75.1646).margin(5e-5));
  CHECK(model->coordinates().size() == 23);
  CHECK(model->bodies().size() == 12);
}

TEST_CASE("CustomJointReproducesGait2354KneeTranslationsAtSeveralFlexionAngles") {
  auto model = loadGait2354();
  if (!model) return;
  model->build();
  SimTK::State s = model->initialState();
  const Coordinate& knee = *model->findCoordinate("knee_angle_r");
  const auto& femur = model->buildContext().mobilizedBody(*model->bodies()[1]);  // femur_r
  const auto& tibia = model->buildContext().mobilizedBody(*model->bodies()[2]);  // tibia_r
  REQUIRE(model->bodies()[1]->name() == "femur_r");
  REQUIRE(model->bodies()[2]->name() == "tibia_r");
  const functions::SimmSpline tx(kTx_x, kTx_y), ty(kTy_x, kTy_y);
  // Angles inside the coordinate range (-120 to +10 deg), knots of both splines among them.
  for (double q : {-2.0943951, -1.74533, -1.22173, -1.0472, -0.523599, -0.349066, -0.174533, 0.0, 0.1, 0.159149}) {
    model->setCoordinateValue(s, knee, q);
    model->system().realize(s, SimTK::Stage::Position);
    const SimTK::Transform X_FT = ~femur.getBodyTransform(s) * tibia.getBodyTransform(s);
    INFO("knee angle " << q);
    CHECK(X_FT.p()[0] == Approx(tx.valueAt(q)).margin(1e-12));
    CHECK(X_FT.p()[1] == Approx(ty.valueAt(q)).margin(1e-12));
    CHECK(X_FT.p()[2] == Approx(0).margin(1e-12));
    // The tibia rotates about the femur's Z axis by the knee angle.
    const SimTK::Vec3 angles = X_FT.R().convertRotationToBodyFixedXYZ();
    CHECK(angles[2] == Approx(q).margin(1e-12));
  }
  // At the knots, the joint gives the data themselves (independent of the spline algorithm).
  for (std::size_t k = 1; k + 1 < kTy_x.size() - 1; ++k) {
    model->setCoordinateValue(s, knee, kTy_x[k]);
    model->system().realize(s, SimTK::Stage::Position);
    const SimTK::Transform X_FT = ~femur.getBodyTransform(s) * tibia.getBodyTransform(s);
    CHECK(X_FT.p()[1] == Approx(kTy_y[k]).margin(1e-12));
  }
}

TEST_CASE("PassiveGait2354UnderGravityConservesEnergyWithoutDamping") {
  auto model = loadGait2354();
  if (!model) return;
  model->build();
  SimTK::State s = model->initialState();
  // Start bent and moving so every joint exchanges energy.
  model->setCoordinateValue(s, *model->findCoordinate("knee_angle_r"), -0.6);
  model->setCoordinateValue(s, *model->findCoordinate("hip_flexion_l"), 0.4);
  model->setCoordinateSpeed(s, *model->findCoordinate("ankle_angle_r"), 1.0);
  simulation::IntegratorSettings settings;
  settings.accuracy = 1e-8;
  auto integrator = simulation::makeIntegrator(simulation::IntegratorKind::RungeKuttaMerson, model->system(), settings);
  integrator->initialize(s);
  const double e0 = model->system().calcEnergy(integrator->getState());
  const double ke0 = model->system().calcKineticEnergy(integrator->getState());
  double worst = 0;
  for (int k = 1; k <= 20; ++k) {
    integrator->stepTo(0.01 * k);
    worst = std::max(worst, std::abs(model->system().calcEnergy(integrator->getState()) - e0));
  }
  const double keEnd = model->system().calcKineticEnergy(integrator->getState());
  // Free fall for 0.2 s turns about m g (g t^2 / 2) = 144 J of potential energy into motion.
  CHECK(keEnd - ke0 > 100.0);
  // Energy is conserved to 1e-6 of that exchange.
  CHECK(worst < 1e-4);
}
