// The queries of the binary tree (Bvh.h): single segments (a fixed-stack loop, nearer child first), batches of
// nearby segments (candidate leaves collected once per batch, then tested per segment), and the frontier leaf
// collection of ContactRayTree. The per-segment triangle lists are BvhSegmentLists.cpp.
#include "geometry/Bvh.h"
#include "geometry/BvhFloatRay.h"
#include "geometry/BvhRounding.h"
#include "geometry/BvhTraversalKernels.h"

#include <immintrin.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace kneesim::geometry {

namespace {

using bvh_rounding::floatDown;
using bvh_rounding::floatUp;
using bvh_float_ray::applyBound;
using bvh_float_ray::FloatRay;
using bvh_float_ray::makeFloatRay;
using bvh_traversal::kStackSize;
using bvh_traversal::slabBoxes;
using bvh_traversal::slabBox;

}  // namespace

RayHit Bvh::intersect(const Ray& ray, FacingFilter facing, const RayHit& seed) const {
  RayHit best = seed;
  FloatRay fr;
  if (!bvh_traversal::startSegment(*this, ray, best, fr)) return best;
  auto slab = [](const BvhNode& n, const FloatRay& r, float& tn, float& tf) { return slabBox(n.lo, n.hi, r, tn, tf); };
  bvh_traversal::nearestHitBinary(nodes_.data(), slab, leafTriangles_.data(), order_.data(), WatertightRay(ray, facing),
                                  margin_, best, fr);
  return best;
}

bool BvhLeafCandidates::add(const float* lo, const float* hi, std::int32_t firstTriangle, std::int32_t triangleCount) {
  if (count == kBvhBatchCandidates) return false;
  for (int a = 0; a < 3; ++a) {
    this->lo[a][count] = lo[a];
    this->hi[a][count] = hi[a];
  }
  first[count] = firstTriangle;
  triangles[count] = triangleCount;
  ++count;
  return true;
}

bool Bvh::collectLeaves(const float gLo[3], const float gHi[3], BvhLeafCandidates& out) const {
  std::int32_t stack[kStackSize];
  int sp = 0;
  const BvhNode* nodes = nodes_.data();
  if (overlaps(nodes[0], gLo, gHi)) stack[sp++] = 0;
  while (sp > 0) {
    const BvhNode& n = nodes[stack[--sp]];
    if (n.count > 0) {
      if (!out.add(n.lo, n.hi, n.index, n.count)) return false;
      continue;
    }
    if (overlaps(nodes[n.index + 1], gLo, gHi)) stack[sp++] = n.index + 1;
    if (overlaps(nodes[n.index], gLo, gHi)) stack[sp++] = n.index;
  }
  return true;
}

bool Bvh::collectLeaves(const std::int32_t* roots, int rootCount, const float gLo[3], const float gHi[3],
                        BvhLeafCandidates& out, const float* probeLo, const float* probeHi, bool* probeHit,
                        TriangleKernel kernel) const {
  if (kernel != TriangleKernel::Scalar)
    return collectLeavesSse(roots, rootCount, gLo, gHi, out, probeLo, probeHi, probeHit);
  const BvhNode* nodes = nodes_.data();
  // A node is wanted while it overlaps the box, or the probe box as long as no leaf has been found to.
  bool probing = probeHit && probeLo && probeHi;
  if (probeHit) *probeHit = false;
  auto wanted = [&](const BvhNode& n) {
    return overlaps(n, gLo, gHi) || (probing && overlaps(n, probeLo, probeHi));
  };
  std::int32_t stack[kStackSize];
  for (int r = 0; r < rootCount; ++r) {
    if (!wanted(nodes[roots[r]])) continue;
    int sp = 0;
    stack[sp++] = roots[r];
    while (sp > 0) {
      const BvhNode& n = nodes[stack[--sp]];
      if (n.count > 0) {
        if (probing && overlaps(n, probeLo, probeHi)) {
          *probeHit = true;
          probing = false;
        }
        if (overlaps(n, gLo, gHi) && !out.add(n.lo, n.hi, n.index, n.count)) return false;
        continue;
      }
      const bool h0 = wanted(nodes[n.index]), h1 = wanted(nodes[n.index + 1]);
      if (h1) stack[sp++] = n.index + 1;
      if (h0) stack[sp++] = n.index;
    }
  }
  return true;
}

