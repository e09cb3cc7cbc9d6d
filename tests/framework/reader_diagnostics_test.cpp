// Bad input gets one clear error per problem, naming file:line and the fix.
#include "TestSupport.h"
#include "framework/XmlComponentReader.h"
#include "tools/Tool.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <regex>

using namespace kneesim;
using Catch::Contains;

namespace {

ReadResult readModel(const std::string& xml, const std::string& file = "bad.osim", ReadOptions options = {}) {
  return XmlComponentReader(test::registry(), options).readString(xml, file, "Model");
}

std::string errors(const ReadResult& r) { return r.diagnostics.format(Severity::Error); }

std::string withBody(const std::string& bodyXml) {
  return "<OpenSimDocument Version=\"40000\"><Model name=\"m\">\n<Ground name=\"ground\"/>\n<BodySet name=\"bodyset\"><objects>\n" +
         bodyXml + "\n</objects></BodySet>\n</Model></OpenSimDocument>";
}

// A model with one body and a PinJoint "hip" whose socket elements (one a line) start at line 5.
std::string hipModel(const std::string& bodyName, const std::string& socketLines) {
  return R"(<OpenSimDocument Version="40000"><Model name="m">
<Ground name="ground"/>
<BodySet name="bodyset"><objects><Body name=")" + bodyName + R"("><mass>1</mass></Body></objects></BodySet>
<JointSet name="jointset"><objects><PinJoint name="hip">
)" + socketLines + R"(
<coordinates><Coordinate name="q"/></coordinates>
</PinJoint></objects></JointSet></Model></OpenSimDocument>)";
}

}  // namespace

TEST_CASE("MalformedXmlReportsFileAndLine") {
  const auto r = readModel("<OpenSimDocument Version=\"40000\">\n<Model name=\"m\">\n<BodySet>\n</Model>\n", "broken.osim");
  REQUIRE(r.diagnostics.hasErrors());
  CHECK_THAT(errors(r), Contains("broken.osim:") && Contains("malformed XML"));
  CHECK_FALSE(r.root);
}

TEST_CASE("UnknownTypeNamesTagFileLineAndSuggestion") {
  const auto r = readModel(withBody("<Body name=\"b\"><mass>1</mass></Body>") + "", "m.osim");
  CHECK_FALSE(r.diagnostics.hasErrors());
  const std::string xml =
      "<OpenSimDocument Version=\"40000\"><Model name=\"m\">\n<Ground name=\"ground\"/>\n<JointSet><objects>\n"
      "<CustomJiont name=\"knee\"/>\n<Thelen2003Muscle name=\"m1\"/>\n</objects></JointSet></Model></OpenSimDocument>";
  const auto bad = readModel(xml, "m.osim");
  const std::string e = errors(bad);
  CHECK_THAT(e, Contains("m.osim:4") && Contains("unknown type <CustomJiont>") && Contains("did you mean 'CustomJoint'"));
  CHECK_THAT(e, Contains("m.osim:5") && Contains("<Thelen2003Muscle>") && Contains("--skip-type Thelen2003Muscle"));
  CHECK(bad.diagnostics.count(Severity::Error) == 2);
}

TEST_CASE("SkippedTypesAreListedNotErrors") {
  const std::string xml =
      "<OpenSimDocument Version=\"40000\"><Model name=\"m\">\n<Ground name=\"ground\"/>\n<ForceSet><objects>\n"
      "<Thelen2003Muscle name=\"m1\"/>\n<Thelen2003Muscle name=\"m2\"/>\n</objects></ForceSet></Model></OpenSimDocument>";
  const auto r = readModel(xml, "m.osim", ReadOptions{{"Thelen2003Muscle"}});
  CHECK_FALSE(r.diagnostics.hasErrors());
  REQUIRE(r.skipped.size() == 2);
  CHECK(r.skipped[1].name == "m2");
  CHECK(r.skipped[1].where.line == 5);
}

TEST_CASE("UnknownPropertyIsReportedWithNearestName") {
  const auto r = readModel(withBody("<Body name=\"thigh\">\n<mas>3</mas>\n</Body>"));
  CHECK_THAT(errors(r), Contains("bad.osim:5") && Contains("unknown property <mas>") && Contains("did you mean 'mass'"));
}

