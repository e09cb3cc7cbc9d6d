// The backend choice and the GPU path's arithmetic, checked on the host: these tests need no GPU (and no CUDA
// build), so they run in CI. The device kernels call the same host-and-device functions tested here.
#include "GpuTestSupport.h"

#include "geometry/ContactEvaluator.h"
#include "geometry/ElasticFoundation.h"
#include "geometry/RayQuery.h"
#include "geometry/cuda/ContactBackend.h"
#include "geometry/cuda/DeviceMath.h"
#include "geometry/cuda/DeviceRayQuery.h"
#include "geometry/cuda/DeviceTraversal.h"
#include "geometry/cuda/GpuSurfaceLayout.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstring>
#include <random>
#include <vector>

using namespace kneesim::geometry;
using namespace kneesim::test;
using Eigen::Isometry3d;

namespace {

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The GpuContactParams of a casting/target pair, pointing at host copies of the device layouts.
struct HostLayouts {
  HostLayouts(const ContactSurface& casting, const ContactSurface& target, const ContactOptions& o)
      : cast(gpu::makeCastingLayout(casting, o)), tgt(gpu::makeTargetLayout(target)) {
    seeds.assign(cast.records.size(), -1);
    P.cast = cast.records.data();
    P.castTriangle = cast.triangle.data();
    P.rayCount = static_cast<int>(cast.records.size());
    P.nodes = tgt.nodes;
    P.leaves = tgt.leaves.data();
    P.leafThickness = tgt.leafThickness.data();
    for (int a = 0; a < 3; ++a) {
      P.bvhOrigin[a] = tgt.bvhOrigin[a];
      P.rootLo[a] = tgt.rootLo[a];
      P.rootHi[a] = tgt.rootHi[a];
    }
    P.margin = tgt.margin;
    P.stackDepth = tgt.depth;
    P.tMin = -o.maxProximity;
    P.tMax = -o.minProximity;
    P.K1 = casting.confinedModulus();
    P.K2 = target.confinedModulus();
    P.law = o.law == PressureLaw::Linear ? gpu::kGpuLawLinear : gpu::kGpuLawLogarithmic;
    P.formulation = o.formulation == ContactFormulation::Lumped ? gpu::kGpuFormulationLumped
                                                                 : gpu::kGpuFormulationVariableThickness;
    P.seedPosition = seeds.data();
  }
  gpu::GpuCastingLayout cast;
  gpu::GpuTargetLayout tgt;
  std::vector<std::int32_t> seeds;
  gpu::GpuContactParams P{};
};

gpu::GpuPose poseOf(const Isometry3d& X_G_cast, const Isometry3d& X_G_target, bool seeded) {
  const Isometry3d X_TC = X_G_target.inverse(Eigen::Isometry) * X_G_cast;
  gpu::GpuPose p{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) p.R[3 * i + j] = X_TC.linear()(i, j);
    p.p[i] = X_TC.translation()[i];
  }
  p.seeded = seeded;
  return p;
}

}  // namespace

TEST_CASE("ParseContactBackendAcceptsCpuGpuAutoAndNamesTheValidValues", "[gpu][backend]") {
  CHECK(parseContactBackend("cpu") == ContactBackend::Cpu);
  CHECK(parseContactBackend("GPU") == ContactBackend::Gpu);
  CHECK(parseContactBackend("Auto") == ContactBackend::Auto);
  CHECK(std::string(toString(ContactBackend::Gpu)) == "gpu");
  CHECK_THROWS_WITH(parseContactBackend("cuda"), Catch::Contains("'cuda'") && Catch::Contains("cpu, gpu or auto"));
}

