#include "segmentation/LayerSides.h"


#include <algorithm>
#include <cmath>
#include <limits>

namespace kneesim::segmentation {

using geometry::Vec3;

namespace {

// A surface point keeps its segment's side when its normal is within 60 degrees of the segment's normal: the
// threshold the radial split used about the ray (ThicknessMap.h), here about the layer's own normal.
constexpr double kSideCosine = 0.5;
// Segments of the slices within this many slices of a point are searched (the surface between two slices is
// interpolated from both; the one beyond them catches the caps past the first and last slice).
constexpr int kSliceReach = 2;

double distanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

}  // namespace

LayerSides::LayerSides(const SlicedVolume& volume) {
  physical0_ = volume.toPhysical({0, 0, 0});
  dk_ = volume.toPhysical({1, 0, 0}) - physical0_;
  du_ = volume.toPhysical({0, 1, 0}) - physical0_;
  dv_ = volume.toPhysical({0, 0, 1}) - physical0_;
  axis_ = dk_ / dk_.squaredNorm();
}

Vec3 LayerSides::physical(int slice, const Eigen::Vector2d& q) const { return physical0_ + slice * dk_ + q[0] * du_ + q[1] * dv_; }

void LayerSides::addSlice(int slice, const std::vector<RayBoundary>& rays, int minRun) {
  std::vector<Segment>& out = bySlice_[slice];
  // The in-slice unit normal of a -> b, turned to point away from `away` (a point on the layer's other side).
  const auto normal = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& away) -> Vec3 {
    Eigen::Vector2d m(-(b - a)[1], (b - a)[0]);
    if (m.dot(away - 0.5 * (a + b)) > 0) m = -m;
    const Vec3 m3 = m[0] * du_ + m[1] * dv_;
    return m3.norm() > 0 ? Vec3(m3.normalized()) : Vec3::Zero();
  };
  const std::size_t n = rays.size();
  std::size_t i = 0;
  while (i < n) {
    if (!rays[i].found) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < n && rays[j].found) ++j;
    if (static_cast<int>(j - i) >= minRun) {
      for (std::size_t k = i; k + 1 < j; ++k) {
        const RayBoundary &r0 = rays[k], &r1 = rays[k + 1];
        out.push_back({physical(slice, r0.inner), physical(slice, r1.inner),
                       normal(r0.inner, r1.inner, 0.5 * (r0.outer + r1.outer)), SurfaceSide::Inner});
        out.push_back({physical(slice, r0.outer), physical(slice, r1.outer),
                       normal(r0.outer, r1.outer, 0.5 * (r0.inner + r1.inner)), SurfaceSide::Outer});
      }
      for (const std::size_t k : {i, j - 1})
        out.push_back({physical(slice, rays[k].inner), physical(slice, rays[k].outer), Vec3::Zero(), SurfaceSide::Rim});
    }
    i = j;
  }
  if (out.empty()) bySlice_.erase(slice);
}

SurfaceSide LayerSides::classify(const Vec3& p, const Vec3& n) const {
  const int k = static_cast<int>(std::lround((p - physical0_).dot(axis_)));
  double best = std::numeric_limits<double>::infinity();
  const Segment* nearest = nullptr;
  for (auto it = bySlice_.lower_bound(k - kSliceReach); it != bySlice_.end() && it->first <= k + kSliceReach; ++it)
    for (const Segment& s : it->second) {
      const double d = distanceToSegment(p, s.a, s.b);
      if (d < best) best = d, nearest = &s;
    }
  if (!nearest || nearest->side == SurfaceSide::Rim) return SurfaceSide::Rim;
  return n.dot(nearest->m) > kSideCosine ? nearest->side : SurfaceSide::Rim;
}

}  // namespace kneesim::segmentation
