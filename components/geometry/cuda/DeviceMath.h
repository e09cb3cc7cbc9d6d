#pragma once
// Arithmetic helpers compiled both by nvcc (device code) and by the host compiler (host tests of the same
// functions, which therefore run in CI without a GPU).
//
// Why exact operations: the CPU builds (x86-64, no -mfma) never fuse a*b + c, while nvcc contracts it into
// one FMA by default. The double-precision parts that decide WHICH triangle is hit (the ray transform and the
// watertight test) use dmul/dadd/dsub, which round every operation like the CPU does (__dmul_rn etc. are never
// contracted), so the GPU computes bitwise the same t for the same triangle and breaks ties the same way. The
// float box traversal may use FMA freely: it is conservative by the BVH margin (Bvh.h), so rounding there can
// only cost time, never change the answer.
#include "geometry/HostDevice.h"

#include <cstdint>

namespace kneesim::geometry::gpu {

KNEESIM_HD double dmul(double a, double b) {
#if defined(__CUDA_ARCH__)
  return __dmul_rn(a, b);
#else
  return a * b;
#endif
}
KNEESIM_HD double dadd(double a, double b) {
#if defined(__CUDA_ARCH__)
  return __dadd_rn(a, b);
#else
  return a + b;
#endif
}
KNEESIM_HD double dsub(double a, double b) {
#if defined(__CUDA_ARCH__)
  return __dsub_rn(a, b);
#else
  return a - b;
#endif
}

// Component k (0, 1, 2) of (x, y, z) without indexing an array by a run-time value (which would put the array
// in local memory on the device).
KNEESIM_HD double select3(double x, double y, double z, int k) { return k == 0 ? x : (k == 1 ? y : z); }

// p = R v (+ t), R row-major, in the association order Eigen 3.4 uses for Matrix3d * Vector3d with SSE2
// (the CPU's `R_TC * c + p_TC`): rows 0 and 1 are one packet, summed left to right; row 2 is a scalar
// reduction, x0 + (x1 + x2). Checked bit for bit against Eigen by gpu_backend_test
// (RayTransformMatchesEigenBitwise); any difference only moves t by an ulp, it never breaks conservativeness.
KNEESIM_HD void rotate(const double* R, const double* v, double* out) {
  out[0] = dadd(dadd(dmul(R[0], v[0]), dmul(R[1], v[1])), dmul(R[2], v[2]));
  out[1] = dadd(dadd(dmul(R[3], v[0]), dmul(R[4], v[1])), dmul(R[5], v[2]));
  out[2] = dadd(dmul(R[6], v[0]), dadd(dmul(R[7], v[1]), dmul(R[8], v[2])));
}
KNEESIM_HD void transformPoint(const double* R, const double* t, const double* v, double* out) {
  rotate(R, v, out);
  out[0] = dadd(out[0], t[0]);
  out[1] = dadd(out[1], t[1]);
  out[2] = dadd(out[2], t[2]);
}

}  // namespace kneesim::geometry::gpu
