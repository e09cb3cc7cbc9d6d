// Inverse kinematics speed: frames solved per second by the InverseKinematicsTool (the Assembler's solves,
// the marker errors and the rows written), for
//   - gait2354 subject01 walk1 with OpenSim's setup (subject01_Setup_IK.xml), over the whole .trc and over the
//     setup's time_range,
//   - with --all, lenhart2015 overground_17 and DM og1 (examples/*_ik), whole trials.
// Each case runs three times; the table gives the fastest run by wall time and by the process's CPU time (the figure to
// trust on a shared machine). Model loading is not counted. Writes into a temporary folder.
#include "framework/PluginLoader.h"
#include "../support/BenchModelRegistry.h"
#include "framework/XmlComponentReader.h"
#include "model/ModelTypes.h"
#include "tools/ForwardTool.h"
#include "tools/InverseKinematicsTool.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

using namespace kneesim;

namespace {

struct Case {
  std::string name, setup;
  bool wholeTrial;
};

}  // namespace

int main(int argc, char** argv) {
  bool all = false;
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--all") all = true;
  // The models load whole, muscles included (GeometryPath comes with the ligaments plugin).
  bench::ModelRegistry loaded({"opensim_basics", "ligaments", "muscles"});
  Registry& registry = loaded.registry;
  PluginLoader& plugins = loaded.plugins;
  const std::string data = KNEESIM_SHARED_DATA, source = KNEESIM_SOURCE_DIR;

  std::vector<Case> cases{{"gait2354 subject01 walk1, whole .trc", data + "/gait2354/pipeline/subject01_Setup_IK.xml", true},
                          {"gait2354 subject01 walk1, setup's 0.4-1.6 s", data + "/gait2354/pipeline/subject01_Setup_IK.xml", false}};
  if (all) {
    cases.push_back({"lenhart2015 overground_17, whole trial", source + "/examples/lenhart2015_ik/overground_17_Setup_IK.xml", true});
    cases.push_back({"DM og1, whole trial", source + "/examples/dm_ik/DM_og1_Setup_IK.xml", true});
  }
  const std::string dir = (std::filesystem::temp_directory_path() / "kneesim_ik_bench").string();
  ToolOptions options;
  options.quiet = true;
  options.resultsDirectoryOverride = dir;
  // Forces play no part in IK and model loading is not timed: the ligaments and contact are left out.
  options.extraSkipTypes = {"Blankevoort1991Ligament", "Smith2018ArticularContactForce", "Smith2018ContactMesh"};

  std::printf("%-44s %7s %10s %13s %13s %9s\n", "case", "frames", "trial [s]", "frames/s wall", "frames/s CPU",
              "RMS mm");
  for (const Case& c : cases) {
    double bestWall = 0, bestCpu = 0, trial = 0, rms = 0;
    long frames = 0;
    for (int pass = 0; pass < 3; ++pass) {
      ReadResult read = XmlComponentReader(registry).readFile(c.setup, "InverseKinematicsTool");
      if (read.diagnostics.hasErrors()) {
        std::fprintf(stderr, "%s: setup has errors\n", c.setup.c_str());
        return 1;
      }
      auto& tool = static_cast<InverseKinematicsTool&>(*read.root);
      if (c.wholeTrial) tool.timeRange.set({});
      const InverseKinematicsResult r = tool.solve(registry, plugins, options);
      bestWall = std::max(bestWall, r.frames / r.solveSeconds);
      bestCpu = std::max(bestCpu, r.frames / std::max(r.solveCpuSeconds, 1e-9));
      frames = r.frames;
      trial = r.lastTime - r.firstTime;
      rms = 1000 * r.meanRms;
    }
    std::printf("%-44s %7ld %10.3f %13.1f %13.1f %9.3f\n", c.name.c_str(), frames, trial,
                bestWall, bestCpu, rms);
    std::fflush(stdout);
  }
  std::filesystem::remove_all(dir);
  return 0;
}
