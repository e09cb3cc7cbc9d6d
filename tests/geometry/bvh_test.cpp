// BVH structure: node layouts, and boxes that bound what they hold.
#include "geometry/Bvh.h"
#include "geometry/BvhComparisonLayouts.h"
#include "geometry/ContactTestSurfaces.h"
#include "geometry/MeshGenerators.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

using namespace kneesim::geometry;

TEST_CASE("BvhNodeLayoutsHaveTheDocumentedSizes", "[bvh]") {
  CHECK(sizeof(BvhNode) == 32);
  CHECK(alignof(BvhNode) == 32);
  CHECK(offsetof(BvhNode, index) == 12);
  CHECK(offsetof(BvhNode, hi) == 16);
  CHECK(offsetof(BvhNode, count) == 28);
  // The comparison layouts (BvhComparisonLayouts.h).
  CHECK(sizeof(Bvh4Node) == 128);
  CHECK(offsetof(Bvh4Node, index) == 96);
  CHECK(offsetof(Bvh4Node, count) == 112);
  CHECK(sizeof(ObbNode) == 64);
  CHECK(offsetof(ObbNode, index) == 48);
  const TriangleMesh m = makeFemoralLikeSurface(650);
  const Bvh bvh(m);
  const WideBvh4 wide(bvh);
  const ObbTree obb(m, bvh);
  CHECK(reinterpret_cast<std::uintptr_t>(bvh.nodes().data()) % 64 == 0);
  CHECK(reinterpret_cast<std::uintptr_t>(wide.nodes().data()) % 64 == 0);
  CHECK(reinterpret_cast<std::uintptr_t>(obb.nodes().data()) % 64 == 0);
  CHECK(bvh.nodes()[1].count == -1);  // padding node
}

TEST_CASE("BvhBoxesContainTheirTrianglesAndChildren", "[bvh]") {
  // Every triangle vertex (BVH frame) lies inside its leaf's float box, every child box inside its parent's,
  // every triangle sits in exactly one leaf, and leaves respect maxLeafSize. Exact (float comparisons).
  const TriangleMesh m = makeTibialLikeSurface(6500);
  for (int leafSize : {1, 4, 8}) {
    const Bvh bvh(m, BvhBuildOptions{leafSize});
    const auto& nodes = bvh.nodes();
    std::vector<int> seen(m.triangles.size(), 0);
    std::vector<std::int32_t> stack = {0};
    while (!stack.empty()) {
      const BvhNode& node = nodes[stack.back()];
      stack.pop_back();
      if (node.count > 0) {
        REQUIRE(node.count <= leafSize);
        for (std::int32_t k = node.index; k < node.index + node.count; ++k) {
          const std::int32_t tri = bvh.triangleOrder()[k];
          ++seen[tri];
          for (int v = 0; v < 3; ++v)
            for (int a = 0; a < 3; ++a) {
              const double x = m.vertices_B[m.triangles[tri][v]][a] - bvh.origin()[a];
              REQUIRE(x >= node.lo[a]);
              REQUIRE(x <= node.hi[a]);
              REQUIRE(bvh.leafTriangles()[k].p[v][a] == m.vertices_B[m.triangles[tri][v]][a]);
            }
        }
        continue;
      }
      REQUIRE(node.count == 0);
      REQUIRE(node.index % 2 == 0);  // sibling pairs at even indices
      for (int c = 0; c < 2; ++c) {
        const BvhNode& child = nodes[node.index + c];
        for (int a = 0; a < 3; ++a) {
          REQUIRE(child.lo[a] >= node.lo[a]);
          REQUIRE(child.hi[a] <= node.hi[a]);
        }
        stack.push_back(node.index + c);
      }
    }
    for (int s : seen) REQUIRE(s == 1);
    CHECK(bvh.stats().binaryDepth < 64);
  }
}

TEST_CASE("LeavesCollectedBelowAFrontierAreThoseOverlappingTheBox", "[bvh]") {
  // collectLeaves from the root, from any frontier that covers the tree (here: all nodes of one depth, plus the
  // shallower leaves), and with a probe box: the same leaves (as a set) as the leaves whose box overlaps, found by
  // brute force over all leaves, and the probe answer is whether any leaf overlaps the probe box.
  const TriangleMesh m = makeFemoralLikeSurface(6500);
  const Bvh bvh(m);
  const auto& nodes = bvh.nodes();
  std::vector<std::int32_t> frontier, stack = {0};
  std::vector<int> depth(nodes.size(), 0);
  while (!stack.empty()) {
    const std::int32_t a = stack.back();
    stack.pop_back();
    if (nodes[a].count > 0 || depth[a] == 5) {
      frontier.push_back(a);
      continue;
    }
    for (int c = 0; c < 2; ++c) {
      depth[nodes[a].index + c] = depth[a] + 1;
      stack.push_back(nodes[a].index + c);
    }
  }
  auto overlaps = [](const BvhNode& n, const float* lo, const float* hi) {
    return n.lo[0] <= hi[0] && n.hi[0] >= lo[0] && n.lo[1] <= hi[1] && n.hi[1] >= lo[1] && n.lo[2] <= hi[2] &&
           n.hi[2] >= lo[2];
  };
  const std::int32_t root = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const double u = trial / 50.0;
    const float lo[3] = {float(-0.03 + 0.05 * u), float(-0.02 + 0.03 * u), -0.01f};
    const float hi[3] = {lo[0] + 0.004f * (1 + trial % 3), lo[1] + 0.003f, lo[2] + 0.002f * (trial % 5)};
    const float plo[3] = {lo[0] + 0.01f, lo[1], float(-0.02 + 0.001 * trial)};
    const float phi[3] = {plo[0] + 0.002f, plo[1] + 0.002f, plo[2] + 0.0005f};
    std::vector<std::int32_t> expected;
    bool probeExpected = false;
    for (const BvhNode& n : nodes)
      if (n.count > 0) {
        if (overlaps(n, lo, hi)) expected.push_back(n.index);
        probeExpected |= overlaps(n, plo, phi);
      }
    std::sort(expected.begin(), expected.end());
    const std::vector<std::int32_t>* const frontiers[] = {&frontier, nullptr};  // nullptr: the root alone
    for (const std::vector<std::int32_t>* roots : frontiers) {
      BvhLeafCandidates c;
      bool probe = !probeExpected;
      const bool complete = roots ? bvh.collectLeaves(roots->data(), static_cast<int>(roots->size()), lo, hi, c, plo,
                                                      phi, &probe)
                                  : bvh.collectLeaves(&root, 1, lo, hi, c, plo, phi, &probe);
      if (!complete) continue;  // more than kBvhBatchCandidates leaves
      std::vector<std::int32_t> got(c.first, c.first + c.count);
      std::sort(got.begin(), got.end());
      REQUIRE(got == expected);
      REQUIRE(probe == probeExpected);
    }
  }
}

TEST_CASE("BvhRejectsAnEmptyMeshAndBadOptions", "[bvh]") {
  TriangleMesh empty;
  CHECK_THROWS_AS(Bvh(empty), std::invalid_argument);
  const TriangleMesh m = makeGridPatch(2, 2, 1.0, 1.0);
  CHECK_THROWS_AS(Bvh(m, BvhBuildOptions{0}), std::invalid_argument);
  CHECK_THROWS_AS(Bvh(m, BvhBuildOptions{4, 1}), std::invalid_argument);
}
