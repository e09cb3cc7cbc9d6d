#pragma once
// Generated contact surfaces for the contact tests and benchmarks: height fields, and a femoral-like /
// tibial-like cartilage pair at the mesh resolutions of the thesis (Table 2), posed in contact.
//
// Knee frames (metres): x mediolateral (medial x < 0), y anteroposterior, z superior.
//   tibial-like surface, tibia frame: two concave dishes (radii 50 mm frontal, 80 mm sagittal) centred at
//     x = -/+20 mm, joined by a smooth spine; 70 x 44 mm; normals +z (towards the femur).
//   femoral-like surface, femur frame: two convex condyles (radii 20 mm frontal, 35 mm sagittal) at
//     x = -/+20 mm, their lowest points 20 mm below the femur origin; 80 x 60 mm; normals -z (towards the tibia).
//   kneeContactPose(): the femur frame in the tibia frame, at 1.1 mm medial and 0.7 mm lateral overlap
//     (about 18% of a 6 mm total cartilage thickness; two elliptical patches of ~300 mm^2 each).
// Triangle counts are exact: the grid nx x ny with 2 nx ny = triangles whose cell shape is closest to square.
#include "geometry/TriangleMesh.h"

#include <Eigen/Geometry>

#include <array>
#include <functional>

namespace kneesim::geometry {

// Triangles per surface of the thesis' Table 2 (femoral = tibial count; the total is twice this).
constexpr std::array<int, 9> kTable2TrianglesPerSurface = {130, 260, 650, 6500, 26000, 65000, 104000, 416000, 650000};

// Height field z = f(x, y) over [x0, x1] x [y0, y1], nx by ny cells, two triangles per cell (alternating
// diagonals), finalized. normalUp: normals have n_z > 0; otherwise n_z < 0.
TriangleMesh makeHeightField(int nx, int ny, double x0, double x1, double y0, double y1,
                             const std::function<double(double, double)>& f, bool normalUp);

// The grid (nx, ny) with 2 nx ny == triangles (even, >= 2) whose cells are closest to the aspect ratio
// width/height of the domain.
std::array<int, 2> gridForTriangleCount(int triangles, double width, double height);

TriangleMesh makeTibialLikeSurface(int triangles);   // tibia frame; triangles even
TriangleMesh makeFemoralLikeSurface(int triangles);  // femur frame; triangles even
Eigen::Isometry3d kneeContactPose();                 // X_tibia_femur

}  // namespace kneesim::geometry
