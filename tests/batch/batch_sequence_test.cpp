// The pieces of the thesis' alignment study (issue 19): one element of a vector property varied by adding to its
// base value, a case that runs a sequence of setups where a later one reads an earlier one's output in the case's
// own folder, and metrics that pick the two peaks of a stance curve.
#include "BatchTestFiles.h"
#include "batch/BatchPlan.h"
#include "batch/BatchTool.h"
#include "batch/Metric.h"
#include "framework/XmlComponentReader.h"
#include "io/StorageReader.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

using namespace kneesim;
namespace fs = std::filesystem;

namespace {

using test::plan;

ToolOptions quietOptions() {
  ToolOptions o;
  o.quiet = true;
  return o;
}

std::string propertyText(const Component& root, const std::string& component, const std::string& property) {
  return dynamic_cast<ValuePropertyBase*>(root.resolvePath(component)->findProperty(property))->text();
}

// A states column in the last row at or before `time` (the row a ForwardTool's states_file starts from).
double valueAtOrBefore(const io::StorageTable& t, const std::string& label, double time) {
  const int c = t.columnIndex(label);
  REQUIRE(c >= 0);
  REQUIRE_FALSE(t.rows.empty());
  std::size_t row = 0;
  while (row + 1 < t.rows.size() && t.rows[row + 1][0] <= time) ++row;
  return t.rows[row][static_cast<std::size_t>(c)];
}

}  // namespace

TEST_CASE("AnAdditiveElementVariationChangesOneNumberOfAVectorInTheCasesModel") {
  // The pivot's frame on the bob is at 0 1 0 (the length 1 m); +0.5 m on element 1 and +0.1 rad about X on
  // orientation[0], one variation, each entry with its factor.
  const std::string file = test::writePendulumBatch(
      "batch_element",
      R"(<Variation name="change"><properties>model:/jointset/pivot/bob_offset/translation[1] model:/jointset/pivot/bob_offset/orientation[0]</properties>
<additive>true</additive><factors>1 0.2</factors><values>0 0.5</values></Variation>)");
  const auto p = plan(file);
  REQUIRE(p.parameters == std::vector<std::string>{"change"});
  const batch::CaseOutcome outcome = batch::runCase(p, 1, test::registry(), test::pluginLoader(), quietOptions());
  REQUIRE(outcome.error == "");
  auto model = XmlComponentReader(test::registry()).readFile((fs::path(p.caseFolder(1)) / "model.osim").string(), "Model");
  REQUIRE_FALSE(model.diagnostics.hasErrors());
  CHECK(propertyText(*model.root, "/jointset/pivot/bob_offset", "translation") == "0 1.5 0");  // 1 + 0.5, the others kept
  CHECK(propertyText(*model.root, "/jointset/pivot/bob_offset", "orientation") == "0.10000000000000001 0 0");  // 0 + 0.2 x 0.5
  // Case 0 adds nothing: the base values, as written.
  REQUIRE(batch::runCase(p, 0, test::registry(), test::pluginLoader(), quietOptions()).error == "");
  auto base = XmlComponentReader(test::registry()).readFile((fs::path(p.caseFolder(0)) / "model.osim").string(), "Model");
  CHECK(propertyText(*base.root, "/jointset/pivot/bob_offset", "translation") == "0 1 0");
}

