#pragma once
// A tool is a setup-file root (<ForwardTool>, <JointMechanicsTool>, ...) that runs itself.
// `kneesim run SETUP.xml` reads the setup with the registry, so plugins can add tools.
#include "model/ModelBuildOptions.h"
#include "model/ModelComponent.h"

#include <functional>
#include <string>
#include <vector>

namespace kneesim {

class Registry;
class PluginLoader;

struct ToolOptions {
  std::vector<std::string> extraSkipTypes;  // from the command line
  std::string integratorOverride;           // from the command line
  std::string resultsDirectoryOverride;
  ModelBuildOptions build;                  // from the command line (--broadphase), for every model the tool builds
  bool quiet = false;
  std::function<void(const std::string&)> log;  // progress and messages; stdout if empty
  void say(const std::string& message) const;
};

class Tool : public ModelComponent {
 public:
  static constexpr const char* ClassTypeName = "Tool";
  // Runs the tool read from its setup file. Throws InputError for bad input.
  virtual void run(Registry& registry, PluginLoader& plugins, const ToolOptions& options) = 0;
  // Path relative to the setup file's folder.
  std::string resolve(const std::string& relative) const;
};

// Reads any tool setup file and runs it.
void runToolSetup(const std::string& setupFile, Registry& registry, PluginLoader& plugins, const ToolOptions& options);

}  // namespace kneesim
