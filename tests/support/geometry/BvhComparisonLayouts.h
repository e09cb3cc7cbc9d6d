#pragma once
// BVH layouts kept only for comparison with the binary tree of Bvh.h (contact_bench --kinds; bench/README.md,
// "BVH layout"): measured slower on the contact rays (binary > OBB > 4-wide as implemented here), so the shipped
// library builds the binary tree alone. Each lives in the frame of a binary Bvh (its origin, margin and root box)
// and gives exactly its answers, bit for bit (ray_query_test).
//   * WideBvh4: 4-wide AABB tree, collapsed from the binary tree; SoA boxes, the four children tested together.
//   * ObbTree: binary OBB tree in the manner of Gottschalk et al. 1996 ("OBBTree"; the thesis' tree): box axes
//     from the area-weighted covariance of the node's triangles, split at the mean centroid along the major axis.
//
// Byte layouts (little-endian; node arrays start 64-byte aligned, CacheLineAllocator):
//
//   Bvh4Node, 128 bytes, alignas(64):
//     0  float lo[3][4]  child box minima, [axis][child] [m]
//     48 float hi[3][4]  child box maxima [m]
//     96 int32 index[4]  inner child: Bvh4Node index; leaf child: first position in the binary triangleOrder()
//     112 int32 count[4] 0: inner child; > 0: leaf triangle count; -1: empty slot
//   Node 0 is the root.
//
//   ObbNode, 64 bytes, alignas(64):
//     0  float axis[3][3]  rows: the box axes divided by the half extents (maps the box onto [-1, 1]^3) [1/m]
//     36 float centre[3]   axis · (box centre in the BVH frame) [1]
//     48 int32 index       as BvhNode (leaf: first position in ObbTree::triangleOrder())
//     52 int32 count       as BvhNode
//     56 8 bytes padding
//   Node 0 is the root, node 1 is padding, siblings are adjacent (pairs at even indices).
#include "geometry/Bvh.h"
#include "geometry/RayQuery.h"
#include "geometry/TriangleMesh.h"

#include <cstdint>
#include <vector>

namespace kneesim::geometry {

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

// The 4-wide tree of a binary Bvh, sharing its leaves. `binary` must outlive it.
class WideBvh4 {
 public:
  explicit WideBvh4(const Bvh& binary);
  // Bvh::intersect on the wide nodes.
  RayHit intersect(const Ray& ray, FacingFilter facing, const RayHit& seed = RayHit{}) const;
  // Bvh::intersectBatch with the candidate leaves collected on the wide tree (the same answers).
  void intersectBatch(const Ray* rays, const RayHit* seeds, int count, FacingFilter facing, RayHit* hits) const;
  // Bvh::collectLeaves(lo, hi, out) on the wide tree: the four child boxes against the box at once.
  bool collectLeaves(const float lo[3], const float hi[3], BvhLeafCandidates& out) const;
  const CacheLineVector<Bvh4Node>& nodes() const { return nodes_; }
  double buildSeconds() const { return buildSeconds_; }  // the collapse, extra to the binary build

 private:
  const Bvh& binary_;
  CacheLineVector<Bvh4Node> nodes_;
  double buildSeconds_ = 0;
};

// The OBB tree over `mesh` in the frame of `frame` (a Bvh of the same mesh; its maxLeafSize), with its own leaf
// order. `frame` must outlive it.
class ObbTree {
 public:
  ObbTree(const TriangleMesh& mesh, const Bvh& frame);
  // Bvh::intersect on the OBB nodes.
  RayHit intersect(const Ray& ray, FacingFilter facing, const RayHit& seed = RayHit{}) const;
  const CacheLineVector<ObbNode>& nodes() const { return nodes_; }
  const std::vector<std::int32_t>& triangleOrder() const { return order_; }  // leaf position -> mesh triangle
  int depth() const { return depth_; }
  double buildSeconds() const { return buildSeconds_; }

 private:
  const Bvh& frame_;
  CacheLineVector<ObbNode> nodes_;
  std::vector<std::int32_t> order_;
  std::vector<LeafTriangle> leafTriangles_;
  int depth_ = 0;
  double buildSeconds_ = 0;
};

}  // namespace kneesim::geometry
