// CMC's initial settle (tools/CMCInitialSettle.h): a free secondary coordinate started out of contact comes into
// contact and balances the load; the settled pose does not depend on where the settle started.
#include "KneeGenerator.h"
#include "TestSupport.h"
#include "tools/CMCInitialSettle.h"
#include "tools/ForceOutputs.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

using namespace kneesim;

namespace {

const double kDeg = SimTK::Pi / 180;

// The generated knee (femur welded to ground) with the tibia's weight turned up the leg: gravity along the femur's
// +y, 27 m/s^2 on the 3.7 kg tibia, is a 100 N compression along the tibia as a stance-phase ground reaction gives.
std::unique_ptr<Model> loadedKnee() {
  for (const char* p : {"libkneesim_contact.so", "libkneesim_ligaments.so"}) test::pluginLoader().load(std::string(KNEESIM_PLUGIN_DIR) + "/" + p);
  static const std::string file = [] {
    knee::KneeGeneratorOptions options;
    options.elementSize = 0.003;  // coarse: seconds per settle (the settle tests of tests/knee_mechanics use the same)
    return knee::generateKnee(test::tempDirectory("cmc_settle_knee"), options).modelFile;
  }();
  auto model = test::modelFromXml(test::readFileText(file), file);
  model->gravity.set({0, 27, 0});
  model->build();
  return model;
}

// The tibiofemoral contact force's magnitude [N] at s.
double contactForce(const Model& model, SimTK::State& s) {
  model.system().realize(s, SimTK::Stage::Dynamics);
  const ForceOutputs outputs(model);
  std::vector<double> v;
  outputs.compute(s, v);
  const auto& labels = outputs.labels();
  const std::size_t i = static_cast<std::size_t>(std::find(labels.begin(), labels.end(), "tf_contact.force_x") - labels.begin());
  REQUIRE(i + 2 < labels.size());
  return std::sqrt(v[i] * v[i] + v[i + 1] * v[i + 1] + v[i + 2] * v[i + 2]);
}

// The tibiofemoral secondary coordinates, free; flexion held at 15 deg, turning at 2 rad/s (heel strike's order).
struct Start {
  double add, rot, tx, ty, tz;  // [rad, rad, m, m, m]
};
SimTK::State startAt(const Model& model, const Start& start) {
  SimTK::State s = model.initialState();
  const double values[] = {start.add, start.rot, start.tx, start.ty, start.tz};
  const char* names[] = {"knee_add_r", "knee_rot_r", "knee_tx_r", "knee_ty_r", "knee_tz_r"};
  for (int i = 0; i < 5; ++i) model.setCoordinateValue(s, *model.findCoordinate(names[i]), values[i]);
  model.setCoordinateValue(s, *model.findCoordinate("knee_flex_r"), 15 * kDeg);
  model.setCoordinateSpeed(s, *model.findCoordinate("knee_flex_r"), 2.0);
  model.setCoordinateSpeed(s, *model.findCoordinate("knee_ty_r"), 0.1);
  return s;
}
const std::vector<std::string> kFree{"knee_add_r", "knee_rot_r", "knee_tx_r", "knee_ty_r", "knee_tz_r"};

}  // namespace

TEST_CASE("TibiaStartedOutOfContactSettlesIntoContactCarryingTheCompression") {
  auto model = loadedKnee();
  const auto free = coordinateIndices(*model, kFree, SourceLocation{}, "free_coordinates");
  SimTK::State s = startAt(*model, {0, 0, 0, -0.004, 0});  // 4 mm distal: the cartilage layers apart
  CHECK(contactForce(*model, s) < 1);
  const InitialSettleReport r = settleInitialFreeCoordinates(*model, s, free);
  INFO(r.text());
  CHECK(r.result.converged);
  CHECK(r.result.maxForceResidual < initialSettleOptions().forceTolerance);
  CHECK(r.result.maxMomentResidual < initialSettleOptions().momentTolerance);
  CHECK(r.after[3] > r.before[3] + 0.002);  // the tibia came up
  // The contact carries the 100 N compression (the ligaments, slack under compression, carry little of it).
  CHECK(contactForce(*model, s) > 80);
  // Held: flexion and its speed; the free coordinates' speeds are zero (header).
  CHECK(model->coordinateValue(s, *model->findCoordinate("knee_flex_r")) == Approx(15 * kDeg).margin(1e-12));
  CHECK(model->coordinateSpeed(s, *model->findCoordinate("knee_flex_r")) == Approx(2.0).margin(1e-12));
  CHECK(model->coordinateSpeed(s, *model->findCoordinate("knee_ty_r")) == 0);
  CHECK(r.text().find("knee_ty_r") != std::string::npos);
}

TEST_CASE("SettledKneePoseIsIndependentOfTheStart") {
  auto model = loadedKnee();
  const auto free = coordinateIndices(*model, kFree, SourceLocation{}, "free_coordinates");
  SimTK::State a = startAt(*model, {0, 3 * kDeg, 0.001, -0.004, 0.001});
  SimTK::State b = startAt(*model, {-2 * kDeg, -2 * kDeg, -0.001, -0.001, -0.001});
  const InitialSettleReport ra = settleInitialFreeCoordinates(*model, a, free);
  const InitialSettleReport rb = settleInitialFreeCoordinates(*model, b, free);
  INFO(ra.text() << rb.text());
  REQUIRE(ra.result.converged);
  REQUIRE(rb.result.converged);
  // Within 0.05 mm and 0.1 deg: the residual tolerance (0.1 N) over the joint's stiffness in contact (~1e5 N/m) is
  // 1e-3 mm; the margin is the facets of the 3 mm meshes.
  for (std::size_t i = 0; i < kFree.size(); ++i) CHECK(ra.after[i] == Approx(rb.after[i]).margin(ra.rotational[i] ? 0.1 * kDeg : 5e-5));
}

TEST_CASE("FreeCoordinateTheModelLacksIsAnInputErrorNamingTheElement") {
  auto model = loadedKnee();
  SourceLocation where;
  where.file = "setup.xml";
  where.line = 7;
  CHECK_THROWS_WITH(coordinateIndices(*model, {"knee_addd_r"}, where, "free_coordinates"),
                    Catch::Contains("setup.xml:7") && Catch::Contains("knee_addd_r"));
}
