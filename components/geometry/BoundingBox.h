#pragma once
// An axis-aligned box in double precision that grows around points and boxes; empty until it has grown
// (lo = +inf, hi = -inf). The BVH build and ContactRayTree add what each needs to it.
#include "geometry/TriangleMesh.h"

#include <limits>

namespace kneesim::geometry {

struct BoundingBox {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::infinity());
  void grow(const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void grow(const BoundingBox& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  bool empty() const { return lo[0] > hi[0]; }
};

}  // namespace kneesim::geometry
