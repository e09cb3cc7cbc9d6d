// tools/TibiofemoralForceReplay.h on a ball pressed into a flat insert fixed to a tilted "tibia": the compressive force
// along the tibia's long axis, per region (the contact's medial and lateral halves) and in total.
#include "TestSupport.h"
#include "geometry/MeshGenerators.h"
#include "tools/TibiofemoralForceReplay.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

using namespace kneesim;

namespace {

void writeStl(const std::string& path, const geometry::TriangleMesh& m) {
  std::ofstream out(path);
  out.precision(17);
  out << "solid generated\n";
  for (const auto& t : m.triangles) {
    out << "facet normal 0 0 0\nouter loop\n";
    for (int k = 0; k < 3; ++k) {
      const auto& v = m.vertices_B[static_cast<std::size_t>(t[k])];
      out << "vertex " << v[0] << " " << v[1] << " " << v[2] << "\n";
    }
    out << "endloop\nendfacet\n";
  }
  out << "endsolid generated\n";
}

// A tibia welded to ground tilted by `tilt` about z; on it a flat insert (casting) whose normal is the tibia's +y;
// a ball (the femoral component, target, radius 10 mm) slides along the tibia's y at `zOffset` along its z (the
// lateral side in OpenSim's right-knee axes), its coordinate `y` the distance of its centre from the insert.
std::string ballOnTiltedTibia(const std::string& dir, double tilt, double zOffset, double y) {
  return R"(<OpenSimDocument Version="40000"><Model name="tibia_ball"><Ground name="ground"/>
<BodySet name="bodyset"><objects><Body name="tibia_r"><mass>1</mass><inertia>1e-3 1e-3 1e-3 0 0 0</inertia></Body>
<Body name="femur"><mass>1</mass><inertia>1e-3 1e-3 1e-3 0 0 0</inertia></Body></objects></BodySet>
<JointSet name="jointset"><objects>
<WeldJoint name="weld"><socket_parent_frame>tilted</socket_parent_frame><socket_child_frame>tibia_frame</socket_child_frame>
<frames><PhysicalOffsetFrame name="tilted"><socket_parent>/ground</socket_parent><orientation>0 0 )" + std::to_string(tilt) + R"(</orientation></PhysicalOffsetFrame>
<PhysicalOffsetFrame name="tibia_frame"><socket_parent>/bodyset/tibia_r</socket_parent></PhysicalOffsetFrame></frames></WeldJoint>
<SliderJoint name="press"><socket_parent_frame>along_y</socket_parent_frame><socket_child_frame>ball_along_y</socket_child_frame>
<coordinates><Coordinate name="y"><default_value>)" + std::to_string(y) + R"(</default_value></Coordinate></coordinates>
<frames><PhysicalOffsetFrame name="along_y"><socket_parent>/bodyset/tibia_r</socket_parent><translation>0 0 )" + std::to_string(zOffset) +
         R"(</translation><orientation>0 0 1.5707963267948966</orientation></PhysicalOffsetFrame>
<PhysicalOffsetFrame name="ball_along_y"><socket_parent>/bodyset/femur</socket_parent><orientation>0 0 1.5707963267948966</orientation></PhysicalOffsetFrame></frames>
</SliderJoint></objects></JointSet>
<ContactGeometrySet name="contactgeometryset"><objects>
<Smith2018ContactMesh name="femur_implant"><socket_frame>/bodyset/femur</socket_frame><mesh_file>)" + dir + R"(/ball.stl</mesh_file>
<elastic_modulus>5e6</elastic_modulus><poissons_ratio>0.45</poissons_ratio><thickness>0.002</thickness></Smith2018ContactMesh>
<Smith2018ContactMesh name="tibia_implant"><socket_frame>/bodyset/tibia_r</socket_frame><orientation>-1.5707963267948966 0 0</orientation><mesh_file>)" + dir +
         R"(/insert.stl</mesh_file><elastic_modulus>5e6</elastic_modulus><poissons_ratio>0.45</poissons_ratio><thickness>0.002</thickness></Smith2018ContactMesh>
</objects></ContactGeometrySet>
<ForceSet name="forceset"><objects><Smith2018ArticularContactForce name="knee_contact">
<socket_casting_mesh>/contactgeometryset/tibia_implant</socket_casting_mesh><socket_target_mesh>/contactgeometryset/femur_implant</socket_target_mesh>
<min_proximity>0</min_proximity><max_proximity>0.004</max_proximity><elastic_foundation_formulation>linear</elastic_foundation_formulation>
<use_lumped_contact_model>true</use_lumped_contact_model></Smith2018ArticularContactForce></objects></ForceSet></Model></OpenSimDocument>)";
}

