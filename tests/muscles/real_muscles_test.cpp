// gait2354 and its subject01 scaling with their 54 Thelen2003Muscles: every muscle loads, starts in
// equilibrium at the default pose, and its moment arms are minus the derivative of its path length.
#include "MuscleTestSupport.h"
#include "Thelen2003Muscle.h"
#include "tools/ModelLoading.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>

using namespace kneesim;
using kneesim::muscles::Thelen2003Muscle;

namespace {

struct Loaded {
  LoadedModel loaded;
  std::vector<const Thelen2003Muscle*> muscles;
};

// Each model is read and built once for all the tests of this file.
Loaded* gait(const std::string& relative) {
  static std::map<std::string, std::unique_ptr<Loaded>> cache;
  if (auto it = cache.find(relative); it != cache.end()) return it->second.get();
  const std::string path = test::realData(relative);
  if (path.empty()) return nullptr;
  auto m = std::make_unique<Loaded>();
  m->loaded = loadModel(path, test::muscleRegistry());
  for (Force* f : m->loaded.model->forces())
    if (auto* t = dynamic_cast<const Thelen2003Muscle*>(f)) m->muscles.push_back(t);
  m->loaded.model->build();
  return cache.emplace(relative, std::move(m)).first->second.get();
}

void checkEquilibriumAtDefaultPose(const Loaded& g) {
  REQUIRE(g.muscles.size() == 54);
  const Model& model = *g.loaded.model;
  SimTK::State s = model.initialState();
  CHECK(model.auxiliaryStates().size() == 2 * 54);
  model.equilibrateAuxiliaryStates(s);
  model.system().realize(s, SimTK::Stage::Acceleration);
  int slack = 0;
  for (const Thelen2003Muscle* m : g.muscles) {
    INFO(m->name());
    const auto& d = m->dynamics(s);
    const muscles::Thelen2003Curves curves(m->curveParameters());
    const double a = std::max(d.activation, m->minimumActivation());
    const double lN = d.normalizedFiberLength;
    // Tendon force against the fibre's at rest (f_V = 1), from the curves alone; 1e-6 F_max (issue 15).
    const double imbalance = d.tendonForce - (a * curves.activeForceLength(lN) + curves.passiveForceLength(lN)) *
                                                 m->maxIsometricForce() * d.cosPennation;
    if (d.tendonForce == 0) ++slack;
    CHECK(std::abs(imbalance) < 1e-6 * m->maxIsometricForce());
    CHECK(std::abs(d.normalizedFiberVelocity) < 1e-6);
  }
  CHECK(slack == 0);
}

}  // namespace

TEST_CASE("EveryGait2354MuscleStartsInEquilibriumAtTheDefaultPose") {
  if (Loaded* g = gait("gait2354/gait2354_simbody.osim")) checkEquilibriumAtDefaultPose(*g);
}

TEST_CASE("EverySubject01MuscleStartsInEquilibriumAtTheDefaultPose") {
  if (Loaded* g = gait("gait2354/pipeline/subject01_simbody.osim")) checkEquilibriumAtDefaultPose(*g);
}

TEST_CASE("Gait2354MomentArmsAreMinusTheDerivativeOfPathLength") {
  Loaded* g = gait("gait2354/gait2354_simbody.osim");
  if (!g) return;
  const Model& model = *g->loaded.model;
  SimTK::State s = model.initialState();
  // A bent pose, so the knee and hip muscles wrap and the moment arms are not those of the default pose.
  const std::map<std::string, double> pose = {{"hip_flexion_r", 0.6}, {"knee_angle_r", -0.9}, {"ankle_angle_r", 0.2}};
  for (const auto& [name, value] : pose) model.setCoordinateValue(s, *model.findCoordinate(name), value);
  int checked = 0;
  for (const auto& [name, value] : pose) {
    const Coordinate& c = *model.findCoordinate(name);
    for (const Thelen2003Muscle* m : g->muscles) {
      INFO(m->name() << " about " << name);
      model.system().realize(s, SimTK::Stage::Position);
      const double r = m->momentArm(s, c);
      // Central difference of the path length, h = 1e-6 rad: truncation ~h^2 L''' ~ 1e-13 m, rounding
      // ~1e-16 m / 1e-6 = 1e-10 m; checked to 1e-8 m.
      SimTK::State p = s;
      const double h = 1e-6;
      model.setCoordinateValue(p, c, value + h);
      model.system().realize(p, SimTK::Stage::Position);
      const double lPlus = m->length(p);
      model.setCoordinateValue(p, c, value - h);
      model.system().realize(p, SimTK::Stage::Position);
      const double lMinus = m->length(p);
      CHECK(std::abs(r + (lPlus - lMinus) / (2 * h)) < 1e-8);
      if (std::abs(r) > 1e-3) ++checked;
    }
  }
  CHECK(checked >= 20);  // the muscles that cross these joints
}
