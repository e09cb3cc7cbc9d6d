// Measures what a user waits for before and during a forward simulation:
//   - loading DM.osim (read + validate), cold (first read of the file in this process) and warm,
//   - building its Simbody system and realizing a state,
//   - the cost of one reporting step of passive gait2354 under gravity with each integrator,
//   - loading a 25k-triangle contact mesh (read + validate + finalize; was the test Loading25kTriangleStlTakesMilliseconds).
// Prints a table; --json FILE writes the rows.
#include "framework/PluginLoader.h"
#include "../support/BenchModelRegistry.h"
#include "../support/BenchReportingSteps.h"
#include "geometry/MeshLoader.h"
#include "model/ModelTypes.h"
#include "simulation/StepIntegrator.h"
#include "tools/ForwardTool.h"
#include "tools/ModelLoading.h"

#include <algorithm>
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
  double ms;
  std::string note;
};

}  // namespace

int main(int argc, char** argv) {
  std::string json;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::string(argv[i]) == "--json") json = argv[i + 1];

  bench::ModelRegistry loaded({"opensim_basics"});
  const Registry& registry = loaded.registry;
  std::vector<Row> rows;
  const std::string data = KNEESIM_SHARED_DATA;

  ModelLoadOptions dmOptions;
  dmOptions.skipTypes = {"Millard2012EquilibriumMuscle", "Blankevoort1991Ligament", "Smith2018ArticularContactForce",
                         "Smith2018ContactMesh"};
  for (int pass = 0; pass < 3; ++pass) {
    auto t0 = Clock::now();
    LoadedModel dm = loadModel(data + "/tka-grand-challenge-DM/DM.osim", registry, dmOptions);
    const double load = msSince(t0);
    t0 = Clock::now();
    dm.model->build();
    const double build = msSince(t0);
    t0 = Clock::now();
    SimTK::State s = dm.model->initialState();
    dm.model->system().realize(s, SimTK::Stage::Acceleration);
    const double realize = msSince(t0);
    const std::string tag = pass == 0 ? " (cold)" : " (warm)";
    if (pass == 0 || pass == 2) {
      rows.push_back({"DM.osim read+validate" + tag, load, "16,656 lines, 23 joints, 52 coordinates"});
      rows.push_back({"DM.osim build Simbody system" + tag, build, ""});
      rows.push_back({"DM.osim initial state + realize Acceleration" + tag, realize, ""});
      rows.push_back({"DM.osim total" + tag, load + build + realize, "target < 1000 ms"});
    }
  }

  ModelLoadOptions gaitOptions;
  gaitOptions.skipTypes = {"Thelen2003Muscle"};
  for (const char* kind : {"RungeKuttaMerson", "CPodes", "CVODE"}) {
    LoadedModel gait = loadModel(data + "/gait2354/gait2354_simbody.osim", registry, gaitOptions);
    gait.model->build();
    SimTK::State s = gait.model->initialState();
    gait.model->setCoordinateValue(s, *gait.model->findCoordinate("knee_angle_r"), -0.6);
    const bench::ReportingStepTiming timing = bench::timeReportingSteps(gait.model->system(), s, kind, 300);
    rows.push_back({std::string("gait2354 passive, 1 ms reporting step, ") + kind, timing.msPerStep, timing.note});
  }

  {
    const std::string stl = data + "/tka-grand-challenge-DM/Geometry/Femoral Component contact.stl";
    geometry::loadMesh(stl);  // warm the file cache
    double best = 1e300;
    std::size_t triangles = 0;
    for (int pass = 0; pass < 5; ++pass) {
      const auto t0 = Clock::now();
      triangles = geometry::loadMesh(stl).triangleCount();
      best = std::min(best, msSince(t0));
    }
    rows.push_back({"DM femoral component STL read+validate+finalize (warm)", best,
                    std::to_string(triangles) + " triangles, best of 5"});
  }

  std::printf("%-58s %12s  %s\n", "measurement", "ms", "note");
  for (const auto& r : rows) std::printf("%-58s %12.3f  %s\n", r.what.c_str(), r.ms, r.note.c_str());
  if (!json.empty()) {
    std::ofstream out(json);
    out << "[\n";
    for (std::size_t i = 0; i < rows.size(); ++i)
      out << "  {\"measurement\": \"" << rows[i].what << "\", \"ms\": " << rows[i].ms << "}" << (i + 1 < rows.size() ? "," : "") << "\n";
    out << "]\n";
  }
  return 0;
}
