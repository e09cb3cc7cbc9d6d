// The CUDA contact evaluator against the CPU evaluator. Every test that needs a device starts with
// REQUIRE_GPU(): without a usable GPU (CI) it WARNs why and returns, so the suite passes there.
#include "AllocationCounter.h"
#include "GpuTestSupport.h"

#include "geometry/ContactEvaluator.h"
#include "geometry/MeshGenerators.h"
#include "geometry/cuda/ContactBackend.h"
#include "geometry/cuda/GpuContactEvaluator.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <thread>
#include <vector>

using namespace kneesim::geometry;
using namespace kneesim::test;
using Eigen::Isometry3d;

#define REQUIRE_GPU()                                   \
  do {                                                  \
    std::string why_;                                   \
    if (!gpuAvailable(&why_)) {                         \
      WARN("GPU test skipped: " << why_);               \
      return;                                           \
    }                                                   \
  } while (false)

namespace {

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool sameBits(const Vec3& a, const Vec3& b) { return std::memcmp(a.data(), b.data(), 3 * sizeof(double)) == 0; }
double rel(double a, double b) { return a == b ? 0.0 : std::fabs(a - b) / std::max(std::fabs(b), 1e-300); }
double rel(const Vec3& a, const Vec3& b) { return a == b ? 0.0 : (a - b).norm() / std::max(b.norm(), 1e-300); }

int hardwareThreads() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

// How closely a GPU evaluation matches the CPU's (per-triangle and totals); printed and checked.
struct Agreement {
  long rays = 0, sameHit = 0;
  double maxDepthRel = 0, maxPressureRel = 0, maxTotalRel = 0;
  void check(const std::string& label) const {
    const double fraction = static_cast<double>(sameHit) / static_cast<double>(rays);
    std::printf("[gpu] %-34s rays %8ld  same hit %.6f%%  depth rel %.1e  pressure rel %.1e  totals rel %.1e\n",
                label.c_str(), rays, 100.0 * fraction, maxDepthRel, maxPressureRel, maxTotalRel);
    INFO(label);
    CHECK(fraction >= 0.9999);
    CHECK(maxDepthRel <= 1e-6);
    CHECK(maxPressureRel <= 1e-6);
    CHECK(maxTotalRel <= 1e-6);
  }
};

Agreement compare(const ContactEvaluator& cpu, const ContactResult& rc, const GpuContactEvaluator& gpu,
                  const ContactResult& rg) {
  Agreement a;
  const auto& hc = cpu.targetTriangle();
  const auto& hg = gpu.targetTriangle();
  const auto& dc = cpu.depth();
  const auto& dg = gpu.depth();
  const auto& pc = cpu.pressure();
  const auto& pg = gpu.pressure();
  a.rays = static_cast<long>(hc.size());
  for (std::size_t i = 0; i < hc.size(); ++i) {
    if (hc[i] != hg[i]) continue;
    ++a.sameHit;
    // Relative to the depth, floored at 1 nm (a depth of exactly 0 has no relative scale).
    a.maxDepthRel = std::max(a.maxDepthRel, std::fabs(dg[i] - dc[i]) / std::max(std::fabs(dc[i]), 1e-9));
    a.maxPressureRel = std::max(a.maxPressureRel, std::fabs(pg[i] - pc[i]) / std::max(std::fabs(pc[i]), 1e-3));
  }
  double& t = a.maxTotalRel;
  t = std::max({rel(rg.onCasting.force_G, rc.onCasting.force_G), rel(rg.onCasting.moment_G, rc.onCasting.moment_G),
                rel(rg.onTarget.force_G, rc.onTarget.force_G), rel(rg.onTarget.moment_G, rc.onTarget.moment_G),
                rel(rg.centreOfPressure_G, rc.centreOfPressure_G), rel(rg.contactArea, rc.contactArea),
                rel(rg.normalForce, rc.normalForce), rel(rg.meanPressure, rc.meanPressure),
                rel(rg.maxPressure, rc.maxPressure), rel(rg.topFractionMeanPressure, rc.topFractionMeanPressure),
                rel(static_cast<double>(rg.contactTriangles), static_cast<double>(rc.contactTriangles))});
  for (std::size_t g = 0; g < rc.regions.size(); ++g) {
    const ContactRegionResult &x = rg.regions[g], &y = rc.regions[g];
    t = std::max({t, rel(x.force_G, y.force_G), rel(x.normalForce, y.normalForce), rel(x.area, y.area),
                  rel(x.centreOfPressure_G, y.centreOfPressure_G),
                  rel(static_cast<double>(x.triangles), static_cast<double>(y.triangles))});
  }
  return a;
}

ContactOptions withRegions(ContactOptions o, const ContactSurface& cast, const Vec3& normal) {
  o.regionCount = 2;
  o.regionLabels = regionLabelsFromPlanes(cast.mesh(), {RegionPlane{normal, 0.0}});
  return o;
}

}  // namespace

