#pragma once
// The kneesim command line: COMMAND [ARGUMENT] [options].
#include <string>
#include <utility>
#include <vector>

namespace kneesim::host {

struct CommandLine {
  std::string command;                 // run, inspect, list-types, help, version
  std::vector<std::string> arguments;  // positional (segment: its own --options too, in order)
  std::vector<std::string> plugins;    // --plugin PATH (repeatable)
  std::vector<std::string> skipTypes;  // --skip-type TAG (repeatable)
  std::string integrator;              // --integrator NAME
  std::string resultsDirectory;        // --results-dir DIR
  std::string broadphase;              // --broadphase cpu|gpu|auto (contact ray queries)
  int threads = 1;                     // --threads N (ModelBuildOptions::threads)
  bool noDefaultPlugins = false;       // --no-default-plugins
  bool quiet = false;                  // --quiet
  // kneesim batch SETUP: one case, or the summary alone, or the engine's choices.
  int caseIndex = -1;                  // --case K
  bool gather = false;                 // --gather
  bool resume = true;                  // --resume (default) / --no-resume
  bool retryFailed = false;            // --retry-failed
  int jobs = 0;                        // -j N (0: the setup's workers, else the cores)
  bool slurm = false, mpi = false;     // --slurm, --mpi (the cluster engines)
  bool dryRun = false;                 // --dry-run (--slurm: print the job script)
  // --partition, --time, --cpus-per-task, --mem, --max-concurrent, --sbatch-option (--slurm), in the order given.
  std::vector<std::pair<std::string, std::string>> slurmFlags;
};

// Throws std::invalid_argument with a message for the user on a bad command line.
CommandLine parseCommandLine(int argc, char** argv);
std::string usage();

}  // namespace kneesim::host
