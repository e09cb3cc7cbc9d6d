// The muscle-state window integration's switch (tools/AuxiliaryStateDynamics.h): with every force but the muscles'
// and every constraint off, the muscle states' derivatives are the same to the bit, while the multibody
// accelerations lose what was switched off.
#include "TestSupport.h"
#include "tools/AuxiliaryStateDynamics.h"

#include <catch2/catch.hpp>

#include <string>

using namespace kneesim;

namespace {

// OpenSim's block hanging from a Thelen muscle, with a spring on the block's slider added (a force that the
// muscle's activation and fibre length do not depend on); `locked`: the slider locked (a constraint).
std::unique_ptr<Model> blockWithSpring(bool locked) {
  test::loadMusclePlugins();
  std::string xml = test::readFileText(test::realData("opensim-core-tests/block_hanging_from_muscle.osim"));
  const std::string forces = "<ForceSet>\n\t\t\t<objects>";
  const std::size_t at = xml.find(forces);
  REQUIRE(at != std::string::npos);
  xml.insert(at + forces.size(), "<SpringGeneralizedForce name=\"spring\"><coordinate>block_ty</coordinate><stiffness>500</stiffness>"
                                 "<rest_length>10</rest_length></SpringGeneralizedForce>");
  auto model = test::modelFromXml(xml);
  if (locked) model->findCoordinate("block_ty")->locked.set(true);
  model->build();
  return model;
}

struct Derivatives {
  SimTK::Vector zDot, uDot;
};

// z' and u' at the default pose with the block moving at 0.1 m/s (the fibre lengthens: z' is not zero), all on
// and with only what z' needs on.
std::pair<Derivatives, Derivatives> derivatives(const Model& model, const AuxiliaryStateDynamics& muscles) {
  SimTK::State s = model.initialState();
  model.setCoordinateSpeed(s, *model.findCoordinate("block_ty"), 0.1);
  model.equilibrateAuxiliaryStates(s);
  SimTK::State off = s;
  model.system().realize(s, SimTK::Stage::Acceleration);
  muscles.disableOthers(off);
  model.system().realize(off, SimTK::Stage::Acceleration);
  return {{s.getZDot(), s.getUDot()}, {off.getZDot(), off.getUDot()}};
}

}  // namespace

TEST_CASE("WithOnlyTheMusclesForcesOnTheMuscleStatesChangeAsWithEveryForce") {
  const auto model = blockWithSpring(false);
  const AuxiliaryStateDynamics muscles(*model);
  CHECK(muscles.otherForcesCount() == 2);  // the spring and gravity
  const auto [all, off] = derivatives(*model, muscles);
  REQUIRE(all.zDot.size() == 2);  // activation and fibre length
  for (int i = 0; i < all.zDot.size(); ++i) CHECK(off.zDot[i] == all.zDot[i]);
  CHECK(off.uDot[0] != all.uDot[0]);  // the spring's force and the weight are gone from the block's acceleration
}

TEST_CASE("WithTheConstraintsOffTheMuscleStatesChangeAsWithThem") {
  // The slider locked: its constraint holds the block (u' = 0) though the state moves it at 0.1 m/s, which the
  // muscle's fibre velocity follows either way.
  const auto model = blockWithSpring(true);
  const AuxiliaryStateDynamics muscles(*model);
  CHECK(muscles.constraintsCount() == 1);
  const auto [all, off] = derivatives(*model, muscles);
  for (int i = 0; i < all.zDot.size(); ++i) CHECK(off.zDot[i] == all.zDot[i]);
  CHECK(std::abs(all.uDot[0]) < 1e-9);
  CHECK(std::abs(off.uDot[0]) > 1);
}

TEST_CASE("TheMuscleStatesRatesAtVelocityAreThoseOfTheAccelerationStageToTheBit") {
  // AuxiliaryStateDynamics::rates (the elements' own z', no Dynamics or Acceleration realized) against State::getZDot,
  // with every force on and with only the muscles' on, at a pose where the fibre lengthens and the activation rises.
  const auto model = blockWithSpring(false);
  const AuxiliaryStateDynamics muscles(*model);
  SimTK::State s = model->initialState();
  model->setCoordinateSpeed(s, *model->findCoordinate("block_ty"), 0.1);
  model->equilibrateAuxiliaryStates(s);
  for (const bool othersOff : {false, true}) {
    SimTK::State w = s;
    if (othersOff) muscles.disableOthers(w);
    model->system().realize(w, SimTK::Stage::Velocity);
    SimTK::Vector rates;
    REQUIRE(muscles.rates(w, rates));
    REQUIRE(w.getSystemStage() < SimTK::Stage::Dynamics);  // nothing beyond Velocity was realized
    model->system().realize(w, SimTK::Stage::Acceleration);
    REQUIRE(rates.size() == w.getNZ());
    for (int i = 0; i < rates.size(); ++i) CHECK(rates[i] == w.getZDot()[i]);
    CHECK(rates.normInf() > 0);
  }
}
