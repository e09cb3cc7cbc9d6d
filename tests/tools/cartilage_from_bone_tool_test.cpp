// CartilageFromBoneTool on the model it exists for: Lenhart 2015, whose femoral cartilage mesh is not public.
// From the femur's subchondral bone it grows the cartilage and writes a copy of the model that uses it; the
// copy reads without error (the original cannot), and the new surface faces the tibial cartilage.
#include "RealData.h"
#include "TestSupport.h"

#include "framework/XmlComponentReader.h"
#include "geometry/CartilageThickness.h"
#include "geometry/MeshLoader.h"
#include "tools/CartilageFromBoneTool.h"
#include "tools/ModelLoading.h"

#include <SimTKcommon.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>

using namespace kneesim;
namespace fs = std::filesystem;

namespace {

void loadModelPlugins() {
  static const bool loaded = [] {
    test::loadMusclePlugins();
    test::pluginLoader().load(std::string(KNEESIM_PLUGIN_DIR) + "/libkneesim_contact.so");
    return true;
  }();
  (void)loaded;
}

// The tool read from a setup file in a fresh folder (so its errors name that file and line).
std::unique_ptr<CartilageFromBoneTool> toolFromSetup(const std::string& tag, const std::string& body, std::string& setupFile) {
  const std::string dir = test::tempDirectory(tag);
  setupFile = dir + "/setup.xml";
  test::writeFile(setupFile, "<CartilageFromBoneTool name=\"femur_cartilage_grown\">\n" + body + "</CartilageFromBoneTool>\n");
  XmlComponentReader reader(test::registry());
  ReadResult read = reader.readFile(setupFile, "CartilageFromBoneTool");
  if (read.diagnostics.hasErrors()) throw InputError("setup", read.diagnostics);
  return std::unique_ptr<CartilageFromBoneTool>(static_cast<CartilageFromBoneTool*>(read.root.release()));
}

ToolOptions quiet() {
  ToolOptions o;
  o.quiet = true;
  return o;
}

}  // namespace

