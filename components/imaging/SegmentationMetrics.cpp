#include "imaging/SegmentationMetrics.h"

#include "geometry/ClosestPointOnTriangle.h"
#include "framework/Diagnostics.h"

#include <itkImageRegionConstIterator.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace kneesim::imaging {
namespace {

using geometry::Vec3;

// Items (triangles or points) binned in a uniform grid of cubic cells, for nearest queries that search
// shells of cells outwards until no nearer item can remain.
class UniformGrid {
 public:
  UniformGrid(const std::vector<std::pair<Vec3, Vec3>>& boxes, double cell) : cell_(cell) {
    lo_ = Vec3::Constant(std::numeric_limits<double>::max());
    for (const auto& b : boxes) lo_ = lo_.cwiseMin(b.first);
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      const auto a = key(boxes[i].first), z = key(boxes[i].second);
      for (long x = a[0]; x <= z[0]; ++x)
        for (long y = a[1]; y <= z[1]; ++y)
          for (long w = a[2]; w <= z[2]; ++w) cells_[pack(x, y, w)].push_back(static_cast<std::int32_t>(i));
    }
  }
  // Calls visit(item) for the items of the cells at Chebyshev ring r around p's cell.
  template <class F>
  void ring(const Vec3& p, long r, F&& visit) const {
    const auto c = key(p);
    for (long x = c[0] - r; x <= c[0] + r; ++x)
      for (long y = c[1] - r; y <= c[1] + r; ++y)
        for (long w = c[2] - r; w <= c[2] + r; ++w) {
          if (std::max({std::labs(x - c[0]), std::labs(y - c[1]), std::labs(w - c[2])}) != r) continue;
          const auto it = cells_.find(pack(x, y, w));
          if (it != cells_.end())
            for (const std::int32_t i : it->second) visit(i);
        }
  }
  double cell() const { return cell_; }

 private:
  std::array<long, 3> key(const Vec3& p) const {
    return {static_cast<long>(std::floor((p[0] - lo_[0]) / cell_)), static_cast<long>(std::floor((p[1] - lo_[1]) / cell_)),
            static_cast<long>(std::floor((p[2] - lo_[2]) / cell_))};
  }
  static long long pack(long x, long y, long w) { return ((x + 4096LL) << 42) | ((y + 4096LL) << 21) | (w + 4096LL); }
  double cell_;
  Vec3 lo_;
  std::unordered_map<long long, std::vector<std::int32_t>> cells_;
};

double meanEdge(const geometry::TriangleMesh& m) {
  double sum = 0;
  for (const auto& t : m.triangles) sum += (m.vertices_B[static_cast<std::size_t>(t[1])] - m.vertices_B[static_cast<std::size_t>(t[0])]).norm();
  return m.triangles.empty() ? 1.0 : sum / static_cast<double>(m.triangles.size());
}

// Distance from p to the nearest triangle of `mesh` binned in `grid`.
double distanceToMesh(const Vec3& p, const geometry::TriangleMesh& mesh, const UniformGrid& grid, long maxRing) {
  double best = std::numeric_limits<double>::max();
  for (long r = 0; r <= maxRing; ++r) {
    grid.ring(p, r, [&](std::int32_t i) {
      const auto& t = mesh.triangles[static_cast<std::size_t>(i)];
      const Vec3 q = geometry::closestPointOnTriangle(p, mesh.vertices_B[static_cast<std::size_t>(t[0])],
                                       mesh.vertices_B[static_cast<std::size_t>(t[1])], mesh.vertices_B[static_cast<std::size_t>(t[2])]);
      best = std::min(best, (q - p).norm());
    });
    // every item not yet seen lies in ring r+1 or beyond: at least r * cell away
    if (best <= static_cast<double>(r) * grid.cell()) break;
  }
  return best;
}

UniformGrid triangleGrid(const geometry::TriangleMesh& mesh, double cell) {
  std::vector<std::pair<Vec3, Vec3>> boxes;
  boxes.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.vertices_B[static_cast<std::size_t>(t[0])];
    const Vec3& b = mesh.vertices_B[static_cast<std::size_t>(t[1])];
    const Vec3& c = mesh.vertices_B[static_cast<std::size_t>(t[2])];
    boxes.emplace_back(a.cwiseMin(b).cwiseMin(c), a.cwiseMax(b).cwiseMax(c));
  }
  return UniformGrid(boxes, cell);
}

