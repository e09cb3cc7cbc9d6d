// Ray queries: the watertight test, its facing rule, and BVH traversal against brute force.
#include "geometry/Bvh.h"
#include "geometry/BvhComparisonLayouts.h"
#include "geometry/ContactTestSurfaces.h"
#include "geometry/MeshGenerators.h"
#include "geometry/MeshTopology.h"
#include "geometry/RayCoherence.h"
#include "geometry/RayQuery.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

using namespace kneesim::geometry;

namespace {

// Every BVH layout of one mesh: the binary tree and the comparison layouts in its frame (BvhComparisonLayouts.h).
struct AllLayouts {
  explicit AllLayouts(const TriangleMesh& m, int maxLeafSize = 4)
      : binary(m, BvhBuildOptions{maxLeafSize}), wide(binary), obb(m, binary) {}
  static constexpr int kCount = 3;
  RayHit intersect(int layout, const Ray& r, FacingFilter facing) const {
    return layout == 0 ? binary.intersect(r, facing) : layout == 1 ? wide.intersect(r, facing) : obb.intersect(r, facing);
  }
  Bvh binary;
  WideBvh4 wide;
  ObbTree obb;
};

Vec3 randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  for (;;) {
    const Vec3 v(g(rng), g(rng), g(rng));
    if (v.norm() > 1e-6) return v.normalized();
  }
}

// A random point on a random triangle, and the triangle's vertices.
Vec3 randomSurfacePoint(const TriangleMesh& m, std::mt19937_64& rng) {
  std::uniform_int_distribution<std::size_t> pick(0, m.triangles.size() - 1);
  std::uniform_real_distribution<double> u(0, 1);
  const Tri& t = m.triangles[pick(rng)];
  double a = u(rng), b = u(rng);
  if (a + b > 1) a = 1 - a, b = 1 - b;
  return m.vertices_B[t[0]] + a * (m.vertices_B[t[1]] - m.vertices_B[t[0]]) + b * (m.vertices_B[t[2]] - m.vertices_B[t[0]]);
}

// A height field with irregular ("nasty") coordinates: a jittered grid with random heights.
TriangleMesh jitteredHeightField(int n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> jitter(-0.3, 0.3), height(-0.05, 0.05);
  TriangleMesh m = makeHeightField(n, n, -0.01, 0.01, -0.01, 0.01, [](double, double) { return 0.0; }, true);
  const double cell = 0.02 / n;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      Vec3& v = m.vertices_B[j * (n + 1) + i];
      if (i > 0 && i < n) v.x() += jitter(rng) * cell;
      if (j > 0 && j < n) v.y() += jitter(rng) * cell;
      v.z() = height(rng) * cell + 0.0123456789;
    }
  finalizeMesh(m);
  return m;
}

}  // namespace

TEST_CASE("OpposingFacingMeansTheNormalPointsAgainstTheRay", "[ray]") {
  // Triangle in z = 0, counter-clockwise seen from +z: normal +z. Exact values (tolerance 1e-15).
  TriangleMesh m;
  m.vertices_B = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  m.triangles = {Tri(0, 1, 2)};
  finalizeMesh(m);
  Ray down;
  down.origin = Vec3(0.2, 0.3, 1.0);
  down.direction = Vec3(0, 0, -1);
  const RayHit h = castRayBruteForce(m, down, FacingFilter::Opposing);
  REQUIRE(h.found());
  CHECK(h.t == Approx(1.0).epsilon(1e-15));
  CHECK(h.b0 + h.b1 + h.b2 == Approx(1.0).epsilon(1e-15));
  const Vec3 p = h.b0 * m.vertices_B[0] + h.b1 * m.vertices_B[1] + h.b2 * m.vertices_B[2];
  CHECK((p - Vec3(0.2, 0.3, 0)).norm() < 1e-15);

  Ray up = down;
  up.direction = Vec3(0, 0, 1);
  CHECK_FALSE(castRayBruteForce(m, up, FacingFilter::Opposing).found());
  const RayHit behind = castRayBruteForce(m, up, FacingFilter::Any);
  REQUIRE(behind.found());
  CHECK(behind.t == Approx(-1.0).epsilon(1e-15));  // double-sided: the hit is behind the origin

  Ray bounded = down;
  bounded.tMin = -0.5;
  bounded.tMax = 0.999;
  CHECK_FALSE(castRayBruteForce(m, bounded, FacingFilter::Any).found());
}