TEST_CASE("WrongValueTypeNamesPropertyAndExpectedType") {
  const auto r = readModel(withBody("<Body name=\"thigh\">\n<mass>heavy</mass>\n</Body>"));
  CHECK_THAT(errors(r), Contains("bad.osim:5") && Contains("<mass>") && Contains("expected a number, got 'heavy'") && Contains("kg"));
}

TEST_CASE("NanValueIsRejected") {
  const auto r = readModel(withBody("<Body name=\"thigh\">\n<mass>nan</mass>\n</Body>"));
  CHECK_THAT(errors(r), Contains("bad.osim:5") && Contains("not finite"));
}

TEST_CASE("MissingRequiredValueIsReported") {
  const auto r = readModel(withBody("<Body name=\"thigh\"/>"));
  CHECK_THAT(errors(r), Contains("bad.osim:4") && Contains("missing required property <mass>"));
}

TEST_CASE("NegativeMassIsRejectedAtLoad") {
  const auto r = readModel(withBody("<Body name=\"thigh\"><mass>-2</mass></Body>"));
  CHECK_THAT(errors(r), Contains("negative"));
}

TEST_CASE("DanglingSocketPathIsReportedWithSuggestion") {
  const auto r = readModel(hipModel("femur_r", "<socket_parent_frame>/ground</socket_parent_frame>\n"
                                              "<socket_child_frame>/bodyset/femurr</socket_child_frame>"));
  CHECK_THAT(errors(r), Contains("bad.osim:6") && Contains("no component at path '/bodyset/femurr'"));
}

TEST_CASE("SocketToTheWrongKindOfComponentIsReported") {
  const std::string xml = hipModel("b", "<socket_parent_frame>/ground</socket_parent_frame>\n"
                                        "<socket_child_frame>/bodyset</socket_child_frame>");
  CHECK_THAT(errors(readModel(xml)), Contains("is a BodySet, but a PhysicalFrame is needed"));
}

TEST_CASE("AllProblemsAreReportedTogether") {
  const auto r = readModel(withBody("<Body name=\"a\">\n<mas>3</mas>\n</Body>\n<Body name=\"b\">\n<mass>x</mass>\n</Body>\n<Bdy name=\"c\"/>"));
  CHECK(r.diagnostics.count(Severity::Error) >= 4);  // unknown property, missing mass, bad value, unknown type
}

TEST_CASE("MissingFileIsReported") {
  const auto r = XmlComponentReader(test::registry()).readFile("/nonexistent/dir/model.osim", "Model");
  CHECK_THAT(errors(r), Contains("/nonexistent/dir/model.osim") && Contains("cannot open"));
}

TEST_CASE("AnOldOpenSimFormatIsReadThroughTheConversionWithOneWarning") {
  // OpenSim 2.x and 3.x models are converted on read (OpenSim3ModelUpdate.h); what is left is the one type of
  // pendulum.osim KneeSim does not have, at its line.
  const std::string pendulum = test::realData("opensim-core-tests/pendulum.osim");
  if (pendulum.empty()) return;
  const auto r = XmlComponentReader(test::registry()).readFile(pendulum, "Model");
  CHECK(r.diagnostics.count(Severity::Error) == 1);
  CHECK_THAT(errors(r), Contains("pendulum.osim:12") && Contains("BodyDragForce"));
  CHECK(r.diagnostics.count(Severity::Warning) == 1);
  CHECK_THAT(r.diagnostics.format(Severity::Warning), Contains("Version 20001") && Contains("converted on read to the OpenSim 4.0 layout"));
}

TEST_CASE("RenamedJointTypeInGait2354IsReportedAtItsLine") {
  const std::string original = test::realData("gait2354/gait2354_simbody.osim");
  if (original.empty()) return;
  std::string text = test::readFileText(original);
  const std::string tag = "<CustomJoint name=\"knee_r\">";
  const auto at = text.find(tag);
  REQUIRE(at != std::string::npos);
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  text.replace(at, tag.size(), "<KneeJointX name=\"knee_r\">");
  const auto close = text.find("</CustomJoint>", at);
  text.replace(close, 14, "</KneeJointX>");
  const std::string copy = test::tempDirectory("gait-renamed") + "/gait2354_renamed.osim";
  test::writeFile(copy, text);
  const auto r = XmlComponentReader(test::registry(), ReadOptions{{"Thelen2003Muscle"}}).readFile(copy, "Model");
  CHECK_THAT(errors(r), Contains("gait2354_renamed.osim:" + std::to_string(line)) && Contains("<KneeJointX>"));
}

