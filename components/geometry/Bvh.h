#pragma once
// Bounding volume hierarchies over the triangles of one TriangleMesh, for nearest-hit segment queries.
//
// One canonical build and layout: BvhNode, a binary AABB tree, binned-SAH build (BvhBuild.cpp), one 32-byte node
// per box, traversed by the CPU (BvhTraversal.cpp, BvhSegmentLists.cpp) and uploaded byte for byte to the CUDA
// kernel. It is the fastest single-segment traversal measured on the contact rays; the 4-wide and OBB layouts it
// was measured against live with the benchmark (tests/support/geometry/BvhComparisonLayouts.h, contact_bench
// --kinds). Batched queries (intersectBatch, and ContactRayTree's dual traversal) are faster again. Their inner
// loops (the slab tests of a batch's segments against its candidate leaves, the triangle tests, the frontier
// candidate walk) run vectorised by default, with the same answers bit for bit (BatchKernels.h;
// TriangleKernel::Scalar keeps the scalar loops). Build time is reported in BvhStats.
//
// Frames and precision. Node boxes are floats in the BVH frame: the mesh frame B translated so that the root
// box centre is at zero (Bvh::origin() is that centre in B). Every box is inflated by margin() (a few
// millionths of the mesh diagonal) and rounded outward, which covers the float rounding of the traversal
// (the query segment is first clipped to the root box and re-centred, so all float quantities are bounded by
// the mesh diagonal). Traversal is therefore conservative: it never culls a triangle that the double-precision
// watertight test would hit. Leaves are tested in double precision with the caller's exact segment.
//
// Byte layouts (little-endian; every node array starts 64-byte aligned, see CacheLineAllocator):
//
//   BvhNode, 32 bytes, alignas(32):
//     0  float lo[3]     box minimum in the BVH frame [m]
//     12 int32 index     inner: index of the first child (the second child is index+1);
//                        leaf: first position in triangleOrder() / leafTriangles()
//     16 float hi[3]     box maximum [m]
//     28 int32 count     0: inner node; > 0: number of triangles in the leaf; -1: padding
//   Node 0 is the root, node 1 is padding, and sibling pairs start at even indices, so the two children of a
//   node share one 64-byte cache line.
//
//   LeafTriangle, 72 bytes: double p[3][3], the vertices (mesh frame B, not re-centred) of the triangle at
//   position k of triangleOrder(); triangleOrder()[k] is its index in the mesh, and leafPositions() the inverse
//   (CPU only: seeds read a mesh triangle from its leaf copy).
#include "geometry/RayQuery.h"
#include "geometry/TriangleMesh.h"
#include "geometry/BatchKernels.h"

#include <cstdint>
#include <memory>
#include <new>
#include <vector>

namespace kneesim::geometry {

// std::allocator with 64-byte alignment, so that node arrays start on a cache line.
template <typename T>
struct CacheLineAllocator {
  using value_type = T;
  static constexpr std::align_val_t kAlignment{64};
  CacheLineAllocator() = default;
  template <typename U>
  CacheLineAllocator(const CacheLineAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), kAlignment)); }
  void deallocate(T* p, std::size_t) noexcept { ::operator delete(p, kAlignment); }
  template <typename U>
  bool operator==(const CacheLineAllocator<U>&) const noexcept { return true; }
  template <typename U>
  bool operator!=(const CacheLineAllocator<U>&) const noexcept { return false; }
};
template <typename T>
using CacheLineVector = std::vector<T, CacheLineAllocator<T>>;

constexpr int kBvhMaxBatch = 64;          // segments per intersectBatch() call at most
// kBvhBatchCandidates (BatchKernels.h): leaves one batch may share before it falls back to single queries

// Leaves collected for a group of segments: their boxes (SoA, BVH frame) and triangle ranges.
struct BvhLeafCandidates {
  int count = 0;
  alignas(64) float lo[3][kBvhBatchCandidates];
  alignas(64) float hi[3][kBvhBatchCandidates];
  std::int32_t first[kBvhBatchCandidates];      // first position in triangleOrder()
  std::int32_t triangles[kBvhBatchCandidates];  // triangle count
  bool add(const float* lo, const float* hi, std::int32_t firstTriangle, std::int32_t triangleCount);  // false: full
};

struct alignas(32) BvhNode {
  float lo[3];
  std::int32_t index;
  float hi[3];
  std::int32_t count;
};
static_assert(sizeof(BvhNode) == 32, "BvhNode is uploaded as 32 bytes");

