#pragma once
// The segment query of RayQuery.h and BvhTraversal.cpp, for the device: the watertight ray-triangle test in double
// precision (Woop, Benthin, Wald 2013) and the float ray of the conservative box traversal. Host-and-device
// functions, so gpu_backend_test can compare them with the CPU's intersectTriangle() without a GPU.
//
// Only FacingFilter::Opposing is implemented: the contact query always uses it (ContactEvaluator.h).
//
// The nearest hit is the minimum of the total order of RayQuery.h's isBetterHit() (smaller |t|, then smaller t,
// then smaller triangle index). Every candidate is tested with the same exact double operations as the CPU
// (DeviceMath.h), so the GPU finds the same triangle and the same t as the CPU for the same segment, whatever
// order the traversal visits the triangles in.
#include "geometry/cuda/DeviceMath.h"

#include <cmath>
#include <cstdint>

namespace kneesim::geometry::gpu {

// Per-ray constants of the watertight test (WatertightRay of RayQuery.h), origin kept in permuted order.
struct DeviceWatertightRay {
  double ox, oy, oz;  // origin components along kx, ky, kz [m]
  int kx, ky, kz;     // axis permutation: kz is the dominant axis of d
  double sx, sy, sz;  // shear constants
  double tMin, tMax;  // [m]
};

struct DeviceHit {
  std::int32_t triangle = -1;  // target mesh index; -1: no hit
  std::int32_t position = -1;  // leaf position (GpuLeafTriangle index)
  double t = 0;                // signed distance along d [m]
};

KNEESIM_HD DeviceWatertightRay makeWatertightRay(const double* o, const double* d, double tMin, double tMax) {
  DeviceWatertightRay r;
  int kz = 0;
  if (fabs(d[1]) > fabs(d[kz])) kz = 1;
  if (fabs(d[2]) > fabs(select3(d[0], d[1], d[2], kz))) kz = 2;
  int kx = (kz + 1) % 3, ky = (kx + 1) % 3;
  const double dz = select3(d[0], d[1], d[2], kz);
  if (dz < 0) {
    const int s = kx;
    kx = ky;
    ky = s;
  }
  r.kx = kx;
  r.ky = ky;
  r.kz = kz;
  r.sx = select3(d[0], d[1], d[2], kx) / dz;
  r.sy = select3(d[0], d[1], d[2], ky) / dz;
  r.sz = 1.0 / dz;
  r.ox = select3(o[0], o[1], o[2], kx);
  r.oy = select3(o[0], o[1], o[2], ky);
  r.oz = select3(o[0], o[1], o[2], kz);
  r.tMin = tMin;
  r.tMax = tMax;
  return r;
}

KNEESIM_HD bool deviceIsBetterHit(double t, std::int32_t triangle, const DeviceHit& than) {
  if (than.triangle < 0) return true;
  const double a = fabs(t), b = fabs(than.t);
  if (a != b) return a < b;
  if (t != than.t) return t < than.t;
  return triangle < than.triangle;
}

struct DeviceSheared {
  double x, y, z;
};

KNEESIM_HD DeviceSheared deviceShear(const DeviceWatertightRay& r, double px, double py, double pz) {
  const double ax = dsub(select3(px, py, pz, r.kx), r.ox);
  const double ay = dsub(select3(px, py, pz, r.ky), r.oy);
  const double az = dsub(select3(px, py, pz, r.kz), r.oz);
  return {dsub(ax, dmul(r.sx, az)), dsub(ay, dmul(r.sy, az)), dmul(r.sz, az)};
}

// e(P, Q) = Px Qy - Py Qx with (P, Q) in lexicographic order, negated if swapped: e(P, Q) == -e(Q, P) exactly.
KNEESIM_HD double deviceEdge(const DeviceSheared& p, const DeviceSheared& q) {
  const bool inOrder = p.x < q.x || (p.x == q.x && p.y <= q.y);
  if (inOrder) return dsub(dmul(p.x, q.y), dmul(p.y, q.x));
  return -dsub(dmul(q.x, p.y), dmul(q.y, p.x));
}

// Tests the triangle with vertices v[0..2], v[3..5], v[6..8]; on a hit in [tMin, tMax] that comes before
// `best`, writes it into best and returns true. Opposing facing only (n·d < 0 <=> all edge functions >= 0).
KNEESIM_HD bool deviceIntersectTriangle(const DeviceWatertightRay& r, const double* v, std::int32_t triangle,
                                        std::int32_t position, DeviceHit& best) {
  const DeviceSheared a = deviceShear(r, v[0], v[1], v[2]);
  const DeviceSheared b = deviceShear(r, v[3], v[4], v[5]);
  const DeviceSheared c = deviceShear(r, v[6], v[7], v[8]);
  const double u = deviceEdge(c, b);
  const double w1 = deviceEdge(a, c);
  const double w2 = deviceEdge(b, a);
  if (u < 0 || w1 < 0 || w2 < 0) return false;
  const double det = dadd(dadd(u, w1), w2);
  if (det == 0) return false;
  const double t = dadd(dadd(dmul(u, a.z), dmul(w1, b.z)), dmul(w2, c.z)) / det;
  if (!(t >= r.tMin && t <= r.tMax)) return false;
  if (!deviceIsBetterHit(t, triangle, best)) return false;
  best.triangle = triangle;
  best.position = position;
  best.t = t;
  return true;
}

// ---- the float ray of the box traversal (BvhFloatRay.h) ----

constexpr float kDeviceTinyDirection = 1e-20f;  // |d_i| below this is traversed as ±this (as BvhFloatRay.h)

struct DeviceFloatRay {
  float o[3];     // origin + tm d - bvhOrigin [m]
  float inv[3];   // 1 / d
  float oi[3];    // -o * inv
  bool neg[3];    // d_i < 0
  float lo, hi;   // current segment in t' = t - tm, inflated by the margin
  float bound;    // current |t| bound plus margin [m]
  float zero;     // t' of the ray origin (t = 0): -tm
  double tm;      // re-centring shift [m]
  double c0, c1;  // segment clipped to the root box, in t [m]
};

// Clips the segment to the root box and re-centres it; false when it misses the root box.
KNEESIM_HD bool makeFloatRay(const double* o, const double* d, double tMin, double tMax, const double* rootLo,
                             const double* rootHi, const double* bvhOrigin, DeviceFloatRay& r) {
  double c0 = tMin, c1 = tMax;
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0) {
      if (o[a] < rootLo[a] || o[a] > rootHi[a]) return false;
      continue;
    }
    double t0 = (rootLo[a] - o[a]) / d[a], t1 = (rootHi[a] - o[a]) / d[a];
    if (t0 > t1) {
      const double s = t0;
      t0 = t1;
      t1 = s;
    }
    c0 = fmax(c0, t0);
    c1 = fmin(c1, t1);
  }
  if (!(c0 <= c1)) return false;
  r.c0 = c0;
  r.c1 = c1;
  r.tm = 0.5 * (c0 + c1);
  r.zero = static_cast<float>(-r.tm);
  for (int a = 0; a < 3; ++a) {
    r.o[a] = static_cast<float>(o[a] + r.tm * d[a] - bvhOrigin[a]);
    float da = static_cast<float>(d[a]);
    if (fabsf(da) < kDeviceTinyDirection) {
      const bool negative = da < 0.0f || (da == 0.0f && 1.0f / da < 0.0f);  // std::signbit, also for -0
      da = negative ? -kDeviceTinyDirection : kDeviceTinyDirection;
    }
    r.inv[a] = 1.0f / da;
    r.oi[a] = -r.o[a] * r.inv[a];
    r.neg[a] = da < 0;
  }
  return true;
}

