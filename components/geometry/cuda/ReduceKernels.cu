// Device reductions after the contact kernel: the totals (one block, fixed order) and the top-fraction mean
// pressure (the mean of the k = ceil(topFraction n) largest pressures of the n triangles in contact).
//
// Top fraction without a sort: positive doubles order like their bit patterns as unsigned 64-bit keys, so the
// k-th largest key is found by a radix selection from the most significant byte down (at most 8 passes of 256
// bins). Each pass histograms the byte of the keys that still match the decided prefix; the last block to
// finish (the "last block" pattern: __threadfence, then an atomic ticket) picks the bin that holds the k-th key
// and narrows the prefix. The selection ends early once the chosen bin holds exactly the keys still needed,
// so continuous pressures usually need 3 or 4 passes; later passes return at once. The sum of the top k is then
// sum(keys above the bin) + (every key of the bin, or remaining * the key when the bin is one exact key,
// which handles ties exactly as a sort would).
#include "geometry/cuda/GpuKernels.h"
#include "geometry/cuda/PartialSums.cuh"

namespace kneesim::geometry::gpu {

namespace {

// Fixed-order block reduction of per-thread values in shared memory (blockDim.x == kGpuReduceThreads).
template <typename T>
__device__ void blockReduce(T* shared) {
  for (int stride = kGpuReduceThreads / 2; stride > 0; stride >>= 1) {
    if (threadIdx.x < stride) add(shared[threadIdx.x], shared[threadIdx.x + stride]);
    __syncthreads();
  }
}

// The same fixed-order reduction of two per-thread double sums at once.
__device__ void blockReducePair(double* a, double* b) {
  for (int stride = kGpuReduceThreads / 2; stride > 0; stride >>= 1) {
    if (threadIdx.x < stride) {
      a[threadIdx.x] += a[threadIdx.x + stride];
      b[threadIdx.x] += b[threadIdx.x + stride];
    }
    __syncthreads();
  }
}

__global__ void __launch_bounds__(kGpuReduceThreads)
    totalsKernel(const GpuPartial* blockPartials, const GpuRegionPartial* regionPartials, int blocks, int regionCount,
                 double topFraction, GpuTotals* totals, GpuSelectState* state) {
  __shared__ union Shared {
    GpuPartial total[kGpuReduceThreads];
    GpuRegionPartial region[kGpuReduceThreads];
  } sh;
  GpuPartial s = {};
  for (int j = threadIdx.x; j < blocks; j += kGpuReduceThreads) add(s, blockPartials[j]);
  sh.total[threadIdx.x] = s;
  __syncthreads();
  blockReduce(sh.total);
  if (threadIdx.x == 0) {
    totals->total = sh.total[0];
    const int n = sh.total[0].triangles;
    int k = 0;
    if (n > 0) k = max(1, min(n, static_cast<int>(ceil(topFraction * n))));
    totals->topCount = k;
    totals->topFractionMeanPressure = 0;
    state->prefix = 0;
    state->mask = 0;
    state->remaining = k;
    state->k = k;
    state->done = k == 0;
    state->exact = 0;
    state->arrived = 0;
  }
  for (int b = threadIdx.x; b < 256; b += kGpuReduceThreads) state->histogram[b] = 0;
  GpuRegionPartial* regionTotals = reinterpret_cast<GpuRegionPartial*>(totals + 1);
  for (int g = 0; g < regionCount; ++g) {
    __syncthreads();
    GpuRegionPartial r = {};
    for (int j = threadIdx.x; j < blocks; j += kGpuReduceThreads)
      add(r, regionPartials[static_cast<size_t>(j) * regionCount + g]);
    sh.region[threadIdx.x] = r;
    __syncthreads();
    blockReduce(sh.region);
    if (threadIdx.x == 0) regionTotals[g] = sh.region[0];
  }
}

__device__ __forceinline__ unsigned long long keyOf(double p) {
  return static_cast<unsigned long long>(__double_as_longlong(p));
}

__global__ void __launch_bounds__(kGpuReduceThreads)
    selectPassKernel(const double* pressure, int n, GpuSelectState* state, int shift) {
  if (state->done) return;  // decided by an earlier pass (the whole grid sees the same value)
  __shared__ unsigned int histogram[256];
  __shared__ bool last;
  const unsigned long long prefix = state->prefix, mask = state->mask;
  for (int b = threadIdx.x; b < 256; b += blockDim.x) histogram[b] = 0;
  __syncthreads();
  for (int i = blockIdx.x * blockDim.x + threadIdx.x; i < n; i += gridDim.x * blockDim.x) {
    const double p = pressure[i];
    if (!(p > 0)) continue;
    const unsigned long long key = keyOf(p);
    if ((key & mask) == prefix) atomicAdd(&histogram[(key >> shift) & 255u], 1u);
  }
  __syncthreads();
  for (int b = threadIdx.x; b < 256; b += blockDim.x)
    if (histogram[b]) atomicAdd(&state->histogram[b], histogram[b]);
  __threadfence();
  __syncthreads();
  if (threadIdx.x == 0) last = atomicAdd(&state->arrived, 1u) == gridDim.x - 1;
  __syncthreads();
  if (!last) return;
  // The last block picks the bin of the k-th largest key, all threads at once: a serial walk of the 256
  // global counters by one thread cost about 0.1 ms per evaluation (one L2 round trip per bin).
  __threadfence();
  static_assert(kGpuReduceThreads == 256, "one thread per bin");
  __shared__ unsigned int atOrAbove[257];  // atOrAbove[b]: keys in bins b..255
  volatile unsigned int* h = state->histogram;
  const int b = threadIdx.x;
  const unsigned int remaining = static_cast<unsigned int>(state->remaining);  // read before anyone writes it
  atOrAbove[b] = h[b];
  h[b] = 0;  // cleared for the next pass
  if (b == 0) atOrAbove[256] = 0;
  __syncthreads();
  for (int offset = 1; offset < 256; offset <<= 1) {  // suffix sums (Hillis-Steele, 8 steps)
    const unsigned int add = b + offset < 256 ? atOrAbove[b + offset] : 0u;
    __syncthreads();
    atOrAbove[b] += add;
    __syncthreads();
  }
  // Exactly one bin b holds the k-th key: the suffix sums do not increase with the bin, and an empty bin
  // leaves them unchanged.
  if (atOrAbove[b] >= remaining && atOrAbove[b + 1] < remaining) {
    const unsigned int left = remaining - atOrAbove[b + 1];
    state->prefix = prefix | (static_cast<unsigned long long>(b) << shift);
    state->mask = mask | (0xffull << shift);
    state->remaining = static_cast<int>(left);
    if (atOrAbove[b] - atOrAbove[b + 1] == left) state->done = 1;  // every key of the bin is taken
    else if (shift == 0) state->done = 1, state->exact = 1;  // the bin is one exact key, with ties
  }
  if (threadIdx.x == 0) state->arrived = 0;
}

__global__ void __launch_bounds__(kGpuReduceThreads)
    topSumKernel(const double* pressure, int n, GpuSelectState* state, double* blockSums, GpuTotals* totals) {
  __shared__ double above[kGpuReduceThreads], inBin[kGpuReduceThreads];
  __shared__ bool last;
  const unsigned long long prefix = state->prefix, mask = state->mask, top = prefix | ~mask;
  double sa = 0, sb = 0;
  if (state->k > 0) {
    for (int i = blockIdx.x * blockDim.x + threadIdx.x; i < n; i += gridDim.x * blockDim.x) {
      const double p = pressure[i];
      if (!(p > 0)) continue;
      const unsigned long long key = keyOf(p);
      if (key > top) sa += p;
      else if ((key & mask) == prefix) sb += p;
    }
  }
  above[threadIdx.x] = sa;
  inBin[threadIdx.x] = sb;
  __syncthreads();
  blockReducePair(above, inBin);
  if (threadIdx.x == 0) {
    blockSums[2 * blockIdx.x] = above[0];
    blockSums[2 * blockIdx.x + 1] = inBin[0];
    __threadfence();
    last = atomicAdd(&state->arrived, 1u) == gridDim.x - 1;
  }
  __syncthreads();
  if (!last) return;
  // The last block adds the block sums in block order.
  __threadfence();
  volatile double* v = blockSums;
  sa = 0, sb = 0;
  for (int j = threadIdx.x; j < static_cast<int>(gridDim.x); j += blockDim.x) {
    sa += v[2 * j];
    sb += v[2 * j + 1];
  }
  above[threadIdx.x] = sa;
  inBin[threadIdx.x] = sb;
  __syncthreads();
  blockReducePair(above, inBin);
  if (threadIdx.x == 0) {
    const int k = state->k;
    double sum = above[0];
    if (state->exact) sum += state->remaining * __longlong_as_double(static_cast<long long>(prefix));
    else sum += inBin[0];
    totals->topFractionMeanPressure = k > 0 ? sum / k : 0.0;
    state->arrived = 0;
  }
}

}  // namespace

cudaError_t launchTotalsKernel(const GpuPartial* blockPartials, const GpuRegionPartial* regionPartials, int blocks,
                               int regionCount, double topFraction, GpuTotals* totals, GpuSelectState* state,
                               cudaStream_t stream) {
  totalsKernel<<<1, kGpuReduceThreads, 0, stream>>>(blockPartials, regionPartials, blocks, regionCount, topFraction,
                                                    totals, state);
  return cudaGetLastError();
}

cudaError_t launchSelectPass(const double* pressure, int n, GpuSelectState* state, int shift, int grid,
                             cudaStream_t stream) {
  selectPassKernel<<<grid, kGpuReduceThreads, 0, stream>>>(pressure, n, state, shift);
  return cudaGetLastError();
}

cudaError_t launchTopSum(const double* pressure, int n, GpuSelectState* state, double* blockSums, int grid,
                         GpuTotals* totals, cudaStream_t stream) {
  topSumKernel<<<grid, kGpuReduceThreads, 0, stream>>>(pressure, n, state, blockSums, totals);
  return cudaGetLastError();
}

}  // namespace kneesim::geometry::gpu