// collectLeaves() with the box overlaps as SSE compares (the same comparisons, four lanes at once; x86-64 baseline).
bool Bvh::collectLeavesSse(const std::int32_t* roots, int rootCount, const float gLo[3], const float gHi[3],
                           BvhLeafCandidates& out, const float* probeLo, const float* probeHi, bool* probeHit) const {
  const BvhNode* nodes = nodes_.data();
  const __m128 qLo = _mm_setr_ps(gLo[0], gLo[1], gLo[2], 0), qHi = _mm_setr_ps(gHi[0], gHi[1], gHi[2], 0);
  bool probing = probeHit && probeLo && probeHi;
  if (probeHit) *probeHit = false;
  const __m128 pLo = probing ? _mm_setr_ps(probeLo[0], probeLo[1], probeLo[2], 0) : qLo;
  const __m128 pHi = probing ? _mm_setr_ps(probeHi[0], probeHi[1], probeHi[2], 0) : qHi;
  // Bits 0-2: the node overlaps the box; bits 4-6: it overlaps the probe box. Lane 3 (index / count) is ignored.
  auto overlapBits = [&](const BvhNode& n) {
    const __m128 lo = _mm_load_ps(n.lo), hi = _mm_load_ps(n.hi);
    const int box = _mm_movemask_ps(_mm_and_ps(_mm_cmple_ps(lo, qHi), _mm_cmpge_ps(hi, qLo)));
    const int probe = _mm_movemask_ps(_mm_and_ps(_mm_cmple_ps(lo, pHi), _mm_cmpge_ps(hi, pLo)));
    return (box & 7) | (probe & 7) << 4;
  };
  auto wanted = [&](int bits) { return (bits & 7) == 7 || (probing && (bits & 0x70) == 0x70); };
  std::int32_t stack[kStackSize];
  for (int r = 0; r < rootCount; ++r) {
    if (!wanted(overlapBits(nodes[roots[r]]))) continue;
    int sp = 0;
    stack[sp++] = roots[r];
    while (sp > 0) {
      const BvhNode& n = nodes[stack[--sp]];
      if (n.count > 0) {
        const int bits = overlapBits(n);
        if (probing && (bits & 0x70) == 0x70) {
          *probeHit = true;
          probing = false;
        }
        if ((bits & 7) == 7 && !out.add(n.lo, n.hi, n.index, n.count)) return false;
        continue;
      }
      const bool h0 = wanted(overlapBits(nodes[n.index])), h1 = wanted(overlapBits(nodes[n.index + 1]));
      if (h1) stack[sp++] = n.index + 1;
      if (h0) stack[sp++] = n.index;
    }
  }
  return true;
}

// Long or far segments are clipped to the root box first.
bool Bvh::segmentsBox(const Ray* rays, const RayHit* bounds, int count, float gLo[3], float gHi[3]) const {
  double glo[3] = {INFINITY, INFINITY, INFINITY}, ghi[3] = {-INFINITY, -INFINITY, -INFINITY};
  int liveCount = 0;
  for (int i = 0; i < count; ++i) {
    const Ray& ray = rays[i];
    const double bound = bounds[i].found() ? std::fabs(bounds[i].t) : INFINITY;
    double t0 = std::max(ray.tMin, -bound), t1 = std::min(ray.tMax, bound);
    if (!(t0 <= t1)) continue;
    if (!(t1 - t0 <= reach_)) {
      FloatRay fr;
      if (!makeFloatRay(ray, rootLo_B_, rootHi_B_, origin_B_, reach_, fr)) continue;
      t0 = std::max(fr.c0, -bound);
      t1 = std::min(fr.c1, bound);
      if (!(t0 <= t1)) continue;
    }
    ++liveCount;
    for (int a = 0; a < 3; ++a) {
      const double e0 = ray.origin[a] + t0 * ray.direction[a] - origin_B_[a];
      const double e1 = ray.origin[a] + t1 * ray.direction[a] - origin_B_[a];
      glo[a] = std::min(glo[a], std::min(e0, e1));
      ghi[a] = std::max(ghi[a], std::max(e0, e1));
    }
  }
  if (liveCount == 0) return false;
  for (int a = 0; a < 3; ++a) {
    gLo[a] = floatDown(glo[a] - margin_);
    gHi[a] = floatUp(ghi[a] + margin_);
  }
  return true;
}

void Bvh::intersectBatch(const Ray* rays, const RayHit* seeds, int count, FacingFilter facing, RayHit* hits,
                         TriangleKernel kernel) const {
  if (count > kBvhMaxBatch) {
    for (int first = 0; first < count; first += kBvhMaxBatch)
      intersectBatch(rays + first, seeds ? seeds + first : nullptr, std::min(kBvhMaxBatch, count - first), facing,
                     hits + first, kernel);
    return;
  }
  // 1. The group's box around its segments, each narrowed by its seed.
  for (int i = 0; i < count; ++i) hits[i] = seeds ? seeds[i] : RayHit{};
  float gLo[3], gHi[3];
  if (!segmentsBox(rays, hits, count, gLo, gHi)) return;
  // 2. The leaves whose boxes overlap the group's box; a spread-out group is halved.
  BvhLeafCandidates candidates;
  if (!collectLeaves(gLo, gHi, candidates)) {
    if (count == 1) {
      hits[0] = intersect(rays[0], facing, hits[0]);
      return;
    }
    RayHit seedCopy[kBvhMaxBatch];
    for (int i = 0; i < count; ++i) seedCopy[i] = hits[i];
    const int half = count / 2;
    intersectBatch(rays, seedCopy, half, facing, hits, kernel);
    intersectBatch(rays + half, seedCopy + half, count - half, facing, hits + half, kernel);
    return;
  }
  // 3. Every segment against those leaves only.
  if (candidates.count > 0) intersectCandidates(rays, hits, count, facing, candidates, hits, kernel);
}

