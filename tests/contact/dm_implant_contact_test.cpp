// The Grand Challenge DM implant meshes (real, open surfaces) in DM.osim's own contact setup.
#include "TestSupport.h"
#include "model/Model.h"
#include "tools/ModelLoading.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace kneesim;

namespace {

std::unique_ptr<Model> loadDMWithContact() {
  const std::string path = test::realData("tka-grand-challenge-DM/DM.osim");
  if (path.empty()) return nullptr;
  test::pluginLoader().load(std::string(KNEESIM_PLUGIN_DIR) + "/libkneesim_contact.so");
  ModelLoadOptions options;
  options.skipTypes = {"Millard2012EquilibriumMuscle", "Blankevoort1991Ligament"};
  auto model = loadModel(path, test::registry(), options).model;
  model->build();
  return model;
}

const Force* findForce(const Model& m, const std::string& name) {
  for (Force* f : m.forces())
    if (f->name() == name) return f;
  return nullptr;
}

std::vector<double> outputs(const Force& f, const SimTK::State& s) {
  std::vector<double> v(f.outputNames().size());
  f.computeOutputs(s, v.data());
  return v;
}

}  // namespace

TEST_CASE("DMTibiofemoralContactForceRisesSmoothlyAndMonotonicallyWithPenetration") {
  auto model = loadDMWithContact();
  if (!model) return;
  const Force* contact = findForce(*model, "knee_contact");
  REQUIRE(contact);
  CHECK(contact->typeName() == "ElasticFoundationContact");
  SimTK::State s = model->initialState();
  const Coordinate& ty = *model->findCoordinate("knee_ty_r");
  const double ty0 = ty.defaultValue();
  std::vector<double> force, penetration;
  for (int k = -10; k <= 10; ++k) {
    const double dy = 1e-4 * k;  // -1 to +1 mm around the default pose
    model->setCoordinateValue(s, ty, ty0 + dy);
    model->system().realize(s, SimTK::Stage::Position);
    const auto v = outputs(*contact, s);
    force.push_back(std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
    penetration.push_back(dy);
  }
  // Monotonic: pushing the tibia up into the femoral component never lowers the force.
  for (std::size_t i = 1; i < force.size(); ++i) CHECK(force[i] >= force[i - 1]);
  CHECK(force.back() > 1000.0);  // 1 mm past the default pose the insert carries over 1 kN (linear law, E = 46.3 MPa)
  // Smooth: successive increments change by less than a factor 2 (a missed ray or a jump in
  // the contact patch would show as an outlier increment).
  for (std::size_t i = 2; i < force.size(); ++i) {
    const double a = force[i - 1] - force[i - 2], b = force[i] - force[i - 1];
    CHECK(b > 0.5 * a);
    CHECK(b < 2.0 * a);
  }
}

TEST_CASE("DMTibiofemoralLoadSplitsBetweenMedialAndLateralCondyles") {
  auto model = loadDMWithContact();
  if (!model) return;
  const Force* contact = findForce(*model, "knee_contact");
  SimTK::State s = model->initialState();
  const Coordinate& ty = *model->findCoordinate("knee_ty_r");
  model->setCoordinateValue(s, ty, ty.defaultValue() + 0.0005);
  model->system().realize(s, SimTK::Stage::Position);
  const auto names = contact->outputNames();
  const auto v = outputs(*contact, s);
  auto value = [&](const std::string& n) { return v[std::find(names.begin(), names.end(), n) - names.begin()]; };
  const double medial = value("medial_force"), lateral = value("lateral_force");
  INFO("medial " << medial << " N, lateral " << lateral << " N");
  CHECK(medial > 0);
  CHECK(lateral > 0);
  // The regions partition the surface: their normal forces add up to the total.
  double total = 0;
  for (const char* n : {"medial_force", "lateral_force"}) total += value(n);
  CHECK(total == Approx(std::sqrt(value("force_x") * value("force_x") + value("force_y") * value("force_y") + value("force_z") * value("force_z"))).epsilon(0.05));
  // The medial centre of pressure is on the medial side: nearer the body's midline (ground z = 0)
  // than the lateral one, for this right knee.
  CHECK(value("medial_cop_z") < value("lateral_cop_z"));
}
