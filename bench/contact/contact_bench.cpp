// contact_bench: time per elastic-foundation contact evaluation on generated femoral-like / tibial-like
// cartilage surfaces at the mesh resolutions of the thesis (Table 2), posed in contact.
//
//   contact_bench [--max-triangles N] [--repeats N] [--brute-max N] [--brute-sample N] [--json FILE]
//                 [--sizes N,N,...] [--methods NAME,NAME,...] [--convergence] [--kinds]
//
// --sizes picks total triangle counts of Table 2, --methods the method names below (default: all).
// Methods (per evaluation: one segment per tibial triangle into the femur, pressure, totals):
//   brute         every casting triangle against every target triangle (measured up to --brute-max total triangles)
//   brute-sampled brute force on --brute-sample random segments (same per-segment routine), scaled per segment to
//                 all of them; from 13,000 total triangles up (where both run, the two are compared)
//   bvh           the default pipeline: dual traversal of the tibial segments' tree and the femoral BVH
//                 (ContactRayTree) down to groups of 64 segments; batches of 16 tested against the femoral leaves
//                 near their segments' near parts (|t| <= 1.25 mm), then the far parts where a leaf is near them
//   bvh-coherent  the same with ContactOptions::coherent: lists reused while the pose moves less than the slack
//                 (CoherencePlan::Auto); bvh-coherent-leaves / -triangles: per-batch leaf lists / per-segment
//                 triangle lists; bvh-coherent-rays: coherent, proximity only (computeLoads = false: the ray queries,
//                 hits and depths, without pressure and totals: our side of a ray-throughput comparison)
//   bvh-onepass   bvh with nearFraction = 1 (whole segments in one pass)
//   bvh-scalar    bvh with the scalar slab and triangle tests (ContactOptions::triangleKernel; bvh: Auto, AVX2 where
//                 the CPU has it, printed at start); bvh-sse2, bvh-avx2, bvh-avx512: that kernel
//   bvh-batch     no segment tree: each group of 16 traverses the femoral BVH from its root (Bvh::intersectBatch)
//   bvh-single    one BVH traversal per segment; bvh-single-coh: seeded with the previous hit
//   bvh-rays      the segment queries alone, on pre-generated rays (facing filter on, as in the contact)
//   bvh-rays-any  the same without the facing filter (what Embree computes)
//   bvh-rays-batch  the same rays through Bvh::intersectBatch, 16 at a time
//   embree-rays   Embree 3 rtcIntersect1 on the identical segments (cast from the near end, t in [0, length])
//   embree-rays-1M  Embree 3 rtcIntersect1M, streams of 1024 rays
// Between timed calls the femur moves on by 1e-5 m and 1e-4 rad (an integration step). Evaluation rows are the mean
// time per step of a forward walk of --repeats steps, best of 3 walks; the embree rows the mean of --repeats calls on
// the base pose's segments, best of 3; the other rows the best single call.
// --kinds compares BVH layouts and leaf sizes on the contact rays (ray throughput and build time).
// --convergence prints contact area, centre of pressure and mean pressure per resolution.
#include "BenchSupport.h"

#include "geometry/Bvh.h"
#include "geometry/BvhComparisonLayouts.h"
#include "geometry/ContactEvaluator.h"
#include "geometry/ContactSurface.h"
#include "geometry/ContactTestSurfaces.h"
#include "geometry/ContactThreadPool.h"

#include <Eigen/Geometry>

#ifdef KNEESIM_HAVE_EMBREE
#include <embree3/rtcore.h>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

using namespace kneesim;
using namespace kneesim::geometry;
using Eigen::Isometry3d;

