// An .osim file's <defaults> block (OpenSim 4, as DM.osim and lenhart2015.osim have it): every object of a type
// takes its default's values unless it gives them itself, at any depth; a default of a type we do not know is one
// warning, a default nobody uses is fine.
#include "TestSupport.h"
#include "framework/XmlComponentReader.h"
#include "model/Coordinate.h"
#include "model/Frame.h"
#include "model/Model.h"

#include <catch2/catch.hpp>

using namespace kneesim;
using Catch::Contains;

namespace {

ReadResult readModel(const std::string& xml) {
  return XmlComponentReader(test::registry()).readString(xml, "defaults.osim", "Model");
}

// <defaults> on lines 3.., then two bodies "a" and "b" whose contents are given, then two PinJoints (coordinates q0, q1).
std::string modelWith(const std::string& defaults, const std::string& bodyA, const std::string& bodyB,
                      const std::string& coordinateQ1 = "") {
  return "<OpenSimDocument Version=\"40000\"><Model name=\"m\">\n<defaults>\n" + defaults +
         "\n</defaults>\n<Ground name=\"ground\"/>\n<BodySet name=\"bodyset\"><objects>\n<Body name=\"a\">" + bodyA +
         "</Body>\n<Body name=\"b\">" + bodyB +
         "</Body>\n</objects></BodySet>\n<JointSet name=\"jointset\"><objects><PinJoint name=\"hip\">\n"
         "<socket_parent_frame>/ground</socket_parent_frame><socket_child_frame>/bodyset/a</socket_child_frame>\n"
         "<coordinates><Coordinate name=\"q0\"/></coordinates></PinJoint>\n<PinJoint name=\"knee\">"
         "<socket_parent_frame>/bodyset/a</socket_parent_frame><socket_child_frame>/bodyset/b</socket_child_frame>\n"
         "<coordinates><Coordinate name=\"q1\">" + coordinateQ1 +
         "</Coordinate></coordinates></PinJoint>\n</objects></JointSet>\n</Model></OpenSimDocument>";
}

Body& body(const ReadResult& r, const std::string& name) {
  auto& model = static_cast<Model&>(*r.root);
  for (Body* b : model.bodies())
    if (b->name() == name) return *b;
  FAIL("no body " << name);
  throw;
}

Coordinate& coordinate(const ReadResult& r, const std::string& name) {
  Coordinate* c = static_cast<Model&>(*r.root).findCoordinate(name);
  REQUIRE(c);
  return *c;
}

}  // namespace

TEST_CASE("APropertyGivenOnlyInTheDefaultsIsUsed") {
  // Body's mass is required: the default gives it to "b", which names none.
  const auto r = readModel(modelWith("<Body name=\"default\"><mass>3.5</mass></Body>", "<mass>1</mass>", ""));
  INFO(r.diagnostics.format(Severity::Info));
  REQUIRE_FALSE(r.diagnostics.hasErrors());
  CHECK(body(r, "b").mass() == 3.5);  // exact: the same text parsed
}

TEST_CASE("AValueTheObjectSetsItselfWinsOverTheDefault") {
  const auto r = readModel(modelWith("<Body name=\"default\"><mass>3.5</mass><mass_center>0 1 0</mass_center></Body>",
                                     "<mass>1</mass>", "<mass_center>0 0 2</mass_center>"));
  REQUIRE_FALSE(r.diagnostics.hasErrors());
  CHECK(body(r, "a").mass() == 1.0);
  CHECK(body(r, "a").massCenter()[1] == 1.0);  // not given by "a": the default's
  CHECK(body(r, "b").mass() == 3.5);
  CHECK(body(r, "b").massCenter()[1] == 0.0);  // "b" gives its own centre
  CHECK(body(r, "b").massCenter()[2] == 2.0);
}

TEST_CASE("DefaultsReachObjectsNestedInsideOthers") {
  // Coordinates sit in a joint's list in the joint set: the default reaches them there.
  const auto r = readModel(modelWith("<Coordinate name=\"default\"><default_value>0.25</default_value>"
                                     "<range>-1 1</range></Coordinate>",
                                     "<mass>1</mass>", "<mass>1</mass>", "<default_value>-0.5</default_value>"));
  INFO(r.diagnostics.format(Severity::Info));
  REQUIRE_FALSE(r.diagnostics.hasErrors());
  CHECK(coordinate(r, "q0").defaultValue() == 0.25);
  CHECK(coordinate(r, "q0").range()[0] == -1.0);
  CHECK(coordinate(r, "q1").defaultValue() == -0.5);
  CHECK(coordinate(r, "q1").range()[1] == 1.0);
}

TEST_CASE("ADefaultOfAnUnknownTypeIsOneWarningAndNoError") {
  const auto r = readModel(modelWith("<NotARealMuscle name=\"default\"><x>1</x></NotARealMuscle>", "<mass>1</mass>",
                                     "<mass>1</mass>"));
  CHECK_FALSE(r.diagnostics.hasErrors());
  REQUIRE(r.diagnostics.count(Severity::Warning) == 1);
  CHECK_THAT(r.diagnostics.format(Severity::Warning), Contains("defaults.osim:3") && Contains("<NotARealMuscle>"));
}

TEST_CASE("AnUnusedDefaultIsSilentlyFine") {
  // A default of a known type that no object in the model has (OpenSim writes defaults for types a model lacks).
  const auto r = readModel(modelWith("<PointActuator name=\"default\"/>", "<mass>1</mass>", "<mass>1</mass>"));
  CHECK(r.diagnostics.all().empty());
}

TEST_CASE("AWrongValueInADefaultIsReportedOnceAtItsLine") {
  // Both bodies take the bad mass; the error is the default's, once, not one per body.
  const auto r = readModel(modelWith("<Body name=\"default\">\n<mass>heavy</mass></Body>", "", ""));
  const std::string errors = r.diagnostics.format(Severity::Error);
  CHECK_THAT(errors, Contains("defaults.osim:4") && Contains("<mass>"));
  CHECK(r.diagnostics.count(Severity::Error) == 1 + 2);  // the bad value, then each body still lacks its mass
}

TEST_CASE("TwoDefaultsOfOneTypeAreAnError") {
  const auto r = readModel(modelWith("<Body name=\"default\"><mass>1</mass></Body>\n<Body name=\"default\"><mass>2</mass></Body>",
                                     "", ""));
  CHECK_THAT(r.diagnostics.format(Severity::Error), Contains("defaults.osim:4") && Contains("two default <Body>"));
}
