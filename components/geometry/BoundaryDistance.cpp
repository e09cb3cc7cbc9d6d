#include "geometry/BoundaryDistance.h"

#include "geometry/MeshTopology.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace kneesim::geometry {

namespace {

double distanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double l2 = ab.squaredNorm();
  const double s = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + s * ab)).norm();
}

}  // namespace

std::vector<double> distanceToOpenBoundary(const TriangleMesh& mesh, double cap) {
  if (!(cap > 0)) throw std::invalid_argument("distanceToOpenBoundary: cap must be > 0 (got " + std::to_string(cap) + ")");
  const std::vector<Vec3>& x = mesh.vertices_B;
  std::vector<double> distance(x.size(), cap);
  const EdgeTopology topology = buildEdgeTopology(mesh);
  // The boundary edges binned by their boxes in cubic cells of side cap: a vertex within cap of an edge finds it in
  // its own cell or one of the 26 around it.
  const auto cellOf = [cap](const Vec3& p) {
    return std::array<long, 3>{static_cast<long>(std::floor(p[0] / cap)), static_cast<long>(std::floor(p[1] / cap)),
                               static_cast<long>(std::floor(p[2] / cap))};
  };
  const auto key = [](long i, long j, long k) {
    return (static_cast<std::uint64_t>(i + (1 << 20)) << 42) | (static_cast<std::uint64_t>(j + (1 << 20)) << 21) |
           static_cast<std::uint64_t>(k + (1 << 20));
  };
  std::unordered_map<std::uint64_t, std::vector<std::int32_t>> cells;
  for (std::size_t e = 0; e < topology.edges.size(); ++e) {
    const MeshEdge& edge = topology.edges[e];
    if (edge.useCount != 1) continue;
    distance[static_cast<std::size_t>(edge.v0)] = distance[static_cast<std::size_t>(edge.v1)] = 0;
    const Vec3 &a = x[static_cast<std::size_t>(edge.v0)], &b = x[static_cast<std::size_t>(edge.v1)];
    const auto lo = cellOf(a.cwiseMin(b)), hi = cellOf(a.cwiseMax(b));
    for (long i = lo[0]; i <= hi[0]; ++i)
      for (long j = lo[1]; j <= hi[1]; ++j)
        for (long k = lo[2]; k <= hi[2]; ++k) cells[key(i, j, k)].push_back(static_cast<std::int32_t>(e));
  }
  if (cells.empty()) return distance;
  for (std::size_t v = 0; v < x.size(); ++v) {
    if (distance[v] == 0) continue;
    const auto c = cellOf(x[v]);
    for (long i = c[0] - 1; i <= c[0] + 1; ++i)
      for (long j = c[1] - 1; j <= c[1] + 1; ++j)
        for (long k = c[2] - 1; k <= c[2] + 1; ++k) {
          const auto it = cells.find(key(i, j, k));
          if (it == cells.end()) continue;
          for (std::int32_t e : it->second) {
            const MeshEdge& edge = topology.edges[static_cast<std::size_t>(e)];
            distance[v] = std::min(distance[v], distanceToSegment(x[v], x[static_cast<std::size_t>(edge.v0)], x[static_cast<std::size_t>(edge.v1)]));
          }
        }
  }
  return distance;
}

}  // namespace kneesim::geometry