// Whether node n's box meets the box [lo, hi] (closed; non-short-circuit, so that it compiles to straight compares).
inline bool overlaps(const BvhNode& n, const float lo[3], const float hi[3]) {
  return (n.lo[0] <= hi[0]) & (n.hi[0] >= lo[0]) & (n.lo[1] <= hi[1]) & (n.hi[1] >= lo[1]) & (n.lo[2] <= hi[2]) &
         (n.hi[2] >= lo[2]);
}

struct LeafTriangle {
  double p[3][3];
};
static_assert(sizeof(LeafTriangle) == 72, "LeafTriangle is 9 doubles");

struct BvhBuildOptions {
  int maxLeafSize = 4;            // triangles per leaf at most [1, 64]
  int binCount = 16;              // SAH bins per axis [2, 64]
  double traversalCost = 1.0;     // SAH cost of one box test, relative
  double intersectionCost = 1.0;  // SAH cost of one triangle test, relative
};

struct BvhStats {
  std::int64_t triangles = 0;
  std::int64_t binaryNodes = 0;
  int binaryDepth = 0;
  double binaryBuildSeconds = 0;  // SAH build and flattening
};

class Bvh {
 public:
  // Builds the binary tree. Copies the vertex data it needs,
  // so the mesh need not outlive the Bvh. Throws std::invalid_argument on an empty mesh or bad options.
  explicit Bvh(const TriangleMesh& mesh, const BvhBuildOptions& options = {});

  // The nearest hit (isBetterHit order) of the segment, or `seed` if nothing comes before it. `seed` is a hit
  // already known (e.g. from temporal coherence; it must be a real hit of this mesh for this ray, or empty):
  // it bounds the traversal to |t| <= |seed.t| and does not change the answer.
  RayHit intersect(const Ray& ray, FacingFilter facing, const RayHit& seed = RayHit{}) const;

  // Batched queries for a group of nearby segments (consecutive casting triangles in spatial order): one
  // traversal of the binary tree with the group's bounding box collects the leaves that box overlaps (at most
  // kBvhBatchCandidates; past that the group falls back to single queries), then every segment tests only those
  // leaves' boxes, in a vectorised loop, and the triangles of the boxes it crosses. hits[i] is exactly
  // intersect(rays[i], facing, seeds ? seeds[i] : RayHit{}). count <= kBvhMaxBatch.
  // kernel: how the leaves' triangles are tested (BatchKernels.h; every kernel gives the same bits).
  void intersectBatch(const Ray* rays, const RayHit* seeds, int count, FacingFilter facing, RayHit* hits,
                      TriangleKernel kernel = TriangleKernel::Auto) const;

  // The box [lo, hi] (float, BVH frame, margin-inflated, rounded outward) around segments 0 .. count-1, each
  // narrowed to |t| <= |bounds[i].t| when bounds[i] is a hit: the box intersectBatch collects candidate leaves in.
  // False when no segment has anything left in the root box.
  bool segmentsBox(const Ray* rays, const RayHit* bounds, int count, float lo[3], float hi[3]) const;
  // The leaves whose boxes overlap the box [lo, hi] (float, BVH frame), appended to `out`. False when `out`
  // filled up (then its content is incomplete).
  bool collectLeaves(const float lo[3], const float hi[3], BvhLeafCandidates& out) const;
  // The same for the leaves below the binary nodes roots[0 .. rootCount) only (a frontier: ContactRayTree). The
  // leaves are appended in the order of a depth-first walk of each root in turn. Given all three probe arguments,
  // the same walk also tells whether any leaf below the roots overlaps a second box [probeLo, probeHi] (*probeHit;
  // valid when true is returned).
  bool collectLeaves(const std::int32_t* roots, int rootCount, const float lo[3], const float hi[3],
                     BvhLeafCandidates& out, const float* probeLo = nullptr, const float* probeHi = nullptr,
                     bool* probeHit = nullptr, TriangleKernel kernel = TriangleKernel::Auto) const;
  // Tests mesh triangle `triangle` alone (from the leaf copy, with the routine every query uses, so the bits are
  // those of intersect()); updates `best` as intersectTriangle() does.
  bool testTriangle(const WatertightRay& ray, std::int32_t triangle, RayHit& best) const {
    const LeafTriangle& l = leafTriangles_[leafPosition_[triangle]];
    return intersectTriangle(ray, l.p[0], l.p[1], l.p[2], triangle, best);
  }
  // Each segment tested against the candidate leaves only (boxes, then triangles). Exactly intersect(rays[i],
  // facing, seeds[i]) provided the candidates include every leaf whose box meets segment i. seeds may equal hits.
  // With a vector kernel the (segment, triangle) pairs of all the segments are tested together (WatertightPairs).
  void intersectCandidates(const Ray* rays, const RayHit* seeds, int count, FacingFilter facing,
                           const BvhLeafCandidates& candidates, RayHit* hits,
                           TriangleKernel kernel = TriangleKernel::Auto) const;

