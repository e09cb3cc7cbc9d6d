// examples/batch_thickness_gait/write_batch.sh on lenhart2015's walk (real data): the batch it writes plans the
// thesis' five thicknesses on the grown-cartilage model, over the gait cycle found from the trial, on an IK motion
// that each case reads as an input. The cases themselves (CMC of the whole cycle, minutes each) are the example's
// README's run, not a test.
#include "RealData.h"
#include "TestSupport.h"

#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace fs = std::filesystem;

namespace {

int shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST_CASE("TheGaitThicknessBatchIsWrittenFromLenhartsWalkWithItsGaitCycleAndFiveThicknesses") {
  const std::string model = kneesim::test::realData("lenhart2015/lenhart2015.osim");
  if (model.empty()) return;
  const fs::path dir = kneesim::test::tempDirectory("thickness_gait_batch");
  const std::string script = std::string(KNEESIM_SOURCE_DIR) + "/examples/batch_thickness_gait/write_batch.sh";
  const std::string data = fs::path(model).parent_path().parent_path().string();
  const int written = shell("env KNEESIM=" + std::string(KNEESIM_BINARY) + " KNEESIM_DATA=" + data + " bash " + script + " --duration 0.02 " +
                            dir.string() + " > " + (dir / "log.txt").string() + " 2>&1");
  INFO(kneesim::test::readFileText((dir / "log.txt").string()));
  REQUIRE(written == 0);
  // The right leg's cycle of overground_17: heel strike on plate FP2 at 1.263 s, the next from the heel marker.
  const std::string batch = kneesim::test::readFileText((dir / "thickness_gait_batch.xml").string());
  CHECK_THAT(batch, Catch::Contains("the right leg's gait cycle 1.263 to 2.313 s") && Catch::Contains("<values>0.002 0.004 0.006 0.008 0.010</values>"));
  // Stance, heel strike to toe-off (the plate's: 1.9415 s), is where the metrics are taken.
  CHECK_THAT(batch, Catch::Contains("<window>1.263 1.9415</window>") && Catch::Contains("<stance>1.263 1.9415</stance>") && !Catch::Contains("@"));
  // The CMC setup writes outside the folder that holds the model and the IK motion, which it reads.
  const std::string cmc = kneesim::test::readFileText((dir / "cmc_setup.xml").string());
  CHECK_THAT(cmc, Catch::Contains("<results_directory>" + (dir / "reference" / "cmc").string() + "</results_directory>") &&
                      Catch::Contains("<final_time>1.283</final_time>") && Catch::Contains("<desired_kinematics_file>" + (dir / "reference" / "overground_17_ik.mot").string()));
  CHECK(fs::exists(dir / "reference" / "overground_17_ik.mot"));
  CHECK(fs::exists(dir / "reference" / "model" / "lenhart2015-R-femur-cartilage.stl"));
  // Gathering the unrun batch plans it: every variation names a property of the model (else an error, naming it).
  shell(std::string(KNEESIM_BINARY) + " batch " + (dir / "thickness_gait_batch.xml").string() + " --gather > " + (dir / "gather.txt").string() + " 2>&1");
  INFO(kneesim::test::readFileText((dir / "gather.txt").string()));
  const std::string summary = kneesim::test::readFileText((dir / "results" / "summary.csv").string());
  CHECK(summary.rfind("case,status,total_thickness,force_at_heel_strike,area_at_heel_strike,top5_pressure_at_heel_strike,peak_force,time_of_peak,"
                      "area_at_peak,top5_pressure_at_peak,max_pressure,first_peak_force,time_of_first_peak,second_peak_force,time_of_second_peak,error\n",
                      0) == 0);
  CHECK_THAT(summary, Catch::Contains("\n0,failed,0.002,") && Catch::Contains("\n2,failed,0.006,") && Catch::Contains("\n4,failed,0.01,"));
}