TEST_CASE("NearestHitIsTheSmallestAbsoluteDistanceEitherWay", "[ray]") {
  // Two parallel planes, at z = -0.3 and z = +0.5 from the origin: the nearer one (behind) wins.
  TriangleMesh a = makeGridPatch(2, 2, 1, 1, -0.3), b = makeGridPatch(2, 2, 1, 1, 0.5);
  TriangleMesh m = a;
  const std::int32_t off = static_cast<std::int32_t>(m.vertices_B.size());
  for (const Vec3& v : b.vertices_B) m.vertices_B.push_back(v);
  for (const Tri& t : b.triangles) m.triangles.emplace_back(t[0] + off, t[1] + off, t[2] + off);
  finalizeMesh(m);
  Ray r;
  r.origin = Vec3(0.1, 0.05, 0);
  r.direction = Vec3(0, 0, 1);
  const RayHit h = castRayBruteForce(m, r, FacingFilter::Any);
  REQUIRE(h.found());
  CHECK(h.t == Approx(-0.3).epsilon(1e-15));
  const Bvh bvh(m);
  const AllLayouts layouts(m);
  for (int k = 0; k < AllLayouts::kCount; ++k) CHECK(layouts.intersect(k, r, FacingFilter::Any).triangle == h.triangle);
}

TEST_CASE("RaysThroughSharedEdgesNeverMiss", "[ray][watertight]") {
  // Every segment through an interior vertex or an interior edge of a height field must hit it: the patch has no
  // gaps, and the watertight test may not invent any. Zero misses allowed, for brute force and every BVH layout.
  std::mt19937_64 rng(7);
  const int n = 16;
  const TriangleMesh m = jitteredHeightField(n, rng);
  const AllLayouts layouts(m);
  std::uniform_real_distribution<double> u(0, 1);

  // Target points: interior vertices, and points along interior edges (midpoints and random positions).
  std::vector<Vec3> targets;
  for (int j = 1; j < n; ++j)
    for (int i = 1; i < n; ++i) targets.push_back(m.vertices_B[j * (n + 1) + i]);
  for (const Tri& t : m.triangles)
    for (int e = 0; e < 3; ++e) {
      const Vec3 &a = m.vertices_B[t[e]], &b = m.vertices_B[t[(e + 1) % 3]];
      const Vec3 mid = 0.5 * (a + b);
      if (std::fabs(mid.x()) > 0.0095 || std::fabs(mid.y()) > 0.0095) continue;  // keep to the interior
      targets.push_back(mid);
      targets.push_back(a + u(rng) * (b - a));
    }
  int misses = 0, tests = 0;
  for (const Vec3& p : targets) {
    for (int k = 0; k < 6; ++k) {
      Vec3 d = randomUnit(rng);
      if (k == 0) d = Vec3(0, 0, -1);                        // axis-aligned
      if (k == 1) d = Vec3(1e-9, -2e-9, -1).normalized();    // nearly axis-aligned
      if (std::fabs(d.z()) < 0.2) d.z() = d.z() < 0 ? -0.5 : 0.5, d.normalize();  // must cross the height field
      Ray r;
      r.direction = d;
      r.origin = p - (u(rng) - 0.5) * 0.004 * d;  // the segment passes through p, on either side of the origin
      // Opposing only where the segment is steeper than any facet (facets tilt < 15 deg, the segment < 26 deg).
      const FacingFilter facing = d.z() < -0.9 ? FacingFilter::Opposing : FacingFilter::Any;
      ++tests;
      if (!castRayBruteForce(m, r, facing).found()) ++misses;
      for (int b = 0; b < AllLayouts::kCount; ++b)
        if (!layouts.intersect(b, r, facing).found()) ++misses;
    }
  }
  INFO(tests << " segments through shared edges and vertices");
  CHECK(misses == 0);

  // Exactly representable grid, rays exactly through its vertices along -z: every edge function is exactly 0.
  const TriangleMesh g = makeGridPatch(8, 8, 8.0, 8.0, 0.0);
  const Bvh gb(g);
  int gridMisses = 0;
  for (int j = 1; j < 8; ++j)
    for (int i = 1; i < 8; ++i) {
      Ray r;
      r.origin = Vec3(i - 4.0, j - 4.0, 1.0);
      r.direction = Vec3(0, 0, -1);
      if (!castRayBruteForce(g, r, FacingFilter::Opposing).found()) ++gridMisses;
      if (!gb.intersect(r, FacingFilter::Opposing).found()) ++gridMisses;
    }
  CHECK(gridMisses == 0);

  // A closed icosphere: rays from the centre through every vertex leave it exactly once.
  const TriangleMesh s = makeIcosphere(0.02, 3);
  const Bvh sb(s);
  int sphereMisses = 0;
  for (const Vec3& v : s.vertices_B) {
    Ray r;
    r.origin = Vec3::Zero();
    r.direction = v.normalized();
    r.tMin = 0;
    if (!castRayBruteForce(s, r, FacingFilter::Any).found()) ++sphereMisses;
    if (!sb.intersect(r, FacingFilter::Any).found()) ++sphereMisses;
  }
  CHECK(sphereMisses == 0);
}

