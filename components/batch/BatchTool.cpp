#include "batch/BatchTool.h"

#include "batch/BatchPlan.h"
#include "batch/LocalEngine.h"
#include "batch/cluster/SlurmRequest.h"
#include "framework/Registry.h"

#include <algorithm>
#include <stdexcept>

namespace kneesim::batch {

const Choices<Combination>& combinationChoices() {
  static const Choices<Combination> c{{{Combination::Grid, "grid", {"cartesian"}}, {Combination::Zip, "zip", {"zipped"}}}};
  return c;
}

void BatchTool::validate(DiagnosticList& out) const {
  if (sampleCount() < 0) out.error(locationOf(sampleCount), describe() + ": sample_count " + sampleCount.text() + " is negative", "give 0 (no distributions) or more");
  if (seed() < 0) out.error(locationOf(seed), describe() + ": seed " + seed.text() + " is negative", "give a seed >= 0");
  if (workers() < 0) out.error(locationOf(workers), describe() + ": workers " + workers.text() + " is negative", "give 0 (the machine's cores) or more");
  // The Slurm resources, checked as sbatch would check them (before any case starts, also without --slurm).
  cluster::checkSlurmResources(slurmResources(), out);
  // Column names: unique, and not the fixed columns.
  std::vector<std::string> names{"case", "status", "error"};
  auto unique = [&](const Component& c, const char* what) {
    if (c.name().empty()) out.error(c.location(), std::string("a ") + what + " needs a name (its column in summary.csv)", "add name=\"...\"");
    else if (std::find(names.begin(), names.end(), c.name()) != names.end())
      out.error(c.location(), std::string("the ") + what + " name '" + c.name() + "' is taken (by another column or case/status/error)", "rename it");
    names.push_back(c.name());
  };
  for (const auto& v : variations) unique(*v, "variation");
  for (const auto& m : metrics) unique(*m, "metric");
}

cluster::SlurmResources BatchTool::slurmResources() const {
  cluster::SlurmResources r;
  r.partition = slurmPartition();
  r.time = slurmTime();
  r.cpusPerTask = slurmCpusPerTask();
  r.memory = slurmMemory();
  r.extraOptions = slurmOptions();
  r.partitionFrom = locationOf(slurmPartition);
  r.timeFrom = locationOf(slurmTime);
  r.cpusPerTaskFrom = locationOf(slurmCpusPerTask);
  r.memoryFrom = locationOf(slurmMemory);
  r.extraOptionsFrom = locationOf(slurmOptions);
  return r;
}

void BatchTool::run(Registry& registry, PluginLoader& plugins, const ToolOptions& options) {
  // `kneesim run BATCH.xml`: every case not finished before, on this machine's cores, then the summary.
  if (!location().known() || location().file.empty() || location().file[0] == '<')
    throw InputError("a BatchTool runs from its setup file (its cases refer to it): write it to BATCH.xml and run kneesim run BATCH.xml");
  const BatchPlan plan = readBatchPlan(location().file, registry, plugins, options);
  LocalRunOptions local;
  local.say = [&options](const std::string& line) { options.say(line); };
  const LocalRunReport report = runLocal(plan, local);
  const std::string summary = gatherSummary(plan);
  options.say("summary: " + summary);
  // One failed case never stops the batch, but the run must not look like a success to a script.
  if (report.failed > 0)
    throw std::runtime_error(std::to_string(report.failed) + " of " + std::to_string(plan.caseCount()) + " cases failed; " + summary +
                             " lists each error (kneesim batch " + location().file + " --retry-failed reruns them)");
}

void registerBatchTypes(Registry& registry) {
  registry.add<BatchTool>("Batch study: a base setup run over varied properties (sweeps, Monte Carlo), resumable, with summary.csv and a report");
  registry.add<Variation>("A varied property of a batch: values, a range or a distribution");
  registry.add<Metric>("A number collected from every case of a batch");
}

}  // namespace kneesim::batch
