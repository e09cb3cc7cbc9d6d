// ModelBuildOptions::threads (kneesim --threads): DM.osim whole (149 ligaments and 44 muscles on ellipsoid-wrapped
// paths, the implant contacts) evaluated with its paths computed ahead on two threads and the muscle states' rates
// taken side by side gives every force output, acceleration and rate of the one-thread evaluation to the bit.
#include "TestSupport.h"
#include "tools/AuxiliaryStateDynamics.h"
#include "tools/ModelLoading.h"

#include <catch2/catch.hpp>

using namespace kneesim;

namespace {

std::unique_ptr<Model> dm(int threads) {
  test::loadMusclePlugins();
  test::pluginLoader().load(std::string(KNEESIM_PLUGIN_DIR) + "/libkneesim_contact.so");
  auto model = loadModel(test::realData("tka-grand-challenge-DM/DM.osim"), test::registry(), {}).model;
  ModelBuildOptions options;
  options.threads = threads;
  model->build(options);
  return model;
}

// A loaded knee in motion: flexed 40 deg, the tibia pressed 1 mm into the femur, every coordinate moving, the
// muscles activated with their fibres in equilibrium; `model`'s own state (the two models' layouts are the same).
SimTK::State movingState(const Model& model) {
  SimTK::State s = model.initialState();
  int k = 0;
  for (const Coordinate* c : model.coordinates()) {
    if (c->name() == "knee_flex_r") model.setCoordinateValue(s, *c, 40 * SimTK::Pi / 180);
    if (c->name() == "knee_ty_r") model.setCoordinateValue(s, *c, model.coordinateValue(s, *c) - 1e-3);
    if (!c->locked()) model.setCoordinateSpeed(s, *c, 0.05 * ((k++ % 5) - 2));
  }
  for (const AuxiliaryState& z : model.auxiliaryStates())
    if (z.label.find("activation") != std::string::npos) z.setValue(s, 0.3);
  model.equilibrateAuxiliaryStates(s);
  return s;
}

}  // namespace

TEST_CASE("DMEvaluatedOnTwoThreadsGivesTheOneThreadValuesToTheBit") {
  if (test::realData("tka-grand-challenge-DM/DM.osim").empty()) return;
  const auto serial = dm(1), parallel = dm(2);
  REQUIRE(serial->workers() == nullptr);
  REQUIRE(parallel->workers() != nullptr);
  // The ahead work's element is the one force more.
  CHECK(parallel->buildContext().forces.getNumForces() == serial->buildContext().forces.getNumForces() + 1);
  SimTK::State a = movingState(*serial), b = movingState(*parallel);
  REQUIRE(a.getNY() == b.getNY());
  for (int i = 0; i < a.getNY(); ++i) REQUIRE(a.getY()[i] == b.getY()[i]);
  const std::vector<double> one = test::stateSnapshot(*serial, a), two = test::stateSnapshot(*parallel, b);
  REQUIRE(one.size() == two.size());
  int differ = 0;
  for (std::size_t i = 0; i < one.size(); ++i) differ += !(one[i] == two[i] || (std::isnan(one[i]) && std::isnan(two[i])));
  CHECK(differ == 0);
  for (int i = 0; i < a.getNZ(); ++i) CHECK(a.getZDot()[i] == b.getZDot()[i]);

  // The muscle states' rates with only what they need on (KneeCMCController's window integrations), side by side.
  const AuxiliaryStateDynamics ra(*serial), rb(*parallel);
  SimTK::State wa = movingState(*serial), wb = movingState(*parallel);
  ra.disableOthers(wa);
  rb.disableOthers(wb);
  serial->system().realize(wa, SimTK::Stage::Velocity);
  parallel->system().realize(wb, SimTK::Stage::Velocity);
  SimTK::Vector za, zb;
  REQUIRE(ra.rates(wa, za));
  REQUIRE(rb.rates(wb, zb));
  REQUIRE(za.size() == a.getNZ());
  for (int i = 0; i < za.size(); ++i) CHECK(za[i] == zb[i]);
  for (int i = 0; i < za.size(); ++i) CHECK(za[i] == a.getZDot()[i]);
}
