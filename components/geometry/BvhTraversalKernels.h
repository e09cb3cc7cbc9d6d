#pragma once
// The pieces every BVH traversal loop is made of: the float slab test of one box, the stack entry, the leaf test
// that narrows the segment. Internal to the geometry core and its comparison layouts (tests/support/geometry):
// not part of the Bvh interface.
#include "geometry/Bvh.h"
#include "geometry/BvhFloatRay.h"

#include <algorithm>
#include <cstdint>

namespace kneesim::geometry::bvh_traversal {

using bvh_float_ray::FloatRay;

constexpr int kStackSize = 256;     // traversal stack entries (build depth stays below kMaxBuildDepth + 32)
constexpr int kMaxBuildDepth = 96;  // past this depth the builders split at the median

// Distance, along the line, from the ray's origin (t = 0, i.e. t' = -tm) to the box's piece [tn, tf] of it.
inline float keyOf(float tn, float tf, float zero) { return std::max(0.0f, std::max(tn - zero, zero - tf)); }

inline const float* r_select(int condition, const float* a, const float* b) { return condition ? a : b; }

// The segment's piece [tn, tf] inside the box [lo, hi] (BVH frame); false when it misses.
inline bool slabBox(const float lo[3], const float hi[3], const FloatRay& r, float& tn, float& tf) {
  const float nx = r.neg[0] ? hi[0] : lo[0], fx = r.neg[0] ? lo[0] : hi[0];
  const float ny = r.neg[1] ? hi[1] : lo[1], fy = r.neg[1] ? lo[1] : hi[1];
  const float nz = r.neg[2] ? hi[2] : lo[2], fz = r.neg[2] ? lo[2] : hi[2];
  const float tnx = nx * r.inv[0] + r.oi[0], tfx = fx * r.inv[0] + r.oi[0];
  const float tny = ny * r.inv[1] + r.oi[1], tfy = fy * r.inv[1] + r.oi[1];
  const float tnz = nz * r.inv[2] + r.oi[2], tfz = fz * r.inv[2] + r.oi[2];
  tn = std::max(std::max(tnx, tny), std::max(tnz, r.lo));
  tf = std::min(std::min(tfx, tfy), std::min(tfz, r.hi));
  return tn <= tf;
}

struct StackEntry {
  std::int32_t index;
  std::int32_t count;  // > 0: a leaf (index = first triangle position); 0: an inner node
  float key;
};

// Tests the triangles [first, first+count) of a leaf; narrows the segment when the best hit changes.
inline void testLeaf(const LeafTriangle* tris, const std::int32_t* order, std::int32_t first, std::int32_t count,
                     const WatertightRay& wr, double margin, RayHit& best, FloatRay& fr) {
  bool changed = false;
  for (std::int32_t k = first; k < first + count; ++k)
    changed |= intersectTriangle(wr, tris[k].p[0], tris[k].p[1], tris[k].p[2], order[k], best);
  if (changed) bvh_float_ray::applyBound(best, margin, fr);
}

}  // namespace kneesim::geometry::bvh_traversal
