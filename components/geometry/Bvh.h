#pragma once
// Bounding volume hierarchies over the triangles of one TriangleMesh, for nearest-hit segment queries.
//
// One canonical build, several node layouts (one per consumer):
//   * BvhNode: binary AABB tree, binned-SAH build, one 32-byte node per box. This is the canonical layout
//     and the one uploaded to the CUDA kernel. Always built.
//   * Bvh4Node: 4-wide AABB tree, collapsed from the binary tree; SoA boxes, the four children tested together.
//   * ObbNode: binary OBB tree in the manner of Gottschalk et al. 1996 ("OBBTree"; the thesis' tree): box axes
//     from the area-weighted covariance of the node's triangles, split at the mean centroid along the major axis.
// BvhKind picks which layout intersect() traverses. The default, Binary, is the fastest single-segment traversal
// measured on the contact rays (bench/README.md: Binary > OBB > Wide4 as implemented here). Batched queries
// (intersectBatch, and ContactRayTree's dual traversal) are faster again; they use the binary nodes (or Wide4
// for the candidate collection when it was built). Their inner loops (the slab tests of a batch's segments against
// its candidate leaves, the triangle tests, the frontier candidate walk) run vectorised by default, with the same
// answers bit for bit (BatchKernels.h; TriangleKernel::Scalar keeps the scalar loops). Build time is reported in
// BvhStats.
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
//   Bvh4Node, 128 bytes, alignas(64):
//     0  float lo[3][4]  child box minima, [axis][child] [m]
//     48 float hi[3][4]  child box maxima [m]
//     96 int32 index[4]  inner child: Bvh4Node index; leaf child: first position in triangleOrder()
//     112 int32 count[4] 0: inner child; > 0: leaf triangle count; -1: empty slot
//   Node 0 is the root.
//
//   ObbNode, 64 bytes, alignas(64):
//     0  float axis[3][3]  rows: the box axes divided by the half extents (maps the box onto [-1, 1]^3) [1/m]
//     36 float centre[3]   axis · (box centre in the BVH frame) [1]
//     48 int32 index       as BvhNode
//     52 int32 count       as BvhNode
//     56 8 bytes padding
//   Node 0 is the root, node 1 is padding, siblings are adjacent (pairs at even indices).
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

struct alignas(64) Bvh4Node {
  float lo[3][4];
  float hi[3][4];
  std::int32_t index[4];
  std::int32_t count[4];
};
static_assert(sizeof(Bvh4Node) == 128, "Bvh4Node is two cache lines");

struct alignas(64) ObbNode {
  float axis[3][3];
  float centre[3];
  std::int32_t index;
  std::int32_t count;
  std::int32_t pad[2];
};
static_assert(sizeof(ObbNode) == 64, "ObbNode is one cache line");

struct LeafTriangle {
  double p[3][3];
};
static_assert(sizeof(LeafTriangle) == 72, "LeafTriangle is 9 doubles");

enum class BvhKind : std::uint8_t {
  Binary,  // BvhNode traversal
  Wide4,   // Bvh4Node traversal
  Obb,     // ObbNode traversal
};

struct BvhBuildOptions {
  BvhKind kind = BvhKind::Binary;  // traversal layout of intersect(); Binary measured fastest (bench/README.md)
  int maxLeafSize = 4;            // triangles per leaf at most [1, 64]
  int binCount = 16;              // SAH bins per axis [2, 64]
  double traversalCost = 1.0;     // SAH cost of one box test, relative
  double intersectionCost = 1.0;  // SAH cost of one triangle test, relative
};

struct BvhStats {
  std::int64_t triangles = 0;
  std::int64_t binaryNodes = 0, wide4Nodes = 0, obbNodes = 0;
  int binaryDepth = 0, obbDepth = 0;
  double binaryBuildSeconds = 0;  // SAH build and flattening
  double wide4BuildSeconds = 0;   // collapse of the binary tree (extra)
  double obbBuildSeconds = 0;     // separate top-down OBB build (extra)
};

class Bvh {
 public:
  // Builds the canonical binary tree and the layout options.kind asks for. Copies the vertex data it needs,
  // so the mesh need not outlive the Bvh. Throws std::invalid_argument on an empty mesh or bad options.
  explicit Bvh(const TriangleMesh& mesh, const BvhBuildOptions& options = {});