// Narrows the float segment to the hits that could still come before `best`: |t| <= |best.t|.
KNEESIM_HD void applyBound(const DeviceHit& best, double margin, DeviceFloatRay& r) {
  double lo = r.c0, hi = r.c1, bound = INFINITY;
  if (best.triangle >= 0) {
    bound = fabs(best.t);
    lo = fmax(lo, -bound);
    hi = fmin(hi, bound);
  }
  r.lo = static_cast<float>(lo - r.tm - margin);
  r.hi = static_cast<float>(hi - r.tm + margin);
  r.bound = static_cast<float>(bound + margin);
  if (lo > hi) {  // nothing can come before best: an empty segment
    r.lo = 1;
    r.hi = 0;
  }
}

// Slab test of one box against the float ray; [tn, tf] is the ray's piece inside the box.
KNEESIM_HD bool slabTest(const float* lo, const float* hi, const DeviceFloatRay& r, float& tn, float& tf) {
  const float tx0 = (r.neg[0] ? hi[0] : lo[0]) * r.inv[0] + r.oi[0];
  const float tx1 = (r.neg[0] ? lo[0] : hi[0]) * r.inv[0] + r.oi[0];
  const float ty0 = (r.neg[1] ? hi[1] : lo[1]) * r.inv[1] + r.oi[1];
  const float ty1 = (r.neg[1] ? lo[1] : hi[1]) * r.inv[1] + r.oi[1];
  const float tz0 = (r.neg[2] ? hi[2] : lo[2]) * r.inv[2] + r.oi[2];
  const float tz1 = (r.neg[2] ? lo[2] : hi[2]) * r.inv[2] + r.oi[2];
  tn = fmaxf(fmaxf(tx0, ty0), fmaxf(tz0, r.lo));
  tf = fminf(fminf(tx1, ty1), fminf(tz1, r.hi));
  return tn <= tf;
}

// Distance along the line from the ray origin to the box's piece [tn, tf] (the visiting-order key).
KNEESIM_HD float boxKey(float tn, float tf, float zero) { return fmaxf(0.0f, fmaxf(tn - zero, zero - tf)); }

}  // namespace kneesim::geometry::gpu