// ----- Hostile but realistic input (issue 14): each a reproducer of a crash or a misleading report.

TEST_CASE("FileWithOnlyAnXmlDeclarationHasNoRootElement") {
  // Dereferenced a null root element (SIGSEGV).
  for (const std::string xml : {"<?xml version=\"1.0\"?>", "<?xml version=\"1.0\"?>\n<!-- only a comment -->\n"}) {
    const auto r = readModel(xml, "decl.osim");
    CHECK_THAT(errors(r), Contains("decl.osim: error: no root element (the file holds only a declaration or comments)"));
    CHECK(r.diagnostics.count(Severity::Error) == 1);
    CHECK_FALSE(r.root);
  }
}

TEST_CASE("EmptyModelFileIsCalledEmpty") {
  CHECK_THAT(errors(readModel("", "empty.osim")), Contains("empty.osim: error: the file is empty"));
}

TEST_CASE("SetupFileWithOnlyAnXmlDeclarationIsAnInputErrorNotACrash") {
  const std::string dir = test::tempDirectory("decl_setup");
  test::writeFile(dir + "/setup.xml", "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!-- nothing -->\n");
  try {
    runToolSetup(dir + "/setup.xml", test::registry(), test::pluginLoader(), ToolOptions{});
    FAIL("the setup file was accepted");
  } catch (const InputError& e) {
    CHECK_THAT(std::string(e.what()), Contains("setup.xml") && Contains("no root element"));
  }
}

TEST_CASE("PathThatIsADirectoryIsCalledADirectoryNotMalformedXml") {
  const std::string dir = test::tempDirectory("dir_model");
  const auto r = XmlComponentReader(test::registry()).readFile(dir, "Model");
  CHECK_THAT(errors(r), Contains(dir + " is a directory, not a file"));
  CHECK_THAT(errors(r), !Contains("malformed"));
  try {
    runToolSetup(dir, test::registry(), test::pluginLoader(), ToolOptions{});
    FAIL("a directory was run as a setup file");
  } catch (const InputError& e) {
    CHECK_THAT(std::string(e.what()), Contains(dir + " is a directory, not a file"));
  }
}

TEST_CASE("PropertyGivenTwiceIsAnErrorAtTheSecondNamingTheFirst") {
  // The second <mass> silently won.
  const auto r = readModel(withBody("<Body name=\"thigh\">\n<mass>3.6</mass>\n<mass>99</mass>\n</Body>"));
  CHECK_THAT(errors(r), Contains("bad.osim:6") && Contains("<mass> of Body 'thigh' is given twice (first at line 5)"));
  CHECK(r.diagnostics.count(Severity::Error) == 1);
}

TEST_CASE("SocketGivenTwiceIsAnError") {
  const std::string xml = hipModel("b", "<socket_parent_frame>/ground</socket_parent_frame>\n"
                                        "<socket_child_frame>/bodyset/b</socket_child_frame>\n"
                                        "<socket_parent_frame>/bodyset/b</socket_parent_frame>");
  CHECK_THAT(errors(readModel(xml)), Contains("bad.osim:7") && Contains("<socket_parent_frame>") &&
                                         Contains("given twice (first at line 5)"));
}

TEST_CASE("TwoBodiesWithTheSameNameAreAnErrorNamingBothLines") {
  const auto r = readModel(withBody("<Body name=\"femur\"><mass>1</mass></Body>\n<Body name=\"femur\"><mass>2</mass></Body>"));
  CHECK_THAT(errors(r), Contains("bad.osim:5") && Contains("two <Body> named 'femur'") && Contains("lines 4 and 5"));
  CHECK(r.diagnostics.count(Severity::Error) == 1);
}

TEST_CASE("BadValueGivesOneErrorNotAlsoMissingRequired") {
  // Each was followed by a false "missing required property <mass>".
  for (const std::string value : {"heavy", "1 2", "nan", "inf", ""}) {
    INFO(value);
    const auto r = readModel(withBody("<Body name=\"thigh\">\n<mass>" + value + "</mass>\n</Body>"));
    CHECK_THAT(errors(r), Contains("bad.osim:5") && Contains("<mass>"));
    CHECK_THAT(errors(r), !Contains("missing required"));
    CHECK(r.diagnostics.count(Severity::Error) == 1);
  }
}