TEST_CASE("GpuRejectsBadOptionsWithTheCpuMessages", "[gpu]") {
  // Validation happens before the device is touched: this runs without a GPU too.
  const KneePair k(650);
  ContactOptions o;
  o.maxProximity = -1;
  CHECK_THROWS_WITH(GpuContactEvaluator(k.tibia, k.femur, o), Catch::Contains("maxProximity must be finite"));
  o = ContactOptions{};
  o.regionCount = 17;
  o.regionLabels.assign(k.tibia.triangleCount(), 0);
  CHECK_THROWS_WITH(GpuContactEvaluator(k.tibia, k.femur, o), Catch::Contains("use the CPU evaluator"));
  GpuContactOptions g;
  g.blockSize = 100;
  CHECK_THROWS_WITH(GpuContactEvaluator(k.tibia, k.femur, {}, g), Catch::Contains("blockSize"));
}

TEST_CASE("GpuMatchesCpuOnTable2KneePairs", "[gpu][table2]") {
  REQUIRE_GPU();
  for (int perSurface : {130, 650, 6500, 65000, 650000}) {
    const KneePair k(perSurface);
    const ContactOptions o = withRegions(ContactOptions{}, k.tibia, Vec3::UnitX());
    ContactOptions oc = o;
    oc.threadCount = hardwareThreads();
    ContactEvaluator cpu(k.tibia, k.femur, oc);
    GpuContactEvaluator gpu(k.tibia, k.femur, o);
    const ContactResult& rc = cpu.evaluate(k.X_G_tibia, k.X_G_femur);
    const ContactResult& rg = gpu.evaluate(k.X_G_tibia, k.X_G_femur);
    REQUIRE(rc.contactTriangles > 0);
    compare(cpu, rc, gpu, rg).check("knee 2 x " + std::to_string(perSurface));
  }
}

TEST_CASE("GpuMatchesCpuOnTheDmImplantPair", "[gpu][dm]") {
  REQUIRE_GPU();
  if (!DmImplantPair::available()) return;
  const DmImplantPair dm;
  ContactOptions o = withRegions(dm.options, dm.insert, Vec3::UnitZ());
  o.coherent = true;  // the steps below are seeded by the previous hits, on both backends
  ContactEvaluator cpu(dm.insert, dm.femoral, o);
  GpuContactEvaluator gpu(dm.insert, dm.femoral, o);
  const ContactResult& rc = cpu.evaluate(dm.X_G_insert, dm.X_G_femoral);
  const ContactResult& rg = gpu.evaluate(dm.X_G_insert, dm.X_G_femoral);
  std::printf("[gpu] DM pair: %d triangles in contact, |F| = %.1f N, area %.1f mm^2, peak %.2f MPa\n",
              rc.contactTriangles, rc.onCasting.force_G.norm(), rc.contactArea * 1e6, rc.maxPressure * 1e-6);
  REQUIRE(rc.contactTriangles > 1000);
  compare(cpu, rc, gpu, rg).check("DM implant pair");
  // A sequence of small steps (as an integrator takes), seeded by the previous hits on both sides.
  for (int i = 1; i <= 5; ++i) {
    const Isometry3d X = dm.X_G_femoral * pose(Vec3(1, 0.2, 0.1), 2e-4 * i, Vec3(0, 5e-5 * i, 2e-5 * i));
    const ContactResult& a = cpu.evaluate(dm.X_G_insert, X);
    const ContactResult& b = gpu.evaluate(dm.X_G_insert, X);
    compare(cpu, a, gpu, b).check("DM implant pair, step " + std::to_string(i));
  }
}