namespace {

using namespace kneesim::bench;  // BenchSupport.h: Clock, msSince, cpuModel, kCartilage, kThickness
using Row = BenchRow;
using Case = KneeCase;

struct Args {
  long maxTriangles = 1300000;  // total (both surfaces)
  long bruteMax = 52000;        // total triangles up to which brute force is measured
  int bruteSample = 2000;       // segments timed by brute-sampled (from 13,000 total triangles up)
  int repeats = 5;
  double coherenceSlack = ContactOptions{}.coherenceSlack;  // --coherence-slack, in mm on the command line
  int pairedRounds = 0;  // --paired: rounds of (one coherent walk, one Embree stream block), interleaved
  std::string json;
  bool convergence = false;
  bool kinds = false;
  std::vector<long> sizes;            // --sizes: only these totals (empty: all up to maxTriangles)
  std::vector<std::string> methods;   // --methods: only these method names (empty: all)
  bool wants(const std::string& m) const {
    return methods.empty() || std::find(methods.begin(), methods.end(), m) != methods.end();
  }
};

// Femur poses of a forward walk from the contact pose: consecutive poses differ by 1e-5 m and 1e-4 rad (an
// integration step; over 41 steps the femur moves 0.4 mm and 0.004 rad).
double gStepScale = 1;  // --step-scale: the walk's step relative to (1e-5 m, 1e-4 rad)

std::vector<Isometry3d> femurPoses(const Case& c, int count) {
  Isometry3d step = Isometry3d::Identity();
  step.linear() = Eigen::AngleAxisd(gStepScale * 1e-4, Vec3(0.3, 1, -0.2).normalized()).toRotationMatrix();
  step.translation() = gStepScale * 1e-5 * Vec3(0.6, -0.5, 0.3).normalized();
  std::vector<Isometry3d> poses;
  Isometry3d X = c.X_G_femur;
  for (int k = 0; k < count; ++k) {
    poses.push_back(X);
    X = X * step;
  }
  return poses;
}

// The best of the repeats: the machine is shared, and other processes only ever add time.
double best(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

constexpr int kWalks = 3;

// Mean ms per evaluation along the forward pose walk (`repeats` steps, after one evaluation at the start pose, not
// timed), best of kWalks walks from the same start. The mean, not the best call: with ContactOptions::coherent some
// steps reuse the leaf lists and some rebuild them, and the mean counts both.
// Coherent rows: the mean ms of the steps that collected the leaf lists and of those that reused them (best walk).
struct CoherentSplit {
  double refreshMs = 0, reuseMs = 0;
  int refreshes = 0, reuses = 0;
};

double timeEvaluations(ContactEvaluator& eval, const Case& c, int repeats, int walks = kWalks,
                       CoherentSplit* split = nullptr) {
  const std::vector<Isometry3d> poses = femurPoses(c, repeats + 1);
  std::vector<double> means;
  for (int w = 0; w < walks; ++w) {
    eval.evaluate(c.X_G_tibia, poses[0]);
    CoherentSplit s;
    const auto t0 = Clock::now();
    for (int r = 1; r <= repeats; ++r) {
      const long before = eval.coherenceRefreshes();
      const auto t1 = Clock::now();
      eval.evaluate(c.X_G_tibia, poses[r]);
      const double ms = msSince(t1);
      if (eval.coherenceRefreshes() != before) s.refreshMs += ms, ++s.refreshes;
      else s.reuseMs += ms, ++s.reuses;
    }
    means.push_back(msSince(t0) / repeats);
    if (split && means.back() == best(means)) {
      *split = s;
      if (s.refreshes) split->refreshMs /= s.refreshes;
      if (s.reuses) split->reuseMs /= s.reuses;
    }
  }
  return best(means);
}

// The contact segments of the base pose, in the femur frame (what ContactEvaluator casts), in the order the
// evaluator visits them (the tibial surface's BVH leaf order).
std::vector<Ray> contactRays(const Case& c, const ContactOptions& o) {
  const Isometry3d X_TC = c.X_G_femur.inverse(Eigen::Isometry) * c.X_G_tibia;
  const TriangleMesh& m = c.tibia->mesh();
  std::vector<Ray> rays(m.triangles.size());
  for (std::size_t k = 0; k < rays.size(); ++k) {
    const std::size_t i = static_cast<std::size_t>(c.tibia->bvh().triangleOrder()[k]);
    rays[k].origin = X_TC * m.centroids_B[i];
    rays[k].direction = X_TC.linear() * m.normals_B[i];
    rays[k].tMin = -o.maxProximity;
    rays[k].tMax = -o.minProximity;
  }
  return rays;
}

// Best ms of casting all rays through a BVH layout (Bvh, or a comparison layout of BvhComparisonLayouts.h), on
// the pool. batch > 1: the layout's intersectBatch on groups of `batch` consecutive rays (Bvh, WideBvh4).
template <class Layout>
double timeRays(const Layout& bvh, const std::vector<Ray>& rays, FacingFilter facing, ContactThreadPool& pool,
                int repeats, std::vector<std::int32_t>* hitsOut = nullptr, int batch = 1) {
  std::vector<std::int32_t> hits(rays.size(), -1);
  const int n = static_cast<int>(rays.size());
  const int chunks = (n + kContactChunkSize - 1) / kContactChunkSize;
  auto fn = [&](int k) {
    const int end = std::min(n, (k + 1) * kContactChunkSize);
    if (batch <= 1) {
      for (int i = k * kContactChunkSize; i < end; ++i) hits[i] = bvh.intersect(rays[i], facing).triangle;
      return;
    }
    if constexpr (!std::is_same_v<Layout, ObbTree>) {
      RayHit h[kBvhMaxBatch];
      for (int i = k * kContactChunkSize; i < end; i += batch) {
        const int m = std::min(batch, end - i);
        bvh.intersectBatch(&rays[i], nullptr, m, facing, h);
        for (int q = 0; q < m; ++q) hits[i + q] = h[q].triangle;
      }
    }
  };
  pool.forEachChunk(chunks, fn);  // warm-up
  std::vector<double> ms;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    pool.forEachChunk(chunks, fn);
    ms.push_back(msSince(t0));
  }
  if (hitsOut) *hitsOut = hits;
  return best(ms);
}

// brute-sampled: brute force (castRayBruteForce against every femoral triangle, the per-segment routine of the full
// brute-force evaluation) on `sample` contact segments drawn at random (fixed seed), best of `repeats`, scaled per
// segment to all of them. Every segment tests every triangle, so the time per segment hardly varies.
double timeBruteSampled(const TriangleMesh& target, const std::vector<Ray>& rays, int sample, int repeats) {
  std::mt19937 rng(20240607);
  std::uniform_int_distribution<std::size_t> pick(0, rays.size() - 1);
  std::vector<std::size_t> chosen(static_cast<std::size_t>(sample));
  for (std::size_t& i : chosen) i = pick(rng);
  std::vector<double> ms;
  long hits = 0;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    for (std::size_t i : chosen) hits += castRayBruteForce(target, rays[i], FacingFilter::Opposing).found();
    ms.push_back(msSince(t0));
  }
  if (hits < 0) std::printf("unreachable\n");  // keeps the loop from being optimised away
  return best(ms) * static_cast<double>(rays.size()) / sample;
}

