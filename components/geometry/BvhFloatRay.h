#pragma once
// The query segment as the BVH's float slab tests see it (BvhTraversal.cpp, BvhSegmentLists.cpp, the comparison
// layouts of tests/support/geometry). Internal to the geometry core: not part of the Bvh interface.
#include "geometry/RayQuery.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace kneesim::geometry::bvh_float_ray {

constexpr float kTinyDirection = 1e-20f;  // |d_i| below this is traversed as +-this (float slab test only)

// The query segment in the float, re-centred BVH frame: p(t') = o' + t' d', t' = t - tm.
struct FloatRay {
  float o[3];     // origin o + tm d - origin_B [m]
  float d[3];     // direction
  float inv[3];   // 1 / d (|d_i| clamped to kTinyDirection)
  float oi[3];    // -o * inv
  int neg[3];     // d_i < 0
  float lo, hi;   // current segment [t'] (inflated by the margin)
  float bound;    // current |t| bound plus margin [m]
  double tm;      // re-centring shift [m]
  double c0, c1;  // segment clipped to the root box, in t [m]
};

// Re-centres the segment on its midpoint. A finite segment no longer than `reach` (twice the mesh diagonal)
// whose midpoint is within `reach` of the BVH origin is used as it is (the float rounding stays far below the
// margin); any other segment is first clipped to the (inflated, double) root box. False when it misses the box.
inline bool makeFloatRay(const Ray& ray, const Vec3& rootLo, const Vec3& rootHi, const Vec3& origin, double reach,
                  FloatRay& r) {
  double c0 = ray.tMin, c1 = ray.tMax;
  bool clip = !(c1 - c0 <= reach);  // also true for infinite or NaN bounds
  if (!clip) {
    const double tm = 0.5 * (c0 + c1);
    const Vec3 mid = ray.origin + tm * ray.direction - origin;
    clip = !(mid.squaredNorm() <= reach * reach);
  }
  if (clip) {
    for (int a = 0; a < 3; ++a) {
      const double da = ray.direction[a], oa = ray.origin[a];
      if (da == 0) {
        if (oa < rootLo[a] || oa > rootHi[a]) return false;
        continue;
      }
      double t0 = (rootLo[a] - oa) / da, t1 = (rootHi[a] - oa) / da;
      if (t0 > t1) std::swap(t0, t1);
      c0 = std::max(c0, t0);
      c1 = std::min(c1, t1);
    }
    if (!(c0 <= c1)) return false;
  }
  r.c0 = c0;
  r.c1 = c1;
  r.tm = 0.5 * (c0 + c1);
  for (int a = 0; a < 3; ++a) {
    r.o[a] = static_cast<float>(ray.origin[a] + r.tm * ray.direction[a] - origin[a]);
    float da = static_cast<float>(ray.direction[a]);
    if (std::fabs(da) < kTinyDirection) da = std::signbit(da) ? -kTinyDirection : kTinyDirection;
    r.d[a] = da;
    r.inv[a] = 1.0f / da;
    r.oi[a] = -r.o[a] * r.inv[a];
    r.neg[a] = da < 0;
  }
  return true;
}

// Narrows the float segment to the hits that could still come before `best`: |t| <= |best.t|.
inline void applyBound(const RayHit& best, double margin, FloatRay& r) {
  double lo = r.c0, hi = r.c1, bound = std::numeric_limits<double>::infinity();
  if (best.found()) {
    bound = std::fabs(best.t);
    lo = std::max(lo, -bound);
    hi = std::min(hi, bound);
  }
  r.lo = static_cast<float>(lo - r.tm - margin);
  r.hi = static_cast<float>(hi - r.tm + margin);
  r.bound = static_cast<float>(bound + margin);
  if (lo > hi) r.lo = 1, r.hi = 0;  // nothing can come before best: empty segment
}

}  // namespace kneesim::geometry::bvh_float_ray
