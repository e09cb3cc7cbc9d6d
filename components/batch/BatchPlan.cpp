// Reading a batch setup into its plan: the trees, the parameters and every case's values, all checked
// before any case runs.
#include "batch/BatchPlan.h"

#include "batch/CaseOutputs.h"
#include "batch/PlanData.h"
#include "batch/PropertyPath.h"
#include "framework/InputFiles.h"
#include "framework/PluginLoader.h"
#include "tools/ForwardTool.h"
#include "tools/ModelTool.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <sstream>

namespace kneesim::batch {

namespace fs = std::filesystem;
using detail::Parameter;
using detail::PlanData;
using detail::Step;
using detail::Target;

std::string BatchPlan::caseName(int k) const {
  const int digits = std::max(4, static_cast<int>(std::to_string(std::max(0, caseCount() - 1)).size()));
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "case_%0*d", digits, k);
  return buffer;
}

std::string BatchPlan::caseFolder(int k) const { return (fs::path(resultsDirectory) / "cases" / caseName(k)).string(); }

std::vector<std::string> BatchPlan::caseCommand(int k, const std::string& kneesimExecutable) const {
  std::vector<std::string> argv{kneesimExecutable, "batch", setupFile, "--case", std::to_string(k), "--results-dir", resultsDirectory};
  argv.insert(argv.end(), caseOptions.begin(), caseOptions.end());
  return argv;
}

std::string currentExecutable() {
  char buffer[4096];
  const ssize_t n = readlink("/proc/self/exe", buffer, sizeof buffer - 1);
  if (n <= 0) return "kneesim";
  buffer[n] = '\0';
  return buffer;
}

namespace detail {

namespace {
std::string valueText(const Target& t, double value, int caseIndex, const std::string& parameter) {
  if (!std::isfinite(value))
    throw InputError("case " + std::to_string(caseIndex) + ": " + parameter + " = " + std::to_string(value) + " for " + t.where + " is not a finite number");
  if (t.integer) {
    if (value != std::round(value))
      throw InputError("case " + std::to_string(caseIndex) + ": " + t.where + " is an integer property; " + parameter + " gives it " +
                       property_text::format(value) + " (use whole numbers, or relative factors that give them)");
    return std::to_string(static_cast<long long>(value));
  }
  return property_text::format(value);
}
}  // namespace

void applyCase(const PlanData& data, const std::vector<double>& values, int caseIndex) {
  for (std::size_t p = 0; p < data.parameters.size(); ++p) {
    const Parameter& param = data.parameters[p];
    const Variation& v = *param.variation;
    for (const Target& t : param.targets) {
      const double change = values[p] * t.factor;
      const double value = v.relative() ? change * t.base : v.additive() ? t.base + change : change;
      std::string text = valueText(t, value, caseIndex, param.name), problem;
      if (t.element >= 0) text = withElement(*t.property, t.element, value, problem);
      if (problem.empty()) problem = t.property->parseText(text);
      if (!problem.empty())
        throw InputError(v.location().str() + ": case " + std::to_string(caseIndex) + ": " + t.where + ": " + problem + " (it must be " +
                         t.property->typeDescription() + ")");
      t.property->markSet(v.locationOf(*t.property));
    }
  }
}

}  // namespace detail