// Area-weighted one-way mean distance from the centroids of `from` to `to`; also the largest.
std::pair<double, double> oneWay(const geometry::TriangleMesh& from, const geometry::TriangleMesh& to, double& weight) {
  // Cells of two edges, but no more than ~100 across the surfaces' extent: a far query then stops within
  // ~100 rings.
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
  for (const auto* m : {&from, &to})
    for (const Vec3& p : m->vertices_B) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const double cell = std::max({2.0 * std::max(meanEdge(to), meanEdge(from)), (hi - lo).norm() / 100.0, 1e-9});
  const UniformGrid grid = triangleGrid(to, cell);
  double sum = 0, maximum = 0;
  weight = 0;
  for (const auto& t : from.triangles) {
    const Vec3& a = from.vertices_B[static_cast<std::size_t>(t[0])];
    const Vec3& b = from.vertices_B[static_cast<std::size_t>(t[1])];
    const Vec3& c = from.vertices_B[static_cast<std::size_t>(t[2])];
    const double area = 0.5 * (b - a).cross(c - a).norm();
    const double d = distanceToMesh((a + b + c) / 3.0, to, grid, 1 << 12);
    sum += area * d;
    weight += area;
    maximum = std::max(maximum, d);
  }
  return {weight > 0 ? sum / weight : 0.0, maximum};
}

}  // namespace

double diceCoefficient(const Mask3& a, const Mask3& b) {
  const auto ra = a.GetLargestPossibleRegion(), rb = b.GetLargestPossibleRegion();
  bool same = ra.GetSize() == rb.GetSize();
  for (unsigned d = 0; d < 3 && same; ++d)
    same = std::abs(a.GetSpacing()[d] - b.GetSpacing()[d]) < 1e-6 && std::abs(a.GetOrigin()[d] - b.GetOrigin()[d]) < 1e-4;
  if (!same)
    throw InputError("Dice needs two masks on one grid (size, spacing, origin); resample one onto the other first");
  std::size_t na = 0, nb = 0, both = 0;
  itk::ImageRegionConstIterator<Mask3> ia(&a, ra), ib(&b, rb);
  for (; !ia.IsAtEnd(); ++ia, ++ib) {
    const bool x = ia.Get() != 0, y = ib.Get() != 0;
    na += x, nb += y, both += x && y;
  }
  return na + nb == 0 ? 1.0 : 2.0 * static_cast<double>(both) / static_cast<double>(na + nb);
}

Mask3::Pointer voxelizeClosedSurface(const geometry::TriangleMesh& surface, const Image3f& grid) {
  auto mask = Mask3::New();
  mask->SetRegions(grid.GetLargestPossibleRegion());
  mask->SetSpacing(grid.GetSpacing());
  mask->SetOrigin(grid.GetOrigin());
  mask->SetDirection(grid.GetDirection());
  mask->Allocate(true);
  const auto size = grid.GetLargestPossibleRegion().GetSize();
  // Work in continuous index coordinates: rows along axis 0 are lines of constant (j, k).
  std::vector<Vec3> v(surface.vertices_B.size());
  for (std::size_t n = 0; n < v.size(); ++n) {
    Image3f::PointType p;
    for (unsigned d = 0; d < 3; ++d) p[d] = surface.vertices_B[n][d];
    const auto c = grid.TransformPhysicalPointToContinuousIndex<double, double>(p);
    v[n] = Vec3(c[0], c[1], c[2]);
  }
  // Each triangle crosses the rows whose (j, k) lie inside its projection on the (j, k) plane.
  std::vector<std::vector<double>> crossings(size[1] * size[2]);
  for (const auto& t : surface.triangles) {
    const Vec3 &a = v[static_cast<std::size_t>(t[0])], &b = v[static_cast<std::size_t>(t[1])], &c = v[static_cast<std::size_t>(t[2])];
    const long j0 = std::max(0L, static_cast<long>(std::ceil(std::min({a[1], b[1], c[1]}))));
    const long j1 = std::min(static_cast<long>(size[1]) - 1, static_cast<long>(std::floor(std::max({a[1], b[1], c[1]}))));
    const long k0 = std::max(0L, static_cast<long>(std::ceil(std::min({a[2], b[2], c[2]}))));
    const long k1 = std::min(static_cast<long>(size[2]) - 1, static_cast<long>(std::floor(std::max({a[2], b[2], c[2]}))));
    for (long k = k0; k <= k1; ++k)
      for (long j = j0; j <= j1; ++j) {
        // barycentric coordinates of (j, k) in the projected triangle; a tiny offset keeps rows off edges
        const double y = static_cast<double>(j) + 1e-7, z = static_cast<double>(k) + 1.3e-7;
        const double det = (b[1] - a[1]) * (c[2] - a[2]) - (c[1] - a[1]) * (b[2] - a[2]);
        if (std::abs(det) < 1e-15) continue;
        const double u = ((y - a[1]) * (c[2] - a[2]) - (c[1] - a[1]) * (z - a[2])) / det;
        const double w = ((b[1] - a[1]) * (z - a[2]) - (y - a[1]) * (b[2] - a[2])) / det;
        if (u < 0 || w < 0 || u + w > 1) continue;
        crossings[static_cast<std::size_t>(k) * size[1] + static_cast<std::size_t>(j)].push_back(a[0] + u * (b[0] - a[0]) + w * (c[0] - a[0]));
      }
  }
  for (std::size_t k = 0; k < size[2]; ++k)
    for (std::size_t j = 0; j < size[1]; ++j) {
      auto& xs = crossings[k * size[1] + j];
      std::sort(xs.begin(), xs.end());
      for (std::size_t n = 0; n + 1 < xs.size(); n += 2) {
        const long i0 = std::max(0L, static_cast<long>(std::ceil(xs[n])));
        const long i1 = std::min(static_cast<long>(size[0]) - 1, static_cast<long>(std::floor(xs[n + 1])));
        for (long i = i0; i <= i1; ++i) mask->SetPixel({{i, static_cast<long>(j), static_cast<long>(k)}}, 1);
      }
    }
  return mask;
}