TEST_CASE("ALaterSetupOfACaseReadsTheEarlierSetupsOutputInTheCasesOwnFolder") {
  // Step 1 swings the pendulum from its case's release angle for 2 s (out/run_states.sto); step 2 starts a second
  // swing at 1 s from those states (states_file out/run_states.sto). A stale out/run_states.sto beside the setups
  // (a run of the setups by hand) must not be what a case reads.
  const std::string dir = test::tempDirectory("batch_sequence");
  test::writeFile(dir + "/pendulum.osim", test::pendulumModelXml(1.0, 1.0, 0.5));
  test::writeFile(dir + "/forward.xml", test::pendulumForwardSetup());
  std::string second = test::pendulumForwardSetup("1.5");
  second.replace(second.find("name=\"run\""), 10, "name=\"second\"");
  second.replace(second.find("<final_time>"), 0, "<initial_time>1</initial_time><states_file>out/run_states.sto</states_file>");
  test::writeFile(dir + "/second.xml", second);
  fs::create_directories(dir + "/out");
  test::writeFile(dir + "/out/run_states.sto", "stale\nendheader\ntime\t/jointset/pivot/theta/value\t/jointset/pivot/theta/speed\n1\t3\t0\n");
  test::writeFile(dir + "/batch.xml", test::batchSetup(R"(<next_setup_files>second.xml</next_setup_files>
<variations><Variation name="theta0"><properties>model:/jointset/pivot/theta/default_value setup2:/final_time</properties><factors>1 0</factors><additive>true</additive><values>0 -0.3</values></Variation></variations>
<metrics><Metric name="second_start"><file>second_states.sto</file><column>/jointset/pivot/theta/value</column><statistic>at_time</statistic><time>1</time></Metric></metrics>)"));
  const auto p = plan(dir + "/batch.xml");
  for (int k = 0; k < 2; ++k) {
    const batch::CaseOutcome outcome = batch::runCase(p, k, test::registry(), test::pluginLoader(), quietOptions());
    REQUIRE(outcome.error == "");
    const fs::path folder = p.caseFolder(k);
    // Both setups run the case's model and write into its results; the second reads the first's output there.
    const std::string step2 = test::readFileText((folder / "setup_2.xml").string());
    CHECK(step2.find("<model_file>model.osim</model_file>") != std::string::npos);
    CHECK(step2.find("<states_file>results/run_states.sto</states_file>") != std::string::npos);
    CHECK(step2.find("<results_directory>results</results_directory>") != std::string::npos);
    const io::StorageTable first = io::readStorage((folder / "results" / "run_states.sto").string());
    const io::StorageTable then = io::readStorage((folder / "results" / "second_states.sto").string());
    const double at1 = valueAtOrBefore(first, "/jointset/pivot/theta/value", 1.0);
    CHECK(then.rows.front()[0] == Approx(1.0));
    CHECK(valueAtOrBefore(then, "/jointset/pivot/theta/value", 1.0) == Approx(at1).margin(1e-12));
    CHECK(std::abs(at1 - 3) > 0.1);  // not the stale file's 3 rad
  }
  // The two cases differ (their release angles 0.5 and 0.2 rad), so each read its own first swing.
  CHECK(batch::readCaseOutcome(p, 0).status == batch::CaseStatus::Done);
  const std::string a = test::readFileText((fs::path(p.caseFolder(0)) / "metrics.csv").string());
  const std::string b = test::readFileText((fs::path(p.caseFolder(1)) / "metrics.csv").string());
  CHECK(a != b);
}

TEST_CASE("StancePeakMetricsPickTheLargestOfEachHalfOfStanceAsTheKneeReport") {
  // Two humps in stance (0 to 0.6 s, mid-stance 0.3 s): 3000 N at 0.15 s, 2500 N at 0.45 s; a larger 4000 N in
  // swing (0.8 s) that no stance peak may take; the medial force 80 % of the total at the first hump, 60 % at the second.
  const std::string dir = test::tempDirectory("batch_stance_peaks");
  std::string csv = "time,medial_N,total_N\n";
  for (int i = 0; i <= 100; ++i) {
    const double t = 0.01 * i;
    const double total = 3000 * std::exp(-std::pow((t - 0.15) / 0.05, 2)) + 2500 * std::exp(-std::pow((t - 0.45) / 0.05, 2)) +
                         4000 * std::exp(-std::pow((t - 0.8) / 0.05, 2)) + 100;
    const double share = t < 0.3 ? 0.8 : 0.6;
    csv += property_text::format(t) + "," + property_text::format(share * total) + "," + property_text::format(total) + "\n";
  }
  test::writeFile(dir + "/tibiofemoral_forces.csv", csv);
  using batch::StancePeak;
  using batch::Statistic;
  // A Metric is a component (not copyable): each check sets one up in place.
  auto set = [](batch::Metric& m, Statistic s, const std::string& column, StancePeak peak) {
    m.file.set("tibiofemoral_forces.csv");
    m.column.set({column});
    m.statistic.set(s);
    m.eventColumn.set({"total_N"});
    m.stance.set({0.0, 0.6});
    m.stancePeak.set(peak);
  };
  auto value = [&](Statistic s, const std::string& column, StancePeak peak) {
    batch::Metric m;
    set(m, s, column, peak);
    return batch::evaluateMetric(m, dir);
  };
  CHECK(value(Statistic::Max, "total_N", StancePeak::First) == Approx(3100).epsilon(1e-9));
  CHECK(value(Statistic::Max, "total_N", StancePeak::Second) == Approx(2600).epsilon(1e-9));
  CHECK(value(Statistic::AtPeakOf, "time", StancePeak::First) == Approx(0.15));
  CHECK(value(Statistic::AtPeakOf, "time", StancePeak::Second) == Approx(0.45));
  batch::Metric share;
  set(share, Statistic::AtPeakOf, "medial_N", StancePeak::Second);
  share.divideBy.set({"total_N"});
  CHECK(batch::evaluateMetric(share, dir) == Approx(0.6));
  CHECK(share.columnLabel() == "medial_N / total_N");
  // Without a stance peak: the whole curve's max is the swing's; a window picks a phase.
  batch::Metric whole;
  set(whole, Statistic::Max, "total_N", StancePeak::None);
  CHECK(batch::evaluateMetric(whole, dir) == Approx(4100).epsilon(1e-9));
  whole.window.set({0.3, 0.6});
  CHECK(batch::evaluateMetric(whole, dir) == Approx(2600).epsilon(1e-9));
  batch::Metric atHeelStrike;
  set(atHeelStrike, Statistic::AtTime, "medial_N", StancePeak::None);
  atHeelStrike.time.set(0.0);
  atHeelStrike.divideBy.set({"total_N"});
  CHECK(batch::evaluateMetric(atHeelStrike, dir) == Approx(0.8));
  // A window holding no row is the case's error, naming the file's span.
  whole.window.set({2.0, 3.0});
  CHECK_THROWS_WITH(batch::evaluateMetric(whole, dir), Catch::Contains("no row has time within the window 2 3") && Catch::Contains("spans 0 to 1"));
}

TEST_CASE("AnInputFileWithSpacesInItsNamePointsBackToItFromTheCaseFolder") {
  // DM.osim's contact meshes are 'Femoral Component contact.stl' and the like: a one-file property is one path,
  // not three names split at its spaces (which were never found, so left pointing nowhere from the case folder).
  const std::string file = test::writePendulumBatch("batch_spaces", R"(<Variation name="mass"><properties>model:/bodyset/bob/mass</properties><values>1</values></Variation>)");
  const fs::path dir = fs::path(file).parent_path();
  test::writeFile((dir / "my controls.sto").string(), "controls\nendheader\ntime\n0\n1\n");
  std::string setup = test::readFileText((dir / "forward.xml").string());
  setup.replace(setup.find("<final_time>"), 0, "<controls_file>my controls.sto</controls_file>");
  test::writeFile((dir / "forward.xml").string(), setup);
  const auto p = plan(file);
  batch::runCase(p, 0, test::registry(), test::pluginLoader(), quietOptions());  // done or not: the setup is written
  CHECK(test::readFileText((fs::path(p.caseFolder(0)) / "setup.xml").string()).find("<controls_file>../../../my controls.sto</controls_file>") !=
        std::string::npos);
}