#ifdef KNEESIM_HAVE_EMBREE
// The femur in Embree (float vertices re-centred on the mesh centre, as our BVH does).
struct EmbreeScene {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  Vec3 centre = Vec3::Zero();
  double buildSeconds = 0;
  explicit EmbreeScene(const TriangleMesh& m) {
    const auto t0 = Clock::now();
    device = rtcNewDevice(nullptr);
    scene = rtcNewScene(device);
    rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
    Vec3 lo = m.vertices_B[0], hi = lo;
    for (const Vec3& v : m.vertices_B) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
    centre = 0.5 * (lo + hi);
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    float* vb = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                            3 * sizeof(float), m.vertices_B.size()));
    for (std::size_t i = 0; i < m.vertices_B.size(); ++i)
      for (int a = 0; a < 3; ++a) vb[3 * i + a] = static_cast<float>(m.vertices_B[i][a] - centre[a]);
    unsigned* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                  3 * sizeof(unsigned), m.triangles.size()));
    for (std::size_t i = 0; i < m.triangles.size(); ++i)
      for (int a = 0; a < 3; ++a) ib[3 * i + a] = static_cast<unsigned>(m.triangles[i][a]);
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
    rtcCommitScene(scene);
    buildSeconds = msSince(t0) / 1000;
  }
  ~EmbreeScene() {
    rtcReleaseScene(scene);
    rtcReleaseDevice(device);
  }
  // The segment [tMin, tMax] as an Embree ray from the end nearer t = 0 (here tMax <= 0: from tMax, along -d).
  void setRay(const Ray& r, RTCRayHit& rh) const {
    const Vec3 o = r.origin + r.tMax * r.direction - centre;
    rh.ray.org_x = static_cast<float>(o.x());
    rh.ray.org_y = static_cast<float>(o.y());
    rh.ray.org_z = static_cast<float>(o.z());
    rh.ray.dir_x = static_cast<float>(-r.direction.x());
    rh.ray.dir_y = static_cast<float>(-r.direction.y());
    rh.ray.dir_z = static_cast<float>(-r.direction.z());
    rh.ray.tnear = 0.0f;
    rh.ray.tfar = static_cast<float>(r.tMax - r.tMin);
    rh.ray.time = 0;
    rh.ray.mask = 0xFFFFFFFFu;
    rh.ray.id = 0;
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  }
};

