#include "segmentation/LayerSplit.h"

#include "segmentation/TriangleGrid.h"

#include <algorithm>

namespace kneesim::segmentation {

using geometry::Vec3;

namespace {

// Rings searched: as ThicknessMap's, far beyond a cartilage layer's thickness.
constexpr int kRings = 200;
// Bisection steps along the segment to the own bone: 2^-30 of a few millimetres.
constexpr int kBisections = 30;

}  // namespace

LayerSplitResult splitAgainstOtherBone(ThicknessMap& layer, const geometry::TriangleMesh& otherBone) {
  LayerSplitResult r;
  if (layer.inner.triangles.empty() || otherBone.triangles.empty()) return r;
  const TriangleGrid own(layer.inner, gridCellFor(layer.inner)), other(otherBone, gridCellFor(otherBone));
  std::vector<Vec3>& x = layer.articular.vertices_B;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Vec3 p = x[i];
    const TriangleGrid::Nearest home = own.nearestPoint(p, kRings);
    if (!(other.nearest(p, kRings) < home.distance)) continue;
    // Along p -> home.point the distance to the own bone falls to 0 and the other bone's rises: one crossing.
    double lo = 0, hi = 1;
    for (int k = 0; k < kBisections; ++k) {
      const double m = 0.5 * (lo + hi);
      const Vec3 q = p + m * (home.point - p);
      (other.nearest(q, kRings) < own.nearest(q, kRings) ? lo : hi) = m;
    }
    x[i] = p + hi * (home.point - p);
    layer.nearest[i] = own.nearest(x[i], kRings);
    ++r.moved;
    r.largestMove = std::max(r.largestMove, (x[i] - p).norm());
  }
  return r;
}

}  // namespace kneesim::segmentation