TEST_CASE("DeviceBuiltTreeGivesExactlyTheAnswersOfTheUploadedTree", "[gpu][lbvh]") {
  // The nearest-hit order is total, so the tree only changes the work, never the answer: the same hit,
  // the same depth bits and (same per-ray values, same reduction order) the same totals, bit for bit.
  REQUIRE_GPU();
  GpuContactOptions built;
  built.buildTargetOnDevice = true;
  auto same = [](GpuContactEvaluator& a, const ContactResult& ra, GpuContactEvaluator& b, const ContactResult& rb,
                 const std::string& what) {
    INFO(what);
    CHECK(a.targetTriangle() == b.targetTriangle());
    CHECK(a.depth() == b.depth());
    CHECK(a.pressure() == b.pressure());
    CHECK(ra.onCasting.force_G == rb.onCasting.force_G);
    CHECK(ra.onCasting.moment_G == rb.onCasting.moment_G);
    CHECK(ra.contactArea == rb.contactArea);
    CHECK(ra.topFractionMeanPressure == rb.topFractionMeanPressure);
    CHECK(ra.contactTriangles == rb.contactTriangles);
  };
  for (int perSurface : {130, 6500, 650000}) {
    const KneePair k(perSurface);
    const ContactOptions o = withRegions(ContactOptions{}, k.tibia, Vec3::UnitX());
    GpuContactEvaluator uploaded(k.tibia, k.femur, o), device(k.tibia, k.femur, o, built);
    const ContactResult& a = uploaded.evaluate(k.X_G_tibia, k.X_G_femur);
    const ContactResult& b = device.evaluate(k.X_G_tibia, k.X_G_femur);
    REQUIRE(a.contactTriangles > 0);
    same(uploaded, a, device, b, "knee 2 x " + std::to_string(perSurface));
  }
  if (!DmImplantPair::available()) return;
  const DmImplantPair dm;
  ContactOptions o = withRegions(dm.options, dm.insert, Vec3::UnitZ());
  o.coherent = true;
  GpuContactEvaluator uploaded(dm.insert, dm.femoral, o), device(dm.insert, dm.femoral, o, built);
  for (int i = 0; i <= 3; ++i) {
    const Isometry3d X = dm.X_G_femoral * pose(Vec3(1, 0.2, 0.1), 2e-4 * i, Vec3(0, 5e-5 * i, 2e-5 * i));
    const ContactResult& a = uploaded.evaluate(dm.X_G_insert, X);
    const ContactResult& b = device.evaluate(dm.X_G_insert, X);
    REQUIRE(a.contactTriangles > 1000);
    same(uploaded, a, device, b, "DM implant pair, step " + std::to_string(i));
  }
}

