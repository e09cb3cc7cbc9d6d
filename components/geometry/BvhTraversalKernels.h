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

// The segment against the first n of a set of SoA boxes (lo[axis][i], hi[axis][i]): the piece [tn[i], tf[i]] of
// each (crossed when tn[i] <= tf[i]), with slabBox's float operations, in a loop the compiler vectorises.
template <int N>
inline void slabBoxes(const float (&lo)[3][N], const float (&hi)[3][N], int n, const FloatRay& r, float* tn, float* tf) {
  const float* nx = r_select(r.neg[0], hi[0], lo[0]);
  const float* fx = r_select(r.neg[0], lo[0], hi[0]);
  const float* ny = r_select(r.neg[1], hi[1], lo[1]);
  const float* fy = r_select(r.neg[1], lo[1], hi[1]);
  const float* nz = r_select(r.neg[2], hi[2], lo[2]);
  const float* fz = r_select(r.neg[2], lo[2], hi[2]);
  const float ix = r.inv[0], iy = r.inv[1], iz = r.inv[2], ox = r.oi[0], oy = r.oi[1], oz = r.oi[2];
  for (int j = 0; j < n; ++j) {
    tn[j] = std::max(std::max(nx[j] * ix + ox, ny[j] * iy + oy), std::max(nz[j] * iz + oz, r.lo));
    tf[j] = std::min(std::min(fx[j] * ix + ox, fy[j] * iy + oy), std::min(fz[j] * iz + oz, r.hi));
  }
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

// The segment set up for a traversal in the frame of `frame` (clipped, re-centred, bounded by `best`); false when it
// misses the root box.
inline bool startSegment(const Bvh& frame, const Ray& ray, const RayHit& best, FloatRay& fr) {
  if (!bvh_float_ray::makeFloatRay(ray, frame.rootLo(), frame.rootHi(), frame.origin(), frame.reach(), fr)) return false;
  bvh_float_ray::applyBound(best, frame.margin(), fr);
  return true;
}

// The nearest-first loop over a binary tree whose sibling pairs are adjacent (children node.index and
// node.index + 1; node.count > 0 for a leaf): both children's boxes are tested (slab(node, fr, tn, tf)), the nearer
// is entered and the farther pushed with its entry distance; popped entries beyond the current bound are skipped.
// BvhNode boxes (Bvh::intersect) and ObbNode boxes (the comparison ObbTree) share it.
template <class Node, class Slab>
inline void nearestHitBinary(const Node* nodes, Slab slab, const LeafTriangle* tris, const std::int32_t* order,
                             const WatertightRay& wr, double margin, RayHit& best, FloatRay& fr) {
  const float zero = static_cast<float>(-fr.tm);
  float tn0, tf0, tn1, tf1;
  if (!slab(nodes[0], fr, tn0, tf0)) return;
  StackEntry stack[kStackSize];
  int sp = 0;
  std::int32_t current = 0;
  for (;;) {
    const Node& node = nodes[current];
    if (node.count > 0) {
      testLeaf(tris, order, node.index, node.count, wr, margin, best, fr);
    } else {
      const Node* c = nodes + node.index;
      const bool h0 = slab(c[0], fr, tn0, tf0);
      const bool h1 = slab(c[1], fr, tn1, tf1);
      if (h0 && h1) {
        const float k0 = keyOf(tn0, tf0, zero), k1 = keyOf(tn1, tf1, zero);
        if (k0 <= k1) {
          stack[sp++] = {node.index + 1, 0, k1};
          current = node.index;
        } else {
          stack[sp++] = {node.index, 0, k0};
          current = node.index + 1;
        }
        continue;
      }
      if (h0) {
        current = node.index;
        continue;
      }
      if (h1) {
        current = node.index + 1;
        continue;
      }
    }
    do {
      if (sp == 0) return;
      --sp;
    } while (stack[sp].key > fr.bound);
    current = stack[sp].index;
  }
}

}  // namespace kneesim::geometry::bvh_traversal