TEST_CASE("AutoUsesTheGpuWhenUsableElseTheCpuWithOneLogLine", "[gpu][backend]") {
  // Both branches are real checks: CI (no GPU) takes the fallback branch, the device machine the GPU branch.
  const KneePair k(650);
  std::vector<std::string> lines;
  auto log = [&lines](const std::string& s) { lines.push_back(s); };
  std::string why;
  const bool usable = gpuAvailable(&why);
  auto eval = makeContactEvaluator(ContactBackend::Auto, k.tibia, k.femur, {}, log);
  REQUIRE(eval);
  if (usable) {
    CHECK(eval->backend() == ContactBackend::Gpu);
    REQUIRE(lines.size() == 1);  // says where it runs
    CHECK_THAT(lines[0], Catch::StartsWith("GPU broadphase on ") && Catch::EndsWith("(device 0)"));
    CHECK(why.empty());
  } else {
    INFO("gpuAvailable: " << why);
    CHECK(!why.empty());
    CHECK(eval->backend() == ContactBackend::Cpu);
    REQUIRE(lines.size() == 1);
    CHECK(lines[0] == "GPU broadphase unavailable (" + why + "); using the CPU");
    CHECK_THROWS_AS(makeContactEvaluator(ContactBackend::Gpu, k.tibia, k.femur), GpuError);
    CHECK_THROWS_WITH(makeContactEvaluator(ContactBackend::Gpu, k.tibia, k.femur),
                      Catch::Contains("GPU broadphase requested") && Catch::Contains(why));
  }
  // Cpu is always the CPU, and says nothing.
  lines.clear();
  auto cpu = makeContactEvaluator(ContactBackend::Cpu, k.tibia, k.femur, {}, log);
  CHECK(cpu->backend() == ContactBackend::Cpu);
  CHECK(lines.empty());
  CHECK(cpu->evaluate(k.X_G_tibia, k.X_G_femur).contactTriangles > 0);
}

TEST_CASE("RayTransformMatchesEigenBitwise", "[gpu][precision]") {
  // The device computes R c + p with Eigen's association order (DeviceMath.h), so its segments are the CPU's
  // bit for bit. If this fails (another Eigen or other vector flags), the GPU still finds the same hits except
  // where a segment passes within an ulp of a triangle edge.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 100000; ++i) {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(3 * u(rng), Vec3(u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
    const Vec3 c(0.05 * u(rng), 0.05 * u(rng), 0.05 * u(rng)), p(u(rng), u(rng), u(rng));
    const Vec3 cpu = R * c + p, cpuDir = R * c;
    double Rr[9], out[3], dir[3];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) Rr[3 * a + b] = R(a, b);
    gpu::transformPoint(Rr, p.data(), c.data(), out);
    gpu::rotate(Rr, c.data(), dir);
    for (int a = 0; a < 3; ++a) {
      REQUIRE(sameBits(out[a], cpu[a]));
      REQUIRE(sameBits(dir[a], cpuDir[a]));
    }
  }
}

TEST_CASE("DeviceWatertightTestMatchesTheCpuTest", "[gpu][precision]") {
  // Random segments against random triangles and against the two triangles of a shared edge, aimed at the edge:
  // same hit or miss and the same t, bit for bit, as intersectTriangle (Opposing).
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  int hits = 0;
  for (int i = 0; i < 200000; ++i) {
    double v[9];
    for (double& x : v) x = 0.01 * u(rng);
    Vec3 o(0.01 * u(rng), 0.01 * u(rng), 0.01 * u(rng));
    if (i % 2) {  // aim at a point of the edge v0-v1
      const double s = 0.5 * (u(rng) + 1);
      const Vec3 e = (1 - s) * Vec3(v[0], v[1], v[2]) + s * Vec3(v[3], v[4], v[5]);
      o = e + 0.005 * Vec3(u(rng), u(rng), u(rng)).normalized();
    }
    Vec3 d = Vec3(u(rng), u(rng), u(rng)).normalized();
    if (i % 2) d = (Vec3(v[0], v[1], v[2]) * 0.5 + Vec3(v[3], v[4], v[5]) * 0.5 - o).normalized();
    Ray ray;
    ray.origin = o;
    ray.direction = d;
    ray.tMin = -0.02;
    ray.tMax = 0.02;
    RayHit cpu;
    const bool cpuHit = intersectTriangle(WatertightRay(ray, FacingFilter::Opposing), v, v + 3, v + 6, 5, cpu);
    gpu::DeviceHit dev;
    const bool devHit = gpu::deviceIntersectTriangle(gpu::makeWatertightRay(o.data(), d.data(), -0.02, 0.02), v, 5, 0, dev);
    REQUIRE(cpuHit == devHit);
    if (cpuHit) {
      ++hits;
      REQUIRE(sameBits(cpu.t, dev.t));
    }
  }
  CHECK(hits > 10000);
}