double timeEmbree(const EmbreeScene& es, const std::vector<Ray>& rays, ContactThreadPool& pool, int repeats,
                  bool stream, std::vector<std::int32_t>* hitsOut = nullptr, int walks = kWalks) {
  std::vector<std::int32_t> hits(rays.size(), -1);
  std::vector<RTCRayHit> buffer(rays.size());
  const int n = static_cast<int>(rays.size());
  const int chunks = (n + kContactChunkSize - 1) / kContactChunkSize;
  auto fn = [&](int k) {
    const int begin = k * kContactChunkSize, end = std::min(n, begin + kContactChunkSize);
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    if (stream) {
      ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
      for (int i = begin; i < end; ++i) es.setRay(rays[i], buffer[i]);
      rtcIntersect1M(es.scene, &ctx, buffer.data() + begin, static_cast<unsigned>(end - begin), sizeof(RTCRayHit));
      for (int i = begin; i < end; ++i)
        hits[i] = buffer[i].hit.geomID == RTC_INVALID_GEOMETRY_ID ? -1 : static_cast<std::int32_t>(buffer[i].hit.primID);
    } else {
      for (int i = begin; i < end; ++i) {
        RTCRayHit rh;
        es.setRay(rays[i], rh);
        rtcIntersect1(es.scene, &ctx, &rh);
        hits[i] = rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? -1 : static_cast<std::int32_t>(rh.hit.primID);
      }
    }
  };
  pool.forEachChunk(chunks, fn);
  std::vector<double> means;  // as timeEvaluations: the mean of `repeats` calls, best of `walks`
  for (int w = 0; w < walks; ++w) {
    const auto t0 = Clock::now();
    for (int r = 0; r < repeats; ++r) pool.forEachChunk(chunks, fn);
    means.push_back(msSince(t0) / repeats);
  }
  if (hitsOut) *hitsOut = hits;
  return best(means);
}
#endif

std::vector<long> gSizes;  // --sizes

std::vector<int> sizesUpTo(long maxTotal) {
  std::vector<int> s;
  for (int n : kTable2TrianglesPerSurface)
    if (2L * n <= maxTotal && (gSizes.empty() || std::find(gSizes.begin(), gSizes.end(), 2L * n) != gSizes.end()))
      s.push_back(n);
  return s;
}

// ---- modes ----

void runKinds(const Args& args, std::vector<Row>& rows) {
  std::printf("\nBVH layouts on the contact rays (1 thread; rays = tibial triangles; facing filter on)\n");
  std::printf("%10s %-8s %5s %10s %10s %12s %10s\n", "triangles", "layout", "leaf", "build_s", "ms", "Mrays/s", "nodes");
  ContactThreadPool pool(1);
  for (int n : sizesUpTo(args.maxTriangles)) {
    if (n < 6500) continue;
    const TriangleMesh femur = makeFemoralLikeSurface(n);
    Case c = bench::makeKneeCase(n);
    const std::vector<Ray> rays = contactRays(c, ContactOptions{});
    for (int leaf : {1, 2, 4, 8}) {
      BvhBuildOptions bo;
      bo.maxLeafSize = leaf;
      const Bvh bvh(femur, bo);
      const WideBvh4 wide(bvh);
      const ObbTree obb(femur, bvh);
      auto report = [&](const char* name, double build, long nodes, double ms) {
        std::printf("%10d %-8s %5d %10.3f %10.3f %12.2f %10ld\n", 2 * n, name, leaf, build, ms,
                    rays.size() / ms / 1e3, nodes);
        rows.push_back({2L * n, std::string("rays-") + name + "-leaf" + std::to_string(leaf), 1, ms});
      };
      const double binaryBuild = bvh.stats().binaryBuildSeconds;
      report("binary", binaryBuild, bvh.stats().binaryNodes,
             timeRays(bvh, rays, FacingFilter::Opposing, pool, args.repeats));
      report("wide4", binaryBuild + wide.buildSeconds(), static_cast<long>(wide.nodes().size()),
             timeRays(wide, rays, FacingFilter::Opposing, pool, args.repeats));
      report("obb", obb.buildSeconds(), static_cast<long>(obb.nodes().size()) - 1,
             timeRays(obb, rays, FacingFilter::Opposing, pool, args.repeats));
      // Batched queries (16 segments per group) with the candidate leaves collected on the binary and the wide tree.
      for (bool onWide : {false, true}) {
        const double ms = onWide ? timeRays(wide, rays, FacingFilter::Opposing, pool, args.repeats, nullptr, 16)
                                 : timeRays(bvh, rays, FacingFilter::Opposing, pool, args.repeats, nullptr, 16);
        const char* name = onWide ? "batch-w4" : "batch-bin";
        std::printf("%10d %-8s %5d %10s %10.3f %12.2f\n", 2 * n, name, leaf, "", ms, rays.size() / ms / 1e3);
        rows.push_back({2L * n, std::string("rays-") + name + "-leaf" + std::to_string(leaf), 1, ms});
      }
    }
  }
}