TEST_CASE("BvhHitsEqualBruteForceOnRandomRays", "[ray][bvh]") {
  // Identical triangle, t and barycentrics (bitwise) for every layout, both facing filters, bounded and
  // unbounded segments, on curved knee-like surfaces and a closed sphere.
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0, 1);
  const std::vector<TriangleMesh> meshes = {makeFemoralLikeSurface(6500), makeTibialLikeSurface(2600),
                                            makeIcosphere(0.015, 3)};
  int compared = 0, hits = 0;
  for (const TriangleMesh& m : meshes) {
    for (int leaf : {1, 4, 8}) {
      const AllLayouts layouts(m, leaf);
      for (int i = 0; i < 400; ++i) {
        Ray r;
        r.direction = randomUnit(rng);
        if (i % 5 == 0) r.direction = Vec3(0, 0, i % 2 ? 1 : -1);  // zero direction components
        r.origin = randomSurfacePoint(m, rng) + (u(rng) - 0.5) * 0.01 * randomUnit(rng);
        r.tMin = i % 7 == 0 ? -INFINITY : -u(rng) * 0.006;
        r.tMax = i % 11 == 0 ? INFINITY : u(rng) * 0.006;
        for (FacingFilter f : {FacingFilter::Any, FacingFilter::Opposing}) {
          const RayHit ref = castRayBruteForce(m, r, f);
          hits += ref.found();
          for (int b = 0; b < AllLayouts::kCount; ++b) {
            const RayHit h = layouts.intersect(b, r, f);
            ++compared;
            REQUIRE(h.triangle == ref.triangle);
            if (ref.found()) {
              REQUIRE(h.t == ref.t);
              REQUIRE(h.b1 == ref.b1);
              REQUIRE(h.b2 == ref.b2);
            }
          }
        }
      }
    }
  }
  INFO(compared << " queries compared, " << hits << " brute-force hits");
  CHECK(hits > compared / 20);
}

TEST_CASE("CoherentSeedsNeverChangeTheAnswer", "[ray][coherence]") {
  // Whatever the cached triangle (right, a neighbour, wrong, stale, none), castRayCoherent returns exactly the
  // unseeded BVH answer.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  const TriangleMesh m = makeFemoralLikeSurface(6500);
  const Bvh bvh(m);
  std::uniform_int_distribution<std::int32_t> anyTri(0, static_cast<std::int32_t>(m.triangles.size()) - 1);
  int seededHits = 0;
  for (int i = 0; i < 2000; ++i) {
    Ray r;
    r.direction = i % 2 ? Vec3(0, 0, 1) : randomUnit(rng);
    r.origin = randomSurfacePoint(m, rng) + (u(rng) - 0.5) * 0.004 * randomUnit(rng);
    r.tMin = -0.004;
    r.tMax = 0.004;
    const RayHit ref = bvh.intersect(r, FacingFilter::Any);
    std::int32_t cached = -1;
    switch (i % 4) {
      case 0: cached = ref.triangle; break;  // right
      case 1: cached = ref.found() ? m.neighbours[m.neighbourStart[ref.triangle]] : -1; break;  // a neighbour
      case 2: cached = anyTri(rng); break;  // wrong
      default: cached = -1;
    }
    const RayHit h = castRayCoherent(bvh, m, r, FacingFilter::Any, cached);
    seededHits += (cached == ref.triangle && ref.found());
    REQUIRE(h.triangle == ref.triangle);
    if (ref.found()) REQUIRE(h.t == ref.t);
  }
  CHECK(seededHits > 100);
}

