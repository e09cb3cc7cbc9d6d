#pragma once
// One contact ray, start to end, as the contact kernel runs it: transform, coherence seed, BVH traversal,
// depth and pressure. Host-and-device code: the kernel calls castContactRay() per thread, and gpu_backend_test
// calls the very same function on the host over whole meshes and compares it with ContactEvaluator (so the
// traversal is checked in CI, where there is no GPU).
//
// Traversal: Bvh::intersectBinary on the device. Float slab tests against the inflated boxes (conservative),
// nearer child first, the farther one on a per-thread stack with its entry distance; the segment is narrowed
// to |t| <= |best t| whenever a leaf improves the best hit, and popped boxes farther than that are skipped.
// The stack holds at most one entry per level, so a tree of depth D needs D entries (kStack > D is checked
// by the host at construction).
#include "geometry/PressureLaw.h"
#include "geometry/cuda/DeviceRayQuery.h"
#include "geometry/cuda/GpuContactTypes.h"

#include <cstring>

namespace kneesim::geometry::gpu {

// The parameter block's law codes are PressureLaw.h's enum values.
static_assert(static_cast<std::int32_t>(PressureLaw::Linear) == kGpuLawLinear &&
                  static_cast<std::int32_t>(PressureLaw::Logarithmic) == kGpuLawLogarithmic &&
                  static_cast<std::int32_t>(ContactFormulation::Lumped) == kGpuFormulationLumped &&
                  static_cast<std::int32_t>(ContactFormulation::VariableThickness) == kGpuFormulationVariableThickness,
              "GpuContactTypes.h's law codes must be the PressureLaw.h enum values");

// Bvh.h's BvhNode, read from the uploaded bytes.
struct DeviceNode {
  float lo[3];
  int index;
  float hi[3];
  int count;
};

KNEESIM_HD DeviceNode loadNode(const void* nodes, int i) {
  DeviceNode n;
#if defined(__CUDA_ARCH__)
  const float4* p = static_cast<const float4*>(nodes) + 2 * i;
  const float4 a = __ldg(p), b = __ldg(p + 1);
  n.lo[0] = a.x, n.lo[1] = a.y, n.lo[2] = a.z, n.index = __float_as_int(a.w);
  n.hi[0] = b.x, n.hi[1] = b.y, n.hi[2] = b.z, n.count = __float_as_int(b.w);
#else
  std::memcpy(&n, static_cast<const char*>(nodes) + 32 * static_cast<long>(i), sizeof n);
#endif
  return n;
}

// Leaf triangle `position`: its nine vertex coordinates and its mesh index (five 16-byte loads on the device).
KNEESIM_HD void loadLeaf(const GpuLeafTriangle* leaves, int position, double* v, int& triangle) {
#if defined(__CUDA_ARCH__)
  const double2* q = reinterpret_cast<const double2*>(leaves + position);
  const double2 a = __ldg(q), b = __ldg(q + 1), c = __ldg(q + 2), d = __ldg(q + 3), e = __ldg(q + 4);
  v[0] = a.x, v[1] = a.y, v[2] = b.x, v[3] = b.y, v[4] = c.x, v[5] = c.y, v[6] = d.x, v[7] = d.y, v[8] = e.x;
  triangle = __double2loint(e.y);
#else
  const GpuLeafTriangle& t = leaves[position];
  for (int k = 0; k < 9; ++k) v[k] = t.p[k / 3][k % 3];
  triangle = t.triangle;
#endif
}

template <typename T>
KNEESIM_HD T readOnly(const T* p) {
#if defined(__CUDA_ARCH__)
  return __ldg(p);
#else
  return *p;
#endif
}

struct TraversalEntry {
  int index;  // BvhNode::index of the node
  int count;  // BvhNode::count (0: inner, > 0: leaf)
  float key;  // boxKey() when pushed
};

struct TraversalWork {
  unsigned nodes = 0;      // inner nodes expanded
  unsigned triangles = 0;  // leaf triangles tested
  unsigned seeds = 0;      // seed triangles tested
};

// The nearest facing hit of the segment (o, d, [tMin, tMax]) in the target BVH; `best` may hold a seed.
template <int kStack>
KNEESIM_HD void nearestHit(const GpuContactParams& P, const double* o, const double* d, const DeviceWatertightRay& wr,
                           DeviceHit& best, TraversalWork& work) {
  DeviceFloatRay fr;
  if (!makeFloatRay(o, d, P.tMin, P.tMax, P.rootLo, P.rootHi, P.bvhOrigin, fr)) return;
  applyBound(best, P.margin, fr);
  float tn, tf, tn1, tf1;
  const DeviceNode root = loadNode(P.nodes, 0);
  if (!slabTest(root.lo, root.hi, fr, tn, tf)) return;
  int index = root.index, count = root.count;
  TraversalEntry stack[kStack];
  int sp = 0;
  for (;;) {
    if (count > 0) {
      bool changed = false;
      for (int k = index; k < index + count; ++k) {
        double v[9];
        int triangle;
        loadLeaf(P.leaves, k, v, triangle);
        changed |= deviceIntersectTriangle(wr, v, triangle, k, best);
      }
      work.triangles += static_cast<unsigned>(count);
      if (changed) applyBound(best, P.margin, fr);
    } else {
      // The two children share one 64-byte line.
      const DeviceNode c0 = loadNode(P.nodes, index), c1 = loadNode(P.nodes, index + 1);
      ++work.nodes;
      const bool h0 = slabTest(c0.lo, c0.hi, fr, tn, tf);
      const bool h1 = slabTest(c1.lo, c1.hi, fr, tn1, tf1);
      if (h0 && h1) {
        const float k0 = boxKey(tn, tf, fr.zero), k1 = boxKey(tn1, tf1, fr.zero);
        if (k0 <= k1) {
          stack[sp++] = {c1.index, c1.count, k1};
          index = c0.index, count = c0.count;
        } else {
          stack[sp++] = {c0.index, c0.count, k0};
          index = c1.index, count = c1.count;
        }
        continue;
      }
      if (h0) {
        index = c0.index, count = c0.count;
        continue;
      }
      if (h1) {
        index = c1.index, count = c1.count;
        continue;
      }
    }
    do {
      if (sp == 0) return;
      --sp;
    } while (stack[sp].key > fr.bound);
    index = stack[sp].index;
    count = stack[sp].count;
  }
}

// What one casting triangle contributes.
struct ContactRayOutcome {
  DeviceHit hit;        // target triangle (mesh index and leaf position) and t
  double depth = 0;     // -t [m], 0 without a hit
  double pressure = 0;  // [Pa]
  double centroid[3];   // C1 in the casting frame [m]
  double normal[3];     // n1 in the casting frame
  double area = 0;      // [m^2]
};

// Ray k (casting BVH leaf order): steps 1-4 of ContactEvaluator.h for one casting triangle.
template <int kStack>
KNEESIM_HD ContactRayOutcome castContactRay(const GpuContactParams& P, const GpuPose& pose, int k, TraversalWork& work) {
  ContactRayOutcome out;
  const GpuCastRecord* rec = P.cast + k;
#if defined(__CUDA_ARCH__)
  const double2* q = reinterpret_cast<const double2*>(rec);
  const double2 r0 = __ldg(q), r1 = __ldg(q + 1), r2 = __ldg(q + 2), r3 = __ldg(q + 3);
  out.centroid[0] = r0.x, out.centroid[1] = r0.y, out.centroid[2] = r1.x;
  out.normal[0] = r1.y, out.normal[1] = r2.x, out.normal[2] = r2.y;
  out.area = r3.x;
  const double h1 = r3.y;
#else
  for (int a = 0; a < 3; ++a) out.centroid[a] = rec->centroid[a], out.normal[a] = rec->normal[a];
  out.area = rec->area;
  const double h1 = rec->thickness;
#endif
  // 1. The casting segment in the target frame (the CPU's exact arithmetic).
  double o[3], d[3];
  transformPoint(pose.R, pose.p, out.centroid, o);
  rotate(pose.R, out.normal, d);
  const DeviceWatertightRay wr = makeWatertightRay(o, d, P.tMin, P.tMax);
  // 2. The previous hit as a seed, then the traversal bounded by it.
  if (pose.seeded) {
    const int s = P.seedPosition[k];
    if (s >= 0) {
      double v[9];
      int triangle;
      loadLeaf(P.leaves, s, v, triangle);
      deviceIntersectTriangle(wr, v, triangle, s, out.hit);
      ++work.seeds;
    }
  }
  nearestHit<kStack>(P, o, d, wr, out.hit, work);
  // 3. Depth (Eq. 1) and 4. pressure.
  if (out.hit.triangle >= 0) {
    out.depth = -out.hit.t;
    out.pressure = contactPressure(static_cast<PressureLaw>(P.law), static_cast<ContactFormulation>(P.formulation), P.K1,
                                   h1, P.K2, readOnly(P.leafThickness + out.hit.position), out.depth);
  }
  return out;
}

}  // namespace kneesim::geometry::gpu
