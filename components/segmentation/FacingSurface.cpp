#include "segmentation/FacingSurface.h"

#include <Eigen/Geometry>

namespace kneesim::segmentation {

FacingSurface facingSurface(const geometry::TriangleMesh& mesh, const std::vector<double>& values, const geometry::Vec3& axis,
                            double minCosine) {
  FacingSurface out;
  std::vector<std::int32_t> remap(mesh.vertices_B.size(), -1);
  for (const geometry::Tri& t : mesh.triangles) {
    const geometry::Vec3& a = mesh.vertices_B[static_cast<std::size_t>(t[0])];
    const geometry::Vec3 w = (mesh.vertices_B[static_cast<std::size_t>(t[1])] - a).cross(mesh.vertices_B[static_cast<std::size_t>(t[2])] - a);
    if (!(w.norm() > 0) || w.normalized().dot(axis) < minCosine) {
      ++out.dropped;
      continue;
    }
    geometry::Tri f;
    for (int k = 0; k < 3; ++k) {
      std::int32_t& r = remap[static_cast<std::size_t>(t[k])];
      if (r < 0) {
        r = static_cast<std::int32_t>(out.mesh.vertices_B.size());
        out.mesh.vertices_B.push_back(mesh.vertices_B[static_cast<std::size_t>(t[k])]);
        if (!values.empty()) out.values.push_back(values[static_cast<std::size_t>(t[k])]);
      }
      f[k] = r;
    }
    out.mesh.triangles.push_back(f);
  }
  return out;
}

}  // namespace kneesim::segmentation
