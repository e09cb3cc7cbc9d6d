// OpenSim 3.x and 2.x model files read as the OpenSim 4.0 model they stand for (framework/OpenSim3ModelUpdate.h):
// the values checked here are read by hand from the files in ../shared/data/opensim-core-tests.
#include "TestSupport.h"
#include "framework/OpenSim3ModelUpdate.h"
#include "framework/XmlComponentReader.h"
#include "tools/ModelLoading.h"

#include <catch2/catch.hpp>
#include <tinyxml2.h>

#include <cmath>

using namespace kneesim;

namespace {

const PhysicalOffsetFrame& offsetFrame(const PhysicalFrame& frame) {
  const auto* offset = dynamic_cast<const PhysicalOffsetFrame*>(&frame);
  REQUIRE(offset);
  return *offset;
}

void checkVec3(const Vec3d& actual, const Vec3d& expected) {
  for (int i = 0; i < 3; ++i) CHECK(actual[i] == Approx(expected[i]).margin(1e-12));
}

// The block of block_hanging_from_muscle.osim: 1 kg, inertia 0.01666667 about each axis.
constexpr double kBlockInertia = 0.01666667;
constexpr double kQuarterTurn = 1.57079632679;  // orientation_in_parent and orientation: 0 0 1.57079632679

}  // namespace

TEST_CASE("TheOpenSim3BlockModelReadsAsItsBodiesJointFramesAndCoordinate") {
  const std::string path = test::realData("opensim-core-tests/block_hanging_from_muscle.osim");
  if (path.empty()) return;
  test::loadMusclePlugins();  // its Thelen2003Muscle
  ModelLoadOptions options;
  LoadedModel loaded = loadModel(path, test::registry(), options);
  Model& model = *loaded.model;

  // Bodies: the 3.x "ground" body is the model's Ground; "block" keeps its mass and inertia.
  REQUIRE(model.ground);
  REQUIRE(model.bodies().size() == 1);
  const Body& block = *model.bodies()[0];
  CHECK(block.name() == "block");
  CHECK(block.mass() == 1.0);
  const std::vector<double> inertia{kBlockInertia, kBlockInertia, kBlockInertia, 0, 0, 0};
  CHECK(block.inertia() == inertia);

  // The SliderJoint moved into the JointSet, between an offset frame on ground and one on the block.
  REQUIRE(model.joints().size() == 1);
  const Joint& joint = *model.joints()[0];
  CHECK(joint.name() == "ground_block");
  CHECK(joint.typeName() == std::string("SliderJoint"));
  const PhysicalOffsetFrame& parent = offsetFrame(joint.parentFrame.get());
  const PhysicalOffsetFrame& child = offsetFrame(joint.childFrame.get());
  CHECK(parent.name() == "ground_offset");
  CHECK(&parent.baseFrame() == model.ground.get());
  checkVec3(parent.translation(), {0, 0, 0});
  checkVec3(parent.orientation(), {0, 0, kQuarterTurn});
  CHECK(child.name() == "block_offset");
  CHECK(&child.baseFrame() == &block);
  checkVec3(child.translation(), {0, 0, 0});
  checkVec3(child.orientation(), {0, 0, kQuarterTurn});

  // The coordinate, from the joint's CoordinateSet.
  REQUIRE(model.coordinates().size() == 1);
  const Coordinate& ty = *model.coordinates()[0];
  CHECK(ty.name() == "block_ty");
  CHECK(ty.defaultValue() == -0.453943080260763);
  CHECK(ty.range() == std::vector<double>{-0.5, -0.1});
  CHECK(ty.clamped());
  CHECK_FALSE(ty.locked());

  // Both frames turn X onto ground's Y, so the slider hangs the block straight below ground's origin, and the
  // muscle's block point (0 0.1 0) is 0.1 m above the block: 0.3539 m below its ground point (0 0 0).
  model.build();
  const SimTK::State s = model.initialState();
  CHECK(model.coordinateValue(s, ty) == -0.453943080260763);
  const SimTK::MobilizedBody& mobod = model.buildContext().mobilizedBody(block);
  const SimTK::Vec3 p_G_block = mobod.getBodyOriginLocation(s);
  CHECK(p_G_block[0] == Approx(0).margin(1e-11));  // the file's quarter turn is pi/2 to 1e-11
  CHECK(p_G_block[1] == Approx(-0.453943080260763).epsilon(1e-12));
  CHECK(p_G_block[2] == Approx(0).margin(1e-12));
  const SimTK::Vec3 p_G_insertion = mobod.findStationLocationInGround(s, SimTK::Vec3(0, 0.1, 0));
  CHECK(p_G_insertion[1] == Approx(-0.353943080260763).epsilon(1e-12));
}