SurfaceDistance symmetricSurfaceDistance(const geometry::TriangleMesh& a, const geometry::TriangleMesh& b) {
  SurfaceDistance out;
  if (a.triangles.empty() || b.triangles.empty())
    throw InputError("surface distance needs two surfaces with triangles; one is empty (nothing segmented?)");
  double wa = 0, wb = 0;
  const auto [ab, maxAB] = oneWay(a, b, wa);
  const auto [ba, maxBA] = oneWay(b, a, wb);
  out.aToB = ab;
  out.bToA = ba;
  out.symmetric = (ab * wa + ba * wb) / (wa + wb);
  out.maximum = std::max(maxAB, maxBA);
  return out;
}

ThicknessError compareThickness(const std::vector<geometry::Vec3>& segmentedVertices,
                                const std::vector<double>& segmentedThickness,
                                const std::vector<geometry::Vec3>& referenceVertices,
                                const std::vector<double>& referenceThickness, double maxMatchDistance,
                                std::vector<double>* perReferenceVertex) {
  if (perReferenceVertex) perReferenceVertex->assign(referenceVertices.size(), std::numeric_limits<double>::quiet_NaN());
  if (segmentedVertices.size() != segmentedThickness.size() || referenceVertices.size() != referenceThickness.size())
    throw InputError("thickness comparison: a thickness per vertex is needed (counts differ)");
  ThicknessError out;
  if (segmentedVertices.empty()) {
    out.unmatched = referenceVertices.size();
    return out;
  }
  std::vector<std::pair<Vec3, Vec3>> boxes;
  for (const Vec3& p : segmentedVertices) boxes.emplace_back(p, p);
  const UniformGrid grid(boxes, std::max(maxMatchDistance, 1e-9));
  double sumAbs = 0, sum = 0;
  for (std::size_t r = 0; r < referenceVertices.size(); ++r) {
    double best = std::numeric_limits<double>::max();
    std::int32_t nearest = -1;
    for (long ring = 0; ring <= 1; ++ring)  // cells as large as the match distance: two rings hold every candidate
      grid.ring(referenceVertices[r], ring, [&](std::int32_t i) {
        const double d = (segmentedVertices[static_cast<std::size_t>(i)] - referenceVertices[r]).norm();
        if (d < best) best = d, nearest = i;
      });
    if (nearest < 0 || best > maxMatchDistance) {
      ++out.unmatched;
      continue;
    }
    const double e = segmentedThickness[static_cast<std::size_t>(nearest)] - referenceThickness[r];
    if (perReferenceVertex) (*perReferenceVertex)[r] = e;
    sumAbs += std::abs(e);
    sum += e;
    ++out.matched;
  }
  if (out.matched > 0) {
    out.meanAbsolute = sumAbs / static_cast<double>(out.matched);
    out.meanSigned = sum / static_cast<double>(out.matched);
  }
  return out;
}

}  // namespace kneesim::imaging
