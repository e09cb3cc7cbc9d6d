#pragma once
// The elastic-foundation contact evaluation of ContactEvaluator.h on a CUDA GPU: same options, same results,
// same per-triangle arrays. Most callers want makeContactEvaluator() (ContactBackend.h), which picks the CPU
// or this class; this header needs no CUDA header and exists only in builds with CUDA (KNEESIM_HAVE_CUDA).
//
// What runs where:
//   construction  the casting records (in the casting BVH's leaf order), the target's CPU-built binary BVH
//                 (Bvh.h's 32-byte BvhNode array, byte for byte), its leaf triangles and thicknesses are
//                 uploaded once; every per-step buffer is allocated once (device and pinned host memory).
//   evaluate()    104 bytes go up (the casting frame in the target frame, GpuPose); one thread per casting
//                 triangle traverses the target BVH; force, moment, area, centre of pressure, maximum, the
//                 regional sums and the top-fraction mean are reduced on the device; one ~200-byte record comes
//                 back. By default the whole sequence (copy up, 11 kernels, copy down) is one CUDA graph launch.
//   pressure(), depth(), targetTriangle()
//                 copied from the device only when asked for, once per evaluation.
//
// Same answers as the CPU: the box traversal is float and conservative (Bvh.h), the leaf tests are the double
// watertight test with the CPU's exact operation order (no FMA contraction, DeviceMath.h), and the nearest hit
// is the minimum of the same total order, so the same segment finds the same triangle and the same t. Totals
// are sums in another (fixed) order: they agree with the CPU to rounding (~1e-15 relative), and repeated
// evaluations of one pose give bitwise the same results. With ContactOptions::coherent the seed is the previous
// hit triangle only (the CPU also tries its neighbours); the seed never changes the answer, only the work.
//
// Options: ContactOptions as for the CPU (method, batchSize and threadCount do not apply: the GPU always
// traverses its BVH), at most kGpuMaxRegions (16) regions. Errors: GpuError for CUDA failures, with the call,
// and for allocations the size asked for; std::invalid_argument for bad options, with the CPU's messages.
// Not thread-safe: one evaluation at a time per evaluator (evaluators on one device may run concurrently).
#include "geometry/ContactEvaluator.h"
#include "geometry/ContactSurface.h"
#include "geometry/cuda/GpuError.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace kneesim::geometry {

struct GpuContactOptions {
  int device = 0;             // CUDA device ordinal
  bool useGraph = true;       // replay one CUDA graph per evaluation instead of 13 separate stream operations
  int blockSize = 128;        // threads per block of the contact kernel: a multiple of 32 in [32, 256]
  // The contact kernel capped at 64 registers per thread (more warps resident): on the H100 as fast up to
  // 208,000 triangles and 4-10 % faster at 832,000 and 1.3 million (bench/README.md).
  bool limitRegisters = true;
  bool countTraversal = false;  // count nodes and triangles visited (benchmark only: adds atomics)
  bool timeStages = false;      // time the device work with CUDA events (lastStageTimes(); benchmark only)
  // Build the target BVH on the device (LBVH) instead of uploading the CPU's SAH tree. Same answers; faster to
  // build, slower to traverse (bench/README.md): the default uploads.
  bool buildTargetOnDevice = false;
};

// Device time of the last evaluation (timeStages only) [ms]. With the graph only `total` is measured.
struct GpuStageTimes {
  double poseUpload = 0;     // 104 bytes host -> device
  double contactKernel = 0;  // rays, pressures, block sums
  double reductions = 0;     // totals, top-fraction selection and sum
  double download = 0;       // totals device -> host
  double total = 0;          // first to last
};

// Work per ray, averaged over the evaluations since construction (countTraversal only).
struct GpuTraversalStats {
  double nodesPerRay = 0;      // inner nodes expanded (both children loaded: 64 bytes)
  double trianglesPerRay = 0;  // leaf triangles tested (80 bytes each)
  double seedTestsPerRay = 0;  // coherence seeds tested
  long evaluations = 0;
};

struct GpuDeviceInfo {
  std::string name;
  int major = 0, minor = 0;        // compute capability
  int multiprocessors = 0;
  std::size_t memoryBytes = 0;
  int contactKernelRegisters = 0;  // per thread
  int contactKernelLocalBytes = 0;  // per thread (the traversal stack)
};

// Whether `device` exists and can run this build's kernels; otherwise false, with the reason in *why.
bool gpuDeviceUsable(int device, std::string* why, GpuDeviceInfo* info = nullptr);

// Allocates and frees `bytes` of memory on `device` the way the evaluator does; throws the same GpuError on
// failure (naming `what`, the size asked for and the device's free memory). A headroom check for callers.
void checkDeviceAllocation(std::size_t bytes, const std::string& what, int device = 0);

class GpuContactEvaluator {
 public:
  // The surfaces must outlive the evaluator. Throws std::invalid_argument for bad options (as ContactEvaluator)
  // and GpuError when the device cannot be used or memory cannot be allocated.
  GpuContactEvaluator(const ContactSurface& casting, const ContactSurface& target, ContactOptions options = {},
                      GpuContactOptions gpu = {});
  ~GpuContactEvaluator();
  GpuContactEvaluator(const GpuContactEvaluator&) = delete;
  GpuContactEvaluator& operator=(const GpuContactEvaluator&) = delete;

  // The contact at this pose (ContactEvaluator::evaluate). The reference stays valid until the next call.
  const ContactResult& evaluate(const Eigen::Isometry3d& X_G_cast, const Eigen::Isometry3d& X_G_target);

  // Per casting triangle, from the last evaluate(); copied from the device on the first call after it.
  const std::vector<double>& pressure() const;             // [Pa], 0 out of contact
  const std::vector<double>& depth() const;                // [m], 0 without a hit
  const std::vector<std::int32_t>& targetTriangle() const;  // -1 without a hit

  void resetCoherence();
  const ContactOptions& options() const;
  const GpuContactOptions& gpuOptions() const;
  const GpuDeviceInfo& deviceInfo() const;
  GpuTraversalStats traversalStats() const;
  GpuStageTimes lastStageTimes() const;
  std::size_t deviceBytes() const;     // device memory held
  double setupSeconds() const;         // layout conversion, allocation, upload and graph capture at construction

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kneesim::geometry
