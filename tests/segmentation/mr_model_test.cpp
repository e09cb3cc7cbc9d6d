// kneesim mr-model, as a user runs it: a small synthetic knee image (two spherical femoral condyles over a cylindrical
// tibial plateau, each with its cartilage layer, LPS), key-slice points for both cartilages, and the command segments,
// places the cartilage in the generated knee by the condyles' knee frame, writes a model that loads and runs its passive
// flexion.
#include "TestSupport.h"
#include "geometry/MeshReader.h"
#include "io/StorageReader.h"
#include "segmentation/PointsFile.h"

#include <catch2/catch.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

using namespace kneesim;
using namespace kneesim::segmentation;
using Catch::Matchers::Contains;

namespace {

// The image: slices along L (2 mm), in-slice P and S at 0.5 mm; voxel axes +L, +P, -S from the origin.
constexpr int kSlices = 41, kP = 121, kS = 181;
constexpr double kSliceSpacing = 2.0, kSpacing = 0.5;
const Eigen::Vector3d kOrigin(-40, -30, 24);  // LPS mm of voxel (0, 0, 0)
// Anatomy (LPS mm; a right knee: its medial condyle at +L): condyle bone spheres of 17 mm at L = +-20, cartilage 2.5 mm
// thick where the direction from the centre is below 0.2 of superior; the tibia a cylinder along L of radius 20 with
// 3 mm of cartilage over |P| < 15 mm, 1 mm below the femoral cartilage.
constexpr double kCondyleL = 20, kFemurBone = 17, kFemurCartilage = 2.5;
constexpr double kTibiaBone = 20, kTibiaCartilage = 3, kGap = 1;
const double kTibiaS = -(kFemurBone + kFemurCartilage + kGap + kTibiaCartilage + kTibiaBone);  // -43.5

double intensity(const Eigen::Vector3d& p) {
  constexpr double bone = 100, soft = 200, cartilage = 400;  // DESS-like contrast (SyntheticImages.h's values)
  const Eigen::Vector3d c(p[0] > 0 ? kCondyleL : -kCondyleL, 0, 0);
  const double r = (p - c).norm();
  if (r <= kFemurBone) return bone;
  if (r <= kFemurBone + kFemurCartilage && (p[2] - c[2]) < 0.2 * r) return cartilage;
  if (std::abs(p[0]) < 38) {
    const double rt = std::hypot(p[1], p[2] - kTibiaS);
    if (rt <= kTibiaBone) return bone;
    if (rt <= kTibiaBone + kTibiaCartilage && std::abs(p[1]) < 15 && std::abs(p[0]) < 37) return cartilage;
  }
  return soft;
}

Eigen::Vector3d voxelCentre(double i, double j, double k) { return kOrigin + Eigen::Vector3d(i * kSliceSpacing, j * kSpacing, -k * kSpacing); }

// The volume as a MetaImage (.mhd and raw float), partial volume from 2 x 2 x 2 sub-samples, Gaussian noise of sd 10.
void writeKneeImage(const std::string& dir) {
  std::vector<float> voxels(static_cast<std::size_t>(kSlices) * kP * kS);
  unsigned state = 12345;
  auto noise = [&] {  // sum of 4 uniforms: near-Gaussian, sd 10
    double s = 0;
    for (int n = 0; n < 4; ++n) s += ((state = state * 1664525u + 1013904223u) >> 8) / 16777216.0 - 0.5;
    return s * 10 / std::sqrt(4.0 / 12.0);
  };
  std::size_t at = 0;
  for (int k = 0; k < kS; ++k)
    for (int j = 0; j < kP; ++j)
      for (int i = 0; i < kSlices; ++i) {
        double sum = 0;
        for (int a = 0; a < 2; ++a)
          for (int b = 0; b < 2; ++b)
            for (int c = 0; c < 2; ++c) sum += intensity(voxelCentre(i - 0.25 + 0.5 * a, j - 0.25 + 0.5 * b, k - 0.25 + 0.5 * c));
        voxels[at++] = static_cast<float>(sum / 8 + noise());
      }
  std::ofstream raw(dir + "/knee.raw", std::ios::binary);
  raw.write(reinterpret_cast<const char*>(voxels.data()), static_cast<std::streamsize>(voxels.size() * sizeof(float)));
  std::ostringstream h;
  h << "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\nCompressedData = False\n"
    << "TransformMatrix = 1 0 0 0 1 0 0 0 -1\nOffset = " << kOrigin[0] << " " << kOrigin[1] << " " << kOrigin[2] << "\n"
    << "ElementSpacing = " << kSliceSpacing << " " << kSpacing << " " << kSpacing << "\nDimSize = " << kSlices << " " << kP << " " << kS
    << "\nElementType = MET_FLOAT\nElementDataFile = knee.raw\n";
  test::writeFile(dir + "/knee.mhd", h.str());
}

KeySlicePoints key(int slice, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, const Eigen::Vector3d& p3) {
  KeySlicePoints k;
  k.slice = slice;
  const Eigen::Vector3d q[3] = {p1, p2, p3};
  for (int i = 0; i < 3; ++i) k.p[static_cast<std::size_t>(i)] = {q[i][0], q[i][1], q[i][2]};
  return k;
}

// Points as a user clicks them: anterior and posterior ends of the layer at mid-thickness, the bone centre.
PointsFile kneePoints() {
  PointsFile points;
  auto& femoral = points.keySlices[CartilageKind::Femoral];
  for (int s : {3, 7, 11, 15, 17, 23, 25, 29, 33, 37}) {
    const double L = kOrigin[0] + s * kSliceSpacing, dl = L - (L > 0 ? kCondyleL : -kCondyleL);
    const double rm = 0.5 * (std::sqrt(kFemurBone * kFemurBone - dl * dl) +
                             std::sqrt(std::pow(kFemurBone + kFemurCartilage, 2) - dl * dl));
    femoral.push_back(key(s, {L, -rm, 0}, {L, 0, 0}, {L, rm, 0}));  // anterior is -P
  }
  auto& tibial = points.keySlices[CartilageKind::Tibial];
  const double rm = kTibiaBone + kTibiaCartilage / 2, a = 40 * 3.14159265358979 / 180;
  for (int s : {2, 8, 14, 20, 26, 32, 38}) {
    const double L = kOrigin[0] + s * kSliceSpacing;
    tibial.push_back(key(s, {L, -rm * std::sin(a), kTibiaS + rm * std::cos(a)}, {L, 0, kTibiaS}, {L, rm * std::sin(a), kTibiaS + rm * std::cos(a)}));
  }
  return points;
}

struct Output {
  int exitCode;
  std::string text;
};

Output runKneesim(const std::string& args) {
  const test::CommandOutput r = test::runCapturingOutput(std::string(KNEESIM_BINARY) + " " + args);
  return {r.exitCode, r.text};
}

// The synthetic knee's image, its key-slice points and a segmentation setup of them (segment.xml) in `dir`.
void writeSyntheticKneeSegmentation(const std::string& dir) {
  writeKneeImage(dir);
  writePointsFile(dir + "/points.csv", kneePoints(), {"synthetic knee (mr_model_test.cpp)"});
  test::writeFile(dir + "/segment.xml", R"(<?xml version="1.0"?>
<OpenSimDocument Version="40000">
  <SegmentationTool name="synthetic_knee">
    <image_file>knee.mhd</image_file>
    <points_file>points.csv</points_file>
    <knee_side>right</knee_side>
    <target_triangles>4000</target_triangles>
  </SegmentationTool>
</OpenSimDocument>
)");
}

}  // namespace

