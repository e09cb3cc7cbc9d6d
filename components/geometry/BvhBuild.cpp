// The binned-SAH build of the canonical binary tree (Bvh.h), flattened into one node array, and the leaf data the
// traversals read (BvhTraversal.cpp, BvhSegmentLists.cpp).
#include "geometry/Bvh.h"
#include "geometry/BoundingBox.h"
#include "geometry/BvhRounding.h"
#include "geometry/BvhTraversalKernels.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace kneesim::geometry {

namespace {

using bvh_traversal::kMaxBuildDepth;
constexpr double kMarginRelative = 4e-6;  // box inflation, relative to the mesh diagonal (see Bvh.h)

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

using bvh_rounding::floatDown;
using bvh_rounding::floatUp;

struct Box : BoundingBox {
  double halfArea() const {
    if (empty()) return 0;
    const Vec3 e = hi - lo;
    return e[0] * e[1] + e[1] * e[2] + e[2] * e[0];
  }
};

}  // namespace

Bvh::Bvh(const TriangleMesh& mesh, const BvhBuildOptions& options) : options_(options) {
  const auto t0 = Clock::now();
  if (mesh.triangles.empty()) throw std::invalid_argument("Bvh: mesh '" + mesh.sourceFile + "' has no triangles");
  if (options.maxLeafSize < 1 || options.maxLeafSize > 64)
    throw std::invalid_argument("Bvh: maxLeafSize must be in [1, 64], got " + std::to_string(options.maxLeafSize));
  if (options.binCount < 2 || options.binCount > 64)
    throw std::invalid_argument("Bvh: binCount must be in [2, 64], got " + std::to_string(options.binCount));
  const std::int32_t n = static_cast<std::int32_t>(mesh.triangles.size());
  const std::int32_t nv = static_cast<std::int32_t>(mesh.vertices_B.size());
  for (std::int32_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k)
      if (mesh.triangles[i][k] < 0 || mesh.triangles[i][k] >= nv)
        throw std::invalid_argument("Bvh: triangle " + std::to_string(i) + " of '" + mesh.sourceFile +
                                    "' has a vertex index out of range");
  const std::vector<Vec3>& vertices_B = mesh.vertices_B;
  const std::vector<Tri>& triangles = mesh.triangles;

  // Per-triangle boxes and box centres (the SAH bins centres).
  std::vector<Box> triBox(n);
  std::vector<Vec3> centre(n);
  Box root;
  for (std::int32_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) triBox[i].grow(vertices_B[triangles[i][k]]);
    if (!triBox[i].lo.allFinite() || !triBox[i].hi.allFinite())
      throw std::invalid_argument("Bvh: triangle " + std::to_string(i) + " of '" + mesh.sourceFile +
                                  "' has a non-finite vertex");
    centre[i] = 0.5 * (triBox[i].lo + triBox[i].hi);
    root.grow(triBox[i]);
  }
  origin_B_ = 0.5 * (root.lo + root.hi);
  const double diag = (root.hi - root.lo).norm();
  margin_ = std::max(kMarginRelative * diag, 1e-12);
  reach_ = 2 * std::max(diag, 1e-9);
  rootLo_B_ = root.lo - Vec3::Constant(2 * margin_);
  rootHi_B_ = root.hi + Vec3::Constant(2 * margin_);

  std::vector<std::int32_t> idx(n);
  std::iota(idx.begin(), idx.end(), 0);
  nodes_.clear();
  nodes_.reserve(static_cast<std::size_t>(2 * n + 2));
  nodes_.resize(2);
  nodes_[1] = BvhNode{{0, 0, 0}, 0, {0, 0, 0}, -1};  // padding: sibling pairs start at even indices

  const int bins = options.binCount;
  const double ct = options.traversalCost, ci = options.intersectionCost;
  int maxDepth = 0;
  auto setBox = [&](std::int32_t node, const Box& b) {
    for (int a = 0; a < 3; ++a) {
      nodes_[node].lo[a] = floatDown(b.lo[a] - origin_B_[a] - margin_);
      nodes_[node].hi[a] = floatUp(b.hi[a] - origin_B_[a] + margin_);
    }
  };
  // Recursive binned-SAH build; sibling pairs are allocated together.
  auto build = [&](auto&& self, std::int32_t node, std::int32_t begin, std::int32_t end, int depth) -> void {
    maxDepth = std::max(maxDepth, depth);
    Box box, cbox;
    for (std::int32_t k = begin; k < end; ++k) {
      box.grow(triBox[idx[k]]);
      cbox.grow(centre[idx[k]]);
    }
    setBox(node, box);
    const std::int32_t count = end - begin;
    auto makeLeaf = [&] {
      nodes_[node].index = begin;
      nodes_[node].count = count;
    };
    if (count == 1) return makeLeaf();

    // Best SAH split over all axes.
    int bestAxis = -1, bestSplit = 0;
    double bestCost = std::numeric_limits<double>::infinity();
    if (depth < kMaxBuildDepth) {
      for (int a = 0; a < 3; ++a) {
        const double extent = cbox.hi[a] - cbox.lo[a];
        if (!(extent > 0)) continue;
        Box binBox[64];
        std::int32_t binCount[64] = {};
        const double scale = bins / extent;
        for (std::int32_t k = begin; k < end; ++k) {
          const int b = std::min(bins - 1, static_cast<int>((centre[idx[k]][a] - cbox.lo[a]) * scale));
          binBox[b].grow(triBox[idx[k]]);
          ++binCount[b];
        }
        double rightArea[64];
        std::int32_t rightCount[64];
        Box acc;
        std::int32_t accCount = 0;
        for (int b = bins - 1; b > 0; --b) {
          acc.grow(binBox[b]);
          accCount += binCount[b];
          rightArea[b] = acc.halfArea();
          rightCount[b] = accCount;
        }
        acc = Box{};
        accCount = 0;
        for (int b = 1; b < bins; ++b) {
          acc.grow(binBox[b - 1]);
          accCount += binCount[b - 1];
          if (accCount == 0 || rightCount[b] == 0) continue;
          const double cost = acc.halfArea() * accCount + rightArea[b] * rightCount[b];
          if (cost < bestCost) {
            bestCost = cost;
            bestAxis = a;
            bestSplit = b;
          }
        }
      }
    }
    const double area = box.halfArea();
    const double splitCost = area > 0 ? ct + ci * bestCost / area : ct;
    const double leafCost = ci * count;
    if (bestAxis >= 0 && count <= options.maxLeafSize && leafCost <= splitCost) return makeLeaf();
    if (bestAxis < 0 && count <= options.maxLeafSize) return makeLeaf();

    std::int32_t mid = begin;
    if (bestAxis >= 0) {
      const double scale = bins / (cbox.hi[bestAxis] - cbox.lo[bestAxis]);
      const double lo = cbox.lo[bestAxis];
      auto it = std::partition(idx.begin() + begin, idx.begin() + end, [&](std::int32_t t) {
        return std::min(bins - 1, static_cast<int>((centre[t][bestAxis] - lo) * scale)) < bestSplit;
      });
      mid = static_cast<std::int32_t>(it - idx.begin());
    }
    if (mid == begin || mid == end) {
      // No usable SAH split (coincident centres, or too deep): median along the widest centre extent.
      int axis = 0;
      const Vec3 e = cbox.hi - cbox.lo;
      if (e[1] > e[axis]) axis = 1;
      if (e[2] > e[axis]) axis = 2;
      mid = begin + count / 2;
      std::nth_element(idx.begin() + begin, idx.begin() + mid, idx.begin() + end, [&](std::int32_t x, std::int32_t y) {
        return centre[x][axis] < centre[y][axis] || (centre[x][axis] == centre[y][axis] && x < y);
      });
    }
    const std::int32_t first = static_cast<std::int32_t>(nodes_.size());
    nodes_.resize(nodes_.size() + 2);
    nodes_[node].index = first;
    nodes_[node].count = 0;
    self(self, first, begin, mid, depth + 1);
    self(self, first + 1, mid, end, depth + 1);
  };
  build(build, 0, 0, n, 0);

  order_ = idx;
  leafPosition_.resize(n);
  for (std::int32_t k = 0; k < n; ++k) leafPosition_[order_[k]] = k;
  leafTriangles_.resize(n);
  for (std::int32_t k = 0; k < n; ++k)
    for (int v = 0; v < 3; ++v)
      for (int a = 0; a < 3; ++a) leafTriangles_[k].p[v][a] = vertices_B[triangles[order_[k]][v]][a];
  // Each triangle's own box, as the nodes' boxes are made (BVH frame, margin, rounded outward): the coherent
  // triangle lists test them (BvhSegmentLists.cpp).
  triangleBoxes_.resize(n);
  double largest = 0;  // of the BVH-frame coordinates
  for (std::int32_t k = 0; k < n; ++k)
    for (int a = 0; a < 3; ++a) {
      const LeafTriangle& l = leafTriangles_[k];
      const double lo = std::min({l.p[0][a], l.p[1][a], l.p[2][a]}) - origin_B_[a];
      const double hi = std::max({l.p[0][a], l.p[1][a], l.p[2][a]}) - origin_B_[a];
      triangleBoxes_[k].lo[a] = floatDown(lo - margin_);
      triangleBoxes_[k].hi[a] = floatUp(hi + margin_);
      largest = std::max({largest, std::fabs(lo - margin_), std::fabs(hi + margin_)});
    }
  largestCoordinate_ = largest;

  stats_.triangles = n;
  stats_.binaryNodes = static_cast<std::int64_t>(nodes_.size()) - 1;
  stats_.binaryDepth = maxDepth;
  stats_.binaryBuildSeconds = secondsSince(t0);
}

}  // namespace kneesim::geometry