TEST_CASE("GpuCoherentSeedsDoNotChangeTheResults", "[gpu][coherence]") {
  // After an integration-sized step and after a large jump (stale seeds), the seeded GPU evaluation gives
  // bitwise the per-triangle results and totals of a fresh unseeded one.
  REQUIRE_GPU();
  const KneePair k(26000);
  ContactOptions seeded, fresh;
  seeded.coherent = true;
  fresh.coherent = false;
  GpuContactEvaluator a(k.tibia, k.femur, seeded);
  a.evaluate(k.X_G_tibia, k.X_G_femur);
  for (const auto& step : {std::make_pair(1e-5, 1e-4), std::make_pair(2e-3, 5e-2)}) {
    const Isometry3d X = k.X_G_femur * pose(Vec3(0.3, 1, -0.2), step.second, Vec3(0.6, -0.5, 0.3) * step.first);
    GpuContactEvaluator b(k.tibia, k.femur, fresh);
    const ContactResult ra = a.evaluate(k.X_G_tibia, X);
    const ContactResult rb = b.evaluate(k.X_G_tibia, X);
    REQUIRE(a.targetTriangle() == b.targetTriangle());
    CHECK(std::memcmp(a.depth().data(), b.depth().data(), a.depth().size() * sizeof(double)) == 0);
    CHECK(sameBits(ra.onCasting.force_G, rb.onCasting.force_G));
    CHECK(sameBits(ra.onCasting.moment_G, rb.onCasting.moment_G));
    CHECK(sameBits(ra.topFractionMeanPressure, rb.topFractionMeanPressure));
    CHECK(ra.contactTriangles == rb.contactTriangles);
  }
}

TEST_CASE("GpuResultsAreBitwiseReproducibleAndTheGraphChangesNothing", "[gpu][determinism]") {
  REQUIRE_GPU();
  const KneePair k(65000);
  const ContactOptions o = withRegions(ContactOptions{}, k.tibia, Vec3::UnitX());
  GpuContactOptions streamOnly;
  streamOnly.useGraph = false;
  GpuContactOptions wide;
  wide.blockSize = 256;
  GpuContactEvaluator graph(k.tibia, k.femur, o), stream(k.tibia, k.femur, o, streamOnly);
  const ContactResult r1 = graph.evaluate(k.X_G_tibia, k.X_G_femur);
  const ContactResult r2 = graph.evaluate(k.X_G_tibia, k.X_G_femur);  // the second call (seeded if coherent)
  const ContactResult r3 = stream.evaluate(k.X_G_tibia, k.X_G_femur);
  for (const ContactResult* r : {&r2, &r3}) {
    CHECK(sameBits(r->onCasting.force_G, r1.onCasting.force_G));
    CHECK(sameBits(r->onTarget.moment_G, r1.onTarget.moment_G));
    CHECK(sameBits(r->centreOfPressure_G, r1.centreOfPressure_G));
    CHECK(sameBits(r->topFractionMeanPressure, r1.topFractionMeanPressure));
    CHECK(sameBits(r->regions[1].force_G, r1.regions[1].force_G));
  }
  // Another block size sums in another order: equal to rounding, and the same per-triangle answers.
  GpuContactEvaluator other(k.tibia, k.femur, o, wide);
  const ContactResult& r4 = other.evaluate(k.X_G_tibia, k.X_G_femur);
  CHECK(rel(r4.onCasting.force_G, r1.onCasting.force_G) < 1e-12);
  CHECK(other.targetTriangle() == graph.targetTriangle());
}

