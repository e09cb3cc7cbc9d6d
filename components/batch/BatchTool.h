#pragma once
// A batch study from one setup file: a base setup of any tool, the quantities varied (Variation.h), how
// they combine into cases, and what is collected from each case (Metric.h). `kneesim run BATCH.xml` runs
// it on this machine (LocalEngine.h) and writes summary.csv and report.html (BatchPlan.h has the layout).
//
//   <BatchTool name="thickness">
//     <base_setup_file>loaded_flexion_setup.xml</base_setup_file>
//     <next_setup_files>cmc_setup.xml forces_setup.xml</next_setup_files>   (optional: a sequence per case)
//     <results_directory>results</results_directory>
//     <combination>grid</combination>
//     <variations> <Variation name="..."> ... </Variation> ... </variations>
//     <metrics> <Metric name="..."> ... </Metric> ... </metrics>
//   </BatchTool>
//
// Cases: the list and range variations combined (grid: every combination, the first variation slowest;
// zip: the i-th values together, all lists of one length), each repeated sample_count times when there
// are distributions (then case k draws its own values). No list variation and no distribution: one case.
//
// A sequence per case (next_setup_files): every case runs the base setup, then each next setup in order (IK, then
// CMC on its motion, then a replay of its states), all in the case's folder and writing into its one results
// folder; a step that fails fails the case. Every setup whose model_file is the base setup's model runs the case's
// model (model: variations). A path of a setup inside the results_directory of one of the setups (relative or
// absolute: the IK's motion that the CMC setup reads) is an output of the case and points into the case's own
// results folder; other relative paths point back to the inputs. A results_directory that holds its own setup
// file (".") is not taken for an output folder (its files are the setup's inputs). Variations address the N-th
// setup as setupN: (setup: and setup1: the base setup).
#include "batch/Metric.h"
#include "batch/Variation.h"
#include "batch/cluster/SlurmRequest.h"
#include "tools/Tool.h"

namespace kneesim::batch {

enum class Combination { Grid, Zip };
const Choices<Combination>& combinationChoices();

class BatchTool : public Tool {
  KNEESIM_COMPONENT(BatchTool)
 public:
  Property<std::string> baseSetupFile{this, "base_setup_file", Required{}, "", "The setup every case runs (any tool), relative to this file"};
  Property<std::vector<std::string>> nextSetupFiles{this, "next_setup_files", std::vector<std::string>{}, "",
                                                    "Setups run after the base setup in every case, in order, in its folder (setup2:, setup3:, ...)"};
  Property<std::string> resultsDirectory{this, "results_directory", "batch_results", "",
                                         "summary.csv, report.html and cases/, relative to this file"};
  EnumProperty<Combination> combination{this, "combination", Combination::Grid, combinationChoices(),
                                        "grid (every combination of the lists) or zip (the i-th values together)"};
  Property<int> sampleCount{this, "sample_count", 0, "", "Cases drawn per list combination when there are distributions (>= 1 then)"};
  Property<int> seed{this, "seed", 1, "", "Seed of the distributions' draws (>= 0)"};
  Property<int> workers{this, "workers", 0, "", "Local worker processes (0: the machine's cores; kneesim batch -j overrides)"};
  ListProperty<Variation> variations{this, "variations", "What is varied"};
  ListProperty<Metric> metrics{this, "metrics", "What is collected from every case"};
  Property<std::string> slurmPartition{this, "slurm_partition", "", "", "Slurm: partition of the case tasks (empty: the default)"};
  Property<std::string> slurmTime{this, "slurm_time", "", "", "Slurm: time limit of one case, e.g. 00:30:00 (empty: the default)"};
  Property<int> slurmCpusPerTask{this, "slurm_cpus_per_task", 1, "", "Slurm: CPUs of one case"};
  Property<std::string> slurmMemory{this, "slurm_memory", "", "", "Slurm: memory of one case, e.g. 2G (empty: the default)"};
  Property<std::vector<std::string>> slurmOptions{this, "slurm_options", std::vector<std::string>{}, "",
                                                  "Slurm: further sbatch options, each e.g. --account=knee"};

  // The slurm_* values with the file:line of each, for the Slurm engine (batch/cluster/).
  cluster::SlurmResources slurmResources() const;

  void validate(DiagnosticList& out) const override;
  void run(Registry& registry, PluginLoader& plugins, const ToolOptions& options) override;
};

void registerBatchTypes(Registry& registry);

}  // namespace kneesim::batch