void runConvergence(const Args& args) {
  std::printf("\nConvergence at the contact pose (log law, lumped, h = 6 mm, E = 5 MPa, nu = 0.45); CoP in the tibia "
              "frame; differences against the finest resolution\n");
  struct Out {
    int n;
    ContactResult r;
    Vec3 cop_T, medial_T, lateral_T;
  };
  std::vector<Out> outs;
  for (int n : sizesUpTo(args.maxTriangles)) {
    Case c = bench::makeKneeCase(n);
    ContactOptions o;
    o.regionCount = 2;
    o.regionLabels = regionLabelsFromPlanes(c.tibia->mesh(), {RegionPlane{Vec3::UnitX(), 0.0}});
    ContactEvaluator eval(*c.tibia, *c.femur, o);
    const ContactResult& r = eval.evaluate(c.X_G_tibia, c.X_G_femur);
    const Isometry3d X_T_G = c.X_G_tibia.inverse(Eigen::Isometry);
    outs.push_back({n, r, X_T_G * r.centreOfPressure_G, X_T_G * r.regions[0].centreOfPressure_G,
                    X_T_G * r.regions[1].centreOfPressure_G});
  }
  if (outs.empty()) return;
  const Out& lim = outs.back();
  std::printf("%10s %10s %8s %9s %9s %9s %8s %10s %8s %9s %8s %10s\n", "triangles", "area_mm2", "d_area%", "copx_mm",
              "copy_mm", "medCoPy", "dCoP_mm", "meanP_MPa", "d_mean%", "top5_MPa", "d_top5%", "force_N");
  for (const Out& o : outs) {
    const double dArea = 100 * (o.r.contactArea / lim.r.contactArea - 1);
    const double dMean = 100 * (o.r.meanPressure / lim.r.meanPressure - 1);
    const double dTop = 100 * (o.r.topFractionMeanPressure / lim.r.topFractionMeanPressure - 1);
    const double dCop = 1e3 * std::max((o.medial_T - lim.medial_T).norm(), (o.lateral_T - lim.lateral_T).norm());
    std::printf("%10d %10.2f %8.2f %9.3f %9.3f %9.3f %8.3f %10.4f %8.2f %9.4f %8.2f %10.2f\n", 2 * o.n,
                o.r.contactArea * 1e6, dArea, o.cop_T.x() * 1e3, o.cop_T.y() * 1e3, o.medial_T.y() * 1e3, dCop,
                o.r.meanPressure * 1e-6, dMean, o.r.topFractionMeanPressure * 1e-6, dTop, o.r.onCasting.force_G.norm());
  }
  std::printf("dCoP_mm: the larger of the medial and lateral centre-of-pressure distances to the finest resolution.\n");
}

#ifdef KNEESIM_HAVE_EMBREE
// The coherent evaluation against Embree's stream call, interleaved so that both see the same load: each round is
// one walk of `repeats` coherent steps and then one block of `repeats` rtcIntersect1M calls; the per-round ratio
// (Embree ms / ours, > 1: we are faster) is printed as its median and range over the rounds.
void printPairedRatio(const Case& c, const EmbreeScene& es, const std::vector<Ray>& rays, const Args& args, long total,
                      ContactThreadPool& pool1, const std::shared_ptr<ContactThreadPool>& pool2) {
  for (const bool loads : {true, false})
    for (int threads : {1, 2}) {
      ContactOptions o;
      o.coherent = true;
      o.coherenceSlack = args.coherenceSlack;
      o.computeLoads = loads;
      ContactEvaluator eval(*c.tibia, *c.femur, o, threads == 1 ? nullptr : pool2);
      ContactThreadPool& pool = threads == 1 ? pool1 : *pool2;
      std::vector<double> ratios;
      for (int r = 0; r < args.pairedRounds; ++r) {
        const double ours = timeEvaluations(eval, c, args.repeats, 1);
        const double embree = timeEmbree(es, rays, pool, args.repeats, true, nullptr, 1);
        ratios.push_back(embree / ours);
      }
      std::sort(ratios.begin(), ratios.end());
      std::printf("%10ld   (paired, %d thread%s, slack %.3g mm: embree-rays-1M ms / %s ms, %d interleaved rounds: "
                  "median %.2f, range %.2f to %.2f)\n",
                  total, threads, threads > 1 ? "s" : "", 1e3 * eval.coherenceSlack(),
                  loads ? "bvh-coherent" : "bvh-coherent-rays", args.pairedRounds, ratios[ratios.size() / 2],
                  ratios.front(), ratios.back());
    }
}
#endif