TEST_CASE("GpuLayoutsKeepTheBvhNodesAndMeshIndices", "[gpu][layout]") {
  const KneePair k(6500);
  ContactOptions o;
  o.regionCount = 2;
  o.regionLabels = regionLabelsFromPlanes(k.tibia.mesh(), {RegionPlane{Vec3::UnitX(), 0.0}});
  const gpu::GpuTargetLayout t = gpu::makeTargetLayout(k.femur);
  REQUIRE(t.nodeCount == k.femur.bvh().nodes().size());
  REQUIRE(t.leaves.size() == k.femur.triangleCount());
  for (std::size_t j = 0; j < t.leaves.size(); ++j) {
    const std::int32_t tri = t.leaves[j].triangle;
    REQUIRE(tri == k.femur.bvh().triangleOrder()[j]);
    const Tri& v = k.femur.mesh().triangles[static_cast<std::size_t>(tri)];
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 3; ++c) REQUIRE(t.leaves[j].p[a][c] == k.femur.mesh().vertices_B[static_cast<std::size_t>(v[a])][c]);
  }
  CHECK(t.depth > 10);
  CHECK(t.depth < gpu::kGpuMaxStack);
  for (int a = 0; a < 3; ++a) CHECK(t.rootLo[a] < t.rootHi[a]);
  const gpu::GpuCastingLayout c = gpu::makeCastingLayout(k.tibia, o);
  std::vector<int> seen(k.tibia.triangleCount(), 0);
  for (std::size_t j = 0; j < c.triangle.size(); ++j) {
    const std::size_t i = static_cast<std::size_t>(c.triangle[j]);
    ++seen[i];
    REQUIRE(c.records[j].area == k.tibia.mesh().areas[i]);
    REQUIRE(c.region[j] == o.regionLabels[i]);
  }
  CHECK(std::count(seen.begin(), seen.end(), 1) == static_cast<long>(seen.size()));  // a permutation
}

TEST_CASE("DeviceRayProcedureRunOnTheHostMatchesTheCpuEvaluatorExactly", "[gpu][traversal]") {
  // castContactRay() (what each GPU thread runs) compiled for the host, over every casting triangle of the
  // knee pair and the DM implant pair: the same target triangle, depth and pressure bit for bit as
  // ContactEvaluator, first without seeds, then seeded by its own hits after a small pose step.
  auto compare = [](const ContactSurface& cast, const ContactSurface& target, ContactOptions o,
                    const Isometry3d& X_G_cast, const Isometry3d& X_G_target, int minContacts) {
    o.coherent = false;
    ContactEvaluator cpu(cast, target, o);
    HostLayouts L(cast, target, o);
    for (int step = 0; step < 2; ++step) {
      const Isometry3d X_G_t = X_G_target * pose(Vec3(0.3, 1, -0.2), 1e-4 * step, Vec3(1e-5, -2e-5, 1e-5) * step);
      cpu.evaluate(X_G_cast, X_G_t);
      const gpu::GpuPose p = poseOf(X_G_cast, X_G_t, step > 0);
      int contacts = 0, mismatches = 0;
      for (int k = 0; k < L.P.rayCount; ++k) {
        gpu::TraversalWork work;
        const gpu::ContactRayOutcome r = gpu::castContactRay<gpu::kGpuMaxStack>(L.P, p, k, work);
        L.seeds[static_cast<std::size_t>(k)] = r.hit.position;
        const std::size_t i = static_cast<std::size_t>(L.cast.triangle[static_cast<std::size_t>(k)]);
        const bool same = r.hit.triangle == cpu.targetTriangle()[i] && sameBits(r.depth, cpu.depth()[i]) &&
                          sameBits(r.pressure, cpu.pressure()[i]);
        mismatches += !same;
        contacts += r.pressure > 0;
      }
      INFO(cast.mesh().sourceFile << " step " << step);
      CHECK(mismatches == 0);
      CHECK(contacts >= minContacts);
    }
  };
  const KneePair k(26000);
  compare(k.tibia, k.femur, ContactOptions{}, k.X_G_tibia, k.X_G_femur, 1000);
  if (!DmImplantPair::available()) return;
  const DmImplantPair dm;
  compare(dm.insert, dm.femoral, dm.options, dm.X_G_insert, dm.X_G_femoral, 1000);
}
