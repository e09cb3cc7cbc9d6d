#include "geometry/CartilageFromBone.h"

#include "geometry/MeshTopology.h"

#include <Eigen/Geometry>

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>
#include <utility>

namespace kneesim::geometry {

std::vector<double> distanceFromBorder(const TriangleMesh& patch) {
  const std::size_t n = patch.vertices_B.size();
  const EdgeTopology topology = buildEdgeTopology(patch);
  // Adjacency as CSR from the undirected edges, with their lengths.
  std::vector<std::int32_t> start(n + 1, 0);
  for (const MeshEdge& e : topology.edges) ++start[e.v0 + 1], ++start[e.v1 + 1];
  for (std::size_t v = 0; v < n; ++v) start[v + 1] += start[v];
  std::vector<std::pair<std::int32_t, double>> adjacent(start[n]);
  std::vector<std::int32_t> fill(start.begin(), start.end() - 1);
  std::vector<double> distance(n, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, std::int32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  for (const MeshEdge& e : topology.edges) {
    const double length = (patch.vertices_B[e.v0] - patch.vertices_B[e.v1]).norm();
    adjacent[fill[e.v0]++] = {e.v1, length};
    adjacent[fill[e.v1]++] = {e.v0, length};
    if (e.useCount == 1)
      for (std::int32_t v : {e.v0, e.v1})
        if (distance[v] != 0) distance[v] = 0, open.push({0.0, v});
  }
  while (!open.empty()) {
    const auto [d, v] = open.top();
    open.pop();
    if (d > distance[v]) continue;
    for (std::int32_t k = start[v]; k < start[v + 1]; ++k) {
      const auto [w, length] = adjacent[k];
      if (d + length < distance[w]) distance[w] = d + length, open.push({distance[w], w});
    }
  }
  return distance;
}

std::vector<Vec3> vertexNormals(const TriangleMesh& patch) {
  std::vector<Vec3> normals(patch.vertices_B.size(), Vec3::Zero());
  for (const Tri& t : patch.triangles) {
    // (b - a) x (c - a) is the normal times twice the area: the area weighting comes with it.
    const Vec3 weighted = (patch.vertices_B[t[1]] - patch.vertices_B[t[0]]).cross(patch.vertices_B[t[2]] - patch.vertices_B[t[0]]);
    for (int k = 0; k < 3; ++k) normals[t[k]] += weighted;
  }
  for (Vec3& n : normals)
    if (n.norm() > 0) n.normalize();
  return normals;
}

std::vector<double> taperedThickness(const std::vector<double>& borderDistance, const TaperedThickness& taper) {
  if (!(std::isfinite(taper.interior) && std::isfinite(taper.edge) && taper.edge > 0 && taper.edge <= taper.interior))
    throw std::invalid_argument("the cartilage's edge thickness must be > 0 and at most its interior thickness (edge " +
                                std::to_string(taper.edge) + " m, interior " + std::to_string(taper.interior) + " m)");
  if (!(taper.width >= 0) || !std::isfinite(taper.width))
    throw std::invalid_argument("the cartilage's taper width must be >= 0 (is " + std::to_string(taper.width) + " m)");
  std::vector<double> h(borderDistance.size());
  for (std::size_t v = 0; v < h.size(); ++v) {
    const double d = borderDistance[v];
    double s = 1;
    if (d <= 0) s = 0;
    else if (d < taper.width) {
      const double x = d / taper.width;
      s = x * x * (3 - 2 * x);
    }
    h[v] = taper.edge + (taper.interior - taper.edge) * s;
  }
  return h;
}

TriangleMesh grownCartilage(const TriangleMesh& patch, const std::vector<double>& vertexThickness, bool flipNormals) {
  if (vertexThickness.size() != patch.vertices_B.size())
    throw std::invalid_argument("the thickness map has " + std::to_string(vertexThickness.size()) + " values for a mesh of " +
                                std::to_string(patch.vertices_B.size()) + " vertices");
  const std::vector<Vec3> normals = vertexNormals(patch);
  TriangleMesh cartilage;
  cartilage.sourceFile = patch.sourceFile;
  cartilage.triangles = patch.triangles;
  cartilage.vertices_B.resize(patch.vertices_B.size());
  const double side = flipNormals ? -1.0 : 1.0;
  for (std::size_t v = 0; v < patch.vertices_B.size(); ++v) {
    const double h = vertexThickness[v];
    if (!std::isfinite(h) || !(h > 0)) throw std::invalid_argument("the thickness of vertex " + std::to_string(v) + " is " + std::to_string(h) + " m (must be > 0)");
    cartilage.vertices_B[v] = patch.vertices_B[v] + side * h * normals[v];
  }
  if (flipNormals)
    for (Tri& t : cartilage.triangles) std::swap(t[1], t[2]);
  finalizeMesh(cartilage);
  return cartilage;
}

}  // namespace kneesim::geometry
