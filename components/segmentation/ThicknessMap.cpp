#include "segmentation/ThicknessMap.h"

#include "geometry/ClosestPointOnTriangle.h"
#include "geometry/Bvh.h"
#include "geometry/MeshTopology.h"
#include "geometry/RayQuery.h"
#include "segmentation/TriangleGrid.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace kneesim::segmentation {

using geometry::Tri;
using geometry::TriangleMesh;
using geometry::Vec3;

namespace {

// radialSides: a vertex is on the outer (inner) surface when its normal is within 60 degrees of (against) the radial
// direction; the rim between, whose normals run along the layer (its ends and sides), is neither.
constexpr double kRadialCosine = 0.5;

// The triangles of `mesh` whose corners all satisfy keep, with their vertices renumbered.
TriangleMesh subMesh(const TriangleMesh& mesh, const std::vector<char>& keep, std::vector<std::int32_t>* original = nullptr) {
  TriangleMesh out;
  std::vector<std::int32_t> remap(mesh.vertices_B.size(), -1);
  for (const Tri& t : mesh.triangles) {
    if (!keep[static_cast<std::size_t>(t[0])] || !keep[static_cast<std::size_t>(t[1])] || !keep[static_cast<std::size_t>(t[2])]) continue;
    Tri f;
    for (int k = 0; k < 3; ++k) {
      std::int32_t& r = remap[static_cast<std::size_t>(t[k])];
      if (r < 0) {
        r = static_cast<std::int32_t>(out.vertices_B.size());
        out.vertices_B.push_back(mesh.vertices_B[static_cast<std::size_t>(t[k])]);
        if (original) original->push_back(t[k]);
      }
      f[k] = r;
    }
    out.triangles.push_back(f);
  }
  return out;
}

std::vector<Vec3> vertexNormals(const TriangleMesh& mesh) {
  std::vector<Vec3> n(mesh.vertices_B.size(), Vec3::Zero());
  for (const Tri& t : mesh.triangles) {
    const Vec3& a = mesh.vertices_B[static_cast<std::size_t>(t[0])];
    const Vec3 w = (mesh.vertices_B[static_cast<std::size_t>(t[1])] - a).cross(mesh.vertices_B[static_cast<std::size_t>(t[2])] - a);
    for (int k = 0; k < 3; ++k) n[static_cast<std::size_t>(t[k])] += w;  // area-weighted
  }
  for (Vec3& v : n)
    if (v.norm() > 0) v.normalize();
  return n;
}

}  // namespace

double enclosedVolume(const TriangleMesh& mesh) {
  double v = 0;
  for (const Tri& t : mesh.triangles)
    v += mesh.vertices_B[static_cast<std::size_t>(t[0])].dot(mesh.vertices_B[static_cast<std::size_t>(t[1])].cross(mesh.vertices_B[static_cast<std::size_t>(t[2])]));
  return v / 6.0;
}

double surfaceArea(const TriangleMesh& mesh) {
  double a = 0;
  for (const Tri& t : mesh.triangles) {
    const Vec3& p = mesh.vertices_B[static_cast<std::size_t>(t[0])];
    a += 0.5 * (mesh.vertices_B[static_cast<std::size_t>(t[1])] - p).cross(mesh.vertices_B[static_cast<std::size_t>(t[2])] - p).norm();
  }
  return a;
}

SideOf raySides(const LayerSides& sides) {
  return [&sides](const Vec3& p, const Vec3& n) { return sides.classify(p, n); };
}

SideOf radialSides(const std::function<Vec3(const Vec3&)>& centreAt) {
  return [centreAt](const Vec3& p, const Vec3& n) {
    const Vec3 d = p - centreAt(p);
    const double cosine = d.norm() > 0 ? n.dot(d) / d.norm() : 0.0;
    return cosine > kRadialCosine ? SurfaceSide::Outer : cosine < -kRadialCosine ? SurfaceSide::Inner : SurfaceSide::Rim;
  };
}

ThicknessMap computeThickness(const TriangleMesh& closed, const SideOf& sideOf) {
  ThicknessMap m;
  const std::vector<Vec3> n = vertexNormals(closed);
  const std::size_t nv = closed.vertices_B.size();
  m.outer.assign(nv, 0);
  std::vector<char> inner(nv, 0);
  for (std::size_t i = 0; i < nv; ++i) {
    const SurfaceSide side = sideOf(closed.vertices_B[i], n[i]);
    m.outer[i] = side == SurfaceSide::Outer ? 1 : 0;
    inner[i] = side == SurfaceSide::Inner ? 1 : 0;
  }
  m.articular = subMesh(closed, m.outer);
  m.inner = subMesh(closed, inner);
  const std::size_t na = m.articular.vertices_B.size();
  m.nearest.assign(na, 0.0);
  m.alongNormal.assign(na, 0.0);
  m.vertexArea.assign(na, 0.0);
  if (m.inner.triangles.empty() || na == 0) return m;
  const TriangleGrid grid(m.inner, gridCellFor(m.inner));
  TriangleMesh innerFinal = m.inner;
  geometry::finalizeMesh(innerFinal);
  const geometry::Bvh bvh(innerFinal);
  const std::vector<Vec3> na_n = vertexNormals(m.articular);
  for (const Tri& t : m.articular.triangles) {
    const Vec3& a = m.articular.vertices_B[static_cast<std::size_t>(t[0])];
    const double area = 0.5 * (m.articular.vertices_B[static_cast<std::size_t>(t[1])] - a).cross(m.articular.vertices_B[static_cast<std::size_t>(t[2])] - a).norm();
    for (int k = 0; k < 3; ++k) m.vertexArea[static_cast<std::size_t>(t[k])] += area / 3.0;
  }
  for (std::size_t i = 0; i < na; ++i) {
    const Vec3& p = m.articular.vertices_B[i];
    m.nearest[i] = grid.nearest(p, 200);
    geometry::Ray ray;
    ray.origin = p;
    ray.direction = -na_n[i];
    ray.tMin = 0;
    const geometry::RayHit hit = bvh.intersect(ray, geometry::FacingFilter::Any);
    if (hit.found()) m.alongNormal[i] = hit.t;
    else ++m.normalMisses;
  }
  return m;
}

}  // namespace kneesim::segmentation
