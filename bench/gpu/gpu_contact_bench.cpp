// gpu_contact_bench: the CPU BVH contact evaluation (1 and 16 threads) against the CUDA evaluator at the mesh
// resolutions of the thesis' Table 2 (260 to 1.3 million triangles in total), in one run on one machine.
//
//   gpu_contact_bench [--json FILE] [--min-triangles N] [--max-triangles N] [--threads A,B] [--repeats N]
//
// The case is contact_bench's (bench/contact): tibial-like casting and femoral-like target surface, log law,
// 3 + 3 mm, the contact pose of ContactTestSurfaces.h, and a walk of poses 1e-5 m / 1e-4 rad apart, so that
// coherence (when on) sees integration-sized steps. Every time is the median over the
// walk of one evaluate() call, measured on the host clock: for the GPU that includes the pose upload, the
// kernels and the download of the totals (the per-triangle arrays stay on the device; "gpu+pertri" adds
// fetching them).
//
// Methods (JSON "method"; "threads" is the CPU thread count, 0 for the GPU rows):
//   cpu-bvh           ContactEvaluator, default ContactOptions
//   cpu-bvh-coherent  the same with coherent = true
//   gpu               GpuContactEvaluator, default ContactOptions (one CUDA graph per evaluation)
//   gpu-stream        the same work as 13 separate stream operations (no graph)
//   gpu-coherent      coherent = true (each ray first tests its previous hit)
//   gpu-device        device time of the graph (CUDA events), without the host's launch and wake-up
//   gpu-kernel        device time of the contact kernel alone (stream mode, CUDA events)
//   gpu-reductions    device time of the totals and top-fraction kernels (stream mode)
//   gpu+pertri        evaluate() and then pressure(), depth(), targetTriangle() (copied on request)
//   gpu-block64, gpu-block256   other block sizes (largest size only)
//   gpu-regs-free     the contact kernel without the default cap of 64 registers per thread
//   gpu-lbvh          the target tree built on the device (LBVH) instead of the uploaded CPU SAH tree
//   gpu-lbvh-setup, gpu-setup, cpu-bvh-build   one-off costs (ms per setup, not per evaluation)
// The memory floor is the bytes the contact kernel must move through device memory at least (each casting
// record read and each per-triangle output written once, the target BVH and leaves read once) over the
// device-to-device copy bandwidth measured here.
#include "BenchSupport.h"

#include "geometry/ContactEvaluator.h"
#include "geometry/ContactSurface.h"
#include "geometry/ContactTestSurfaces.h"
#include "geometry/cuda/GpuContactEvaluator.h"

#include <cuda_runtime_api.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

using namespace kneesim;
using namespace kneesim::geometry;
using Eigen::Isometry3d;

