#pragma once
// Contact pairs shared by the GPU tests: the generated Table 2 knee pair and the DM implant pair.
#include "RealData.h"
#include "geometry/ContactEvaluator.h"
#include "geometry/ContactSurface.h"
#include "geometry/ContactTestSurfaces.h"
#include "geometry/MeshLoader.h"

#include <Eigen/Geometry>

#include <cstdlib>
#include <memory>
#include <string>

namespace kneesim::test {

using geometry::ContactSurface;
using geometry::Vec3;
using Eigen::Isometry3d;

// Shared data: $KNEESIM_SHARED_DATA when set (the device machine, where ../shared is not copied), else the
// folder beside the checkout (tests/support/RealData.h).
inline std::string sharedData(const std::string& relative) { return kneesim::test::realDataRoot() + "/" + relative; }

inline Isometry3d pose(const Vec3& axis, double angle, const Vec3& p) {
  Isometry3d X = Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  X.translation() = p;
  return X;
}

// The generated knee pair (ContactTestSurfaces.h) at `perSurface` triangles each: tibia casting, femur target,
// 3 mm cartilage each, E = 5 MPa, nu = 0.45 (thesis ch. 6), posed in contact in a tilted ground frame.
struct KneePair {
  explicit KneePair(int perSurface)
      : tibia(geometry::makeTibialLikeSurface(perSurface), 0.003, geometry::ElasticMaterial{5e6, 0.45}),
        femur(geometry::makeFemoralLikeSurface(perSurface), 0.003, geometry::ElasticMaterial{5e6, 0.45}) {}
  ContactSurface tibia, femur;
  Isometry3d X_G_tibia = pose(Vec3(0.3, -1, 0.2), 0.7, Vec3(0.1, 0.9, -0.2));
  Isometry3d X_G_femur = X_G_tibia * geometry::kneeContactPose();
};

// The DM total knee (Grand Challenge): tibial insert casting, femoral component target, both in metres,
// E = 46.3 MPa, nu = 0.46, 5 mm each (DM.osim's Smith2018ContactMesh values), linear law, lumped, 20 mm
// proximity. The pose is DM.osim's knee_r at its default coordinates, in the tibia frame G:
//   femur_r_offset (in femur_r) -> knee_r spatial transform (Rz(flex) Rx(add) Ry(rot), then tx, ty, tz) ->
//   tibia_r; the meshes sit in the femur_implant and tibia_implant offset frames (body-fixed XYZ angles).
// About 3,000 of the 15,042 insert triangles are in contact there.
struct DmImplantPair {
  // Whether the DM meshes are there: FAILs the test when they are missing, false when KNEESIM_SKIP_REAL_DATA=1
  // skips it (the caller returns).
  static bool available() { return !kneesim::test::realData("tka-grand-challenge-DM/Geometry").empty(); }
  DmImplantPair()
      : insert(geometry::loadMesh(sharedData("tka-grand-challenge-DM/Geometry/Tibial Insert contact.stl")), 0.005,
               geometry::ElasticMaterial{46.3e6, 0.46}),
        femoral(geometry::loadMesh(sharedData("tka-grand-challenge-DM/Geometry/Femoral Component contact.stl")),
                0.005, geometry::ElasticMaterial{46.3e6, 0.46}) {
    auto frame = [](const Vec3& t, const Vec3& xyz) {
      Isometry3d X = Isometry3d::Identity();
      X.linear() = (Eigen::AngleAxisd(xyz[0], Vec3::UnitX()) * Eigen::AngleAxisd(xyz[1], Vec3::UnitY()) *
                    Eigen::AngleAxisd(xyz[2], Vec3::UnitZ()))
                       .toRotationMatrix();
      X.translation() = t;
      return X;
    };
    const Isometry3d X_F_FI = frame({0.00800132, -0.418005, -0.0039984}, {-3.12413977, -9.88335384e-06, -3.05956442});
    const Isometry3d X_T_TI = frame({0.010001, -0.0400074, 0.00399948}, {-3.08936249, 0.003626, -3.07187223});
    const Isometry3d X_F_P = frame({-0.00633, -0.426668, -0.001335}, {0, 0, 0});
    Isometry3d X_P_C = Isometry3d::Identity();
    X_P_C.linear() = (Eigen::AngleAxisd(3.4697146e-05, Vec3::UnitZ()) * Eigen::AngleAxisd(-0.0715101188, Vec3::UnitX()) *
                      Eigen::AngleAxisd(-0.0167370443, Vec3::UnitY()))
                         .toRotationMatrix();
    X_P_C.translation() = Vec3(-0.004326, 0.007976, -0.009608);
    X_G_insert = X_T_TI;
    X_G_femoral = (X_F_P * X_P_C).inverse() * X_F_FI;
    options.law = geometry::PressureLaw::Linear;
    options.formulation = geometry::ContactFormulation::Lumped;
    options.maxProximity = 0.02;
  }
  ContactSurface insert, femoral;
  Isometry3d X_G_insert, X_G_femoral;
  geometry::ContactOptions options;
};

}  // namespace kneesim::test
