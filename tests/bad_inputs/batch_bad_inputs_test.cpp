// Bad batch setups (issue 19): each is an error naming the batch file and line and the fix, before any case
// starts (no "batch: N cases" line, no case folder).
#include "BadInputCase.h"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using kneesim::test::BadInputCase;
using kneesim::test::forwardSetup;
using kneesim::test::oneBodyModel;

namespace {

std::string batch(const std::string& variations, const std::string& extra = "") {
  return "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"40000\">\n<BatchTool name=\"b\">\n<base_setup_file>setup.xml</base_setup_file>\n" + extra +
         "<variations>\n" + variations + "\n</variations>\n</BatchTool>\n</OpenSimDocument>\n";
}

std::string variation(const std::string& path, const std::string& body) {
  return "<Variation name=\"v\"><properties>" + path + "</properties>" + body + "</Variation>";
}

std::vector<std::pair<std::string, std::string>> files(const std::string& batchXml) {
  return {{"model.osim", oneBodyModel()}, {"setup.xml", forwardSetup("model.osim", "")}, {"batch.xml", batchXml}};
}

}  // namespace

TEST_CASE("BadBatchSetupsAreErrorsNamingTheFileAndLineBeforeAnyCaseStarts") {
  const std::string run = "run batch.xml";
  const std::vector<std::string> noCase = {"batch: ", "case_0000"};
  const std::vector<BadInputCase> cases = {
      {"a variation path naming a component the model lacks", files(batch(variation("model:/bodyset/bb/mass", "<values>1 2</values>"))), run, 1,
       {"batch.xml:6", "'model:/bodyset/bb/mass'", "/bodyset has no component 'bb'", "nearest: b"}, noCase},
      {"a variation path naming no property", files(batch(variation("model:/bodyset/b/mas", "<values>1 2</values>"))), run, 1,
       {"batch.xml:6", "names no property", "no property 'mas'", "nearest: mass"}, noCase},
      {"a variation path without model: or setup:", files(batch(variation("/bodyset/b/mass", "<values>1 2</values>"))), run, 1,
       {"batch.xml:6", "must begin with model:", "setup:"}, noCase},
      {"a variation of a text property", files(batch(variation("setup:/model_file", "<values>1 2</values>"))), run, 1,
       {"batch.xml:6", "setup:/model_file is a property of type text", "a variation sets numbers"}, noCase},
      {"a fraction for an integer property", files(batch(variation("setup:/output_precision", "<values>4 5.5</values>"))), run, 1,
       {"case 1", "setup:/output_precision is an integer property", "5.5", "whole numbers"}, noCase},
      {"a fixed text the property refuses", files(batch(variation("setup:/use_specified_dt", "<fixed>maybe</fixed>"))), run, 1,
       {"batch.xml:6", "<fixed> maybe", "setup:/use_specified_dt", "true/false"}, noCase},
      {"a value out of the property's range", files(batch(variation("model:/bodyset/b/mass", "<values>1 -2</values>"))), run, 1,
       {"case 1", "v = -2", "out of range", "mass -2 kg is negative", "give a mass >= 0 kg"}, noCase},
      {"a normal distribution with a negative spread",
       files(batch(variation("model:/bodyset/b/mass", "<distribution>normal</distribution><mean>1</mean><standard_deviation>-0.1</standard_deviation>"),
                   "<sample_count>10</sample_count>\n")),
       run, 1, {"batch.xml:7", "standard_deviation -0.1", "is negative", ">= 0"}, noCase},
      {"a uniform distribution with upper below lower",
       files(batch(variation("model:/bodyset/b/mass", "<distribution>uniform</distribution><lower>2</lower><upper>1</upper>"),
                   "<sample_count>10</sample_count>\n")),
       run, 1, {"batch.xml:7", "upper 1 is below lower 2", "negative spread"}, noCase},
      {"distributions without a sample count",
       files(batch(variation("model:/bodyset/b/mass", "<distribution>uniform</distribution><lower>1</lower><upper>2</upper>"))), run, 1,
       {"has distributions but sample_count 0", "<sample_count> >= 1"}, noCase},
      {"a variation with both values and a range", files(batch(variation("model:/bodyset/b/mass", "<values>1</values><range>1 2 1</range>"))), run, 1,
       {"batch.xml:6", "exactly one of <values>, <range>, <distribution> or <fixed>"}, noCase},
      {"an element index past a vector's last element", files(batch(variation("model:/bodyset/b/mass_center[3]", "<values>0.1</values><additive>true</additive>"))), run, 1,
       {"batch.xml:6", "'model:/bodyset/b/mass_center[3]'", "holds 3 numbers", "no element [3]", "give [0] to [2]"}, noCase},
      {"an element of a property of one number", files(batch(variation("model:/bodyset/b/mass[0]", "<values>1 2</values>"))), run, 1,
       {"batch.xml:6", "mass of", "is of type number, not several numbers", "no element [0]", "vary it whole (mass)"}, noCase},
      {"an element index that is not a number", files(batch(variation("model:/bodyset/b/mass_center[x]", "<values>1</values>"))), run, 1,
       {"batch.xml:6", "'mass_center[x]' is not PROPERTY[INDEX]", "e.g. orientation[0]"}, noCase},
      {"a variation both relative and additive", files(batch(variation("model:/bodyset/b/mass", "<values>1 2</values><relative>true</relative><additive>true</additive>"))), run, 1,
       {"batch.xml:6", "relative and additive both set", "keep one of"}, noCase},
      {"a variation of a next setup the batch does not have", files(batch(variation("setup2:/final_time", "<values>1 2</values>"))), run, 1,
       {"batch.xml:6", "'setup2:/final_time' must begin with model:", "setup:"}, noCase},
      {"a next setup that does not exist", files(batch(variation("model:/bodyset/b/mass", "<values>1</values>"), "<next_setup_files>then.xml</next_setup_files>\n")), run, 1,
       {"batch.xml:5", "next_setup_files entry 'then.xml' not found", "relative to the batch setup"}, noCase},
      {"a stance peak without the stance's times",
       files(batch(variation("model:/bodyset/b/mass", "<values>1</values>"),
                   "<metrics><Metric name=\"p\"><file>run_states.sto</file><column>/jointset/pin/q/value</column><stance_peak>first</stance_peak></Metric></metrics>\n")),
       run, 1, {"batch.xml:5", "stance_peak first needs <stance>heel_strike toe_off</stance>", "kneesim gait-cycle prints them"}, noCase},
      {"a base setup that does not exist", {{"batch.xml", batch(variation("model:/bodyset/b/mass", "<values>1</values>"))}}, run, 1,
       {"batch.xml:4", "base_setup_file 'setup.xml' not found"}, noCase},
      {"a case number past the last case", files(batch(variation("model:/bodyset/b/mass", "<values>1 2</values>"))), "batch batch.xml --case 2", 1,
       {"--case 2", "cases 0 to 1"}, noCase},
      {"Slurm resources in the setup that sbatch would reject",
       files(batch(variation("model:/bodyset/b/mass", "<values>1 2</values>"), "<slurm_time>2h</slurm_time>\n<slurm_options>--array=1</slurm_options>\n")),
       run, 1, {"batch.xml:5", "wall time '2h' is not a time sbatch accepts", "batch.xml:6", "'--array=1' is set by kneesim batch --slurm itself"}, noCase},
      {"Slurm resource flags that sbatch would reject", files(batch(variation("model:/bodyset/b/mass", "<values>1 2</values>"))),
       "batch batch.xml --slurm --dry-run --cpus-per-task -1 --time 1:2:3:4", 1,
       {"--cpus-per-task: error: cpus per task -1 is not positive", "--time: error: wall time '1:2:3:4'"}, noCase},
      {"an MPI batch not started by mpirun", files(batch(variation("model:/bodyset/b/mass", "<values>1 2</values>"))),
       "batch batch.xml --mpi", 1, {"batch.xml: error: --mpi: this process was not started by mpirun", "mpirun -np N kneesim batch SETUP --mpi"}, noCase},
  };
  for (const auto& c : cases) kneesim::test::checkBadInput(c, KNEESIM_BINARY);
}
