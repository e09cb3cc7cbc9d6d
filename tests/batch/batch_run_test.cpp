// Batches run by kneesim's local workers: a failed case never stops the batch, and a batch killed midway
// loses no finished case, leaves no half-written case folder and, rerun, gives the uninterrupted summary.
#include "BatchTestFiles.h"

#include <catch2/catch.hpp>

#include <signal.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

using namespace kneesim;
namespace fs = std::filesystem;

namespace {

int runKneesim(const std::string& arguments) {
  const int status = std::system((std::string(KNEESIM_BINARY) + " " + arguments + " > /dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Case folders that are finished (no dot), and the partial ones.
std::vector<fs::path> finishedCases(const fs::path& results) {
  std::vector<fs::path> out;
  if (!fs::exists(results / "cases")) return out;
  for (const auto& e : fs::directory_iterator(results / "cases"))
    if (e.path().filename().string()[0] != '.') out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

const char* kTwelveCases =
    R"(<Variation name="theta0"><properties>model:/jointset/pivot/theta/default_value</properties><range>0.1 0.6 0.1</range></Variation>
<Variation name="mass"><properties>model:/bodyset/bob/mass</properties><values>1 2</values></Variation>)";

}  // namespace

TEST_CASE("AFailedCaseIsListedWithItsErrorAndTheOtherCasesFinish") {
  // Case 1 ends at 0.5 s, so its angle at 1 s cannot be read: that case fails, the others are done.
  const std::string file = test::writePendulumBatch(
      "batch_failed_case", R"(<Variation name="tf"><properties>setup:/final_time</properties><values>2 0.5 2</values></Variation>)");
  const fs::path dir = fs::path(file).parent_path();
  // The batch runs to its end, and exits 1 so that a script sees the failure.
  REQUIRE(runKneesim("batch " + file + " -j 2") == 1);
  const std::string summary = test::readFileText((dir / "batch" / "summary.csv").string());
  CHECK(summary.rfind("case,status,tf,peak_theta,theta_at_1s,error\n", 0) == 0);
  CHECK(summary.find("\n0,done,2,") != std::string::npos);
  CHECK(summary.find("\n1,failed,0.5,,,\"results/run_states.sto: time = 1") != std::string::npos);
  CHECK(summary.find("\n2,done,2,") != std::string::npos);
  CHECK(fs::exists(dir / "batch" / "report.html"));
  // A rerun skips every finished case; --retry-failed reruns the failed one (and it fails again, alone).
  const auto statusTime = [&](int k) { return fs::last_write_time(dir / "batch" / "cases" / ("case_000" + std::to_string(k)) / "status.txt"); };
  const auto done0 = statusTime(0), failed1 = statusTime(1);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  REQUIRE(runKneesim("batch " + file) == 1);  // still one failed case
  CHECK(statusTime(0) == done0);
  CHECK(statusTime(1) == failed1);
  REQUIRE(runKneesim("batch " + file + " --retry-failed") == 1);
  CHECK(runKneesim("run " + file) == 1);  // kneesim run BATCH.xml alike
  CHECK(statusTime(0) == done0);
  CHECK(statusTime(1) != failed1);
}

TEST_CASE("OneCaseRunsAloneWithCaseK") {
  const std::string file = test::writePendulumBatch("batch_case_k", kTwelveCases);
  const fs::path dir = fs::path(file).parent_path();
  REQUIRE(runKneesim("batch " + file + " --case 5") == 0);
  const auto finished = finishedCases(dir / "batch");
  REQUIRE(finished.size() == 1);
  CHECK(finished[0].filename() == "case_0005");
  CHECK(runKneesim("batch " + file + " --case 12") == 1);  // cases 0 to 11
  REQUIRE(runKneesim("batch " + file + " --gather") == 0);
  const std::string summary = test::readFileText((dir / "batch" / "summary.csv").string());
  CHECK(summary.find("\n5,done,0.3") != std::string::npos);   // theta0 0.1 + 2 x 0.1, mass 2
  CHECK(summary.find("\n0,failed,0.1,1,,,\"not run\"") != std::string::npos);
}

TEST_CASE("ABatchKilledMidwayKeepsItsFinishedCasesAndRerunGivesTheUninterruptedSummary") {
  // The reference: the same batch, uninterrupted.
  const std::string reference = test::writePendulumBatch("batch_uninterrupted", kTwelveCases, "", "6");
  REQUIRE(runKneesim("batch " + reference + " -j 2") == 0);
  const std::string expected = test::readFileText((fs::path(reference).parent_path() / "batch" / "summary.csv").string());

  // Killed with SIGKILL once a few cases are finished.
  const std::string file = test::writePendulumBatch("batch_killed", kTwelveCases, "", "6");
  const fs::path results = fs::path(file).parent_path() / "batch";
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, 1), dup2(null, 2);
    execl(KNEESIM_BINARY, KNEESIM_BINARY, "batch", file.c_str(), "-j", "2", static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto start = std::chrono::steady_clock::now();
  while (finishedCases(results).size() < 3 && std::chrono::steady_clock::now() - start < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the case processes die with it (PR_SET_PDEATHSIG)
  const auto finished = finishedCases(results);
  INFO("finished before the kill: " << finished.size());
  REQUIRE(finished.size() >= 3);
  REQUIRE(finished.size() < 12);  // killed midway, not after the end
  // Every finished folder is whole: its documents, status and metrics; the unfinished ones have a dot.
  std::map<std::string, fs::file_time_type> written;
  for (const auto& f : finished) {
    CHECK(test::readFileText((f / "status.txt").string()) == "done\n");
    CHECK(fs::exists(f / "setup.xml"));
    CHECK(fs::exists(f / "model.osim"));
    CHECK(fs::exists(f / "metrics.csv"));
    written[f.filename().string()] = fs::last_write_time(f / "metrics.csv");
  }
  CHECK_FALSE(fs::exists(results / "summary.csv"));

  // Rerun: the finished cases are not recomputed; the summary equals the uninterrupted one.
  REQUIRE(runKneesim("batch " + file + " -j 2") == 0);
  for (const auto& [name, time] : written) CHECK(fs::last_write_time(results / "cases" / name / "metrics.csv") == time);
  CHECK(finishedCases(results).size() == 12);
  for (const auto& e : fs::directory_iterator(results / "cases")) CHECK(e.path().filename().string()[0] != '.');
  CHECK(test::readFileText((results / "summary.csv").string()) == expected);
}

TEST_CASE("CasesRunOneByOneAndGatheredGiveTheSummaryOfTheLocalWorkers") {
  // What every engine does (a Slurm task or an MPI rank per case, then --gather) gives the local run's summary.
  const char* variations = R"(<Variation name="theta0"><properties>model:/jointset/pivot/theta/default_value</properties><values>0.2 0.4 0.6</values></Variation>)";
  const std::string local = test::writePendulumBatch("batch_engine_local", variations);
  REQUIRE(runKneesim("batch " + local + " -j 2") == 0);
  const std::string single = test::writePendulumBatch("batch_engine_single", variations);
  for (int k = 2; k >= 0; --k) REQUIRE(runKneesim("batch " + single + " --case " + std::to_string(k)) == 0);
  REQUIRE(runKneesim("batch " + single + " --gather") == 0);
  const auto summary = [](const std::string& file) { return test::readFileText((fs::path(file).parent_path() / "batch" / "summary.csv").string()); };
  CHECK(summary(single) == summary(local));
  CHECK(summary(local).find("\n2,done,0.6,0.6,") != std::string::npos);
}

TEST_CASE("AMetricAddedAfterTheCasesRanIsMeasuredByGatherFromTheirResultsWithoutRerunningThem") {
  const std::string file = test::writePendulumBatch(
      "batch_added_metric", R"(<Variation name="theta0"><properties>model:/jointset/pivot/theta/default_value</properties><values>0.2 0.4</values></Variation>)");
  const fs::path dir = fs::path(file).parent_path();
  REQUIRE(runKneesim("batch " + file + " -j 2") == 0);
  const fs::path case0 = dir / "batch" / "cases" / "case_0000";
  const std::string before = test::readFileText((case0 / "metrics.csv").string());
  const auto statusTime = fs::last_write_time(case0 / "status.txt");
  // The user adds the angle at 0.5 s (and a metric that cannot be measured) to the setup, then gathers.
  std::string setup = test::readFileText(file);
  const std::string added = R"(<Metric name="theta_at_half_s"><file>run_states.sto</file><column>/jointset/pivot/theta/value</column><statistic>at_time</statistic><time>0.5</time></Metric>
<Metric name="missing_column"><file>run_states.sto</file><column>/jointset/pivot/nothing/value</column></Metric>
</metrics>)";
  setup.replace(setup.find("</metrics>"), 10, added);
  test::writeFile(file, setup);
  REQUIRE(runKneesim("batch " + file + " --gather") == 0);
  const std::string summary = test::readFileText((dir / "batch" / "summary.csv").string());
  CHECK(summary.rfind("case,status,theta0,peak_theta,theta_at_1s,theta_at_half_s,missing_column,error\n", 0) == 0);
  // The new metric has the value the angle has at 0.5 s in the case's states (the forward run's report times), the
  // unmeasurable one is empty, and the cases were not rerun: their folders are as they finished.
  std::istringstream rows(summary);
  std::string header, row0;
  std::getline(rows, header);
  std::getline(rows, row0);
  std::vector<std::string> cells;
  for (std::stringstream cell(row0); cells.size() < 8;) {
    std::string c;
    if (!std::getline(cell, c, ',')) break;
    cells.push_back(c);
  }
  REQUIRE(cells.size() >= 7);
  CHECK(cells[1] == "done");
  // The angle at 0.5 s, read from the case's states file by hand.
  std::istringstream states(test::readFileText((case0 / "results" / "run_states.sto").string()));
  std::string line;
  while (std::getline(states, line) && line != "endheader") {
  }
  std::getline(states, line);
  std::vector<std::string> labels;
  for (std::stringstream l(line); std::getline(l, header, '\t');) labels.push_back(header);
  const auto column = std::find(labels.begin(), labels.end(), "/jointset/pivot/theta/value") - labels.begin();
  double expected = std::nan("");
  while (std::getline(states, line)) {
    std::stringstream l(line);
    std::vector<double> v;
    for (double x; l >> x;) v.push_back(x);
    if (!v.empty() && std::abs(v[0] - 0.5) < 1e-9 && column < static_cast<long>(v.size())) expected = v[column];
  }
  REQUIRE(std::isfinite(expected));
  CHECK(std::stod(cells[5]) == Approx(expected).epsilon(1e-9));
  CHECK(std::abs(expected - std::stod(cells[4])) > 1e-6);  // not the 1 s value
  CHECK(cells[6].empty());
  CHECK(test::readFileText((case0 / "metrics.csv").string()) == before);
  CHECK(fs::last_write_time(case0 / "status.txt") == statusTime);
}