namespace {

using namespace kneesim::bench;  // BenchSupport.h: Clock, msSince, cpuModel, BenchRow, KneeCase

struct Args {
  long maxTriangles = 1300000;  // total (both surfaces)
  long minTriangles = 0;
  std::vector<int> threads = {1, 16};
  int repeats = 9;
  std::string json;
};

// A walk around the contact pose, consecutive poses 1e-5 m and 1e-4 rad apart, there and back again.
std::vector<Isometry3d> femurPoses(const KneeCase& c, int count) {
  Isometry3d step = Isometry3d::Identity();
  step.linear() = Eigen::AngleAxisd(1e-4, Vec3(0.3, 1, -0.2).normalized()).toRotationMatrix();
  step.translation() = 1e-5 * Vec3(0.6, -0.5, 0.3).normalized();
  std::vector<Isometry3d> poses;
  Isometry3d X = c.X_G_femur;
  for (int k = 0; k < count; ++k) {
    poses.push_back(X);
    X = (k / 4) % 2 == 0 ? X * step : X * step.inverse();
  }
  return poses;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// Median of f(pose) over the walk: at least `repeats` calls and at least `minMs` of them, after two warm-ups.
template <typename F>
double timeWalk(const KneeCase& c, int repeats, double minMs, F&& f) {
  const std::vector<Isometry3d> poses = femurPoses(c, 64);
  f(poses[0]);
  f(poses[1]);
  std::vector<double> ms;
  double spent = 0;
  for (int r = 0; (r < repeats || spent < minMs) && r < 4000; ++r) {
    const auto t0 = Clock::now();
    f(poses[static_cast<std::size_t>(2 + r % 62)]);
    ms.push_back(msSince(t0));
    spent += ms.back();
  }
  return median(ms);
}

void checkCudaOrDie(cudaError_t s, const char* what) {
  if (s == cudaSuccess) return;
  std::fprintf(stderr, "gpu_contact_bench: %s: %s\n", what, cudaGetErrorString(s));
  std::exit(1);
}

// Device-to-device copy bandwidth (bytes read + written per second), the best of 20 copies of 1 GiB.
double copyBandwidth() {
  const std::size_t bytes = std::size_t(1) << 30;
  void *a = nullptr, *b = nullptr;
  checkCudaOrDie(cudaMalloc(&a, bytes), "cudaMalloc");
  checkCudaOrDie(cudaMalloc(&b, bytes), "cudaMalloc");
  checkCudaOrDie(cudaMemset(a, 1, bytes), "cudaMemset");
  cudaEvent_t e0, e1;
  cudaEventCreate(&e0);
  cudaEventCreate(&e1);
  float best = 1e30f;
  for (int i = 0; i < 20; ++i) {
    cudaEventRecord(e0);
    cudaMemcpy(i % 2 ? a : b, i % 2 ? b : a, bytes, cudaMemcpyDeviceToDevice);
    cudaEventRecord(e1);
    cudaEventSynchronize(e1);
    float ms = 0;
    cudaEventElapsedTime(&ms, e0, e1);
    best = std::min(best, ms);
  }
  cudaEventDestroy(e0);
  cudaEventDestroy(e1);
  cudaFree(a);
  cudaFree(b);
  return 2.0 * bytes / (best * 1e-3);
}

struct Summary {
  long total = 0;
  std::map<int, double> cpuMs;  // by threads
  double gpuMs = 0, gpuDeviceMs = 0, kernelMs = 0, reduceMs = 0, floorMs = 0;
  double nodesPerRay = 0, trianglesPerRay = 0, seedsPerRay = 0, requestedMB = 0;
  double uploadMs = 0, bvhBuildMs = 0;
  int contacts = 0;
};

}  // namespace

int main(int argc, char** argv) {
  Args args;
  BenchArgs cl(argc, argv);
  while (cl.next()) {
    const std::string& a = cl.option();
    auto value = [&] { return cl.value(); };
    if (a == "--json") args.json = value();
    else if (a == "--max-triangles") args.maxTriangles = std::stol(value());
    else if (a == "--min-triangles") args.minTriangles = std::stol(value());
    else if (a == "--repeats") args.repeats = std::stoi(value());
    else if (a == "--threads") {
      args.threads.clear();
      for (const std::string& t : splitList(value())) args.threads.push_back(std::stoi(t));
    } else {
      std::printf("usage: gpu_contact_bench [--json FILE] [--min-triangles N] [--max-triangles N] [--threads A,B] "
                  "[--repeats N]\n");
      return a == "--help" ? 0 : 2;
    }
  }
  std::string why;
  GpuDeviceInfo info;
  if (!gpuDeviceUsable(0, &why, &info)) {
    std::printf("gpu_contact_bench: no usable GPU (%s)\n", why.c_str());
    return 1;
  }
  const double bandwidth = copyBandwidth();
  std::printf("gpu_contact_bench: %s, %u hardware threads | %s, %d SMs, %.1f GiB, cc %d.%d | contact kernel %d "
              "registers, %d bytes stack | device copy bandwidth %.0f GB/s (read + write)\n",
              cpuModel().c_str(), std::thread::hardware_concurrency(), info.name.c_str(), info.multiprocessors,
              info.memoryBytes / 1073741824.0, info.major, info.minor, info.contactKernelRegisters,
              info.contactKernelLocalBytes, bandwidth * 1e-9);
  std::printf("medians over a pose walk (1e-5 m, 1e-4 rad steps), >= %d calls each; ms per evaluation\n\n",
              args.repeats);
  std::printf("%9s %-16s %7s %10s   %s\n", "triangles", "method", "threads", "ms", "note");

  std::vector<BenchRow> rows;
  std::vector<Summary> summaries;
  auto print = [&rows](long total, const std::string& method, int threads, double ms, const std::string& note) {
    rows.push_back({total, method, threads, ms});
    std::printf("%9ld %-16s %7d %10.4f   %s\n", total, method.c_str(), threads, ms, note.c_str());
    std::fflush(stdout);
  };

  int largest = 0;  // the largest size measured gets the block-size sweep
  for (int n : kTable2TrianglesPerSurface)
    if (2L * n <= args.maxTriangles) largest = n;
  for (int n : kTable2TrianglesPerSurface) {
    const long total = 2L * n;
    if (total > args.maxTriangles) break;
    if (total < args.minTriangles) continue;
    const KneeCase c = bench::makeKneeCase(n);
    Summary s;
    s.total = total;
    s.bvhBuildMs = c.femur->bvh().stats().binaryBuildSeconds * 1e3;
    const ContactOptions o;  // the defaults: log law, [0, 5] mm
    const double minMs = 150;

    // CPU: the default options (the headline) and coherent; the faster of the two is the CPU's time.
    for (int threads : args.threads) {
      for (bool coherent : {false, true}) {
        ContactOptions oc = o;
        oc.threadCount = threads;
        oc.coherent = coherent;
        ContactEvaluator cpu(*c.tibia, *c.femur, oc);
        const double ms = timeWalk(c, args.repeats, minMs, [&](const Isometry3d& X) { cpu.evaluate(c.X_G_tibia, X); });
        if (!s.cpuMs.count(threads) || ms < s.cpuMs[threads]) s.cpuMs[threads] = ms;
        s.contacts = cpu.evaluate(c.X_G_tibia, c.X_G_femur).contactTriangles;
        print(total, coherent ? "cpu-bvh-coherent" : "cpu-bvh", threads, ms, "");
      }
    }

    // GPU, default (graph).
    {
      GpuContactEvaluator gpu(*c.tibia, *c.femur, o);
      s.uploadMs = gpu.setupSeconds() * 1e3;
      s.gpuMs = timeWalk(c, args.repeats, minMs, [&](const Isometry3d& X) { gpu.evaluate(c.X_G_tibia, X); });
      char note[160];
      std::snprintf(note, sizeof note, "setup (layout + upload + graph) %.1f ms; CPU BVH build of the femur %.1f ms; "
                    "%.1f MB on the device", s.uploadMs, s.bvhBuildMs, gpu.deviceBytes() * 1e-6);
      print(total, "gpu", 0, s.gpuMs, note);
      const double withPerTriangle = timeWalk(c, args.repeats, minMs, [&](const Isometry3d& X) {
        gpu.evaluate(c.X_G_tibia, X);
        gpu.pressure();
        gpu.depth();
        gpu.targetTriangle();
      });
      print(total, "gpu+pertri", 0, withPerTriangle, "");
    }
    {
      GpuContactOptions g;
      g.useGraph = false;
      GpuContactEvaluator gpu(*c.tibia, *c.femur, o, g);
      print(total, "gpu-stream", 0,
            timeWalk(c, args.repeats, minMs, [&](const Isometry3d& X) { gpu.evaluate(c.X_G_tibia, X); }), "");
    }
    {
      ContactOptions seeded = o;
      seeded.coherent = true;
      GpuContactEvaluator gpu(*c.tibia, *c.femur, seeded);
      print(total, "gpu-coherent", 0,
            timeWalk(c, args.repeats, minMs, [&](const Isometry3d& X) { gpu.evaluate(c.X_G_tibia, X); }), "");
    }
    // The target tree built on the device (LBVH) instead of the uploaded CPU SAH tree: setup and step times.
    {
      GpuContactOptions g;
      g.buildTargetOnDevice = true;
      GpuContactEvaluator gpu(*c.tibia, *c.femur, o, g);
      const double setupMs = gpu.setupSeconds() * 1e3;
      const double ms = timeWalk(c, args.repeats, minMs, [&](const Isometry3d& X) { gpu.evaluate(c.X_G_tibia, X); });
      g.countTraversal = true;
      GpuContactEvaluator counted(*c.tibia, *c.femur, o, g);
      for (const Isometry3d& X : femurPoses(c, 9)) counted.evaluate(c.X_G_tibia, X);
      const GpuTraversalStats t = counted.traversalStats();
      char note[200];
      std::snprintf(note, sizeof note, "device-built LBVH: %.1f nodes, %.1f triangles per ray; setup %.1f ms "
                    "(LBVH build included) against %.1f ms + %.1f ms CPU SAH build", t.nodesPerRay, t.trianglesPerRay,
                    setupMs, s.uploadMs, s.bvhBuildMs);
      print(total, "gpu-lbvh", 0, ms, note);
      print(total, "gpu-lbvh-setup", 0, setupMs, "one-off: casting upload + LBVH build on the device + graph");
      print(total, "gpu-setup", 0, s.uploadMs, "one-off: layout + upload of the CPU tree + graph");
      print(total, "cpu-bvh-build", 1, s.bvhBuildMs, "one-off: binned-SAH build of the femoral tree");
    }
    // Device times (events).
    {
      GpuContactOptions g;
      g.timeStages = true;
      GpuContactEvaluator gpu(*c.tibia, *c.femur, o, g);
      std::vector<double> device;
      timeWalk(c, args.repeats, minMs, [&](const Isometry3d& X) {
        gpu.evaluate(c.X_G_tibia, X);
        device.push_back(gpu.lastStageTimes().total);
      });
      s.gpuDeviceMs = median(device);
      print(total, "gpu-device", 0, s.gpuDeviceMs, "graph, CUDA events");
      g.useGraph = false;
      GpuContactEvaluator stages(*c.tibia, *c.femur, o, g);
      std::vector<double> kernel, reduce;
      timeWalk(c, args.repeats, minMs, [&](const Isometry3d& X) {
        stages.evaluate(c.X_G_tibia, X);
        kernel.push_back(stages.lastStageTimes().contactKernel);
        reduce.push_back(stages.lastStageTimes().reductions);
      });
      s.kernelMs = median(kernel);
      s.reduceMs = median(reduce);
    }
    // Work per ray, and the memory floor of the contact kernel.
    {
      GpuContactOptions g;
      g.countTraversal = true;
      GpuContactEvaluator gpu(*c.tibia, *c.femur, o, g);
      for (const Isometry3d& X : femurPoses(c, 9)) gpu.evaluate(c.X_G_tibia, X);
      const GpuTraversalStats t = gpu.traversalStats();
      s.nodesPerRay = t.nodesPerRay;
      s.trianglesPerRay = t.trianglesPerRay;
      s.seedsPerRay = t.seedTestsPerRay;
      const double rays = n;
      const double castBytes = rays * (64 + 4 + 4 + 4 + 8 + 8 + 4);  // record, order, seed in/out, outputs
      const double targetBytes = c.femur->bvh().nodes().size() * 32.0 + n * (80.0 + 8.0);
      s.floorMs = (castBytes + targetBytes) / bandwidth * 1e3;
      s.requestedMB = (castBytes + rays * (t.nodesPerRay * 64 + (t.trianglesPerRay + t.seedTestsPerRay) * 80)) * 1e-6;
    }
    char note[200];
    std::snprintf(note, sizeof note, "floor %.4f ms (%.1f MB / %.0f GB/s); %.1f nodes, %.1f triangles, %.2f seeds "
                  "per ray (%.0f MB requested)", s.floorMs, s.floorMs * 1e-3 * bandwidth * 1e-6, bandwidth * 1e-9,
                  s.nodesPerRay, s.trianglesPerRay, s.seedsPerRay, s.requestedMB);
    print(total, "gpu-kernel", 0, s.kernelMs, note);
    print(total, "gpu-reductions", 0, s.reduceMs, "totals + 8 selection passes + top sum");
    if (n == largest) {
      for (int block : {64, 256}) {
        GpuContactOptions g;
        g.blockSize = block;
        GpuContactEvaluator gpu(*c.tibia, *c.femur, o, g);
        print(total, "gpu-block" + std::to_string(block), 0,
              timeWalk(c, args.repeats, minMs, [&](const Isometry3d& X) { gpu.evaluate(c.X_G_tibia, X); }), "");
      }
    }
    {
      GpuContactOptions g;
      g.limitRegisters = false;
      GpuContactEvaluator gpu(*c.tibia, *c.femur, o, g);
      print(total, "gpu-regs-free", 0,
            timeWalk(c, args.repeats, minMs, [&](const Isometry3d& X) { gpu.evaluate(c.X_G_tibia, X); }),
            "contact kernel without the 64-register cap");
    }
    summaries.push_back(s);
  }

  // The summary table.
  const int tA = args.threads.front(), tB = args.threads.back();
  std::printf("\nsummary (ms per evaluation; CPU: the faster of cpu-bvh and cpu-bvh-coherent; GPU: default options, "
              "including the pose upload and the totals download)\n");
  std::printf("%9s %9s %10s %10s %9s %9s %9s %9s %9s %8s\n", "triangles", "contacts", "cpu_1T", "cpu_16T", "gpu",
              "x_vs_1T", "x_vs_16T", "kernel", "floor", "kern/flr");
  for (const Summary& s : summaries) {
    const double a = s.cpuMs.count(tA) ? s.cpuMs.at(tA) : 0, b = s.cpuMs.count(tB) ? s.cpuMs.at(tB) : 0;
    std::printf("%9ld %9d %10.3f %10.3f %9.4f %9.1f %9.1f %9.4f %9.4f %8.1f\n", s.total, s.contacts, a, b, s.gpuMs,
                a / s.gpuMs, b / s.gpuMs, s.kernelMs, s.floorMs, s.kernelMs / s.floorMs);
  }
  std::printf("(columns cpu_1T / cpu_16T: --threads %d,%d)\n", tA, tB);
  if (!args.json.empty()) {
    bench::writeBenchJson(args.json, rows);
    std::printf("wrote %zu rows to %s\n", rows.size(), args.json.c_str());
  }
  return 0;
}