// Written once for every case (the 160 x 160 grid takes a while).
const std::string& meshes() {
  static const std::string dir = [] {
    const std::string d = test::tempDirectory("tibiofemoral");
    writeStl(d + "/ball.stl", geometry::makeIcosphere(0.01, 5));
    writeStl(d + "/insert.stl", geometry::makeGridPatch(160, 160, 0.04, 0.04));
    return d;
  }();
  return dir;
}

struct Pressed {
  TibiofemoralForceRow probe;
  double medialNormal = 0, lateralNormal = 0;  // the contact's own REGION_force outputs (sums of p A)
};

Pressed press(const std::string& dir, double tilt, double zOffset) {
  test::pluginLoader().load(std::string(KNEESIM_PLUGIN_DIR) + "/libkneesim_contact.so");
  auto model = test::modelFromXml(ballOnTiltedTibia(dir, tilt, zOffset, 0.01 - 2e-4), dir + "/tibia_ball.osim");
  model->build();
  SimTK::State s = model->initialState();
  s.setTime(1.25);
  model->system().realize(s, SimTK::Stage::Velocity);
  const TibiofemoralForceProbe probe(*model, "knee_contact");
  Pressed p;
  p.probe = probe.at(s);
  for (const Force* f : model->forces()) {
    const auto names = f->outputNames();
    std::vector<double> v(names.size());
    f->computeOutputs(s, v.data());
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == "medial_force") p.medialNormal = v[i];
      if (names[i] == "lateral_force") p.lateralNormal = v[i];
    }
  }
  return p;
}

}  // namespace

TEST_CASE("APressedInsertIsInCompressionAlongTheTibiasAxisWhateverTheTibiasTilt") {
  const std::string& dir = meshes();
  const Pressed level = press(dir, 0, 0), tilted = press(dir, 0.4, 0);
  INFO("level: medial " << level.probe.medial << " lateral " << level.probe.lateral << " N; tilted total " << tilted.probe.total);
  CHECK(level.probe.time == 1.25);
  CHECK(level.probe.total > 1);  // 0.2 mm into a 4 mm layer of 5 MPa: tens of newtons
  // The insert is flat and normal to the tibia's axis: every p A acts along it, so the projection is the normal sum.
  CHECK(level.probe.medial == Approx(level.medialNormal).epsilon(1e-9));
  CHECK(level.probe.lateral == Approx(level.lateralNormal).epsilon(1e-9));
  CHECK(level.probe.total == Approx(level.probe.medial + level.probe.lateral).epsilon(1e-12));
  // Tilting the tibia (and all on it) in ground changes nothing in the tibia's frame.
  CHECK(tilted.probe.total == Approx(level.probe.total).epsilon(1e-6));
}

TEST_CASE("ABallPressedOnTheLateralSideLoadsTheLateralCompartmentMore") {
  const std::string& dir = meshes();
  const Pressed centred = press(dir, 0, 0), lateral = press(dir, 0, 0.001);
  INFO("centred " << centred.probe.medial << " / " << centred.probe.lateral << " N, 1 mm lateral " << lateral.probe.medial << " / "
                  << lateral.probe.lateral << " N");
  // The region plane runs through the insert's centroid: a centred ball loads both halves alike (to the mesh's grain).
  CHECK(centred.probe.medial == Approx(centred.probe.lateral).epsilon(0.05));
  CHECK(lateral.probe.lateral > 2 * lateral.probe.medial);
  CHECK(lateral.probe.total == Approx(centred.probe.total).epsilon(0.02));  // the same depth, the same force
}

TEST_CASE("AProbeOfAContactTheModelLacksNamesTheContactsItHas") {
  const std::string& dir = meshes();
  test::pluginLoader().load(std::string(KNEESIM_PLUGIN_DIR) + "/libkneesim_contact.so");
  auto model = test::modelFromXml(ballOnTiltedTibia(dir, 0, 0, 0.01), dir + "/tibia_ball.osim");
  model->build();
  CHECK_THROWS_WITH(TibiofemoralForceProbe(*model, "tf_contact"),
                    Catch::Contains("no force 'tf_contact'") && Catch::Contains("knee_contact") && Catch::Contains("contact_force"));
  CHECK_THROWS_WITH(TibiofemoralForceProbe(*model, "knee_contact", SimTK::Vec3(0)), Catch::Contains("tibia_long_axis"));
}
