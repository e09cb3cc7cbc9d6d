// A batch setup read into its plan: which cases there are, what each case's documents hold, and the draws
// of the distributions.
#include "BatchTestFiles.h"
#include "batch/BatchPlan.h"
#include "batch/BatchTool.h"
#include "framework/XmlComponentReader.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

using namespace kneesim;
namespace fs = std::filesystem;

namespace {

using test::plan;

const char* kAngles = R"(<Variation name="theta0"><properties>model:/jointset/pivot/theta/default_value</properties><values>0.1 0.2 0.3</values></Variation>)";
const char* kMasses = R"(<Variation name="mass"><properties>model:/bodyset/bob/mass</properties><range>1 2 0.5</range></Variation>)";

}  // namespace

TEST_CASE("AGridIsEveryCombinationWithTheFirstVariationSlowest") {
  const auto p = plan(test::writePendulumBatch("batch_grid", std::string(kAngles) + kMasses));
  REQUIRE(p.parameters == std::vector<std::string>{"theta0", "mass"});
  REQUIRE(p.caseCount() == 9);
  CHECK(p.values[0] == std::vector<double>{0.1, 1.0});
  CHECK(p.values[1] == std::vector<double>{0.1, 1.5});
  CHECK(p.values[3] == std::vector<double>{0.2, 1.0});
  CHECK(p.values[8] == std::vector<double>{0.3, 2.0});
  CHECK(p.caseName(7) == "case_0007");
  CHECK(fs::path(p.caseFolder(7)).parent_path().filename() == "cases");
  CHECK(p.caseCommand(7, "/bin/kneesim") ==
        std::vector<std::string>{"/bin/kneesim", "batch", p.setupFile, "--case", "7", "--results-dir", p.resultsDirectory, "--quiet"});  // read quietly
}

TEST_CASE("ACaseProcessGetsTheCommandLinesPluginsAndOverrides") {
  // A case runs in its own kneesim process: without the parent's --plugin, --no-default-plugins, --skip-type,
  // --integrator and --broadphase it would run another model, or fail on a type only the plugin declares.
  batch::registerBatchTypes(test::registry());
  ToolOptions options;
  options.quiet = true;
  options.plugins = {"/opt/lab/libmy_ligaments.so"};
  options.noDefaultPlugins = true;
  options.extraSkipTypes = {"WrapEllipsoid"};
  options.integrator = simulation::IntegratorKind::RungeKuttaMerson;
  const auto p = batch::readBatchPlan(test::writePendulumBatch("batch_case_options", kAngles), test::registry(), test::pluginLoader(), options);
  const std::vector<std::string> argv = p.caseCommand(0, "/bin/kneesim");
  const std::vector<std::string> expectedTail{"--skip-type", "WrapEllipsoid", "--integrator", "RungeKuttaMerson", "--quiet",
                                              "--plugin", "/opt/lab/libmy_ligaments.so", "--no-default-plugins"};
  REQUIRE(argv.size() == 7 + expectedTail.size());
  CHECK(std::vector<std::string>(argv.begin() + 7, argv.end()) == expectedTail);
}

TEST_CASE("AZipTakesTheIthValuesTogether") {
  const auto p = plan(test::writePendulumBatch("batch_zip", std::string(kAngles) + kMasses, "<combination>zip</combination>"));
  REQUIRE(p.caseCount() == 3);
  CHECK(p.values[2] == std::vector<double>{0.3, 2.0});
}

TEST_CASE("DrawsAreTheSameOnEveryReadAndStayWithinTheirBounds") {
  const std::string variations =
      R"(<Variation name="u"><properties>model:/bodyset/bob/mass</properties><distribution>uniform</distribution><lower>0.9</lower><upper>1.1</upper><relative>true</relative></Variation>
<Variation name="t"><properties>model:/jointset/pivot/theta/default_value</properties><distribution>truncated_normal</distribution><mean>0.5</mean><standard_deviation>0.2</standard_deviation><lower>0.4</lower><upper>0.7</upper></Variation>)";
  const std::string file = test::writePendulumBatch("batch_draws", variations, "<sample_count>200</sample_count><seed>7</seed>");
  const auto a = plan(file), b = plan(file);
  REQUIRE(a.caseCount() == 200);
  CHECK(a.values == b.values);
  double mean = 0;
  for (const auto& v : a.values) {
    CHECK(v[0] >= 0.9);
    CHECK(v[0] <= 1.1);
    CHECK(v[1] >= 0.4);
    CHECK(v[1] <= 0.7);
    mean += v[0] / a.caseCount();
  }
  CHECK(mean == Approx(1.0).margin(0.02));  // uniform on [0.9, 1.1]: SD of the mean of 200 is 0.004
}

