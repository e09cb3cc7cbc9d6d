// The contact kernel: one thread per casting triangle (ray), in the casting BVH's leaf order.
//
//   1-3. castContactRay() (DeviceTraversal.h): the segment in the target frame, the previous hit as a seed, the
//        conservative float BVH traversal with double leaf tests, depth d = -t and the pressure law; the
//        per-triangle outputs are written by casting mesh index;
//   4. the block's sums: a warp-shuffle tree, then the warps in index order (fixed order: the same inputs give
//      bitwise the same sums on every run).
#include "geometry/cuda/DeviceTraversal.h"
#include "geometry/cuda/GpuKernels.h"
#include "geometry/cuda/PartialSums.cuh"

namespace kneesim::geometry::gpu {

namespace {

constexpr unsigned kFullMask = 0xffffffffu;

__device__ __forceinline__ double shuffleDown(double x, int offset) { return __shfl_down_sync(kFullMask, x, offset); }

__device__ void warpReduce(GpuPartial& s) {
  for (int offset = 16; offset > 0; offset >>= 1) {
    for (int a = 0; a < 3; ++a) {
      s.force[a] += shuffleDown(s.force[a], offset);
      s.moment[a] += shuffleDown(s.moment[a], offset);
      s.weightedCentroid[a] += shuffleDown(s.weightedCentroid[a], offset);
    }
    s.normalForce += shuffleDown(s.normalForce, offset);
    s.area += shuffleDown(s.area, offset);
    s.maxPressure = fmax(s.maxPressure, shuffleDown(s.maxPressure, offset));
    s.triangles += __shfl_down_sync(kFullMask, s.triangles, offset);
  }
}

__device__ void warpReduce(GpuRegionPartial& s) {
  for (int offset = 16; offset > 0; offset >>= 1) {
    for (int a = 0; a < 3; ++a) {
      s.force[a] += shuffleDown(s.force[a], offset);
      s.weightedCentroid[a] += shuffleDown(s.weightedCentroid[a], offset);
    }
    s.normalForce += shuffleDown(s.normalForce, offset);
    s.area += shuffleDown(s.area, offset);
    s.triangles += __shfl_down_sync(kFullMask, s.triangles, offset);
  }
}

// kMinBlocks > 1 caps the registers (65536 / (256 kMinBlocks) per thread) for more resident warps.
template <int kStack, int kMinBlocks>
__global__ void __launch_bounds__(kGpuMaxBlockSize, kMinBlocks) contactKernel(const GpuContactParams P) {
  const int k = blockIdx.x * blockDim.x + threadIdx.x;
  const int lane = threadIdx.x & 31, warp = threadIdx.x >> 5, warps = blockDim.x >> 5;
  GpuPartial mine = {};
  GpuRegionPartial mineRegion = {};
  int region = -1;
  bool inContact = false;
  TraversalWork work;

  if (k < P.rayCount) {
    // Steps 1-3: transform, seeded traversal, depth and pressure (DeviceTraversal.h).
    const ContactRayOutcome r = castContactRay<kStack>(P, *P.pose, k, work);
    P.seedPosition[k] = r.hit.position;
    const int tri = __ldg(P.castTriangle + k);
    P.hitTriangle[tri] = r.hit.triangle;
    P.depth[tri] = r.depth;
    P.pressure[tri] = r.pressure;
    if (r.pressure > 0) {
      // 4. This triangle's load on the casting body, in the casting frame.
      inContact = true;
      const double pA = r.pressure * r.area;
      const double* c = r.centroid;
      const double f[3] = {-pA * r.normal[0], -pA * r.normal[1], -pA * r.normal[2]};
      for (int a = 0; a < 3; ++a) {
        mine.force[a] = f[a];
        mine.weightedCentroid[a] = pA * c[a];
      }
      mine.moment[0] = c[1] * f[2] - c[2] * f[1];
      mine.moment[1] = c[2] * f[0] - c[0] * f[2];
      mine.moment[2] = c[0] * f[1] - c[1] * f[0];
      mine.normalForce = pA;
      mine.area = r.area;
      mine.maxPressure = r.pressure;
      mine.triangles = 1;
      if (P.regionCount > 0) {
        region = __ldg(P.castRegion + k);
        for (int a = 0; a < 3; ++a) {
          mineRegion.force[a] = f[a];
          mineRegion.weightedCentroid[a] = mine.weightedCentroid[a];
        }
        mineRegion.normalForce = pA;
        mineRegion.area = r.area;
        mineRegion.triangles = 1;
      }
    }
  }
  if (P.counters) {
    atomicAdd(&P.counters->nodesVisited, static_cast<unsigned long long>(work.nodes));
    atomicAdd(&P.counters->trianglesTested, static_cast<unsigned long long>(work.triangles));
    atomicAdd(&P.counters->seedTests, static_cast<unsigned long long>(work.seeds));
  }

  // Block sums in a fixed order. Warps without contact (most of them) skip the shuffles.
  __shared__ GpuPartial warpSums[kGpuMaxBlockSize / 32];
  extern __shared__ GpuRegionPartial warpRegionSums[];  // [warp][region]
  if (__any_sync(kFullMask, inContact)) warpReduce(mine);
  if (lane == 0) warpSums[warp] = mine;
  for (int g = 0; g < P.regionCount; ++g) {
    GpuRegionPartial s = region == g ? mineRegion : GpuRegionPartial{};
    if (__any_sync(kFullMask, region == g)) warpReduce(s);
    if (lane == 0) warpRegionSums[warp * P.regionCount + g] = s;
  }
  __syncthreads();
  if (threadIdx.x == 0) {
    GpuPartial s = warpSums[0];
    for (int w = 1; w < warps; ++w) add(s, warpSums[w]);
    P.blockPartials[blockIdx.x] = s;
  }
  for (int g = threadIdx.x; g < P.regionCount; g += blockDim.x) {
    GpuRegionPartial s = warpRegionSums[g];
    for (int w = 1; w < warps; ++w) add(s, warpRegionSums[w * P.regionCount + g]);
    P.regionPartials[static_cast<size_t>(blockIdx.x) * P.regionCount + g] = s;
  }
}

}  // namespace

cudaError_t launchContactKernel(const GpuContactParams& params, int blockSize, bool limitRegisters,
                                cudaStream_t stream) {
  if (params.rayCount == 0) return cudaSuccess;
  const int blocks = (params.rayCount + blockSize - 1) / blockSize;
  const size_t shared = static_cast<size_t>(blockSize / 32) * params.regionCount * sizeof(GpuRegionPartial);
  if (params.stackDepth >= 64) contactKernel<kGpuMaxStack, 1><<<blocks, blockSize, shared, stream>>>(params);
  else if (limitRegisters) contactKernel<64, 4><<<blocks, blockSize, shared, stream>>>(params);
  else contactKernel<64, 1><<<blocks, blockSize, shared, stream>>>(params);
  return cudaGetLastError();
}

cudaError_t probeContactKernel(int* registers, int* localBytes) {
  cudaFuncAttributes a{};
  const cudaError_t status = cudaFuncGetAttributes(&a, contactKernel<64, 4>);  // the default variant
  if (status != cudaSuccess) return status;
  if (registers) *registers = a.numRegs;
  if (localBytes) *localBytes = static_cast<int>(a.localSizeBytes);
  return cudaSuccess;
}

}  // namespace kneesim::geometry::gpu