TEST_CASE("BatchedQueriesMatchSingleQueries", "[ray][bvh][batch]") {
  // Bvh::intersectBatch gives exactly (bitwise) the single-query answers: compact groups, groups spread over the
  // whole mesh (which overflow the candidate buffer and are halved), with and without seeds, on the binary and
  // the wide candidate collection.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  const TriangleMesh m = makeFemoralLikeSurface(26000);
  const Bvh binary(m);
  const WideBvh4 wide(binary);  // the candidate leaves collected on the 4-wide tree (BvhComparisonLayouts.h)
  int hits = 0;
  for (int group = 0; group < 300; ++group) {
    const int count = 1 + group % 64;
    const bool spread = group % 3 == 0;
    const Vec3 centre = randomSurfacePoint(m, rng);
    std::vector<Ray> rays(count);
    std::vector<RayHit> seeds(count);
    for (int i = 0; i < count; ++i) {
      Ray& r = rays[i];
      r.direction = (Vec3(0, 0, -1) + 0.3 * randomUnit(rng)).normalized();
      const Vec3 p = spread ? randomSurfacePoint(m, rng) : centre + 0.001 * (u(rng) - 0.5) * Vec3(1, 1, 0);
      r.origin = p + (u(rng) - 0.5) * 0.004 * r.direction;
      r.tMin = -0.003;
      r.tMax = group % 5 == 0 ? INFINITY : 0.003;
      if (group % 2) seeds[i] = binary.intersect(r, FacingFilter::Any);  // a real hit as the seed
      if (group % 4 == 1 && seeds[i].found()) seeds[i] = castRayBruteForce(m, r, FacingFilter::Any);
    }
    for (bool onWide : {false, true}) {
      std::vector<RayHit> out(count);
      const RayHit* seedsOrNone = group % 2 ? seeds.data() : nullptr;
      if (onWide) wide.intersectBatch(rays.data(), seedsOrNone, count, FacingFilter::Any, out.data());
      else binary.intersectBatch(rays.data(), seedsOrNone, count, FacingFilter::Any, out.data());
      for (int i = 0; i < count; ++i) {
        const RayHit ref = binary.intersect(rays[i], FacingFilter::Any);
        hits += ref.found();
        REQUIRE(out[i].triangle == ref.triangle);
        if (ref.found()) REQUIRE(out[i].t == ref.t);
      }
    }
  }
  CHECK(hits > 1000);
}