TEST_CASE("TheOpenSim3BlockModelsPathPointsNameTheirBodiesAsFramePaths") {
  // The muscle's path is checked in the converted XML, since the muscle itself is not read here.
  const std::string path = test::realData("opensim-core-tests/block_hanging_from_muscle.osim");
  if (path.empty()) return;
  tinyxml2::XMLDocument doc;
  REQUIRE(doc.LoadFile(path.c_str()) == tinyxml2::XML_SUCCESS);
  tinyxml2::XMLElement* model = doc.RootElement()->FirstChildElement("Model");
  OpenSim3Update update;
  DiagnosticList diagnostics;
  updateOpenSim3Model(*model, 30000, path, update, diagnostics);
  CHECK_FALSE(diagnostics.hasErrors());

  const tinyxml2::XMLElement* geometryPath =
      model->FirstChildElement("ForceSet")->FirstChildElement("objects")->FirstChildElement("Thelen2003Muscle")->FirstChildElement("GeometryPath");
  REQUIRE(geometryPath);
  CHECK_FALSE(geometryPath->FirstChildElement("VisibleObject"));
  const tinyxml2::XMLElement* points = geometryPath->FirstChildElement("PathPointSet")->FirstChildElement("objects");
  const tinyxml2::XMLElement* p1 = points->FirstChildElement("PathPoint");
  REQUIRE(p1);
  const tinyxml2::XMLElement* p2 = p1->NextSiblingElement("PathPoint");
  REQUIRE(p2);
  CHECK(std::string(p1->Attribute("name")) == "muscle-P1");
  CHECK(std::string(p1->FirstChildElement("socket_parent_frame")->GetText()) == "/ground");
  CHECK(std::string(p1->FirstChildElement("location")->GetText()) == " 0 0 0");
  CHECK(p1->FirstChildElement("socket_parent_frame")->GetLineNum() == 156);  // <body>ground</body> in the file
  CHECK(std::string(p2->FirstChildElement("socket_parent_frame")->GetText()) == "/bodyset/block");
  CHECK(std::string(p2->FirstChildElement("location")->GetText()) == " 0 0.1 0");
  CHECK_FALSE(p1->FirstChildElement("body"));
}

TEST_CASE("TheOpenSim2PendulumHangsHalfAMetreFromItsPinAtItsDefaultAngle") {
  const std::string path = test::realData("opensim-core-tests/pendulum.osim");
  if (path.empty()) return;
  ModelLoadOptions options;
  options.skipTypes = {"BodyDragForce"};  // not a KneeSim type
  LoadedModel loaded = loadModel(path, test::registry(), options);
  Model& model = *loaded.model;
  REQUIRE(model.bodies().size() == 1);
  const Body& pend = *model.bodies()[0];
  CHECK(pend.mass() == 0.75);
  CHECK(pend.inertia() == std::vector<double>{0.025, 0.025, 0.025, 0, 0, 0});
  const Joint& pin = *model.joints().at(0);
  CHECK(pin.typeName() == std::string("CustomJoint"));
  checkVec3(offsetFrame(pin.childFrame.get()).translation(), {0, 0.5, 0});
  const Coordinate& r1 = *model.findCoordinate("r1_z");
  CHECK(r1.defaultValue() == 1.570796327);
  CHECK(r1.range() == std::vector<double>{-3.141592654, 3.141592654});
  CHECK_FALSE(r1.clamped());

  // The pin is 0.5 m above the body origin (location 0 0.5 0); turned 90 degrees about Z it lies along ground +X.
  model.build();
  const SimTK::State s = model.initialState();
  const SimTK::Vec3 p_G = model.buildContext().mobilizedBody(pend).getBodyOriginLocation(s);
  CHECK(p_G[0] == Approx(0.5).epsilon(1e-9));
  CHECK(p_G[1] == Approx(0).margin(1e-9));
}

TEST_CASE("TheOpenSim2BouncingBallHasASixCoordinateFreeJointOnGround") {
  const std::string path = test::realData("opensim-core-tests/BouncingBallModelEF.osim");
  if (path.empty()) return;
  ModelLoadOptions options;
  options.skipTypes = {"ElasticFoundationForce", "ContactHalfSpace", "ContactMesh"};  // OpenSim's contact, not KneeSim's
  LoadedModel loaded = loadModel(path, test::registry(), options);
  Model& model = *loaded.model;
  const Joint& free = *model.joints().at(0);
  CHECK(free.typeName() == std::string("FreeJoint"));
  CHECK(&free.parentFrame.get().baseFrame() == model.ground.get());
  std::vector<std::string> names;
  for (const Coordinate* c : model.coordinates()) names.push_back(c->name());
  CHECK(names == std::vector<std::string>{"ball_rx", "ball_ry", "ball_rz", "ball_tx", "ball_ty", "ball_tz"});
  CHECK(model.findCoordinate("ball_ty")->range() == std::vector<double>{-1, 2});
  CHECK(model.bodies().at(0)->inertia() == std::vector<double>{1, 1, 1, 0, 0, 0});
  model.build();
}

