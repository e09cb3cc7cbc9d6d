// What muscles cost (issue 15), on gait2354's 54 Thelen2003Muscles:
//   - one evaluation of a muscle's equations (force, fibre velocity and activation rate: everything a step
//     needs from the law), in ns per muscle, the law alone and through the element's Simbody cache;
//   - one 1 ms reporting step of a forward simulation of gait2354 with every muscle at a constant excitation,
//     equilibrated at t0, with CVODE and RK-Merson (accuracy 1e-5), against the same model without muscles.
// Prints a table; --json FILE writes the rows.
#include "PathMuscle.h"
#include "../support/BenchModelRegistry.h"
#include "../support/BenchReportingSteps.h"
#include "framework/PluginLoader.h"
#include "model/ModelTypes.h"
#include "simulation/StepIntegrator.h"
#include "tools/ForwardTool.h"
#include "tools/ModelLoading.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

using namespace kneesim;
using Clock = std::chrono::steady_clock;

namespace {

double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

struct Row {
  std::string what;
  double value;
  std::string unit, note;
};

class ConstantControls : public ControlSource {
 public:
  explicit ConstantControls(double u) : u_(u) {}
  double control(int, const SimTK::State&) const override { return u_; }

 private:
  double u_;
};

std::vector<const muscles::PathMuscle*> musclesOf(const Model& model) {
  std::vector<const muscles::PathMuscle*> out;
  for (Force* f : model.forces())
    if (auto* m = dynamic_cast<const muscles::PathMuscle*>(f)) out.push_back(m);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string json;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::string(argv[i]) == "--json") json = argv[i + 1];

  bench::ModelRegistry loaded({"opensim_basics", "ligaments", "muscles"});
  const Registry& registry = loaded.registry;
  const std::string gaitFile = std::string(KNEESIM_SHARED_DATA) + "/gait2354/gait2354_simbody.osim";
  std::vector<Row> rows;
  constexpr double kExcitation = 0.2;  // a moderate constant drive: every muscle active, none saturated

  // 1. The muscle equations.
  {
    LoadedModel gait = loadModel(gaitFile, registry);
    gait.model->setControlSource(std::make_shared<ConstantControls>(kExcitation));
    gait.model->build();
    const auto muscles = musclesOf(*gait.model);
    SimTK::State s = gait.model->initialState();
    gait.model->equilibrateAuxiliaryStates(s);
    gait.model->system().realize(s, SimTK::Stage::Velocity);
    std::vector<std::unique_ptr<muscles::MuscleLaw>> laws;
    std::vector<muscles::MuscleInputs> inputs;
    for (const auto* m : muscles) {
      laws.push_back(m->makeLaw());
      const auto& d = m->dynamics(s);
      muscles::MuscleInputs in;
      in.excitation = kExcitation;
      in.activation = d.activation;
      in.fiberLength = d.fiberLength * 1.001;  // slightly off equilibrium: the fibre moves
      in.muscleTendonLength = m->length(s);
      in.muscleTendonSpeed = 0.05;
      inputs.push_back(in);
    }
    muscles::MuscleDynamics out;
    double sink = 0;
    const int reps = 20000;
    const auto t0 = Clock::now();
    for (int r = 0; r < reps; ++r)
      for (std::size_t i = 0; i < laws.size(); ++i) {
        inputs[i].activation += 1e-12;  // defeat hoisting
        laws[i]->evaluate(inputs[i], out);
        sink += out.tendonForce + out.fiberVelocity + out.activationRate;
      }
    const double ns = msSince(t0) * 1e6 / (double(reps) * laws.size());
    rows.push_back({"Thelen2003 law: force + state derivatives", ns, "ns/muscle", std::to_string(laws.size()) + " muscles x " +
                                                                                      std::to_string(reps) + " (sink " + std::to_string(sink > 0) + ")"});

    // Through the element: a change of z invalidates Dynamics, so dynamics() recomputes from the cached path.
    const auto aux = gait.model->auxiliaryStates();
    const int reps2 = 2000;
    const auto t1 = Clock::now();
    for (int r = 0; r < reps2; ++r) {
      aux[0].setValue(s, aux[0].value(s) + 1e-12);
      for (const auto* m : muscles) sink += m->dynamics(s).tendonForce;
    }
    const double ns2 = msSince(t1) * 1e6 / (double(reps2) * muscles.size());
    rows.push_back({"Thelen2003 element: dynamics() through the Simbody cache", ns2, "ns/muscle", "path cached; law + cache lookup"});
  }

  // 2. Forward steps.
  for (const char* kind : {"CVODE", "RungeKuttaMerson"}) {
    for (bool withMuscles : {false, true}) {
      ModelLoadOptions options;
      if (!withMuscles) options.skipTypes = {"Thelen2003Muscle"};
      LoadedModel gait = loadModel(gaitFile, registry, options);
      gait.model->setControlSource(std::make_shared<ConstantControls>(kExcitation));
      gait.model->build();
      SimTK::State s = gait.model->initialState();
      gait.model->setCoordinateValue(s, *gait.model->findCoordinate("knee_angle_r"), -0.6);
      gait.model->equilibrateAuxiliaryStates(s);
      const bench::ReportingStepTiming timing = bench::timeReportingSteps(gait.model->system(), s, kind, 100);
      rows.push_back({std::string("gait2354 ") + (withMuscles ? "54 muscles at u = 0.2" : "no muscles") + ", 1 ms step, " + kind,
                      timing.msPerStep, "ms/step", timing.note});
    }
  }

  std::printf("%-62s %12s %-10s %s\n", "measurement", "value", "unit", "note");
  for (const auto& r : rows) std::printf("%-62s %12.3f %-10s %s\n", r.what.c_str(), r.value, r.unit.c_str(), r.note.c_str());
  if (!json.empty()) {
    std::ofstream out(json);
    out << "[\n";
    for (std::size_t i = 0; i < rows.size(); ++i)
      out << "  {\"measurement\": \"" << rows[i].what << "\", \"value\": " << rows[i].value << ", \"unit\": \"" << rows[i].unit << "\"}"
          << (i + 1 < rows.size() ? "," : "") << "\n";
    out << "]\n";
  }
  return 0;
}