BatchPlan readBatchPlan(const std::string& setupFile, Registry& registry, PluginLoader& plugins, const ToolOptions& options) {
  auto data = std::make_shared<PlanData>();
  BatchPlan plan;
  plan.setupFile = fs::absolute(setupFile).lexically_normal().string();

  // 1. The batch setup.
  data->batch = XmlComponentReader(registry).readFile(plan.setupFile, "BatchTool");
  if (data->batch.diagnostics.hasErrors()) throw InputError("batch setup " + setupFile + " has errors:", data->batch.diagnostics);
  data->tool = dynamic_cast<const BatchTool*>(data->batch.root.get());
  const BatchTool& tool = *data->tool;
  for (const auto& d : data->batch.diagnostics.all())
    if (d.severity == Severity::Warning) options.say(d.format());
  plan.resultsDirectory = fs::absolute(options.resultsDirectoryOverride.empty() ? tool.resolve(tool.resultsDirectory()) : options.resultsDirectoryOverride)
                              .lexically_normal()
                              .string();
  plan.workers = tool.workers();
  plan.resources = tool.slurmResources();
  for (const auto& t : options.extraSkipTypes) plan.caseOptions.insert(plan.caseOptions.end(), {"--skip-type", t});
  if (options.integrator) plan.caseOptions.insert(plan.caseOptions.end(), {"--integrator", integratorChoices().name(*options.integrator)});
  if (options.build.broadphase) {
    const geometry::ContactBackend b = *options.build.broadphase;
    plan.caseOptions.insert(plan.caseOptions.end(), {"--broadphase", b == geometry::ContactBackend::Cpu ? "cpu" : b == geometry::ContactBackend::Gpu ? "gpu" : "auto"});
  }
  if (options.quiet) plan.caseOptions.push_back("--quiet");
  for (const auto& p : options.plugins) plan.caseOptions.insert(plan.caseOptions.end(), {"--plugin", p});
  if (options.noDefaultPlugins) plan.caseOptions.push_back("--no-default-plugins");
  const fs::path caseFolder = fs::path(plan.resultsDirectory) / "cases" / "case_0000";  // every case folder is at this depth

  // 2. The case's setups (the base setup, then the next ones), their plugins, and the base setup's model.
  auto readStep = [&](const std::string& given, const SourceLocation& from, const char* property) {
    const std::string file = tool.resolve(given);
    if (!fs::exists(file))
      throw InputError(from.str() + ": " + property + " '" + given + "' not found (looked for " + file +
                       "); give the path of a tool setup relative to the batch setup");
    Step step{XmlComponentReader(registry).readFile(file, ""), data->steps.empty() ? "setup.xml" : "setup_" + std::to_string(data->steps.size() + 1) + ".xml"};
    if (step.setup.diagnostics.hasErrors()) throw InputError("setup " + file + " has errors:", step.setup.diagnostics);
    auto* stepTool = dynamic_cast<Tool*>(step.setup.root.get());
    if (!stepTool || dynamic_cast<BatchTool*>(stepTool))
      throw InputError(from.str() + ": " + property + " " + file + " holds <" + step.setup.root->sourceTag() +
                       ">, not a tool setup a case can run (a batch of batches is not supported)");
    if (auto* m = dynamic_cast<ModelTool*>(stepTool))
      for (const auto& p : m->plugins()) plugins.load(m->resolve(p));
    data->steps.push_back(std::move(step));
  };
  readStep(tool.baseSetupFile(), tool.baseSetupFile.location(), "base_setup_file");
  for (const std::string& next : tool.nextSetupFiles()) readStep(next, tool.nextSetupFiles.location(), "next_setup_files entry");
  auto toolOf = [&](std::size_t i) { return dynamic_cast<Tool*>(data->steps[i].setup.root.get()); };
  auto* baseTool = toolOf(0);
  auto* modelTool = dynamic_cast<ModelTool*>(baseTool);
  std::string modelFile;
  if (modelTool) modelFile = modelTool->resolve(modelTool->modelFile());
  for (const auto& vp : tool.variations)
    for (const std::string& spec : vp->properties())
      if (spec.rfind("model:", 0) == 0) data->modelVaried = true;
  if (data->modelVaried) {
    if (!modelTool)
      throw InputError(tool.location().str() + ": a variation names a model: property, but <" + baseTool->sourceTag() + "> has no model_file");
    ReadOptions read;
    read.skipTypes.insert(modelTool->skipTypes().begin(), modelTool->skipTypes().end());
    read.skipTypes.insert(options.extraSkipTypes.begin(), options.extraSkipTypes.end());
    data->model = XmlComponentReader(registry, read).readFile(modelFile, "Model");
    if (data->model.diagnostics.hasErrors()) throw InputError("model " + modelFile + " of the base setup has errors:", data->model.diagnostics);
  }

  // 3. The parameters: each variation's properties, with their base values.
  int drawIndex = 0;
  for (const auto& vp : tool.variations) {
    const Variation& v = *vp;
    std::vector<Target> targets;
    for (std::size_t entry = 0; entry < v.properties().size(); ++entry) {
      const std::string& spec = v.properties()[entry];
      const std::string where = v.properties.location().str() + ": " + v.describe();
      const std::string prefix = spec.substr(0, spec.find(':'));
      const bool inModel = prefix == "model";
      const std::size_t step = detail::setupIndex(prefix);
      if (!inModel && (spec.find(':') == std::string::npos || step == 0 || step > data->steps.size()))
        throw InputError(where + ": '" + spec + "' must begin with model: (a property of the base setup's model), setup: (of the base setup)" +
                         (data->steps.size() > 1 ? " or setup2: to setup" + std::to_string(data->steps.size()) + ": (of the next setups)" : std::string()));
      Component& root = inModel ? *data->model.root : *data->steps[step - 1].setup.root;
      for (const detail::PropertyRef& ref : detail::findProperties(root, spec, where)) {
        ValuePropertyBase* property = ref.property;
        const std::string type = ref.element >= 0 ? "number" : property->typeDescription();
        const std::string at = prefix + ":" + (ref.component->path() == "/" ? std::string("/") : ref.component->path() + "/") + property->name() +
                               (ref.element >= 0 ? "[" + std::to_string(ref.element) + "]" : std::string());
        if (v.isFixed()) {  // one text for every case: put in now, checked by the property's own parser
          std::string problem, text = v.fixed();
          if (ref.element >= 0) {  // the number put into the element, the others kept
            double number = 0;
            problem = property_text::parse(v.fixed(), number);
            if (problem.empty()) text = detail::withElement(*property, ref.element, number, problem);
          }
          if (problem.empty()) problem = property->parseText(text);
          if (!problem.empty())
            throw InputError(v.fixed.location().str() + ": " + v.describe() + ": <fixed> " + v.fixed() + " for " + at + ": " + problem + " (it must be " + type + ")");
          property->markSet(v.locationOf(*property));
          continue;
        }
        if (type != "number" && type != "integer")
          throw InputError(where + ": " + at + " is a property of type " + type + "; a variation sets numbers" +
                           (type == "3 numbers" || type == "list of numbers" ? " (one element of it: " + property->name() + "[0])" : std::string()));
        Target t{inModel, ref.component, property, ref.element, 0, v.factors().empty() ? 1.0 : v.factors()[entry], type == "integer", at};
        if (ref.element >= 0) t.base = detail::elementValue(*property, ref.element);
        else property_text::parse(property->text(), t.base);
        targets.push_back(t);
      }
    }
    if (v.isFixed()) continue;
    if (v.sampled()) {
      for (Target& t : targets) {
        const std::string name = targets.size() == 1 ? v.name()
                                 : v.name() + "." + t.component->name() +
                                       (t.element >= 0 ? "." + t.property->name() + "[" + std::to_string(t.element) + "]" : std::string());
        for (const Parameter& q : data->parameters)
          if (q.name == name) throw InputError(v.location().str() + ": two varied properties share the column " + name + "; give the variations other names");
        data->parameters.push_back({name, &v, {t}, drawIndex++});
      }
    } else {
      data->parameters.push_back({v.name(), &v, targets, 0});
    }
  }
  for (const Parameter& p : data->parameters) plan.parameters.push_back(p.name);
  for (const auto& m : tool.metrics) plan.metrics.push_back(m->name());

  // 4. The cases: the lists combined (grid or zip), times the samples of the distributions.
  std::vector<std::size_t> listed;  // parameters of list/range variations
  for (std::size_t p = 0; p < data->parameters.size(); ++p)
    if (!data->parameters[p].variation->sampled()) listed.push_back(p);
  std::vector<std::vector<double>> combos{{}};
  if (tool.combination() == Combination::Zip && !listed.empty()) {
    const std::size_t n = data->parameters[listed[0]].variation->listedValues().size();
    for (std::size_t p : listed)
      if (data->parameters[p].variation->listedValues().size() != n)
        throw InputError(data->parameters[p].variation->location().str() + ": combination zip needs lists of one length; " + data->parameters[listed[0]].name +
                         " has " + std::to_string(n) + " values, " + data->parameters[p].name + " " +
                         std::to_string(data->parameters[p].variation->listedValues().size()));
    combos.assign(n, {});
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t p : listed) combos[i].push_back(data->parameters[p].variation->listedValues()[i]);
  } else {
    for (std::size_t p : listed) {  // the first variation varies slowest
      std::vector<std::vector<double>> next;
      for (const auto& c : combos)
        for (double v : data->parameters[p].variation->listedValues()) {
          next.push_back(c);
          next.back().push_back(v);
        }
      combos = std::move(next);
    }
  }
  const bool sampled = listed.size() < data->parameters.size();
  if (sampled && tool.sampleCount() < 1)
    throw InputError(tool.sampleCount.location().str() + ": " + tool.describe() + " has distributions but sample_count " + std::to_string(tool.sampleCount()) +
                     "; give <sample_count> >= 1 (the cases drawn per combination of the lists)");
  const int samples = sampled ? tool.sampleCount() : 1;
  for (const auto& combo : combos)
    for (int s = 0; s < samples; ++s) {
      const int k = static_cast<int>(plan.values.size());
      std::vector<double> row(data->parameters.size());
      std::size_t next = 0;
      for (std::size_t p = 0; p < data->parameters.size(); ++p) {
        const Parameter& param = data->parameters[p];
        row[p] = param.variation->sampled() ? drawSample(*param.variation, static_cast<unsigned long long>(tool.seed()), param.drawIndex, k) : combo[next++];
      }
      plan.values.push_back(std::move(row));
    }

  // 5. The trees as the case folders see them: inputs found from cases/case_K, the setups' outputs in the case folder.
  if (data->modelVaried) {
    auto* model = dynamic_cast<Model*>(data->model.root.get());
    rebaseInputFiles(*data->model.root, [model](const std::string& f) { return model->findModelFile(f); }, caseFolder);
  }
  std::vector<fs::path> outputFolders;  // the setups' own results folders: what lies there is the case's own
  for (std::size_t i = 0; i < data->steps.size(); ++i) {
    const fs::path folder = detail::resultsFolderOf(*toolOf(i));
    if (!folder.empty() && !detail::isInside(fs::weakly_canonical(fs::absolute(toolOf(i)->resolve("."))), folder, true)) outputFolders.push_back(folder);
  }
  for (std::size_t i = 0; i < data->steps.size(); ++i) {
    Tool* stepTool = toolOf(i);
    auto* m = dynamic_cast<ModelTool*>(stepTool);
    const bool caseModel = m && data->modelVaried && fs::weakly_canonical(fs::absolute(m->resolve(m->modelFile()))) == fs::weakly_canonical(fs::absolute(modelFile));
    detail::pointOutputsIntoCase(*stepTool, outputFolders, caseFolder);
    if (m) {
      if (data->modelVaried) {
        if (caseModel) m->modelFile.set("model.osim");
        else
          options.say("note: " + data->steps[i].caseFile + " (" + m->location().str() + ") reads the model " + m->modelFile() +
                      ", not the base setup's; the model: variations do not change it");
      }
      m->resultsDirectory.set("results");
    } else if (auto* results = dynamic_cast<ValuePropertyBase*>(stepTool->findProperty("results_directory"))) {
      results->parseText("results");
      results->markSet(results->location());
    }
  }

  // 6. Every case's values taken by its properties and passing its components' checks, before any case runs.
  for (int k = 0; k < plan.caseCount(); ++k) {
    detail::applyCase(*data, plan.values[k], k);
    DiagnosticList problems;
    if (data->modelVaried) validateTree(*data->model.root, problems);
    for (const Step& step : data->steps) validateTree(*step.setup.root, problems);
    if (problems.hasErrors()) {
      std::string values;
      for (std::size_t p = 0; p < plan.parameters.size(); ++p) values += (p ? ", " : "") + plan.parameters[p] + " = " + property_text::format(plan.values[k][p]);
      throw InputError("case " + std::to_string(k) + " of " + setupFile + " (" + values + ") gives values out of range:", problems);
    }
  }
  plan.data = data;
  return plan;
}

}  // namespace kneesim::batch
