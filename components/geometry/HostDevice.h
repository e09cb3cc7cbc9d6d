#pragma once
// KNEESIM_HD marks a function compiled both by nvcc (for the device and the host) and by the host compiler:
// __host__ __device__ __forceinline__ under nvcc, plain inline otherwise. Functions marked with it use only
// what both sides have: no Eigen, no std:: containers, math through the C names (log1p, expm1, exp, fabs),
// which are CUDA's math functions on the device and the C library's (= std::log1p etc.) on the host.
#if defined(__CUDACC__)
#define KNEESIM_HD __host__ __device__ __forceinline__
#else
#define KNEESIM_HD inline
#endif
