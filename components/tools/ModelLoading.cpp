#include "tools/ModelLoading.h"

#include <map>

namespace kneesim {

LoadedModel loadModel(const std::string& path, const Registry& registry, const ModelLoadOptions& options) {
  XmlComponentReader reader(registry, ReadOptions{options.skipTypes});
  ReadResult read = reader.readFile(path, "Model");
  LoadedModel out;
  out.diagnostics = read.diagnostics;
  out.skipped = read.skipped;
  if (read.root) out.model.reset(static_cast<Model*>(read.root.release()));
  if (!options.lenient && (out.diagnostics.hasErrors() || !out.model)) {
    const std::size_t n = out.diagnostics.count(Severity::Error);
    throw InputError("model " + path + " has " + std::to_string(n) + " error(s):", out.diagnostics);
  }
  return out;
}

std::string describeSkipped(const std::vector<SkippedComponent>& skipped) {
  std::map<std::string, int> counts;
  for (const auto& s : skipped) ++counts[s.tag];
  std::string text = "skipped as asked:";
  for (const auto& [tag, n] : counts) text += " " + std::to_string(n) + " " + tag + ",";
  text.back() = '.';
  return text;
}

namespace {

ForceSet& forceSetOf(Model& model) {
  if (!model.forceSet) model.forceSet.set(std::make_unique<ForceSet>());
  return *model.forceSet.get();
}

void revalidate(Model& model, const std::string& what) {
  DiagnosticList problems;
  connectSockets(model, problems);
  validateTree(model, problems);
  loadTreeData(model, problems);
  if (problems.hasErrors()) throw InputError("after adding " + what + ", the model has errors:", problems);
}

}  // namespace

void addForceSetFiles(Model& model, const std::vector<std::string>& files, bool replace, const Registry& registry,
                      const std::function<std::string(const std::string&)>& resolve) {
  if (files.empty()) return;
  ForceSet& target = forceSetOf(model);
  if (replace) (void)target.objects.release();
  XmlComponentReader reader(registry);
  for (const auto& f : files) {
    ReadResult read = reader.readFile(resolve(f), "ForceSet");
    if (read.diagnostics.hasErrors()) throw InputError("force set file " + resolve(f) + " has errors:", read.diagnostics);
    for (auto& force : static_cast<ForceSet&>(*read.root).objects.release()) target.objects.add(std::move(force));
  }
  revalidate(model, "the force set files");
}

void addExternalLoads(Model& model, const std::string& file, const Registry& registry) {
  XmlComponentReader reader(registry);
  ReadResult read = reader.readFile(file, "ExternalLoads");
  if (read.diagnostics.hasErrors()) throw InputError("external loads file " + file + " has errors:", read.diagnostics);
  auto* loads = dynamic_cast<ModelComponent*>(read.root.get());
  loads->loadExternalData();
  if (!model.componentSet) model.componentSet.set(std::make_unique<ModelComponentSet>());
  model.componentSet.get()->objects.adopt(std::move(read.root));
  revalidate(model, "the external loads of " + file);
}

}  // namespace kneesim