  // The nearest hit (isBetterHit order) of the segment, or `seed` if nothing comes before it. `seed` is a hit
  // already known (e.g. from temporal coherence; it must be a real hit of this mesh for this ray, or empty):
  // it bounds the traversal to |t| <= |seed.t| and does not change the answer.
  RayHit intersect(const Ray& ray, FacingFilter facing, const RayHit& seed = RayHit{}) const;
  // The same query on a chosen layout (which must have been built: Binary always is).
  RayHit intersect(BvhKind kind, const Ray& ray, FacingFilter facing, const RayHit& seed = RayHit{}) const;

  // Batched queries for a group of nearby segments (consecutive casting triangles in spatial order): one
  // traversal of the binary tree with the group's bounding box collects the leaves that box overlaps (at most
  // kBvhBatchCandidates; past that the group falls back to single queries), then every segment tests only those
  // leaves' boxes, in a vectorised loop, and the triangles of the boxes it crosses. hits[i] is exactly
  // intersect(rays[i], facing, seeds ? seeds[i] : RayHit{}). count <= kBvhMaxBatch.
  // kernel: how the leaves' triangles are tested (BatchKernels.h; every kernel gives the same bits).
  void intersectBatch(const Ray* rays, const RayHit* seeds, int count, FacingFilter facing, RayHit* hits,
                      TriangleKernel kernel = TriangleKernel::Auto) const;

  // The leaves whose boxes overlap the box [lo, hi] (float, BVH frame), appended to `out` (Wide4 tree if built,
  // else binary). False when `out` filled up (then its content is incomplete).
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

  // Builds another layout after construction (for comparisons).
  void buildLayout(BvhKind kind);
  bool hasLayout(BvhKind kind) const;

  BvhKind kind() const { return kind_; }
  const Vec3& origin() const { return origin_B_; }  // BVH frame origin in the mesh frame [m]
  double margin() const { return margin_; }         // box inflation [m]
  const CacheLineVector<BvhNode>& nodes() const { return nodes_; }
  const CacheLineVector<Bvh4Node>& wide4Nodes() const { return nodes4_; }
  const CacheLineVector<ObbNode>& obbNodes() const { return obbNodes_; }
  const std::vector<std::int32_t>& triangleOrder() const { return order_; }
  const std::vector<std::int32_t>& leafPositions() const { return leafPosition_; }  // inverse of triangleOrder()
  const std::vector<LeafTriangle>& leafTriangles() const { return leafTriangles_; }
  const std::vector<std::int32_t>& obbTriangleOrder() const { return obbOrder_; }
  const BvhStats& stats() const { return stats_; }

 private:
  RayHit intersectBinary(const Ray& ray, FacingFilter facing, const RayHit& seed) const;
  bool collectLeavesSse(const std::int32_t* roots, int rootCount, const float lo[3], const float hi[3],
                        BvhLeafCandidates& out, const float* probeLo, const float* probeHi, bool* probeHit) const;
  void intersectCandidatesVector(const Ray* rays, const RayHit* seeds, int count, FacingFilter facing,
                                 const BvhLeafCandidates& candidates, RayHit* hits, TriangleKernel kernel) const;
  RayHit intersectWide4(const Ray& ray, FacingFilter facing, const RayHit& seed) const;
  RayHit intersectObb(const Ray& ray, FacingFilter facing, const RayHit& seed) const;
  void buildWide4();
  void buildObb();

  BvhBuildOptions options_;
  BvhKind kind_;
  Vec3 origin_B_ = Vec3::Zero();
  double margin_ = 0;
  double reach_ = 0;  // segments shorter than this, near the mesh, skip the root-box clipping [m]
  Vec3 rootLo_B_ = Vec3::Zero(), rootHi_B_ = Vec3::Zero();  // inflated root box, mesh frame (double)
  std::vector<Vec3> vertices_B_;  // kept for the OBB build
  std::vector<Tri> triangles_;
  CacheLineVector<BvhNode> nodes_;
  CacheLineVector<Bvh4Node> nodes4_;
  CacheLineVector<ObbNode> obbNodes_;
  std::vector<std::int32_t> order_;     // binary/wide leaf position -> mesh triangle
  std::vector<std::int32_t> leafPosition_;  // mesh triangle -> binary/wide leaf position (CPU only)
  std::vector<LeafTriangle> leafTriangles_;
  struct TriangleBox {
    float lo[3], hi[3];
  };
  std::vector<TriangleBox> triangleBoxes_;  // by leaf position (BVH frame, margin-inflated, rounded outward)
  double largestCoordinate_ = 0;            // of every box, BVH frame [m]
  std::vector<std::int32_t> obbOrder_;  // OBB leaf position -> mesh triangle
  std::vector<LeafTriangle> obbLeafTriangles_;
  BvhStats stats_;
};

}  // namespace kneesim::geometry