void Bvh::intersectCandidates(const Ray* rays, const RayHit* seeds, int count, FacingFilter facing,
                              const BvhLeafCandidates& c, RayHit* hits, TriangleKernel kernel) const {
  const int nc = c.count;
  kernel = resolveTriangleKernel(kernel);
  if (kernel != TriangleKernel::Scalar) return intersectCandidatesVector(rays, seeds, count, facing, c, hits, kernel);
  alignas(64) std::uint8_t crossed[kBvhBatchCandidates];
  alignas(64) float tn[kBvhBatchCandidates], tf[kBvhBatchCandidates];
  for (int i = 0; i < count; ++i) {
    if (seeds != hits) hits[i] = seeds ? seeds[i] : RayHit{};
    FloatRay r;
    if (!makeFloatRay(rays[i], rootLo_B_, rootHi_B_, origin_B_, reach_, r)) continue;
    applyBound(hits[i], margin_, r);
    // The segment against every candidate box (vectorised), then the triangles of the boxes it crosses.
    slabBoxes(c.lo, c.hi, nc, r, tn, tf);
    int any = 0;
    for (int j = 0; j < nc; ++j) {
      crossed[j] = tn[j] <= tf[j];
      any |= crossed[j];
    }
    if (!any) continue;
    const WatertightRay wr(rays[i], facing);
    for (int j = 0; j < nc; ++j) {
      if (!crossed[j]) continue;
      for (std::int32_t k = c.first[j]; k < c.first[j] + c.triangles[j]; ++k)
        intersectTriangle(wr, leafTriangles_[k].p[0], leafTriangles_[k].p[1], leafTriangles_[k].p[2], order_[k], hits[i]);
    }
  }
}

// The same answers as the scalar loop above: blocks of 16 segments, one per lane, against every candidate box at
// once (the same float slab test), then all the (segment, triangle) pairs of the crossed boxes through the vector
// watertight test, reduced in the (total) nearest-hit order.
void Bvh::intersectCandidatesVector(const Ray* rays, const RayHit* seeds, int count, FacingFilter facing,
                                    const BvhLeafCandidates& c, RayHit* hits, TriangleKernel kernel) const {
  const int nc = c.count;
  const bool opposing = facing == FacingFilter::Opposing;
  SegmentBlock block;
  alignas(64) std::uint32_t mask[kBvhBatchCandidates];
  WatertightRay wr[SegmentBlock::kLanes];
  WatertightPairs pairs;
  for (int first = 0; first < count; first += SegmentBlock::kLanes) {
    const int lanes = std::min(SegmentBlock::kLanes, count - first);
    for (int i = 0; i < SegmentBlock::kLanes; ++i) {
      block.clear(i);
      if (i >= lanes) continue;
      RayHit& hit = hits[first + i];
      if (seeds != hits) hit = seeds ? seeds[first + i] : RayHit{};
      FloatRay r;
      if (!makeFloatRay(rays[first + i], rootLo_B_, rootHi_B_, origin_B_, reach_, r)) continue;
      applyBound(hit, margin_, r);
      for (int a = 0; a < 3; ++a) {
        block.inv[a][i] = r.inv[a];
        block.oi[a][i] = r.oi[a];
      }
      block.lo[i] = r.lo;
      block.hi[i] = r.hi;
    }
    std::uint32_t any = block.crossedMasks(c.lo, c.hi, nc, mask, kernel);
    if (!any) continue;
    // Start loading the crossed leaves' triangles (mostly not in cache) while the segments' shears are computed.
    for (int j = 0; j < nc; ++j) {
      if (!mask[j]) continue;
      const char* p = reinterpret_cast<const char*>(leafTriangles_.data() + c.first[j]);
      const char* end = reinterpret_cast<const char*>(leafTriangles_.data() + c.first[j] + c.triangles[j]);
      for (; p < end; p += 64) __builtin_prefetch(p);
    }
    for (std::uint32_t bits = any; bits; bits &= bits - 1) {
      const int i = __builtin_ctz(bits);
      wr[i] = WatertightRay(rays[first + i], facing);
    }
    for (int j = 0; j < nc; ++j) {
      for (std::uint32_t bits = mask[j]; bits; bits &= bits - 1) {
        const int i = __builtin_ctz(bits);
        for (std::int32_t k = c.first[j]; k < c.first[j] + c.triangles[j]; ++k) {
          if (pairs.full()) {
            pairs.test(opposing, kernel);
            pairs.reduce(hits);
          }
          const LeafTriangle& l = leafTriangles_[k];
          pairs.add(wr[i], first + i, l.p[0], l.p[1], l.p[2], order_[k]);
        }
      }
    }
  }
  if (pairs.count > 0) {
    pairs.test(opposing, kernel);
    pairs.reduce(hits);
  }
}

}  // namespace kneesim::geometry
