#pragma once
// The vectorised inner loops of a batch of segments tested against its candidate leaves (Bvh::intersectCandidates),
// SSE2, AVX2 or AVX-512, picked at run time by the CPU's features (no -march needed):
//   * SegmentBlock::crossedMasks: the float slab test of up to 16 segments (one per lane) against each candidate
//     leaf box: per leaf, the mask of the segments that cross it. Lane by lane the same float operations as the
//     scalar slab test (BvhTraversalKernels.h), so the same leaves are crossed.
//   * WatertightPairs: the watertight ray-triangle test of RayQuery.h on many (segment, triangle) pairs at once,
//     vectorised over the pairs (2, 4 or 8 doubles).
//
// Every lane performs the IEEE operations of intersectTriangle() in the same order (this file is compiled with
// -ffp-contract=off, and so is RayQuery.cpp), and the hit / miss decisions use the same comparisons, so the u, v,
// w and t of a pair are bitwise those of the scalar test. The nearest-hit order being total, reducing the pairs
// into the best hits in any order (WatertightPairs::reduce) gives exactly the scalar answer
// (tests: ray_query_test "VectorTriangleTestsMatchTheScalarTestBitwise", contact_evaluator_test
// "VectorTriangleKernelsGiveTheScalarAnswersBitwise"). Bvh::collectLeaves' SSE box overlaps (BvhTraversal.cpp) follow the
// same TriangleKernel choice (Scalar: the scalar walk).
#include "geometry/RayQuery.h"

#include <cstdint>

namespace kneesim::geometry {

constexpr int kBvhBatchCandidates = 256;  // leaves one batch may share before it falls back to single queries

// Which implementation runs a batch's slab and triangle tests (and the candidate walk: SSE unless Scalar).
enum class TriangleKernel : std::uint8_t {
  Auto,    // AVX2 where the CPU has it (also with AVX-512: measured faster, bench/README.md), else SSE2
  Scalar,  // the scalar loops: per segment, its slab tests, then one intersectTriangle() call per triangle
  Sse2,    // 2 doubles per vector
  Avx2,    // 4 (falls back to SSE2 on a CPU without AVX2)
  Avx512,  // 8 (falls back to AVX2 / SSE2)
};
// The kernel `requested` resolves to on this CPU (Auto resolved; never wider than the CPU supports).
TriangleKernel resolveTriangleKernel(TriangleKernel requested);
const char* triangleKernelName(TriangleKernel kernel);

// Up to 16 segments in the float, re-centred BVH frame (BvhFloatRay.h), one per lane: t' is in [lo, hi] and the
// slab of axis a is crossed at t' = box * inv[a] + oi[a]. An unused lane has lo = 1, hi = 0 (crosses nothing).
struct SegmentBlock {
  static constexpr int kLanes = 16;
  alignas(64) float inv[3][kLanes];
  alignas(64) float oi[3][kLanes];
  alignas(64) float lo[kLanes], hi[kLanes];
  void clear(int lane) {
    for (int a = 0; a < 3; ++a) inv[a][lane] = 1, oi[a][lane] = 0;
    lo[lane] = 1;
    hi[lane] = 0;
  }
  // mask[j] bit i: lane i crosses box j, boxes given SoA (lo[a][j], hi[a][j], j < count). kernel: resolved, not
  // Scalar or Auto. Returns the OR of the masks.
  std::uint32_t crossedMasks(const float (*boxLo)[kBvhBatchCandidates],
                             const float (*boxHi)[kBvhBatchCandidates], int count, std::uint32_t* mask,
                             TriangleKernel kernel) const;
};

// Pairs of one segment (a WatertightRay, by index) and one triangle (its three vertices), SoA, in the sheared
// axis order of the pair's segment. Fixed capacity, on the stack of the caller: no heap allocation.
struct WatertightPairs {
  static constexpr int kCapacity = 64;  // pairs held at most (a multiple of 8)
  int count = 0;
  alignas(64) double p[9][kCapacity];   // p0[kx], p0[ky], p0[kz], p1[kx], ..., p2[kz] [m]
  alignas(64) double o[3][kCapacity];   // the segment's origin, o[kx], o[ky], o[kz] [m]
  alignas(64) double s[3][kCapacity];   // shear constants sx, sy, sz
  alignas(64) double tMin[kCapacity], tMax[kCapacity];
  alignas(64) double u[kCapacity], v[kCapacity], w[kCapacity], t[kCapacity];  // outputs of test()
  alignas(64) std::int64_t hit[kCapacity];  // output: nonzero where the pair hits (before the nearest-hit order)
  std::int32_t ray[kCapacity];       // the caller's segment index
  std::int32_t triangle[kCapacity];  // the triangle's index (mesh order)

  bool full() const { return count == kCapacity; }
  // Appends a pair (the caller checks full() first).
  void add(const WatertightRay& r, std::int32_t rayIndex, const double* p0, const double* p1, const double* p2,
           std::int32_t triangleIndex) {
    const int n = count++;
    const double* v[3] = {p0, p1, p2};
    for (int a = 0; a < 3; ++a) {
      p[3 * a + 0][n] = v[a][r.kx];
      p[3 * a + 1][n] = v[a][r.ky];
      p[3 * a + 2][n] = v[a][r.kz];
    }
    o[0][n] = r.o[r.kx];
    o[1][n] = r.o[r.ky];
    o[2][n] = r.o[r.kz];
    s[0][n] = r.sx;
    s[1][n] = r.sy;
    s[2][n] = r.sz;
    tMin[n] = r.tMin;
    tMax[n] = r.tMax;
    ray[n] = rayIndex;
    triangle[n] = triangleIndex;
  }
  // Tests every pair (kernel: a resolved vector kernel, not Scalar or Auto). opposingOnly: FacingFilter::Opposing.
  void test(bool opposingOnly, TriangleKernel kernel);
  // Instead of test(): hit[n] = whether pair n's segment can cross its triangle after a rigid motion that moves
  // none of its points by more than reach[n] [m]. Conservative (never false where it can): in the sheared plane the
  // moved segment's points lie within reach[n] |sz| of the origin (the shear is the projection along the direction,
  // of norm 1 / |d_kz| = |sz|), so the origin must lie within that distance of the sheared triangle, i.e. on the
  // inner side of each edge line offset outward by it, for one of the two orientations. The t range is not used.
  void testReach(TriangleKernel kernel);
  alignas(64) double reach[kCapacity];  // testReach()'s distances [m]
  // Folds the hits into best[ray] in the isBetterHit order (as intersectTriangle() does), then empties the set.
  void reduce(RayHit* best);
};

}  // namespace kneesim::geometry