  // Per-segment triangle lists for temporal coherence (BvhSegmentLists.cpp). For each segment i < count (at most
  // kBvhMaxBatch): the leaf positions (indices into triangleOrder() / leafTriangles()) of the candidates' triangles
  // whose boxes, grown by `grow` [m] on every side, segment i crosses and that pass the reach test
  // (WatertightPairs::testReach), appended to `positions`; counts[i] = how many. A triangle that the segment can hit
  // after a rigid motion that moves none of its points by more than `grow` is listed, provided the candidates include
  // every leaf whose box grown by `grow` meets the segment.
  void listCandidateTriangles(const Ray* rays, int count, const BvhLeafCandidates& candidates, double grow,
                              std::vector<std::int32_t>& positions, std::int32_t* counts) const;
  // hits[i] = the nearest hit (isBetterHit order) of segment i among its listed triangles, leaf positions
  // positions[first[i] .. first[i] + counts[i]); exactly intersect(rays[i], facing) when the list holds every
  // triangle the segment can hit. The same watertight test as every other query (the same bits). count <=
  // kBvhMaxBatch.
  void intersectListed(const Ray* rays, int count, FacingFilter facing, const std::int32_t* positions,
                       const std::int32_t* first, const std::int32_t* counts, RayHit* hits,
                       TriangleKernel kernel = TriangleKernel::Auto) const;

  const BvhBuildOptions& options() const { return options_; }
  const Vec3& origin() const { return origin_B_; }  // BVH frame origin in the mesh frame [m]
  double margin() const { return margin_; }         // box inflation [m]
  // The inflated root box in the mesh frame (double) and the segment length below which a segment near the mesh
  // skips the root-box clipping (makeFloatRay, BvhFloatRay.h) [m]: for other traversals in this BVH's frame.
  const Vec3& rootLo() const { return rootLo_B_; }
  const Vec3& rootHi() const { return rootHi_B_; }
  double reach() const { return reach_; }
  const CacheLineVector<BvhNode>& nodes() const { return nodes_; }
  const std::vector<std::int32_t>& triangleOrder() const { return order_; }
  const std::vector<std::int32_t>& leafPositions() const { return leafPosition_; }  // inverse of triangleOrder()
  const std::vector<LeafTriangle>& leafTriangles() const { return leafTriangles_; }
  const BvhStats& stats() const { return stats_; }

 private:
  bool collectLeavesSse(const std::int32_t* roots, int rootCount, const float lo[3], const float hi[3],
                        BvhLeafCandidates& out, const float* probeLo, const float* probeHi, bool* probeHit) const;
  void intersectCandidatesVector(const Ray* rays, const RayHit* seeds, int count, FacingFilter facing,
                                 const BvhLeafCandidates& candidates, RayHit* hits, TriangleKernel kernel) const;

  BvhBuildOptions options_;
  Vec3 origin_B_ = Vec3::Zero();
  double margin_ = 0;
  double reach_ = 0;  // segments shorter than this, near the mesh, skip the root-box clipping [m]
  Vec3 rootLo_B_ = Vec3::Zero(), rootHi_B_ = Vec3::Zero();  // inflated root box, mesh frame (double)
  CacheLineVector<BvhNode> nodes_;
  std::vector<std::int32_t> order_;         // leaf position -> mesh triangle
  std::vector<std::int32_t> leafPosition_;  // mesh triangle -> leaf position (CPU only)
  std::vector<LeafTriangle> leafTriangles_;
  struct TriangleBox {
    float lo[3], hi[3];
  };
  std::vector<TriangleBox> triangleBoxes_;  // by leaf position (BVH frame, margin-inflated, rounded outward)
  double largestCoordinate_ = 0;            // of every box, BVH frame [m]
  BvhStats stats_;
};

}  // namespace kneesim::geometry