TEST_CASE("GpuTopFractionMeanIsTheMeanOfTheHighestPressures", "[gpu][topfraction]") {
  // Against a full sort of the GPU's own per-triangle pressures, including a flat punch, where many pressures
  // tie and the radix selection ends on one exact key.
  REQUIRE_GPU();
  const KneePair k(65000);
  auto sortedMean = [](const std::vector<double>& pressure, double fraction) {
    std::vector<double> p;
    for (double x : pressure)
      if (x > 0) p.push_back(x);
    std::sort(p.begin(), p.end(), std::greater<double>());
    const std::size_t n = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(fraction * p.size())));
    double s = 0;
    for (std::size_t i = 0; i < n; ++i) s += p[i];
    return s / static_cast<double>(n);
  };
  for (double fraction : {0.05, 0.3, 1.0, 1e-9}) {
    ContactOptions o;
    o.topFraction = fraction;
    GpuContactEvaluator gpu(k.tibia, k.femur, o);
    const ContactResult& r = gpu.evaluate(k.X_G_tibia, k.X_G_femur);
    CHECK(r.topFractionMeanPressure == Approx(sortedMean(gpu.pressure(), fraction)).epsilon(1e-12));
  }
  const ContactSurface punch(makeGridPatch(40, 40, 0.02, 0.02), 0.003, ElasticMaterial{5e6, 0.45});
  TriangleMesh layerMesh = makeGridPatch(60, 60, 0.04, 0.04);
  flipOrientation(layerMesh);
  const ContactSurface layer(std::move(layerMesh), 0.003, ElasticMaterial{5e6, 0.45});
  for (double fraction : {0.05, 0.5}) {
    ContactOptions o;
    o.topFraction = fraction;
    o.law = PressureLaw::Linear;
    GpuContactEvaluator gpu(punch, layer, o);
    ContactEvaluator cpu(punch, layer, o);
    const Isometry3d X_G_layer = pose(Vec3::UnitZ(), 0, Vec3(0, 0, -0.0004));  // 0.4 mm overlap
    const ContactResult& r = gpu.evaluate(Isometry3d::Identity(), X_G_layer);
    const ContactResult& rc = cpu.evaluate(Isometry3d::Identity(), X_G_layer);
    REQUIRE(r.contactTriangles == 3200);
    CHECK(r.topFractionMeanPressure == Approx(sortedMean(gpu.pressure(), fraction)).epsilon(1e-12));
    CHECK(r.topFractionMeanPressure == Approx(rc.topFractionMeanPressure).epsilon(1e-12));
  }
}

TEST_CASE("GpuWithoutContactGivesZeros", "[gpu]") {
  REQUIRE_GPU();
  const KneePair k(6500);
  GpuContactEvaluator gpu(k.tibia, k.femur);
  const ContactResult& r = gpu.evaluate(k.X_G_tibia, k.X_G_femur * pose(Vec3::UnitZ(), 0, Vec3(0, 0, 0.05)));
  CHECK(r.contactTriangles == 0);
  CHECK(r.onCasting.force_G == Vec3::Zero());
  CHECK(r.centreOfPressure_G == Vec3::Zero());
  CHECK(r.topFractionMeanPressure == 0);
  CHECK(r.maxPressure == 0);
  CHECK(std::all_of(gpu.targetTriangle().begin(), gpu.targetTriangle().end(), [](int t) { return t == -1; }));
}

TEST_CASE("GpuEvaluationAllocatesNoHostMemory", "[gpu]") {
  REQUIRE_GPU();
  const KneePair k(6500);
  ContactOptions o = withRegions(ContactOptions{}, k.tibia, Vec3::UnitX());
  GpuContactEvaluator gpu(k.tibia, k.femur, o);
  gpu.evaluate(k.X_G_tibia, k.X_G_femur);
  gpu.pressure();
  AllocationScope scope;
  for (int i = 0; i < 3; ++i) {
    gpu.evaluate(k.X_G_tibia, k.X_G_femur * pose(Vec3::UnitY(), 1e-4 * i, Vec3::Zero()));
    gpu.pressure();
  }
  const long allocations = scope.count();
  CHECK(allocations == 0);
}

TEST_CASE("GpuOutOfMemoryErrorNamesTheSizeAskedFor", "[gpu][errors]") {
  REQUIRE_GPU();
  const std::size_t petabyte = std::size_t(1) << 50;
  CHECK_THROWS_AS(checkDeviceAllocation(petabyte, "a test buffer"), GpuError);
  CHECK_THROWS_WITH(checkDeviceAllocation(petabyte, "a test buffer"),
                    Catch::Contains("1125899906842624 bytes") && Catch::Contains("a test buffer") &&
                        Catch::Contains("free of"));
  // The failure leaves the device usable.
  const KneePair k(650);
  GpuContactEvaluator gpu(k.tibia, k.femur);
  CHECK(gpu.evaluate(k.X_G_tibia, k.X_G_femur).contactTriangles > 0);
  std::printf("[gpu] out-of-memory message: ");
  try {
    checkDeviceAllocation(petabyte, "a test buffer");
  } catch (const GpuError& e) {
    std::printf("%s\n", e.what());
  }
}
