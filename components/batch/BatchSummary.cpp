#include "batch/BatchSummary.h"

#include "batch/Metric.h"
#include "batch/PlanData.h"
#include "io/WholeFile.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace kneesim::batch {

namespace fs = std::filesystem;

std::vector<CaseRow> readCaseRows(const BatchPlan& plan) {
  std::vector<CaseRow> rows;
  for (int k = 0; k < plan.caseCount(); ++k) {
    CaseRow row{k, readCaseOutcome(plan, k), std::vector<double>(plan.metrics.size(), std::nan(""))};
    if (row.outcome.status == CaseStatus::NotRun) row.outcome = {CaseStatus::Failed, "not run"};
    if (row.outcome.status == CaseStatus::Done) {
      std::ifstream in(fs::path(plan.caseFolder(k)) / "metrics.csv");
      std::string line;
      std::getline(in, line);  // header
      std::vector<bool> recorded(plan.metrics.size(), false);
      while (std::getline(in, line)) {
        const auto comma = line.rfind(',');
        if (comma == std::string::npos) continue;
        const std::string name = line.substr(0, comma);
        for (std::size_t m = 0; m < plan.metrics.size(); ++m) {
          if (plan.metrics[m] != name) continue;
          row.metrics[m] = std::strtod(line.c_str() + comma + 1, nullptr);
          recorded[m] = true;
        }
      }
      // A metric added to the setup after the case ran is measured now, from the case's results (a finished case's
      // outputs stay in its folder): a user adds a metric to a batch of long cases without rerunning them. Not
      // written back, so the case folder stays as it finished; a metric that cannot be measured is named, and left empty.
      const auto& metrics = plan.data->tool->metrics;
      for (std::size_t m = 0; m < plan.metrics.size() && m < metrics.size(); ++m) {
        if (recorded[m]) continue;
        try {
          row.metrics[m] = evaluateMetric(metrics[m], (fs::path(plan.caseFolder(k)) / "results").string());
        } catch (const std::exception& e) {
          std::cerr << "kneesim batch: case " << k << ": metric '" << plan.metrics[m] << "' (not measured when the case ran): " << e.what() << "\n";
        }
      }
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

namespace {

std::string number(double v) {
  if (!std::isfinite(v)) return "";
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.12g", v);
  return buffer;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

std::string summaryCsv(const BatchPlan& plan, const std::vector<CaseRow>& rows) {
  std::ostringstream o;
  o << "case,status";
  for (const auto& p : plan.parameters) o << "," << p;
  for (const auto& m : plan.metrics) o << "," << m;
  o << ",error\n";
  for (const CaseRow& r : rows) {
    o << r.index << "," << (r.outcome.status == CaseStatus::Done ? "done" : "failed");
    for (double v : plan.values[static_cast<std::size_t>(r.index)]) o << "," << number(v);
    for (double v : r.metrics) o << "," << number(v);
    o << "," << (r.outcome.status == CaseStatus::Done ? "" : quoted(r.outcome.error.substr(0, r.outcome.error.find('\n')))) << "\n";
  }
  return o.str();
}

std::string gatherSummary(const BatchPlan& plan) {
  const std::vector<CaseRow> rows = readCaseRows(plan);
  io::createFolder(plan.resultsDirectory, "the batch's summary and report");
  const std::string path = (fs::path(plan.resultsDirectory) / "summary.csv").string();
  io::writeWholeFile(path, summaryCsv(plan, rows));
  writeBatchReport(plan, rows);
  return path;
}

}  // namespace kneesim::batch