TEST_CASE("VectorTriangleTestsMatchTheScalarTestBitwise", "[ray][watertight][simd]") {
  // WatertightPairs (every vector kernel this CPU has) against intersectTriangle() on the same (segment, triangle)
  // pairs: the same hit / miss for every pair, bitwise the same t, and after the reduction bitwise the same nearest
  // hit (triangle, t, barycentrics). Segments through shared vertices and edges of a jittered height field (edge
  // functions at or near 0), random segments, both facing filters; and through the vertices of an exactly
  // representable grid (edge functions exactly 0).
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(0, 1);
  const int n = 12;
  const TriangleMesh field = jitteredHeightField(n, rng);
  const TriangleMesh grid = makeGridPatch(8, 8, 8.0, 8.0, 0.0);
  struct Case {
    const TriangleMesh* mesh;
    Ray ray;
  };
  std::vector<Case> cases;
  for (const Tri& t : field.triangles)
    for (int e = 0; e < 3; ++e) {
      const Vec3 &a = field.vertices_B[t[e]], &b = field.vertices_B[t[(e + 1) % 3]];
      for (const Vec3& p : {a, Vec3(0.5 * (a + b)), Vec3(a + u(rng) * (b - a))})
        for (int k = 0; k < 3; ++k) {
          Ray r;
          r.direction = k == 0 ? Vec3(0, 0, -1) : k == 1 ? Vec3(1e-9, -2e-9, -1).normalized() : randomUnit(rng);
          r.origin = p - (u(rng) - 0.5) * 0.004 * r.direction;
          r.tMin = -0.003;
          r.tMax = 0.003;
          cases.push_back({&field, r});
        }
    }
  for (int j = 0; j <= 8; ++j)
    for (int i = 0; i <= 8; ++i) {
      Ray r;
      r.origin = Vec3(i - 4.0, j - 4.0, 1.0);
      r.direction = (i + j) % 2 ? Vec3(0, 0, -1) : Vec3(0, 0, 1);
      r.tMin = -2;
      r.tMax = 2;
      cases.push_back({&grid, r});
    }
  std::vector<TriangleKernel> kernels;
  for (TriangleKernel k : {TriangleKernel::Sse2, TriangleKernel::Avx2, TriangleKernel::Avx512})
    if (resolveTriangleKernel(k) == k) kernels.push_back(k);
  REQUIRE(!kernels.empty());
  int pairHits = 0, pairsTested = 0;
  for (TriangleKernel kernel : kernels) {
    INFO("kernel " << triangleKernelName(kernel));
    for (FacingFilter facing : {FacingFilter::Any, FacingFilter::Opposing}) {
      // The segments in groups of 5, each against every triangle of its mesh.
      for (std::size_t first = 0; first < cases.size(); first += 5) {
        const std::size_t last = std::min(cases.size(), first + 5);
        std::vector<RayHit> scalarBest(last - first), vectorBest(last - first);
        WatertightPairs pairs;
        auto flush = [&]() {
          pairs.test(facing == FacingFilter::Opposing, kernel);
          for (int q = 0; q < pairs.count; ++q) {  // pair by pair against a scalar test of that pair alone
            const Case& c = cases[first + pairs.ray[q]];
            const Tri& t = c.mesh->triangles[pairs.triangle[q]];
            RayHit alone;
            const bool hit = intersectTriangle(WatertightRay(c.ray, facing), c.mesh->vertices_B[t[0]].data(),
                                               c.mesh->vertices_B[t[1]].data(), c.mesh->vertices_B[t[2]].data(),
                                               pairs.triangle[q], alone);
            ++pairsTested;
            pairHits += hit;
            INFO("pair " << q << " of " << pairs.count << " u " << pairs.u[q] << " v " << pairs.v[q] << " w " << pairs.w[q]
                          << " t " << pairs.t[q] << " scalar t " << alone.t << " tMin " << pairs.tMin[q] << " tMax "
                          << pairs.tMax[q] << " opposing " << (facing == FacingFilter::Opposing));
            REQUIRE((pairs.hit[q] != 0) == hit);
            if (hit) REQUIRE(std::memcmp(&pairs.t[q], &alone.t, sizeof(double)) == 0);
          }
          pairs.reduce(vectorBest.data());
        };
        for (std::size_t c = first; c < last; ++c) {
          const WatertightRay wr(cases[c].ray, facing);
          const TriangleMesh& m = *cases[c].mesh;
          for (std::int32_t i = 0; i < static_cast<std::int32_t>(m.triangles.size()); ++i) {
            const Tri& t = m.triangles[i];
            const double *p0 = m.vertices_B[t[0]].data(), *p1 = m.vertices_B[t[1]].data(),
                         *p2 = m.vertices_B[t[2]].data();
            intersectTriangle(wr, p0, p1, p2, i, scalarBest[c - first]);
            if (pairs.full()) flush();
            pairs.add(wr, static_cast<std::int32_t>(c - first), p0, p1, p2, i);
          }
        }
        flush();
        for (std::size_t c = 0; c < scalarBest.size(); ++c) {
          const RayHit &s = scalarBest[c], &v = vectorBest[c];
          REQUIRE(v.triangle == s.triangle);
          CHECK(std::memcmp(&v.t, &s.t, sizeof(double)) == 0);
          CHECK(std::memcmp(&v.b0, &s.b0, sizeof(double)) == 0);
          CHECK(std::memcmp(&v.b1, &s.b1, sizeof(double)) == 0);
          CHECK(std::memcmp(&v.b2, &s.b2, sizeof(double)) == 0);
        }
      }
    }
  }
  INFO(pairsTested << " pairs, " << pairHits << " hits");
  CHECK(pairHits > 1000);
}

