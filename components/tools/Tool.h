#pragma once
// A tool is a setup-file root (<ForwardTool>, <JointMechanicsTool>, ...) that runs itself.
// `kneesim run SETUP.xml` reads the setup with the registry, so plugins can add tools. A tool is a
// plain Component: it is no part of a model's multibody system (ModelTool.h: tools that load a model).
#include "framework/Component.h"
#include "model/ModelBuildOptions.h"
#include "simulation/IntegratorKind.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace kneesim {

class Registry;
class PluginLoader;

// The command line's choices for one tool run (kneesim run and kneesim tool alike).
struct ToolOptions {
  std::vector<std::string> extraSkipTypes;              // --skip-type, added to the setup's skip_types
  std::optional<simulation::IntegratorKind> integrator;  // --integrator, overrides the setup's <integrator>
  std::string resultsDirectoryOverride;                  // --results-dir, overrides the setup's results_directory
  ModelBuildOptions build;                  // from the command line (--broadphase), for every model the tool builds
  // --plugin PATH and --no-default-plugins: the processes a tool starts (a batch's cases) load what this one did.
  std::vector<std::string> plugins;
  bool noDefaultPlugins = false;
  bool quiet = false;
  // Wall time after which an explicit integrator still taking tiny steps prints the stiff-model hint once
  // (3 s: long enough that a short run is never bothered, short enough to save a user minutes).
  double stiffHintAfterSeconds = 3;
  std::function<void(const std::string&)> log;  // progress and messages; stdout if empty
  void say(const std::string& message) const;
};

class Tool : public Component {
 public:
  static constexpr const char* ClassTypeName = "Tool";
  // Runs the tool read from its setup file. Throws InputError for bad input.
  virtual void run(Registry& registry, PluginLoader& plugins, const ToolOptions& options) = 0;
  // Path relative to the setup file's folder.
  std::string resolve(const std::string& relative) const;
};

// Reads any tool setup file (one parse: its root element names the tool), says its warnings and runs it.
void runToolSetup(const std::string& setupFile, Registry& registry, PluginLoader& plugins, const ToolOptions& options);

}  // namespace kneesim
