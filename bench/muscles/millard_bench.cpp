// ns per muscle per force + state-derivative evaluation of Millard2012EquilibriumMuscle (issue 15, Measure): the
// muscle's equations alone (Millard2012Law::evaluate: tendon force, da/dt, dl_M/dt, outputs), over every Millard
// muscle of lenhart2015 and DM at states near their equilibria (fibre length 0.9..1.1 x equilibrium, path speed
// -0.2..0.2 m/s, activation 0.05..1), so that the damped fibre-velocity Newton does its usual work rather than the
// one iteration of a state at rest. The path (GeometryPath, wrapping) is the ligaments' and not timed here.
// Wall time and this thread's CPU time, best of 5 passes. Prints a table; --json FILE writes the rows.
#include "Millard2012EquilibriumMuscle.h"
#include "../support/BenchModelRegistry.h"
#include "framework/PluginLoader.h"
#include "model/ModelTypes.h"
#include "tools/ForwardTool.h"
#include "tools/ModelLoading.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

using namespace kneesim;
using Clock = std::chrono::steady_clock;
using kneesim::muscles::Millard2012EquilibriumMuscle;
using kneesim::muscles::Millard2012Law;
using kneesim::muscles::MuscleDynamics;
using kneesim::muscles::MuscleInputs;

namespace {

// This thread's CPU time [ns]: on a machine shared with other builds, less disturbed than the wall clock.
double threadCpuNs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e9 * double(t.tv_sec) + double(t.tv_nsec);
}

struct Row {
  std::string what;
  double nsPerEvaluation;
  double cpuNsPerEvaluation;
  double newtonIterations;  // mean per evaluation
  std::string note;
};

Row measure(const std::string& label, const std::string& file, const Registry& registry) {
  ModelLoadOptions options;
  options.skipTypes = {"Smith2018ContactMesh", "Smith2018ArticularContactForce"};  // not muscles' business
  LoadedModel loaded = loadModel(file, registry, options);
  Model& model = *loaded.model;
  model.build();
  SimTK::State s = model.initialState();
  model.equilibrateAuxiliaryStates(s);
  model.system().realize(s, SimTK::Stage::Velocity);

  std::vector<std::unique_ptr<muscles::MuscleLaw>> laws;
  std::vector<std::vector<MuscleInputs>> inputs;
  constexpr int kVariants = 27;  // 3 fibre lengths x 3 path speeds x 3 activations
  for (const auto* m : model.descendantsOfType<Millard2012EquilibriumMuscle>()) {
    laws.push_back(m->makeLaw());
    const MuscleDynamics& d = m->dynamics(s);
    std::vector<MuscleInputs> v;
    for (double stretch : {0.9, 1.0, 1.1})
      for (double speed : {-0.2, 0.0, 0.2})
        for (double a : {0.05, 0.4, 1.0}) {
          MuscleInputs in;
          in.excitation = a;
          in.activation = a;
          in.fiberLength = d.fiberLength * stretch;
          in.muscleTendonLength = m->length(s);
          in.muscleTendonSpeed = speed;
          v.push_back(in);
        }
    inputs.push_back(v);
  }
  long iterations = 0;
  for (std::size_t i = 0; i < laws.size(); ++i)
    for (const auto& in : inputs[i])
      iterations += static_cast<const Millard2012Law&>(*laws[i]).evaluation(in).iterations;

  MuscleDynamics out;
  double sink = 0;
  double best = 1e300, bestCpu = 1e300;
  const int rounds = 200;
  for (int pass = 0; pass < 5; ++pass) {
    const auto t0 = Clock::now();
    const double cpu0 = threadCpuNs();
    for (int r = 0; r < rounds; ++r)
      for (std::size_t i = 0; i < laws.size(); ++i)
        for (const auto& in : inputs[i]) {
          laws[i]->evaluate(in, out);
          sink += out.tendonForce + out.fiberVelocity + out.activationRate;
        }
    const double ns = std::chrono::duration<double, std::nano>(Clock::now() - t0).count();
    const double evaluations = double(rounds) * laws.size() * kVariants;
    best = std::min(best, ns / evaluations);
    bestCpu = std::min(bestCpu, (threadCpuNs() - cpu0) / evaluations);
  }
  if (sink == 42.0) std::printf(" ");  // keeps the loop's results alive
  return {label + " (" + std::to_string(laws.size()) + " Millard muscles)", best, bestCpu,
          double(iterations) / double(laws.size() * kVariants), "best of 5 passes of 200 rounds x 27 states each"};
}

}  // namespace

int main(int argc, char** argv) {
  std::string json;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::string(argv[i]) == "--json") json = argv[i + 1];
  bench::ModelRegistry loaded({"opensim_basics", "ligaments", "muscles"});
  const Registry& registry = loaded.registry;
  const std::string data = KNEESIM_SHARED_DATA;
  std::vector<Row> rows;
  rows.push_back(measure("lenhart2015", data + "/lenhart2015/lenhart2015.osim", registry));
  rows.push_back(measure("DM", data + "/tka-grand-challenge-DM/DM.osim", registry));

  std::printf("%-36s %12s %12s %12s  %s\n", "muscle evaluation", "ns/muscle", "CPU ns", "Newton its", "note");
  for (const auto& r : rows)
    std::printf("%-36s %12.1f %12.1f %12.2f  %s\n", r.what.c_str(), r.nsPerEvaluation, r.cpuNsPerEvaluation,
                r.newtonIterations, r.note.c_str());
  if (!json.empty()) {
    std::ofstream out(json);
    out << "[\n";
    for (std::size_t i = 0; i < rows.size(); ++i)
      out << "  {\"measurement\": \"" << rows[i].what << "\", \"ns_per_muscle\": " << rows[i].nsPerEvaluation
          << ", \"cpu_ns_per_muscle\": " << rows[i].cpuNsPerEvaluation << ", \"newton_iterations\": " << rows[i].newtonIterations << "}" << (i + 1 < rows.size() ? "," : "") << "\n";
    out << "]\n";
  }
  return 0;
}