TEST_CASE("TriangleListsHoldEveryTriangleTheMovedSegmentCanHit", "[ray][coherence]") {
  // Bvh::listCandidateTriangles (the coherent per-segment lists): after any rigid motion that moves no point of the
  // segment by more than the slack, every triangle the moved segment hits (either facing) is in its list. Motions:
  // rotations about the segment's midpoint plus translations, with the largest displacement just below the slack,
  // many of them sideways (towards the neighbours); slacks from 0.01 to 1 mm; a jittered height field and the
  // femoral-like surface. The lists must also stay short (they are what a reusing evaluation tests).
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  const std::vector<TriangleMesh> meshes = {jitteredHeightField(24, rng), makeFemoralLikeSurface(6500)};
  long checked = 0, moved = 0, listed = 0, lists = 0;
  for (const TriangleMesh& m : meshes) {
    const Bvh bvh(m);
    for (double slack : {1e-5, 2e-4, 1e-3}) {
      for (int i = 0; i < 150; ++i) {
        Ray r;
        r.direction = (randomUnit(rng) + Vec3(0, 0, i % 2 ? 2.5 : -2.5)).normalized();
        r.origin = randomSurfacePoint(m, rng) + (u(rng) - 0.5) * 0.002 * randomUnit(rng);
        r.tMin = -u(rng) * 0.003;
        r.tMax = u(rng) * 0.003;
        // Candidates: every leaf near the segment's box grown by the slack (generously).
        const Vec3 a = r.origin + r.tMin * r.direction - bvh.origin(), b = r.origin + r.tMax * r.direction - bvh.origin();
        float lo[3], hi[3];
        for (int k = 0; k < 3; ++k) {
          lo[k] = static_cast<float>(std::min(a[k], b[k]) - 2 * slack - 1e-6);
          hi[k] = static_cast<float>(std::max(a[k], b[k]) + 2 * slack + 1e-6);
        }
        BvhLeafCandidates candidates;
        REQUIRE(bvh.collectLeaves(lo, hi, candidates));
        std::vector<std::int32_t> positions;
        std::int32_t count = 0;
        bvh.listCandidateTriangles(&r, 1, candidates, slack, positions, &count);
        REQUIRE(count == static_cast<std::int32_t>(positions.size()));
        listed += count;
        ++lists;
        const RayHit original = castRayBruteForce(m, r, FacingFilter::Any);
        const Vec3 mid = r.origin + 0.5 * (r.tMin + r.tMax) * r.direction;
        const double half = 0.5 * (r.tMax - r.tMin);
        for (int j = 0; j < 20; ++j) {
          // Largest displacement of a segment point <= 2 sin(phi / 2) half + |t| <= 0.999 slack.
          const double share = j % 3 == 0 ? 0.0 : u(rng);
          const double phi = half > 0 ? share * 0.999 * slack / half : 0.0;
          Vec3 side = randomUnit(rng);
          if (j % 2 == 0) side = (side - side.dot(r.direction) * r.direction).normalized();  // sideways
          const Vec3 t = (1 - share) * 0.999 * slack * side;
          const Eigen::Matrix3d R = Eigen::AngleAxisd(phi, randomUnit(rng)).toRotationMatrix();
          Ray q = r;
          q.origin = R * (r.origin - mid) + mid + t;
          q.direction = R * r.direction;
          const WatertightRay wr(q, FacingFilter::Any);
          for (std::size_t tri = 0; tri < m.triangles.size(); ++tri) {
            RayHit hit;
            const Tri& v = m.triangles[tri];
            if (!intersectTriangle(wr, m.vertices_B[v[0]].data(), m.vertices_B[v[1]].data(), m.vertices_B[v[2]].data(),
                                   static_cast<std::int32_t>(tri), hit))
              continue;
            ++checked;
            moved += hit.triangle != original.triangle;
            const std::int32_t position = bvh.leafPositions()[tri];
            INFO("slack " << slack << " segment " << i << " motion " << j << " triangle " << tri);
            REQUIRE(std::find(positions.begin(), positions.end(), position) != positions.end());
          }
        }
      }
    }
  }
  INFO(checked << " hits of moved segments checked, " << moved << " on another triangle than before the motion");
  CHECK(checked > 5000);
  CHECK(moved > 500);
  CHECK(double(listed) / lists < 20);
}
