#pragma once
// A tool that works on one model: the forward, joint-mechanics and passive-mechanics tools, and the
// tools to come (IK, ID, CMC, batch). The properties every such tool has are declared here once, and
// one prelude loads the model the same way for all of them:
//   1. load the setup's plugins (relative to the setup file);
//   2. read the model with the setup's skip_types and the command line's --skip-type, saying its
//      warnings and what was skipped;
//   3. let the tool add what its setup brings (force sets, external loads, controls: addToModel);
//   4. build it with the command line's build options (--broadphase).
#include "model/Model.h"
#include "tools/Tool.h"

#include <memory>
#include <string>
#include <vector>

namespace kneesim {

class ModelTool : public Tool {
 public:
  static constexpr const char* ClassTypeName = "ModelTool";
  Property<std::string> modelFile{this, "model_file", Required{}, "", "Model (.osim), relative to the setup file"};
  Property<std::vector<std::string>> plugins{this, "plugins", std::vector<std::string>{}, "", "Plugin libraries to load, relative to the setup file"};
  Property<std::vector<std::string>> skipTypes{this, "skip_types", std::vector<std::string>{}, "", "Model types to leave out"};
  Property<std::string> resultsDirectory;  // default per tool (ModelTool's constructor)

 protected:
  explicit ModelTool(const char* defaultResultsDirectory);

  // The prelude above; throws InputError for a model or setup content that cannot be used.
  std::unique_ptr<Model> loadAndBuildModel(Registry& registry, PluginLoader& pluginLoader, const ToolOptions& options) const;
  // Step 3: what the setup adds to the model before it is built. Throws InputError.
  virtual void addToModel(Model& model, const Registry& registry, const ToolOptions& options) const;

  // The results folder, created: the command line's --results-dir, else results_directory relative to the setup.
  std::string createResultsDirectory(const ToolOptions& options) const;
  // The stem of every output file: results folder / the tool's name (or `fallback` when it has none).
  std::string outputBase(const ToolOptions& options, const std::string& fallback) const;
};

}  // namespace kneesim
