// Bad computed-muscle-control setups (issue 16): each is an error naming the file and element and the
// fix, before any output is written.
#include "BadInputCase.h"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using kneesim::test::BadInputCase;
using kneesim::test::oneBodyModel;

namespace {

std::string cmcSetup(const std::string& window = "0.01") {
  return "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"30000\">\n<CMCTool name=\"run\">\n<model_file>model.osim</model_file>\n"
         "<results_directory>out</results_directory>\n<initial_time>0</initial_time>\n<final_time>0.05</final_time>\n"
         "<desired_kinematics_file>q.sto</desired_kinematics_file>\n<task_set_file>tasks.xml</task_set_file>\n"
         "<cmc_time_window>" + window + "</cmc_time_window>\n</CMCTool>\n</OpenSimDocument>\n";
}

// q(t) of the pin's coordinate at 10 rows from t0 every 0.01 s.
std::string kinematics(double t0) {
  std::string rows;
  for (int i = 0; i < 10; ++i) rows += std::to_string(t0 + 0.01 * i) + "\t" + std::to_string(0.1 * i) + "\n";
  return "q\nversion=1\nnRows=10\nnColumns=2\ninDegrees=no\nendheader\ntime\tq\n" + rows;
}

std::string tasks(const std::string& coordinate) {
  return "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"30000\">\n<CMC_TaskSet name=\"t\">\n<objects>\n"
         "<CMC_Joint name=\"track\"><active>true false false</active><kp>100 1 1</kp><kv>20 1 1</kv>"
         "<coordinate>" + coordinate + "</coordinate></CMC_Joint>\n</objects>\n</CMC_TaskSet>\n</OpenSimDocument>\n";
}

}  // namespace

TEST_CASE("BadCMCSetupsAreErrorsNamingTheFileAndElementWithNoOutputs") {
  const std::string run = "run setup.xml";
  const std::vector<BadInputCase> cases = {
      {"a cmc_time_window of 0", {{"model.osim", oneBodyModel()}, {"setup.xml", cmcSetup("0")}, {"q.sto", kinematics(0)}, {"tasks.xml", tasks("q")}},
       run, 1, {"setup.xml:10", "cmc_time_window must be > 0 s", "0.01 s"}},
      {"a negative cmc_time_window", {{"model.osim", oneBodyModel()}, {"setup.xml", cmcSetup("-0.01")}, {"q.sto", kinematics(0)}, {"tasks.xml", tasks("q")}},
       run, 1, {"setup.xml:10", "cmc_time_window must be > 0 s"}},
      {"a task for a coordinate the model lacks", {{"model.osim", oneBodyModel()}, {"setup.xml", cmcSetup()}, {"q.sto", kinematics(0)},
                                                    {"tasks.xml", tasks("knee_angle_r")}},
       run, 1, {"tasks.xml:5", "knee_angle_r", "lacks", "name a coordinate of the model"}, {"done:"}},
      {"desired kinematics that start after initial_time", {{"model.osim", oneBodyModel()}, {"setup.xml", cmcSetup()}, {"q.sto", kinematics(0.5)},
                                                            {"tasks.xml", tasks("q")}},
       run, 1, {"q.sto", "desired kinematics cover 0.5", "initial_time", "setup.xml:8"}, {"done:"}},
  };
  for (const auto& c : cases) kneesim::test::checkBadInput(c, KNEESIM_BINARY);
}
