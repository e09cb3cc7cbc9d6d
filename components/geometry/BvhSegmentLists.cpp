// Per-segment triangle lists (Bvh.h listCandidateTriangles, intersectListed): the temporal coherence of the contact
// evaluation lists, once, the triangles each casting segment can reach while its body moves by less than a slack,
// and then tests only those for as long as that holds.
#include "geometry/Bvh.h"
#include "geometry/BvhFloatRay.h"
#include "geometry/BvhRounding.h"

#include <algorithm>

namespace kneesim::geometry {

namespace {

using bvh_float_ray::applyBound;
using bvh_float_ray::FloatRay;
using bvh_float_ray::makeFloatRay;
using bvh_rounding::floatUp;

// Boxes for SegmentBlock::crossedMasks (SoA) with the leaf positions they stand for.
struct BoxSet {
  int count = 0;
  alignas(64) float lo[3][kBvhBatchCandidates];
  alignas(64) float hi[3][kBvhBatchCandidates];
  std::int32_t position[kBvhBatchCandidates];
};

// A float that, subtracted from (added to) any box coordinate in float arithmetic, moves it by at least `grow`:
// `grow` plus half an ulp of the largest result, rounded up.
float growthOf(double grow, double largest) { return floatUp(grow + 0x1p-23 * (largest + grow)); }

}  // namespace

void Bvh::listCandidateTriangles(const Ray* rays, int count, const BvhLeafCandidates& c, double grow,
                                 std::vector<std::int32_t>& positions, std::int32_t* counts) const {
  // The lists need only be supersets, so the widest slab kernel runs whatever kernel the triangle tests use.
  const TriangleKernel kernel = resolveTriangleKernel(TriangleKernel::Auto);
  // 1. The candidate leaves' boxes grown by `grow` (already margin-inflated and rounded outward).
  const float g = growthOf(grow, largestCoordinate_);
  BoxSet leaves;
  leaves.count = c.count;
  for (int a = 0; a < 3; ++a)
    for (int j = 0; j < c.count; ++j) {
      leaves.lo[a][j] = c.lo[a][j] - g;
      leaves.hi[a][j] = c.hi[a][j] + g;
    }
  BoxSet triangles;
  auto addTriangleBox = [&](std::int32_t p) {
    const TriangleBox& b = triangleBoxes_[p];
    const int n = triangles.count++;
    for (int a = 0; a < 3; ++a) {
      triangles.lo[a][n] = b.lo[a] - g;
      triangles.hi[a][n] = b.hi[a] + g;
    }
    triangles.position[n] = p;
  };
  alignas(64) std::uint32_t leafMask[kBvhBatchCandidates];
  alignas(64) std::uint32_t triangleMask[kBvhBatchCandidates];
  SegmentBlock block, single;
  // Step 3 (used by step 2 below): the (segment, triangle) pairs the boxes leave, through the reach test in the
  // sheared plane; the pairs are added segment by segment, so each segment's survivors are contiguous.
  WatertightPairs pairs;
  auto flushReach = [&] {
    pairs.testReach(kernel == TriangleKernel::Sse2 ? TriangleKernel::Sse2 : TriangleKernel::Avx2);
    for (int n = 0; n < pairs.count; ++n)
      if (pairs.hit[n]) {
        positions.push_back(pairs.triangle[n]);
        ++counts[pairs.ray[n]];
      }
    pairs.count = 0;
  };
  auto addReachPair = [&](const WatertightRay& wr, int segment, std::int32_t position) {
    if (pairs.full()) flushReach();
    const LeafTriangle& l = leafTriangles_[position];
    pairs.reach[pairs.count] = grow + margin_;
    pairs.add(wr, segment, l.p[0], l.p[1], l.p[2], position);
  };
  for (int i = 0; i < count; ++i) counts[i] = 0;
  for (int first = 0; first < count; first += SegmentBlock::kLanes) {
    const int lanes = std::min(SegmentBlock::kLanes, count - first);
    for (int i = 0; i < SegmentBlock::kLanes; ++i) {
      block.clear(i);
      if (i >= lanes) continue;
      FloatRay r;
      if (!makeFloatRay(rays[first + i], rootLo_B_, rootHi_B_, origin_B_, reach_, r)) continue;
      applyBound(RayHit{}, margin_, r);
      for (int a = 0; a < 3; ++a) {
        block.inv[a][i] = r.inv[a];
        block.oi[a][i] = r.oi[a];
      }
      block.lo[i] = r.lo;
      block.hi[i] = r.hi;
    }
    // 2. The segments against the grown leaf boxes, then against the grown boxes of the crossed leaves' triangles.
    if (!block.crossedMasks(leaves.lo, leaves.hi, leaves.count, leafMask, kernel)) continue;
    int total = 0;
    for (int j = 0; j < leaves.count; ++j) total += leafMask[j] ? c.triangles[j] : 0;
    if (total <= kBvhBatchCandidates) {
      triangles.count = 0;
      for (int j = 0; j < leaves.count; ++j) {
        if (!leafMask[j]) continue;
        for (std::int32_t p = c.first[j]; p < c.first[j] + c.triangles[j]; ++p)
          addTriangleBox(p);
      }
      block.crossedMasks(triangles.lo, triangles.hi, triangles.count, triangleMask, kernel);
      std::uint32_t crossing = 0;
      for (int n = 0; n < triangles.count; ++n) crossing |= triangleMask[n];
      for (std::uint32_t bits = crossing; bits; bits &= bits - 1) {
        const int i = __builtin_ctz(bits);
        const WatertightRay wr(rays[first + i], FacingFilter::Any);
        for (int n = 0; n < triangles.count; ++n)
          if (triangleMask[n] >> i & 1u) addReachPair(wr, first + i, triangles.position[n]);
      }
      continue;
    }
    // Too many triangles for one set: lane by lane (each segment's pairs stay in order).
    for (int i = 0; i < lanes; ++i) {
      for (int a = 0; a < 3; ++a) {
        single.inv[a][0] = block.inv[a][i];
        single.oi[a][0] = block.oi[a][i];
      }
      single.lo[0] = block.lo[i];
      single.hi[0] = block.hi[i];
      for (int k = 1; k < SegmentBlock::kLanes; ++k) single.clear(k);
      const WatertightRay wr(rays[first + i], FacingFilter::Any);
      triangles.count = 0;
      auto flush = [&] {
        single.crossedMasks(triangles.lo, triangles.hi, triangles.count, triangleMask, kernel);
        for (int n = 0; n < triangles.count; ++n)
          if (triangleMask[n] & 1u) addReachPair(wr, first + i, triangles.position[n]);
        triangles.count = 0;
      };
      for (int j = 0; j < leaves.count; ++j) {
        if (!(leafMask[j] >> i & 1u)) continue;
        for (std::int32_t p = c.first[j]; p < c.first[j] + c.triangles[j]; ++p) {
          if (triangles.count == kBvhBatchCandidates) flush();
          addTriangleBox(p);
        }
      }
      flush();
    }
  }
  flushReach();
}

void Bvh::intersectListed(const Ray* rays, int count, FacingFilter facing, const std::int32_t* positions,
                          const std::int32_t* first, const std::int32_t* counts, RayHit* hits,
                          TriangleKernel kernel) const {
  kernel = resolveTriangleKernel(kernel);
  // The listed triangles are scattered over the leaf array: start loading them all before the first test.
  for (int i = 0; i < count; ++i)
    for (std::int32_t n = first[i]; n < first[i] + counts[i]; ++n) {
      const char* p = reinterpret_cast<const char*>(leafTriangles_.data() + positions[n]);
      __builtin_prefetch(p);
      __builtin_prefetch(p + sizeof(LeafTriangle) - 1);
    }
  if (kernel == TriangleKernel::Scalar) {
    for (int i = 0; i < count; ++i) {
      hits[i] = RayHit{};
      if (counts[i] == 0) continue;
      const WatertightRay wr(rays[i], facing);
      for (std::int32_t n = first[i]; n < first[i] + counts[i]; ++n) {
        const LeafTriangle& l = leafTriangles_[positions[n]];
        intersectTriangle(wr, l.p[0], l.p[1], l.p[2], order_[positions[n]], hits[i]);
      }
    }
    return;
  }
  const bool opposing = facing == FacingFilter::Opposing;
  WatertightPairs pairs;
  for (int i = 0; i < count; ++i) {
    hits[i] = RayHit{};
    if (counts[i] == 0) continue;
    const WatertightRay wr(rays[i], facing);
    for (std::int32_t n = first[i]; n < first[i] + counts[i]; ++n) {
      if (pairs.full()) {
        pairs.test(opposing, kernel);
        pairs.reduce(hits);
      }
      const std::int32_t p = positions[n];
      const LeafTriangle& l = leafTriangles_[p];
      pairs.add(wr, i, l.p[0], l.p[1], l.p[2], order_[p]);
    }
  }
  if (pairs.count > 0) {
    pairs.test(opposing, kernel);
    pairs.reduce(hits);
  }
}

}  // namespace kneesim::geometry
