#pragma once
// Nearest-point queries on a triangle mesh: its triangles binned in a uniform grid of cubic cells by their bounding
// boxes, searched ring by ring outwards from the query's cell (ThicknessMap's thickness, LayerSplit's bone distances).
#include "geometry/ClosestPointOnTriangle.h"
#include "geometry/TriangleMesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <unordered_map>
#include <vector>

namespace kneesim::segmentation {

// The grid cell for a mesh: twice the mean length of its triangles' first edges (a few triangles per cell), at least
// 1e-9 (a degenerate mesh still bins).
inline double gridCellFor(const geometry::TriangleMesh& m) {
  double edge = 0;
  for (const geometry::Tri& t : m.triangles)
    edge += (m.vertices_B[static_cast<std::size_t>(t[0])] - m.vertices_B[static_cast<std::size_t>(t[1])]).norm();
  return std::max(2.0 * edge / static_cast<double>(std::max<std::size_t>(1, m.triangles.size())), 1e-9);
}

// Triangles binned in a uniform grid of cubic cells (by their bounding boxes), for nearest-point queries. The mesh
// must outlive the grid.
class TriangleGrid {
 public:
  using TriangleMesh = geometry::TriangleMesh;
  using Vec3 = geometry::Vec3;
  TriangleGrid(const TriangleMesh& mesh, double cell) : mesh_(mesh), h_(cell) {
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      Vec3 lo = vertex(t, 0), hi = lo;
      for (int k = 1; k < 3; ++k) lo = lo.cwiseMin(vertex(t, k)), hi = hi.cwiseMax(vertex(t, k));
      const auto l = cellOf(lo), u = cellOf(hi);
      for (long i = l[0]; i <= u[0]; ++i)
        for (long j = l[1]; j <= u[1]; ++j)
          for (long k = l[2]; k <= u[2]; ++k) cells_[key(i, j, k)].push_back(static_cast<std::int32_t>(t));
    }
  }
  // Distance to the nearest triangle (infinity beyond maxRings cells).
  double nearest(const Vec3& p, int maxRings) const { return nearestPoint(p, maxRings).distance; }
  // The nearest point of the triangles and its distance (infinite distance, point p, beyond maxRings cells).
  struct Nearest {
    double distance;
    Vec3 point;
  };
  Nearest nearestPoint(const Vec3& p, int maxRings) const {
    const auto c = cellOf(p);
    double best = std::numeric_limits<double>::infinity();
    Vec3 point = p;
    for (int r = 0; r <= maxRings; ++r) {
      if (best <= (r - 1) * h_) break;  // nothing in ring r can be nearer
      for (long i = c[0] - r; i <= c[0] + r; ++i)
        for (long j = c[1] - r; j <= c[1] + r; ++j)
          for (long k = c[2] - r; k <= c[2] + r; ++k) {
            if (std::max({std::abs(i - c[0]), std::abs(j - c[1]), std::abs(k - c[2])}) != r) continue;
            const auto it = cells_.find(key(i, j, k));
            if (it == cells_.end()) continue;
            for (std::int32_t t : it->second) {
              const std::size_t tt = static_cast<std::size_t>(t);
              const Vec3 q = geometry::closestPointOnTriangle(p, vertex(tt, 0), vertex(tt, 1), vertex(tt, 2));
              if ((q - p).norm() < best) best = (q - p).norm(), point = q;
            }
          }
    }
    return {best, point};
  }

 private:
  const Vec3& vertex(std::size_t t, int k) const { return mesh_.vertices_B[static_cast<std::size_t>(mesh_.triangles[t][k])]; }
  std::array<long, 3> cellOf(const Vec3& p) const {
    return {static_cast<long>(std::floor(p[0] / h_)), static_cast<long>(std::floor(p[1] / h_)), static_cast<long>(std::floor(p[2] / h_))};
  }
  static std::uint64_t key(long i, long j, long k) {
    return (static_cast<std::uint64_t>(i + (1 << 20)) << 42) | (static_cast<std::uint64_t>(j + (1 << 20)) << 21) | static_cast<std::uint64_t>(k + (1 << 20));
  }
  const TriangleMesh& mesh_;
  double h_;
  std::unordered_map<std::uint64_t, std::vector<std::int32_t>> cells_;
};

}  // namespace kneesim::segmentation
