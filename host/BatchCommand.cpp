#include "BatchCommand.h"

#include "ToolCommand.h"
#include "batch/BatchPlan.h"
#include "batch/LocalEngine.h"
#include "batch/cluster/ClusterLaunch.h"
#include "batch/cluster/SlurmSubmit.h"

#include <filesystem>
#include <iostream>

namespace kneesim::host {

int runBatchCommand(HostSession& session, const CommandLine& cl) {
  if (cl.arguments.size() != 1) throw InputError("usage: kneesim batch BATCH.xml [--case K | --gather] [--no-resume] [--retry-failed] [-j N]");
  if (cl.slurm && cl.mpi) throw InputError("kneesim batch: give --slurm or --mpi, not both");
  if (cl.dryRun && !cl.slurm) throw InputError("kneesim batch --dry-run goes with --slurm (it prints the job scripts)");
  if (!cl.slurmFlags.empty() && !cl.slurm)
    throw InputError("kneesim batch " + cl.slurmFlags.front().first + ": the Slurm resource flags go with --slurm");
  const ToolOptions options = toolOptions(cl);
  const batch::BatchPlan plan = batch::readBatchPlan(cl.arguments[0], session.registry(), session.plugins(), options);

  // The cluster engines: the cases not finished before, as `kneesim batch SETUP --case K` tasks, then --gather.
  if (cl.slurm || cl.mpi) {
    if (cl.caseIndex >= 0 || cl.gather) throw InputError("kneesim batch: --slurm and --mpi run every case; --case and --gather run here");
    cluster::ClusterBatch work;
    work.setupFile = plan.setupFile;
    work.resultsDirectory = plan.resultsDirectory;
    work.name = std::filesystem::path(plan.setupFile).stem().string();
    for (int k = 0; k < plan.caseCount(); ++k) {
      const batch::CaseStatus status = batch::readCaseOutcome(plan, k).status;
      if (!cl.resume || status == batch::CaseStatus::NotRun || (status == batch::CaseStatus::Failed && cl.retryFailed)) work.cases.push_back(k);
    }
    // What the tasks need to run a case as this command would: its options (plugins, skip types, integrator,
    // broadphase), and a rerun of finished cases.
    work.extraArguments = plan.caseOptions;
    if (!cl.resume) work.extraArguments.push_back("--no-resume");
    if (cl.retryFailed) work.extraArguments.push_back("--retry-failed");
    // Under mpirun every rank gets here: the MPI worker gathers on rank 0 alone, even with no case left.
    if (cl.mpi) cluster::execMpiWorker(cluster::mpiRequestOf(work), plan.setupFile);  // returns only by throwing
    if (work.cases.empty()) {
      options.say("every case finished before; summary: " + batch::gatherSummary(plan));
      return 0;
    }
    cluster::SlurmResources resources = plan.resources;
    for (const auto& [flag, value] : cl.slurmFlags) cluster::applySlurmResourceFlag(flag, value, resources);
    cluster::submitSlurmBatch(cluster::slurmRequestOf(work, resources), cl.dryRun, std::cout);
    return 0;
  }

  // One case, in this process: what every engine's task runs.
  if (cl.caseIndex >= 0) {
    if (cl.gather) throw InputError("kneesim batch: --case runs one case, --gather gathers them; give one");
    if (cl.caseIndex >= plan.caseCount())
      throw InputError("kneesim batch --case " + std::to_string(cl.caseIndex) + ": the batch has cases 0 to " + std::to_string(plan.caseCount() - 1));
    const batch::CaseOutcome before = batch::readCaseOutcome(plan, cl.caseIndex);
    if (cl.resume && (before.status == batch::CaseStatus::Done || (before.status == batch::CaseStatus::Failed && !cl.retryFailed))) {
      options.say(plan.caseName(cl.caseIndex) + " finished before (" + (before.status == batch::CaseStatus::Done ? "done" : "failed") +
                  "), skipped; --no-resume reruns it" + (before.status == batch::CaseStatus::Failed ? ", as does --retry-failed" : ""));
      return before.status == batch::CaseStatus::Done ? 0 : 1;
    }
    const batch::CaseOutcome outcome = batch::runCase(plan, cl.caseIndex, session.registry(), session.plugins(), options);
    if (outcome.status == batch::CaseStatus::Failed) {
      std::cerr << "kneesim: " << plan.caseName(cl.caseIndex) << " failed: " << outcome.error << "\n";
      return 1;
    }
    options.say(plan.caseName(cl.caseIndex) + " done: " + plan.caseFolder(cl.caseIndex));
    return 0;
  }
  if (!cl.gather) {
    batch::LocalRunOptions local;
    local.workers = cl.jobs;
    local.resume = cl.resume;
    local.retryFailed = cl.retryFailed;
    local.say = [&options](const std::string& line) { options.say(line); };
    const batch::LocalRunReport report = batch::runLocal(plan, local);
    const std::string summary = batch::gatherSummary(plan);
    options.say("summary: " + summary);
    // A script must see that some cases failed (exit 1), though the batch itself ran to its end.
    if (report.failed > 0) {
      std::cerr << "kneesim: " << report.failed << " of " << plan.caseCount() << " cases failed; " << summary
                << " lists each error (--retry-failed reruns them)\n";
      return 1;
    }
    return 0;
  }
  options.say("summary: " + batch::gatherSummary(plan));
  return 0;
}

}  // namespace kneesim::host
