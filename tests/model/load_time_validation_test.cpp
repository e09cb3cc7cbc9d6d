// Models Simbody cannot build are rejected when they are read, with the file and line, instead of
// aborting (parallel joint axes) or failing with an unrelated message (a massless body with inertia).
#include "TestSupport.h"
#include "framework/XmlComponentReader.h"

#include <catch2/catch.hpp>

using namespace kneesim;

namespace {

// Ground -> body "b" through a CustomJoint whose six axes are given (rotations then translations);
// each moving axis takes its own coordinate.
std::string customJointModel(const std::string& axes, const std::string& body = "<mass>1</mass><inertia>0.1 0.1 0.1 0 0 0</inertia>") {
  return R"(<OpenSimDocument Version="40000"><Model name="m">
<Ground name="ground"/>
<BodySet name="bodyset"><objects>
<Body name="b">)" + body + R"(</Body>
</objects></BodySet>
<JointSet name="jointset"><objects>
<CustomJoint name="j"><socket_parent_frame>/ground</socket_parent_frame><socket_child_frame>/bodyset/b</socket_child_frame>
<coordinates><Coordinate name="r1"/><Coordinate name="r2"/><Coordinate name="r3"/><Coordinate name="t1"/><Coordinate name="t2"/><Coordinate name="t3"/></coordinates>
<SpatialTransform>
)" + axes + R"(
</SpatialTransform></CustomJoint>
</objects></JointSet>
</Model></OpenSimDocument>)";
}

std::string axis(const char* name, const char* coordinate, const char* direction) {
  return std::string("<TransformAxis name=\"") + name + "\"><coordinates>" + coordinate + "</coordinates><axis>" + direction +
         "</axis></TransformAxis>\n";
}

std::string sixAxes(const char* r1, const char* r2, const char* r3, const char* t1, const char* t2, const char* t3) {
  return axis("rotation1", "r1", r1) + axis("rotation2", "r2", r2) + axis("rotation3", "r3", r3) + axis("translation1", "t1", t1) +
         axis("translation2", "t2", t2) + axis("translation3", "t3", t3);
}

DiagnosticList read(const std::string& xml) {
  return XmlComponentReader(test::registry()).readString(xml, "joint.osim", "Model").diagnostics;
}

}  // namespace

TEST_CASE("ParallelTranslationAxesAreAnErrorAtTheSecondAxisLine") {
  const DiagnosticList d = read(customJointModel(sixAxes("1 0 0", "0 1 0", "0 0 1", "1 0 0", "2 0 0", "0 0 1")));
  REQUIRE(d.hasErrors());
  const std::string text = d.format();
  CHECK_THAT(text, Catch::Contains("joint.osim:") && Catch::Contains("translation axes translation1") &&
                       Catch::Contains("translation2") && Catch::Contains("parallel"));
  // The second translation axis is on line 14 of the inline model.
  CHECK_THAT(text, Catch::Contains("joint.osim:14"));
}

TEST_CASE("ParallelRotationAxesAreAnError") {
  const DiagnosticList d = read(customJointModel(sixAxes("0 0 1", "0 0 -1", "1 0 0", "1 0 0", "0 1 0", "0 0 1")));
  REQUIRE(d.hasErrors());
  CHECK_THAT(d.format(), Catch::Contains("rotation axes rotation1") && Catch::Contains("parallel"));
}

TEST_CASE("CoplanarRotationAxesAreAnError") {
  const DiagnosticList d = read(customJointModel(sixAxes("1 0 0", "0 1 0", "1 1 0", "1 0 0", "0 1 0", "0 0 1")));
  REQUIRE(d.hasErrors());
  CHECK_THAT(d.format(), Catch::Contains("lie in one plane"));
}

TEST_CASE("ZeroAndNonFiniteAxesAreErrors") {
  CHECK_THAT(read(customJointModel(sixAxes("1 0 0", "0 1 0", "0 0 1", "0 0 0", "0 1 0", "0 0 1"))).format(),
             Catch::Contains("zero axis"));
  CHECK_THAT(read(customJointModel(sixAxes("1 0 0", "0 1 0", "0 0 1", "nan 0 0", "0 1 0", "0 0 1"))).format(),
             Catch::Contains("joint.osim:"));
}

TEST_CASE("NonOrthogonalButIndependentAxesAreAccepted") {
  const DiagnosticList d = read(customJointModel(sixAxes("1 0 0", "0.3 1 0", "0 0 1", "1 0 0", "0 1 0", "0.2 0.1 1")));
  CHECK_FALSE(d.hasErrors());
  auto model = test::modelFromXml(customJointModel(sixAxes("1 0 0", "0.3 1 0", "0 0 1", "1 0 0", "0 1 0", "0.2 0.1 1")));
  CHECK_NOTHROW(model->build());
}

TEST_CASE("MasslessBodyWithInertiaIsAnErrorNamingTheBody") {
  const DiagnosticList d = read(customJointModel(sixAxes("1 0 0", "0 1 0", "0 0 1", "1 0 0", "0 1 0", "0 0 1"),
                                                 "<mass>0</mass><inertia>0.1 0.1 0.1 0 0 0</inertia>"));
  REQUIRE(d.hasErrors());
  CHECK_THAT(d.format(), Catch::Contains("Body 'b'") && Catch::Contains("mass is 0 kg but the inertia"));
}

TEST_CASE("NonFiniteMassIsAnError") {
  const DiagnosticList d = read(customJointModel(sixAxes("1 0 0", "0 1 0", "0 0 1", "1 0 0", "0 1 0", "0 0 1"),
                                                 "<mass>inf</mass><inertia>0.1 0.1 0.1 0 0 0</inertia>"));
  REQUIRE(d.hasErrors());
}