TEST_CASE("NormalDrawsHaveTheirMeanAndStandardDeviation") {
  const std::string file = test::writePendulumBatch(
      "batch_normal",
      R"(<Variation name="n"><properties>model:/jointset/pivot/theta/default_value</properties><distribution>normal</distribution><mean>0.3</mean><standard_deviation>0.05</standard_deviation></Variation>)",
      "<sample_count>2000</sample_count>");
  const auto p = plan(file);
  double mean = 0, var = 0;
  for (const auto& v : p.values) mean += v[0] / p.caseCount();
  for (const auto& v : p.values) var += (v[0] - mean) * (v[0] - mean) / (p.caseCount() - 1);
  CHECK(mean == Approx(0.3).margin(0.005));        // SD of the mean: 0.05 / sqrt(2000) = 0.0011
  CHECK(std::sqrt(var) == Approx(0.05).epsilon(0.08));
}

TEST_CASE("AWildcardPathDrawsEveryMatchedPropertyInItsOwnColumn") {
  const std::string dir = test::tempDirectory("batch_wildcard");
  test::writeFile(dir + "/pendulum.osim", test::pendulumModelXml(1.0, 1.0, 0.5));
  test::writeFile(dir + "/forward.xml", test::pendulumForwardSetup());
  // Two bodies' masses by one path: /bodyset/*/mass. The pendulum has one body, so a second model adds one.
  std::string model = test::pendulumModelXml(2.0, 1.0, 0.5);
  model.replace(model.find("</objects></BodySet>"), 0, R"(<Body name="other"><mass>4</mass><mass_center>0 0 0</mass_center><inertia>1 1 1 0 0 0</inertia></Body>)");
  test::writeFile(dir + "/pendulum.osim", model);
  test::writeFile(dir + "/batch.xml", test::batchSetup(R"(<sample_count>3</sample_count><variations>
<Variation name="m"><properties>model:/bodyset/*/mass</properties><distribution>uniform</distribution><lower>0.5</lower><upper>1.5</upper><relative>true</relative></Variation>
</variations>)"));
  const auto p = plan(dir + "/batch.xml");
  CHECK(p.parameters == std::vector<std::string>{"m.bob", "m.other"});
  CHECK(p.values[0][0] != p.values[0][1]);  // drawn independently
}

TEST_CASE("ACaseFolderHoldsTheCasesValuesAndRunsAlone") {
  const std::string file = test::writePendulumBatch(
      "batch_case_alone",
      R"(<Variation name="mass"><properties>model:/bodyset/bob/mass</properties><values>0.5 2</values><relative>true</relative></Variation>
<Variation name="tf"><properties>setup:/final_time</properties><values>1.5</values></Variation>)");
  const auto p = plan(file);
  ToolOptions quiet;
  quiet.quiet = true;
  const batch::CaseOutcome outcome = batch::runCase(p, 1, test::registry(), test::pluginLoader(), quiet);
  REQUIRE(outcome.error == "");
  REQUIRE(outcome.status == batch::CaseStatus::Done);
  const fs::path folder = p.caseFolder(1);
  CHECK_FALSE(fs::exists(fs::path(p.resultsDirectory) / "cases" / ".case_0001.partial"));
  // The case's model has mass 2 x 1 kg; its setup reads that model and ends at 1.5 s.
  auto model = XmlComponentReader(test::registry()).readFile((folder / "model.osim").string(), "Model");
  REQUIRE_FALSE(model.diagnostics.hasErrors());
  CHECK(model.root->resolvePath("/bodyset/bob")->findProperty("mass") != nullptr);
  CHECK(dynamic_cast<ValuePropertyBase*>(model.root->resolvePath("/bodyset/bob")->findProperty("mass"))->text() == "2");
  const std::string setup = test::readFileText((folder / "setup.xml").string());
  CHECK(setup.find("<model_file>model.osim</model_file>") != std::string::npos);
  CHECK(setup.find("<final_time>1.5</final_time>") != std::string::npos);
  CHECK(test::readFileText((folder / "status.txt").string()) == "done\n");
  // Run alone from its folder, it gives the same states.
  const std::string states = test::readFileText((folder / "results" / "run_states.sto").string());
  runToolSetup((folder / "setup.xml").string(), test::registry(), test::pluginLoader(), [] {
    ToolOptions o;
    o.quiet = true;
    o.resultsDirectoryOverride = "";
    return o;
  }());
  CHECK(test::readFileText((folder / "results" / "run_states.sto").string()) == states);
}