namespace {

// An OpenSim 3.x model with ground and one body on a pin; `jointXml` is the inside of its PinJoint. Line 4 is
// <Body name="b">, line 5 its inertia_xx, line 6 the PinJoint, and jointXml starts on line 7.
std::string opensim3Model(const std::string& jointXml, const std::string& inertiaXx = "0.1") {
  return "<?xml version=\"1.0\"?>\n"
         "<OpenSimDocument Version=\"30000\"><Model name=\"m\"><BodySet><objects>\n"
         "<Body name=\"ground\"><mass>0</mass><Joint/></Body>\n"
         "<Body name=\"b\"><mass>1</mass>\n"
         "<inertia_xx>" + inertiaXx + "</inertia_xx><inertia_yy>0.1</inertia_yy><inertia_zz>0.1</inertia_zz>\n"
         "<Joint><PinJoint name=\"pin\">\n" +
         jointXml +
         "\n<CoordinateSet><objects><Coordinate name=\"q\"/></objects></CoordinateSet>\n"
         "</PinJoint></Joint></Body></objects></BodySet></Model></OpenSimDocument>\n";
}

std::string readErrors(const std::string& xml) {
  XmlComponentReader reader(test::registry());
  return reader.readString(xml, "old.osim", "Model").diagnostics.format(Severity::Error);
}

}  // namespace

TEST_CASE("AnErrorInAConvertedOpenSim3JointNamesTheLineTheUserWrote") {
  SECTION("a parent body that does not exist") {
    const std::string errors = readErrors(opensim3Model("<parent_body>femur</parent_body>"));
    INFO(errors);
    CHECK(errors.find("old.osim:7:") != std::string::npos);
    CHECK(errors.find("/bodyset/femur") != std::string::npos);
  }
  SECTION("a location in the parent that is not three numbers") {
    const std::string errors =
        readErrors(opensim3Model("<parent_body>ground</parent_body>\n<location_in_parent>0 0 x</location_in_parent>"));
    INFO(errors);
    CHECK(errors.find("old.osim:8:") != std::string::npos);
    CHECK(errors.find("translation") != std::string::npos);
  }
  SECTION("an inertia that is not a number") {
    const std::string errors = readErrors(opensim3Model("<parent_body>ground</parent_body>", "heavy"));
    INFO(errors);
    CHECK(errors.find("old.osim:5:") != std::string::npos);
  }
  SECTION("a well-formed one reads with no error and one conversion warning") {
    XmlComponentReader reader(test::registry());
    const ReadResult read = reader.readString(opensim3Model("<parent_body>ground</parent_body>"), "old.osim", "Model");
    CHECK_FALSE(read.diagnostics.hasErrors());
    CHECK(read.diagnostics.count(Severity::Warning) == 1);
  }
}

TEST_CASE("AReversedOpenSim3JointSwapsItsFramesAndAMarkerNamesItsBodyAsAFramePath") {
  // reverse=true: the 3.x joint's coordinates move the parent relative to the child, so the 4.0 joint has the
  // child's frame as its parent frame (Model::build then mounts it as a reversed mobilizer).
  const std::string xml =
      "<?xml version=\"1.0\"?>\n"
      "<OpenSimDocument Version=\"30000\"><Model name=\"m\"><BodySet><objects>\n"
      "<Body name=\"ground\"><mass>0</mass><Joint/></Body>\n"
      "<Body name=\"b\"><mass>1</mass><inertia_xx>0.1</inertia_xx><inertia_yy>0.1</inertia_yy><inertia_zz>0.1</inertia_zz>\n"
      "<Joint><PinJoint name=\"pin\"><parent_body>ground</parent_body><location_in_parent>0 1 0</location_in_parent>\n"
      "<CoordinateSet><objects><Coordinate name=\"q\"><default_value>0.3</default_value></Coordinate></objects></CoordinateSet>\n"
      "<reverse>true</reverse></PinJoint></Joint></Body></objects></BodySet>\n"
      "<MarkerSet><objects><Marker name=\"tip\"><body>b</body><location>0 -0.5 0</location><fixed>false</fixed></Marker></objects></MarkerSet>\n"
      "</Model></OpenSimDocument>\n";
  XmlComponentReader reader(test::registry());
  ReadResult read = reader.readString(xml, "reversed.osim", "Model");
  INFO(read.diagnostics.format(Severity::Info));
  REQUIRE_FALSE(read.diagnostics.hasErrors());
  auto model = std::unique_ptr<Model>(static_cast<Model*>(read.root.release()));
  const Joint& pin = *model->joints().at(0);
  CHECK(pin.parentFrame.get().name() == "b_offset");
  CHECK(&pin.parentFrame.get().baseFrame() == model->bodies().at(0));
  CHECK(pin.childFrame.get().name() == "ground_offset");
  checkVec3(offsetFrame(pin.childFrame.get()).translation(), {0, 1, 0});
  REQUIRE(model->markerSet);
  const Marker& tip = *model->markerSet.get()->objects.begin()[0];
  CHECK(&tip.parentFrame.get() == model->bodies().at(0));
  model->build();
  // The pin is at ground (0 1 0) either way: b's origin stays there whatever q is.
  const SimTK::State s = model->initialState();
  const SimTK::Vec3 p_G = model->buildContext().mobilizedBody(*model->bodies().at(0)).getBodyOriginLocation(s);
  CHECK(p_G[1] == Approx(1).epsilon(1e-12));
}