void runTimings(const Args& args, std::vector<Row>& rows) {
  const unsigned hw = std::thread::hardware_concurrency();
  std::printf("contact_bench: %s, %u hardware threads; best of %d repeats\n", cpuModel().c_str(), hw, args.repeats);
  std::printf("surfaces: tibial-like (casting) and femoral-like (target), log law, 3 + 3 mm, contact pose of "
              "ContactTestSurfaces.h; proximity [0, 5] mm\n\n");
  std::printf("triangle kernel of bvh (Auto): %s\n", triangleKernelName(resolveTriangleKernel(TriangleKernel::Auto)));
  std::printf("%10s %-15s %7s %11s %10s %9s %9s %10s\n", "triangles", "method", "threads", "ms", "vs_brute", "vs_bvh",
              "vs_embree", "Mrays/s");
  ContactThreadPool pool1(1), pool2(2);
  std::map<std::pair<long, int>, double> bruteMs, bvhMs, embreeMs;
  auto print = [&](long total, const std::string& method, int threads, double ms, long rays) {
    rows.push_back({total, method, threads, ms});
    char b[16] = "", v[16] = "", e[16] = "";
    auto it = bruteMs.find({total, 1});
    if (it != bruteMs.end()) std::snprintf(b, sizeof b, "%.0f", it->second / ms);
    auto jt = bvhMs.find({total, 1});
    if (jt != bvhMs.end()) std::snprintf(v, sizeof v, "%.2f", jt->second / ms);
    auto kt = embreeMs.find({total, threads});
    if (kt != embreeMs.end()) std::snprintf(e, sizeof e, "%.2f", kt->second / ms);
    std::printf("%10ld %-15s %7d %11.3f %10s %9s %9s %10.2f\n", total, method.c_str(), threads, ms, b, v, e,
                rays / ms / 1e3);
    std::fflush(stdout);
  };
  std::vector<std::pair<long, double>> bruteFit;  // (total triangles, ms)
  std::map<long, double> sampledMs;               // brute-sampled
  std::map<long, double> coherent2;
  for (int n : sizesUpTo(args.maxTriangles)) {
    const long total = 2L * n;
    Case c = bench::makeKneeCase(n);
    const std::vector<Ray> rays = contactRays(c, ContactOptions{});
    std::vector<std::int32_t> embreeHits, anyHits;
    auto shared2 = std::shared_ptr<ContactThreadPool>(&pool2, [](ContactThreadPool*) {});
    // Embree first, so that the ratios can refer to it.
#ifdef KNEESIM_HAVE_EMBREE
    const bool withEmbree = args.wants("embree-rays");
    EmbreeScene es(c.femur->mesh());
    for (int threads : {1, 2})
      if (withEmbree)
        embreeMs[{total, threads}] = timeEmbree(es, rays, threads == 1 ? pool1 : pool2, args.repeats, false, &embreeHits);
#endif
    if (total <= args.bruteMax && args.wants("brute")) {
      ContactOptions o;
      o.method = ContactQueryMethod::BruteForce;
      ContactEvaluator eval(*c.tibia, *c.femur, o);
      const auto t0 = Clock::now();
      eval.evaluate(c.X_G_tibia, c.X_G_femur);
      double ms = msSince(t0);
      if (ms < 2000) ms = timeEvaluations(eval, c, std::max(1, std::min(args.repeats, 3)), 1);
      bruteMs[{total, 1}] = ms;
      bruteFit.emplace_back(total, ms);
      print(total, "brute", 1, ms, n);
    }
    if (total >= 13000 && args.bruteSample > 0 && args.wants("brute-sampled")) {
      const int sample = static_cast<int>(std::min<std::size_t>(args.bruteSample, rays.size()));
      const double ms = timeBruteSampled(c.femur->mesh(), rays, sample, total > 300000 ? 2 : 3);
      const auto full = bruteMs.find({total, 1});
      if (full != bruteMs.end())
        std::printf("%10ld   (brute-sampled on %d segments: %.1f ms, %+.1f%% against the full brute force)\n", total,
                    sample, ms, 100 * (ms / full->second - 1));
      else
        bruteMs[{total, 1}] = ms;  // the speed-up columns then refer to the sampled brute force
      sampledMs[total] = ms;
      print(total, "brute-sampled", 1, ms, n);
    }
    struct Variant {
      const char* name;
      bool coherent, tree;
      int batch;
      double nearFraction = 0.25;
      TriangleKernel kernel = TriangleKernel::Auto;
      CoherencePlan plan = CoherencePlan::Auto;
      bool loads = true;
    };
    for (const Variant& v : {Variant{"bvh", false, true, 16}, Variant{"bvh-coherent", true, true, 16},
                             Variant{"bvh-coherent-leaves", true, true, 16, 0.25, TriangleKernel::Auto,
                                     CoherencePlan::Leaves},
                             Variant{"bvh-coherent-triangles", true, true, 16, 0.25, TriangleKernel::Auto,
                                     CoherencePlan::Triangles},
                             Variant{"bvh-coherent-rays", true, true, 16, 0.25, TriangleKernel::Auto,
                                     CoherencePlan::Auto, false},
                             Variant{"bvh-onepass", false, true, 16, 1.0},
                             Variant{"bvh-scalar", false, true, 16, 0.25, TriangleKernel::Scalar},
                             Variant{"bvh-sse2", false, true, 16, 0.25, TriangleKernel::Sse2},
                             Variant{"bvh-avx2", false, true, 16, 0.25, TriangleKernel::Avx2},
                             Variant{"bvh-avx512", false, true, 16, 0.25, TriangleKernel::Avx512},
                             Variant{"bvh-batch", false, false, 16}, Variant{"bvh-single", false, false, 1},
                             Variant{"bvh-single-coh", true, false, 1}}) {
      if (!args.wants(v.name)) continue;
      for (int threads : {1, 2}) {
        ContactOptions o;
        o.coherent = v.coherent;
        o.coherenceSlack = args.coherenceSlack;
        o.rayTree = v.tree;
        o.batchSize = v.batch;
        o.nearFraction = v.nearFraction;
        o.triangleKernel = v.kernel;
        o.coherencePlan = v.plan;
        o.computeLoads = v.loads;
        ContactEvaluator eval(*c.tibia, *c.femur, o, threads == 1 ? nullptr : shared2);
        CoherentSplit split;
        const double ms = timeEvaluations(eval, c, args.repeats, kWalks, &split);
        if (v.coherent && v.tree)
          std::printf("%10ld   (%s, %d thread%s, slack %g mm: best walk %d steps collecting the lists, %.3f ms "
                      "each, %d not (reusing them, or plain while paused), %.3f ms each)\n",
                      total, v.name, threads, threads > 1 ? "s" : "", 1e3 * eval.coherenceSlack(), split.refreshes,
                      split.refreshMs, split.reuses, split.reuseMs);
        if (std::string(v.name) == "bvh" && threads == 1) bvhMs[{total, 1}] = ms;
        if (std::string(v.name) == "bvh-coherent" && threads == 2) coherent2[total] = ms;
        print(total, v.name, threads, ms, n);
      }
    }
    const Bvh& bvh = c.femur->bvh();
    for (int threads : {1, 2}) {
      if (!args.wants("bvh-rays")) break;
      ContactThreadPool& pool = threads == 1 ? pool1 : pool2;
      print(total, "bvh-rays", threads, timeRays(bvh, rays, FacingFilter::Opposing, pool, args.repeats), n);
      print(total, "bvh-rays-batch", threads,
            timeRays(bvh, rays, FacingFilter::Opposing, pool, args.repeats, nullptr, 16), n);
      print(total, "bvh-rays-any", threads,
            timeRays(bvh, rays, FacingFilter::Any, pool, args.repeats, &anyHits), n);
    }
#ifdef KNEESIM_HAVE_EMBREE
    if (!withEmbree) continue;
    for (int threads : {1, 2}) print(total, "embree-rays", threads, embreeMs[{total, threads}], n);
    for (int threads : {1, 2})
      print(total, "embree-rays-1M", threads,
            timeEmbree(es, rays, threads == 1 ? pool1 : pool2, args.repeats, true), n);
    if (args.pairedRounds > 0) printPairedRatio(c, es, rays, args, total, pool1, shared2);
    if (anyHits.empty()) continue;  // bvh-rays not run: no hit comparison
    long differ = 0, hitsAny = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
      differ += embreeHits[i] != anyHits[i];
      hitsAny += anyHits[i] >= 0;
    }
    std::printf("%10ld   (embree vs bvh-rays-any: %ld of %zu rays hit a different triangle or none; %ld rays hit; "
                "embree build %.3f s, ours %.3f s for both surfaces)\n",
                total, differ, rays.size(), hitsAny, es.buildSeconds, c.buildSeconds);
#else
    if (n == sizesUpTo(args.maxTriangles).front()) std::printf("(Embree 3 not found at build time: embree rows skipped)\n");
#endif
  }
  // Speed-ups against the measured (sampled) brute force.
  for (const auto& [N, ms] : sampledMs) {
    auto it = bvhMs.find({N, 1});
    auto ct = coherent2.find(N);
    if (it == bvhMs.end()) continue;
    std::printf("brute-sampled at %ld triangles: %.0f ms (%.1f min); bvh (1 thread) %.3f ms: %.0fx", N, ms, ms / 60000,
                it->second, ms / it->second);
    if (ct != coherent2.end()) std::printf("; bvh-coherent (2 threads) %.3f ms: %.0fx", ct->second, ms / ct->second);
    std::printf("\n");
  }
  // Brute force beyond what was measured: fit t = c N^2 to the measured sizes >= 13,000 (or all).
  if (bruteFit.size() >= 2) {
    double sumLog = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    int count = 0;
    for (const auto& [N, ms] : bruteFit) {
      if (N < 13000 && bruteFit.back().first >= 13000) continue;
      const double x = std::log(static_cast<double>(N)), y = std::log(ms);
      sumLog += y - 2 * x;
      sx += x, sy += y, sxx += x * x, sxy += x * y;
      ++count;
    }
    const double c2 = std::exp(sumLog / count);
    const double slope = count >= 2 ? (count * sxy - sx * sy) / (count * sxx - sx * sx) : 2.0;
    std::printf("\nbrute force fit on %d measured sizes: ms = %.4g * N^2 (free-exponent fit: N^%.2f)\n", count, c2, slope);
    for (long N : {130000L, 1300000L}) {
      if (N > args.maxTriangles) continue;
      const double ms = c2 * static_cast<double>(N) * static_cast<double>(N);
      rows.push_back({N, "brute", 1, ms, true});
      auto it = bvhMs.find({N, 1});
      std::printf("EXTRAPOLATED brute at %ld triangles: %.0f ms (%.1f min)", N, ms, ms / 60000);
      if (it != bvhMs.end()) std::printf("; measured bvh (1 thread) %.2f ms: speed-up %.0fx (extrapolated)", it->second, ms / it->second);
      auto ct = coherent2.find(N);
      if (ct != coherent2.end()) std::printf("; bvh-coherent (2 threads) %.2f ms: %.0fx", ct->second, ms / ct->second);
      std::printf("\n");
    }
  }
}

