// One case in this process: its documents written with the case's values, its setups run on them in order, the
// metrics collected, and the folder renamed into place.
#include "batch/CaseFolders.h"
#include "batch/PlanData.h"
#include "framework/XmlComponentWriter.h"
#include "io/FileErrors.h"
#include "io/WholeFile.h"

#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace kneesim::batch {

namespace fs = std::filesystem;

namespace detail {

std::string partialFolder(const BatchPlan& plan, int k) {
  return (fs::path(plan.resultsDirectory) / "cases" / ("." + plan.caseName(k) + ".partial")).string();
}

void finishCase(const BatchPlan& plan, int k, const CaseOutcome& outcome) {
  const fs::path partial = partialFolder(plan, k), final = plan.caseFolder(k);
  io::writeWholeFile((partial / "status.txt").string(), (outcome.status == CaseStatus::Done ? "done\n" : "failed\n") + outcome.error +
                                                            (outcome.error.empty() || outcome.error.back() == '\n' ? "" : "\n"));
  std::error_code ec;
  fs::remove_all(final, ec);
  fs::rename(partial, final, ec);  // atomic within one file system: the case folder appears whole or not at all
  if (ec) throw io::FileAccessError(final.string(), "the finished case folder cannot be put in place (" + ec.message() + "); is the results folder writable?");
}

std::string tailOfFile(const std::string& path, int lines) {
  std::ifstream in(path);
  std::deque<std::string> last;
  std::string line;
  while (std::getline(in, line)) {
    last.push_back(line);
    if (static_cast<int>(last.size()) > lines) last.pop_front();
  }
  std::string out;
  for (const auto& l : last) out += l + "\n";
  return out;
}

}  // namespace detail

namespace {

std::string number(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);  // bit for bit back
  return buffer;
}

}  // namespace

CaseOutcome runCase(const BatchPlan& plan, int k, Registry& registry, PluginLoader& plugins, const ToolOptions& options) {
  const detail::PlanData& data = *plan.data;
  const fs::path partial = detail::partialFolder(plan, k);
  // 1. The partial folder, emptied of an earlier attempt (a parent's log.txt of this attempt stays).
  io::createFolder(partial.string(), "case " + std::to_string(k) + " of the batch");
  for (const auto& entry : fs::directory_iterator(partial))
    if (entry.path().filename() != "log.txt") fs::remove_all(entry.path());

  // 2. The case's documents: its model (when varied) and setup, with its values, reproducible alone.
  detail::applyCase(data, plan.values[k], k);
  std::string header = "Case " + std::to_string(k) + " of batch " + plan.setupFile + ":";
  std::ostringstream parameters;
  parameters << "parameter,value\n";
  for (std::size_t p = 0; p < plan.parameters.size(); ++p) {
    header += " " + plan.parameters[p] + " = " + number(plan.values[k][p]);
    parameters << plan.parameters[p] << "," << number(plan.values[k][p]) << "\n";
  }
  if (data.modelVaried)
    XmlComponentWriter({data.model.documentVersion, header}).writeFile((partial / "model.osim").string(), *data.model.root);
  for (const detail::Step& step : data.steps)
    XmlComponentWriter({step.setup.documentVersion, header}).writeFile((partial / step.caseFile).string(), *step.setup.root);
  io::writeWholeFile((partial / "parameters.csv").string(), parameters.str());

  // 3. The tool, then the metrics; any failure is the case's, never the batch's.
  CaseOutcome outcome{CaseStatus::Done, ""};
  try {
    ToolOptions caseOptions = options;
    caseOptions.resultsDirectoryOverride.clear();  // the case's results go into its own folder
    for (std::size_t i = 0; i < data.steps.size(); ++i) {
      const detail::Step& step = data.steps[i];
      try {
        runToolSetup((partial / step.caseFile).string(), registry, plugins, caseOptions);
      } catch (const std::exception& e) {
        if (data.steps.size() == 1) throw;
        // Which setup of the sequence failed (the later ones did not run).
        throw std::runtime_error("setup " + std::to_string(i + 1) + " of " + std::to_string(data.steps.size()) + " (" + step.caseFile + ", <" +
                                 step.setup.root->sourceTag() + ">) failed: " + e.what());
      }
    }
    std::ostringstream metrics;
    metrics << "metric,value\n";
    for (const auto& m : data.tool->metrics) metrics << m->name() << "," << number(evaluateMetric(*m, (partial / "results").string())) << "\n";
    io::writeWholeFile((partial / "metrics.csv").string(), metrics.str());
  } catch (const std::exception& e) {
    outcome = {CaseStatus::Failed, e.what()};
  }
  // 4. Complete: status.txt, then the rename.
  detail::finishCase(plan, k, outcome);
  return outcome;
}

CaseOutcome readCaseOutcome(const BatchPlan& plan, int k) {
  const fs::path status = fs::path(plan.caseFolder(k)) / "status.txt";
  std::ifstream in(status);
  std::string first;
  if (!in || !std::getline(in, first)) return {CaseStatus::NotRun, ""};
  std::ostringstream rest;
  rest << in.rdbuf();
  return {first == "done" ? CaseStatus::Done : CaseStatus::Failed, rest.str()};
}

void clearCase(const BatchPlan& plan, int k) {
  std::error_code ec;
  fs::remove_all(plan.caseFolder(k), ec);
  fs::remove_all(detail::partialFolder(plan, k), ec);
}

}  // namespace kneesim::batch