TEST_CASE("MrModelOfASyntheticKneeLoadsAndFlexesPassively", "[segmentation][mr_model]") {
  const std::string dir = test::tempDirectory("mr_model");
  writeSyntheticKneeSegmentation(dir);
  const std::string out = dir + "/mr";
  const Output r = runKneesim("mr-model '" + dir + "/segment.xml' '" + out + "' --flexion-end 10 --flexion-step 10");
  INFO(r.text);
  REQUIRE(r.exitCode == 0);
  CHECK_THAT(r.text, Contains("knee frame from the femoral condyles"));
  const std::string model = test::readFileText(out + "/mr_knee.osim");
  CHECK_THAT(model, Contains("femoral_articular_mr.vtp") && Contains("tibial_articular_mr.vtp") && Contains("Registration: the image's LPS axes"));
  // The tibial contact surface faces the femur: no triangle steeper than 60 deg from the tibia's superior axis (y of
  // the generated knee's tibia_plateau frame; the layer's sides stalled the passive solve, FacingSurface.h).
  CHECK_THAT(r.text, Contains("tibial contact surface:"));
  const geometry::TriangleMesh plateau = geometry::readMesh(out + "/Geometry/tibial_articular_mr.vtp");
  REQUIRE(!plateau.triangles.empty());
  int steep = 0;
  for (const auto& t : plateau.triangles) {
    const auto& a = plateau.vertices_B[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d w = (plateau.vertices_B[static_cast<std::size_t>(t[1])] - a).cross(plateau.vertices_B[static_cast<std::size_t>(t[2])] - a);
    steep += w.normalized().y() < 0.5 - 1e-9;
  }
  CHECK(steep == 0);
  // The model loads (kneesim inspect) with its 19 ligament bundles and the segmented meshes.
  const Output inspect = runKneesim("inspect '" + out + "/mr_knee.osim'");
  INFO(inspect.text);
  CHECK(inspect.exitCode == 0);
  // The passive flexion ran its two frames (0 and 10 deg) and settled them.
  const io::StorageTable k = io::readStorage(out + "/passive_flexion/passive_flexion_kinematics.sto");
  REQUIRE(k.rowCount() == 2);
  CHECK_THAT(test::readFileText(out + "/passive_flexion/passive_flexion_convergence.csv"), !Contains(",NO,"));
  // The segmented surfaces carry the joint: both condyles in contact on the segmented plateau at every frame.
  const io::StorageTable f = io::readStorage(out + "/passive_flexion/passive_flexion_outputs.sto");
  for (const char* side : {"tf_contact.medial_force", "tf_contact.lateral_force"})
    for (double v : f.column(side)) CHECK(v > 1.0);
}

// --into a user's model: Lenhart et al. 2015's (../shared/data/lenhart2015), whose femoral cartilage mesh is not
// public, so the model does not load as shipped; mr-model replaces that mesh and the tibial one with the segmented
// surfaces, and the model it writes loads and its passive flexion runs (one frame, few settler iterations: the
// synthetic knee's cartilage is not Lenhart's subject's, so the frame is not expected to settle here).
TEST_CASE("MrModelIntoLenhart2015ReplacesItsMissingFemoralCartilageAndTheModelLoadsAndFlexes", "[segmentation][mr_model]") {
  const std::string data = test::realData("lenhart2015");
  if (data.empty()) return;
  const std::string dir = test::tempDirectory("mr_model_lenhart");
  writeSyntheticKneeSegmentation(dir);
  // examples/mr_to_model/lenhart2015_passive_flexion.xml's names, 0 deg only, 5 settler iterations (a test: it
  // checks that the tool runs on the model, not the knee's equilibrium).
  test::writeFile(dir + "/passive.xml", R"(<?xml version="1.0"?>
<OpenSimDocument Version="40000">
  <PassiveMechanicsTool name="passive_flexion">
    <model_file>mr_knee.osim</model_file>
    <flexion_coordinate>knee_flex_r</flexion_coordinate>
    <free_coordinates>knee_add_r knee_rot_r knee_tx_r knee_ty_r knee_tz_r pf_flex_r pf_rot_r pf_tilt_r pf_tx_r pf_ty_r pf_tz_r</free_coordinates>
    <flexion_start>0</flexion_start>
    <flexion_end>0</flexion_end>
    <flexion_step>10</flexion_step>
    <tibia_body>tibia_proximal_r</tibia_body>
    <femur_body>femur_distal_r</femur_body>
    <patella_body>patella_r</patella_body>
    <laxity_flexion_angles></laxity_flexion_angles>
    <max_iterations>5</max_iterations>
  </PassiveMechanicsTool>
</OpenSimDocument>
)");
  const std::string out = dir + "/mr";
  const Output r = runKneesim("mr-model '" + dir + "/segment.xml' '" + out + "' --into '" + data + "/lenhart2015.osim' --femoral-mesh femur_cartilage "
                              "--tibial-mesh tibia_cartilage --passive '" + dir + "/passive.xml'");
  INFO(r.text);
  REQUIRE(r.exitCode == 0);
  const std::string model = test::readFileText(out + "/mr_knee.osim");
  // The contact meshes read the segmented surfaces (the femur's display mesh keeps its unpublished file's name).
  CHECK_THAT(model, Contains("<mesh_file>femoral_articular_mr.vtp</mesh_file>") && Contains("<mesh_file>tibial_articular_mr.vtp</mesh_file>") &&
                        Contains(data + "/lenhart2015.osim"));
  const Output inspect = runKneesim("inspect '" + out + "/mr_knee.osim'");
  INFO(inspect.text);
  CHECK(inspect.exitCode == 0);
  const io::StorageTable k = io::readStorage(out + "/passive_flexion/passive_flexion_kinematics.sto");
  CHECK(k.rowCount() == 1);
}

TEST_CASE("MrModelIntoAModelWithAnotherMissingMeshNamesThatMesh", "[segmentation][mr_model]") {
  const std::string data = test::realData("lenhart2015");
  if (data.empty()) return;
  const std::string dir = test::tempDirectory("mr_model_lenhart_bad");
  writeKneeImage(dir);
  writePointsFile(dir + "/points.csv", kneePoints(), {"synthetic knee (mr_model_test.cpp)"});
  test::writeFile(dir + "/segment.xml", "<OpenSimDocument Version=\"40000\"><SegmentationTool name=\"k\"><image_file>knee.mhd</image_file>"
                                        "<points_file>points.csv</points_file><target_triangles>2000</target_triangles></SegmentationTool></OpenSimDocument>\n");
  // The femoral cartilage (missing) is kept and the patella's replaced instead: the missing femoral mesh is an error.
  const Output r = runKneesim("mr-model '" + dir + "/segment.xml' '" + dir + "/mr' --into '" + data + "/lenhart2015.osim' --femoral-mesh patella_cartilage "
                              "--tibial-mesh tibia_cartilage");
  INFO(r.text);
  CHECK(r.exitCode != 0);
  CHECK_THAT(r.text, Contains("lenhart2015.osim:13801") && Contains("lenhart2015-R-femur-cartilage.stl"));
}