void usage() {
  std::printf("usage: contact_bench [--max-triangles N] [--repeats N] [--brute-max N] [--brute-sample N] [--json FILE]\n"
              "                     [--sizes N,N,...] [--methods NAME,NAME,...] [--convergence] [--kinds]\n"
              "                     [--coherence-slack MM] [--step-scale X] [--paired ROUNDS]\n");
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  BenchArgs cl(argc, argv);
  while (cl.next()) {
    const std::string& a = cl.option();
    auto value = [&] { return cl.value(); };
    if (a == "--max-triangles") args.maxTriangles = std::stol(value());
    else if (a == "--repeats") args.repeats = std::max(1, std::stoi(value()));
    else if (a == "--brute-max") args.bruteMax = std::stol(value());
    else if (a == "--brute-sample") args.bruteSample = std::stoi(value());
    else if (a == "--coherence-slack") args.coherenceSlack = 1e-3 * std::stod(value());
    else if (a == "--step-scale") gStepScale = std::stod(value());
    else if (a == "--paired") args.pairedRounds = std::max(0, std::stoi(value()));
    else if (a == "--json") args.json = value();
    else if (a == "--convergence") args.convergence = true;
    else if (a == "--kinds") args.kinds = true;
    else if (a == "--sizes") {
      for (const std::string& v : splitList(value())) args.sizes.push_back(std::stol(v));
    } else if (a == "--methods") args.methods = splitList(value());
    else if (a == "--help" || a == "-h") {
      usage();
      return 0;
    } else {
      std::fprintf(stderr, "contact_bench: unknown option '%s'\n", a.c_str());
      usage();
      return 2;
    }
  }
  gSizes = args.sizes;
  std::vector<Row> rows;
  if (args.kinds) runKinds(args, rows);
  else if (args.convergence) runConvergence(args);
  else runTimings(args, rows);
  if (!args.json.empty()) {
    bench::writeBenchJson(args.json, rows);
    std::printf("wrote %zu rows to %s\n", rows.size(), args.json.c_str());
  }
  return 0;
}