TEST_CASE("Lenhart2015GetsAFemoralCartilageGrownOnItsSubchondralBoneAndThenLoads") {
  const std::string data = test::realData("lenhart2015");
  if (data.empty()) return;
  loadModelPlugins();
  // The original does not load: its femoral cartilage mesh is missing.
  CHECK_THROWS_WITH(loadModel(data + "/lenhart2015.osim", test::registry()), Catch::Contains("lenhart2015-R-femur-cartilage.stl"));

  std::string setup;
  const auto tool = toolFromSetup("cartilage_from_bone_lenhart",
                                  "<bone_mesh_file>" + data + "/Geometry/lenhart2015-R-femur-subchondral-bone.stl</bone_mesh_file>\n"
                                  "<model_file>" + data + "/lenhart2015.osim</model_file>\n<contact_mesh>femur_cartilage</contact_mesh>\n",
                                  setup);
  const CartilageFromBoneResult r = tool->grow(test::registry(), quiet());
  CHECK(r.triangles == 19229);  // the bone patch's triangles, in its order
  CHECK(r.minThickness == Approx(1.5e-3));  // the rim: half of the 3 mm interior
  CHECK(r.maxThickness == Approx(3e-3));
  REQUIRE(fs::exists(r.modelFile));
  CHECK(fs::path(r.modelFile).parent_path() == fs::path(setup).parent_path() / "ResultsCartilage");
  const LoadedModel copy = loadModel(r.modelFile, test::registry());  // throws with every error if it does not read
  CHECK_FALSE(copy.diagnostics.hasErrors());

  // The grown surface lies on the joint's side of the bone, one thickness out: rays from the tibial cartilage
  // along its normal (out of it, towards the femur), at the model's default pose, meet the grown surface about
  // 3 mm before the bone (the interior thickness; less at the rim, more where the ray runs oblique). A surface
  // grown into the bone would be met 3 mm after it.
  Model& model = *copy.model;
  model.build();
  SimTK::State s = model.initialState();
  model.system().realize(s, SimTK::Stage::Position);
  const auto frameOf = [&](const std::string& name) -> SimTK::Transform {
    for (Body* b : model.bodies())
      if (b->name() == name) return model.buildContext().mobilizedBody(*b).getBodyTransform(s);
    FAIL("no body " << name);
    return {};
  };
  const SimTK::Transform X_FT = ~frameOf("femur_distal_r") * frameOf("tibia_proximal_r");
  const geometry::TriangleMesh tibia_T = geometry::loadMesh(data + "/Geometry/lenhart2015-R-tibia-cartilage.stl");
  const auto toGrown = geometry::makeBruteForceRayHitDistance(geometry::loadMesh(r.meshFile));
  const auto toBone = geometry::makeBruteForceRayHitDistance(geometry::loadMesh(data + "/Geometry/lenhart2015-R-femur-subchondral-bone.stl"));
  std::vector<double> boneMinusGrown;
  for (std::size_t t = 0; t < tibia_T.triangles.size(); t += 10) {
    const geometry::Vec3& c = tibia_T.centroids_B[t];
    const geometry::Vec3& n = tibia_T.normals_B[t];
    const SimTK::Vec3 p_F = X_FT * SimTK::Vec3(c.x(), c.y(), c.z());
    const SimTK::Vec3 n_F = X_FT.R() * SimTK::Vec3(n.x(), n.y(), n.z());
    const geometry::Vec3 origin(p_F[0], p_F[1], p_F[2]), direction(n_F[0], n_F[1], n_F[2]);
    const auto grown = toGrown(origin, direction), bone = toBone(origin, direction);
    if (grown && bone && *grown < 0.02 && *bone < 0.02) boneMinusGrown.push_back(*bone - *grown);
  }
  REQUIRE(boneMinusGrown.size() > 100);
  std::sort(boneMinusGrown.begin(), boneMinusGrown.end());
  const double median = boneMinusGrown[boneMinusGrown.size() / 2];
  INFO(boneMinusGrown.size() << " tibial rays meet both; the bone lies " << median * 1e3 << " mm (median) beyond the grown surface");
  CHECK(median > 2.0e-3);
  CHECK(median < 4.5e-3);  // 3 mm at up to 45 degrees of obliquity
  // A thickness map file that does not fit the bone is an error naming both files.
  std::string setup2;
  const auto badMap = toolFromSetup("cartilage_from_bone_map",
                                    "<bone_mesh_file>" + data + "/Geometry/lenhart2015-R-femur-subchondral-bone.stl</bone_mesh_file>\n"
                                    "<thickness_map_file>map.txt</thickness_map_file>\n",
                                    setup2);
  test::writeFile((fs::path(setup2).parent_path() / "map.txt").string(), "0.002\n0.002\n");
  CHECK_THROWS_WITH(badMap->grow(test::registry(), quiet()), Catch::Contains("setup.xml:3") && Catch::Contains("2 values") &&
                                                                  Catch::Contains("9837 vertices"));
}

TEST_CASE("ACartilageFromBoneSetupWithAThicknessInMillimetresOrAModelWithoutItsMeshIsRejectedWithItsLine") {
  const std::string setup = test::tempDirectory("cartilage_from_bone_bad") + "/setup.xml";
  test::writeFile(setup, "<CartilageFromBoneTool name=\"femur\">\n<bone_mesh_file>bone.stl</bone_mesh_file>\n<thickness>3</thickness>\n"
                         "<model_file>knee.osim</model_file>\n</CartilageFromBoneTool>\n");
  const std::string text = XmlComponentReader(test::registry()).readFile(setup, "CartilageFromBoneTool").diagnostics.format();
  CHECK_THAT(text, Catch::Contains("setup.xml:3") && Catch::Contains("in metres"));
  CHECK_THAT(text, Catch::Contains("setup.xml:4") && Catch::Contains("model_file and contact_mesh go together"));
}
