#include "tools/ModelTool.h"

#include "framework/PluginLoader.h"
#include "tools/ModelLoading.h"
#include "tools/ResultsDirectory.h"

#include <filesystem>

namespace kneesim {

namespace fs = std::filesystem;

ModelTool::ModelTool(const char* defaultResultsDirectory)
    : resultsDirectory{this, "results_directory", defaultResultsDirectory, "", "Output folder, relative to the setup file"} {}

std::unique_ptr<Model> ModelTool::loadAndBuildModel(Registry& registry, PluginLoader& pluginLoader, const ToolOptions& options) const {
  for (const auto& p : plugins()) pluginLoader.load(resolve(p));
  ModelLoadOptions loadOptions;
  loadOptions.skipTypes.insert(skipTypes().begin(), skipTypes().end());
  loadOptions.skipTypes.insert(options.extraSkipTypes.begin(), options.extraSkipTypes.end());
  LoadedModel loaded = loadModel(resolve(modelFile()), registry, loadOptions);
  for (const auto& d : loaded.diagnostics.all())
    if (d.severity == Severity::Warning) options.say(d.format());
  if (!loaded.skipped.empty()) options.say(describeSkipped(loaded.skipped));
  addToModel(*loaded.model, registry, options);
  loaded.model->build(options.build);
  return std::move(loaded.model);
}

void ModelTool::addToModel(Model&, const Registry&, const ToolOptions&) const {}

std::string ModelTool::createResultsDirectory(const ToolOptions& options) const {
  const std::string dir = options.resultsDirectoryOverride.empty() ? resolve(resultsDirectory()) : options.resultsDirectoryOverride;
  kneesim::createResultsDirectory(dir);  // with an error naming the folder and the reason
  return dir;
}

std::string ModelTool::outputBase(const ToolOptions& options, const std::string& fallback) const {
  return (fs::path(createResultsDirectory(options)) / (name().empty() ? fallback : name())).string();
}

}  // namespace kneesim
