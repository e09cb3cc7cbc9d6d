#pragma once
// A batch study read once into a plan that any engine runs (the local workers of LocalEngine.h, the
// Slurm array and MPI ranks of batch/cluster/): the plan knows every case's varied values, its folder and
// the command line that runs it alone; a case runs anywhere (in this process or in `kneesim batch SETUP
// --case K`), and gatherSummary() builds summary.csv and the report from the case folders alone, so
// cases can run on other machines and be gathered at the end.
//
// Layout of a batch's results directory (the contract scripts rely on):
//   RESULTS/summary.csv           one row per case: case, status (done|failed), one column per varied
//                                 parameter, one per metric, error (the first line of a failed case's error)
//   RESULTS/report.html (+ SVGs)  curves of every case overlaid per metric, metric-versus-parameter plots
//   RESULTS/cases/case_0007/      one finished case: setup.xml (and model.osim when the model is varied)
//                                 with the case's values, so `kneesim run cases/case_0007/setup.xml`
//                                 reproduces it alone (a sequence: setup.xml, then setup_2.xml, setup_3.xml,
//                                 ... in order); results/ (the outputs of every setup); log.txt;
//                                 status.txt ("done" or "failed", then the error); metrics.csv
//   RESULTS/cases/.case_0007.partial/  a case being run: renamed to case_0007 only when status.txt is
//                                 written, so a case folder without the dot is always complete.
#include "batch/cluster/SlurmRequest.h"
#include "tools/Tool.h"

#include <memory>
#include <string>
#include <vector>

namespace kneesim::batch {

namespace detail { struct PlanData; }

struct BatchPlan {
  std::string setupFile;         // the batch setup, absolute
  std::string resultsDirectory;  // absolute; summary.csv, report.html and cases/ live here
  std::vector<std::string> parameters;      // one column per varied parameter
  std::vector<std::vector<double>> values;  // values[k][p]: case k's value of parameters[p] (SI, as written)
  std::vector<std::string> metrics;         // one column per collected metric
  int workers = 0;                          // local worker processes from the setup; 0 = the machine's cores
  cluster::SlurmResources resources;  // per case, from the setup's slurm_* (flags may override)
  // kneesim options every case process repeats: the command line's --skip-type, --integrator and --broadphase
  // (from the ToolOptions the plan was read with) and --quiet.
  std::vector<std::string> caseOptions;
  std::shared_ptr<const detail::PlanData> data;  // what runCase needs (the base documents, the variations)

  int caseCount() const { return static_cast<int>(values.size()); }
  std::string caseName(int k) const;    // "case_0007" (4 digits at least, more for larger batches)
  std::string caseFolder(int k) const;  // RESULTS/cases/case_0007 (absolute)
  // The argv that runs case k alone: {kneesimExecutable, "batch", setupFile, "--case", "7", "--results-dir",
  // resultsDirectory, caseOptions...}.
  std::vector<std::string> caseCommand(int k, const std::string& kneesimExecutable) const;
};

// Reads a batch setup (<BatchTool>) and checks everything before any case runs: the base setup and its
// model read, every variation path names a property (else InputError with the nearest names), every
// case's values are of the property's type and pass its component's validation, distributions have
// non-negative spreads. Throws InputError.
BatchPlan readBatchPlan(const std::string& setupFile, Registry& registry, PluginLoader& plugins, const ToolOptions& options);

enum class CaseStatus { Done, Failed, NotRun };
struct CaseOutcome {
  CaseStatus status = CaseStatus::NotRun;
  std::string error;  // a failed case's error ("" otherwise)
};

// Runs case k in this process: writes its setups (and model) with the varied values into the case's
// .partial folder, runs them there in order, collects the metrics, writes status.txt and renames the
// folder into place. A failing case is returned as Failed (never thrown); throws only when the batch's
// own folders cannot be written.
CaseOutcome runCase(const BatchPlan& plan, int k, Registry& registry, PluginLoader& plugins, const ToolOptions& options);

// Runs case k in a child process (caseCommand), its output in the case's log.txt, and waits. A child that
// dies without finishing its folder (a crash, a signal, SIGKILL) leaves a Failed case naming the reason.
CaseOutcome runCaseProcess(const BatchPlan& plan, int k, const std::string& kneesimExecutable);

// The finished case k from its folder (NotRun if it has none).
CaseOutcome readCaseOutcome(const BatchPlan& plan, int k);
// Removes case k's folder (done or failed) and any partial folder, so that it runs again.
void clearCase(const BatchPlan& plan, int k);

// Writes RESULTS/summary.csv and RESULTS/report.html from the case folders alone (cases not run are
// rows with status failed and the error "not run"). Returns the summary's path.
std::string gatherSummary(const BatchPlan& plan);

// This executable's path (/proc/self/exe), for caseCommand.
std::string currentExecutable();

}  // namespace kneesim::batch
