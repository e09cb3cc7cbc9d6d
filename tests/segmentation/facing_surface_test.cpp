// The facing part of a surface (segmentation/FacingSurface.h): the triangles within a cone about an axis, with
// their vertices' values; mr-model keeps the tibial articular triangles within 60 deg of superior.
#include "geometry/MeshGenerators.h"
#include "segmentation/FacingSurface.h"

#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include <cmath>

using namespace kneesim;

TEST_CASE("FacingSurfaceOfASphereIsTheCapWithinTheConeAngle", "[segmentation]") {
  // A sphere's normals are radial: the triangles within 60 deg of +z are the cap of half-angle 60 deg, area
  // 2 pi R^2 (1 - cos 60) = pi R^2; the kept vertices carry their own values (here their z).
  const double R = 0.02;
  const geometry::TriangleMesh sphere = geometry::makeIcosphere(R, 5);
  std::vector<double> z;
  for (const auto& v : sphere.vertices_B) z.push_back(v.z());
  const segmentation::FacingSurface cap = segmentation::facingSurface(sphere, z, geometry::Vec3::UnitZ(), 0.5);
  double area = 0;
  for (const auto& t : cap.mesh.triangles) {
    const auto& a = cap.mesh.vertices_B[static_cast<std::size_t>(t[0])];
    area += 0.5 * (cap.mesh.vertices_B[static_cast<std::size_t>(t[1])] - a).cross(cap.mesh.vertices_B[static_cast<std::size_t>(t[2])] - a).norm();
  }
  CHECK(area == Approx(M_PI * R * R).epsilon(0.02));  // the cap's rim is a row of whole triangles (5 subdivisions: ~1 deg)
  CHECK(cap.dropped + cap.mesh.triangles.size() == sphere.triangles.size());
  REQUIRE(cap.values.size() == cap.mesh.vertices_B.size());
  for (std::size_t i = 0; i < cap.values.size(); ++i) CHECK(cap.values[i] == cap.mesh.vertices_B[i].z());
  for (const auto& v : cap.mesh.vertices_B) CHECK(v.z() > R * 0.45);  // no vertex far below the 60 deg circle (z = R/2)
}
