#include "geometry/BatchKernels.h"

#include <immintrin.h>

#include <cstring>

// Compiled with -ffp-contract=off (CMakeLists.txt): no multiply-add may be fused, in any kernel, so that every lane
// rounds exactly as the scalar intersectTriangle() does.

namespace kneesim::geometry {

namespace {

// The vector of lanes [n, n + lanes) of a (unaligned).
template <class V, class T>
__attribute__((always_inline)) inline V loadAt(const T* a, int n) {
  V x;
  std::memcpy(&x, a + n, sizeof x);
  return x;
}

typedef double V2d __attribute__((vector_size(16)));
typedef std::int64_t V2l __attribute__((vector_size(16)));
typedef double V4d __attribute__((vector_size(32)));
typedef std::int64_t V4l __attribute__((vector_size(32)));
typedef double V8d __attribute__((vector_size(64)));
typedef std::int64_t V8l __attribute__((vector_size(64)));

// The three vertices of pairs [n, n + W), sheared (RayQuery.cpp shear()): a = p - o, then (ax - sx az, ay - sy az,
// sz az).
template <class V>
__attribute__((always_inline)) inline void shearVertices(const WatertightPairs& q, int n, V* X, V* Y, V* Z) {
  const auto ld = [&](const double* a) { return loadAt<V>(a, n); };
  const V ox = ld(q.o[0]), oy = ld(q.o[1]), oz = ld(q.o[2]);
  const V sx = ld(q.s[0]), sy = ld(q.s[1]), sz = ld(q.s[2]);
  for (int a = 0; a < 3; ++a) {
    const V ax = ld(q.p[3 * a + 0]) - ox;
    const V ay = ld(q.p[3 * a + 1]) - oy;
    const V az = ld(q.p[3 * a + 2]) - oz;
    X[a] = ax - sx * az;
    Y[a] = ay - sy * az;
    Z[a] = sz * az;
  }
}

// One vector of pairs [n, n + W): intersectTriangle()'s operations, lane by lane.
template <class V, class M>
__attribute__((always_inline)) inline void testPairs(WatertightPairs& q, bool opposingOnly) {
  for (int n = 0; n < q.count; n += static_cast<int>(sizeof(V) / sizeof(double))) {
    auto ld = [&](const double* a) { return loadAt<V>(a, n); };
    V X[3], Y[3], Z[3];
    shearVertices(q, n, X, Y, Z);
    // Edge functions in canonical vertex order (RayQuery.cpp edge()).
    auto edge = [&](int pi, int qi) {
      const V px = X[pi], py = Y[pi], qx = X[qi], qy = Y[qi];
      const M inOrder = (px < qx) | ((px == qx) & (py <= qy));
      const V forward = px * qy - py * qx;
      const V backward = -(qx * py - qy * px);
      return inOrder ? forward : backward;
    };
    const V u = edge(2, 1), v = edge(0, 2), w = edge(1, 0);
    const V z0 = {};
    const M negative = (u < z0) | (v < z0) | (w < z0);
    M ok;
    if (opposingOnly)
      ok = ~negative;
    else
      ok = ~(negative & ((u > z0) | (v > z0) | (w > z0)));
    const V det = u + v + w;
    ok &= det != z0;
    const V t = (u * Z[0] + v * Z[1] + w * Z[2]) / det;
    ok &= (t >= ld(q.tMin)) & (t <= ld(q.tMax));
    std::memcpy(q.u + n, &u, sizeof u);
    std::memcpy(q.v + n, &v, sizeof v);
    std::memcpy(q.w + n, &w, sizeof w);
    std::memcpy(q.t + n, &t, sizeof t);
    std::memcpy(q.hit + n, &ok, sizeof ok);
  }
}

// One vector of pairs at a time: WatertightPairs::testReach(). Edge functions as in testPairs (their rounding is
// ~1e-16 of the products, far below the reach).
template <class V, class M>
__attribute__((always_inline)) inline void reachPairs(WatertightPairs& q) {
  for (int n = 0; n < q.count; n += static_cast<int>(sizeof(V) / sizeof(double))) {
    V X[3], Y[3], Z[3];  // Z unused: the reach test ignores t
    shearVertices(q, n, X, Y, Z);
    const V sz = loadAt<V>(q.s[2], n);
    const V reach = loadAt<V>(q.reach, n);
    const V r2 = reach * reach * (sz * sz);
    // e(P, Q) = Px Qy - Py Qx is |PQ| times the signed distance of the origin from the line PQ: within r of the line
    // when e^2 <= r^2 |PQ|^2 (no square root).
    auto edge = [&](int pi, int qi) { return X[pi] * Y[qi] - Y[pi] * X[qi]; };
    auto nearLine = [&](const V& e, int pi, int qi) {
      const V dx = X[qi] - X[pi], dy = Y[qi] - Y[pi];
      return e * e <= r2 * (dx * dx + dy * dy);
    };
    const V u = edge(2, 1), v = edge(0, 2), w = edge(1, 0);
    const M nu = nearLine(u, 2, 1), nv = nearLine(v, 0, 2), nw = nearLine(w, 1, 0);
    const V z0 = {};
    const M positive = ((u >= z0) | nu) & ((v >= z0) | nv) & ((w >= z0) | nw);
    const M negative = ((u <= z0) | nu) & ((v <= z0) | nv) & ((w <= z0) | nw);
    const M ok = positive | negative;
    std::memcpy(q.hit + n, &ok, sizeof ok);
  }
}

typedef float V4f __attribute__((vector_size(16)));
typedef std::int32_t V4i __attribute__((vector_size(16)));
typedef float V8f __attribute__((vector_size(32)));
typedef std::int32_t V8i __attribute__((vector_size(32)));
typedef float V16f __attribute__((vector_size(64)));
typedef std::int32_t V16i __attribute__((vector_size(64)));

// The slab test of BvhTraversalKernels.h (near = min, far = max of the two slab planes: the same floats as its sign-selected
// planes, rounding being monotonic), W lanes at a time; toMask turns a lane comparison into bits.
template <class V, class I, class ToMask>
__attribute__((always_inline)) inline std::uint32_t slabMasks(const SegmentBlock& s, const float (*boxLo)[kBvhBatchCandidates],
                                                             const float (*boxHi)[kBvhBatchCandidates], int count,
                                                             std::uint32_t* mask, ToMask toMask) {
  constexpr int W = sizeof(V) / sizeof(float);
  std::uint32_t any = 0;
  for (int j = 0; j < count; ++j) mask[j] = 0;
  for (int h = 0; h < SegmentBlock::kLanes; h += W) {
    auto ld = [&](const float* a) { return loadAt<V>(a, h); };
    const V ix = ld(s.inv[0]), iy = ld(s.inv[1]), iz = ld(s.inv[2]);
    const V ox = ld(s.oi[0]), oy = ld(s.oi[1]), oz = ld(s.oi[2]);
    const V lo = ld(s.lo), hi = ld(s.hi);
    for (int j = 0; j < count; ++j) {
      const V ax = boxLo[0][j] * ix + ox, bx = boxHi[0][j] * ix + ox;
      const V ay = boxLo[1][j] * iy + oy, by = boxHi[1][j] * iy + oy;
      const V az = boxLo[2][j] * iz + oz, bz = boxHi[2][j] * iz + oz;
      const V nx = ax < bx ? ax : bx, fx = ax < bx ? bx : ax;
      const V ny = ay < by ? ay : by, fy = ay < by ? by : ay;
      const V nz = az < bz ? az : bz, fz = az < bz ? bz : az;
      V tn = nx > ny ? nx : ny;
      tn = tn > nz ? tn : nz;
      tn = tn > lo ? tn : lo;
      V tf = fx < fy ? fx : fy;
      tf = tf < fz ? tf : fz;
      tf = tf < hi ? tf : hi;
      const std::uint32_t bits = toMask(tn <= tf) << h;
      mask[j] |= bits;
      any |= bits;
    }
  }
  return any;
}

std::uint32_t slabSse2(const SegmentBlock& s, const float (*lo)[kBvhBatchCandidates],
                       const float (*hi)[kBvhBatchCandidates], int count, std::uint32_t* mask) {
  return slabMasks<V4f, V4i>(s, lo, hi, count, mask,
                             [](V4i m) { return static_cast<std::uint32_t>(_mm_movemask_ps(reinterpret_cast<__m128&>(m))); });
}
__attribute__((target("avx2"))) std::uint32_t slabAvx2(const SegmentBlock& s, const float (*lo)[kBvhBatchCandidates],
                                                        const float (*hi)[kBvhBatchCandidates], int count,
                                                        std::uint32_t* mask) {
  return slabMasks<V8f, V8i>(s, lo, hi, count, mask, [](V8i m) __attribute__((target("avx2"))) {
    return static_cast<std::uint32_t>(_mm256_movemask_ps(reinterpret_cast<__m256&>(m)));
  });
}
__attribute__((target("avx512f"))) std::uint32_t slabAvx512(const SegmentBlock& s,
                                                             const float (*lo)[kBvhBatchCandidates],
                                                             const float (*hi)[kBvhBatchCandidates], int count,
                                                             std::uint32_t* mask) {
  return slabMasks<V16f, V16i>(s, lo, hi, count, mask, [](V16i m) __attribute__((target("avx512f"))) {
    return static_cast<std::uint32_t>(_mm512_test_epi32_mask(reinterpret_cast<__m512i&>(m), reinterpret_cast<__m512i&>(m)));
  });
}

void testSse2(WatertightPairs& q, bool opposingOnly) { testPairs<V2d, V2l>(q, opposingOnly); }
void reachSse2(WatertightPairs& q) { reachPairs<V2d, V2l>(q); }
__attribute__((target("avx2"))) void reachAvx2(WatertightPairs& q) { reachPairs<V4d, V4l>(q); }
__attribute__((target("avx2"))) void testAvx2(WatertightPairs& q, bool opposingOnly) {
  testPairs<V4d, V4l>(q, opposingOnly);
}
__attribute__((target("avx512f,avx512dq,avx512vl"))) void testAvx512(WatertightPairs& q, bool opposingOnly) {
  testPairs<V8d, V8l>(q, opposingOnly);
}

}  // namespace

TriangleKernel resolveTriangleKernel(TriangleKernel requested) {
  static const bool avx2 = __builtin_cpu_supports("avx2");
  static const bool avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
                             __builtin_cpu_supports("avx512vl");
  switch (requested) {
    case TriangleKernel::Scalar:
    case TriangleKernel::Sse2:
      return requested;
    case TriangleKernel::Avx2:
      return avx2 ? TriangleKernel::Avx2 : TriangleKernel::Sse2;
    case TriangleKernel::Avx512:
      return avx512 ? TriangleKernel::Avx512 : avx2 ? TriangleKernel::Avx2 : TriangleKernel::Sse2;
    case TriangleKernel::Auto:
      break;
  }
  // AVX2 also where AVX-512 is there: on the AMD EPYC of bench/README.md the 8-wide triangle test was slower than
  // the scalar one and the 16-wide slab test no faster than AVX2's two 8-wide halves.
  return avx2 ? TriangleKernel::Avx2 : TriangleKernel::Sse2;
}

const char* triangleKernelName(TriangleKernel kernel) {
  switch (kernel) {
    case TriangleKernel::Auto: return "auto";
    case TriangleKernel::Scalar: return "scalar";
    case TriangleKernel::Sse2: return "sse2";
    case TriangleKernel::Avx2: return "avx2";
    case TriangleKernel::Avx512: return "avx512";
  }
  return "?";
}

std::uint32_t SegmentBlock::crossedMasks(const float (*boxLo)[kBvhBatchCandidates],
                                         const float (*boxHi)[kBvhBatchCandidates], int count, std::uint32_t* mask,
                                         TriangleKernel kernel) const {
  if (kernel == TriangleKernel::Avx512) return slabAvx512(*this, boxLo, boxHi, count, mask);
  if (kernel == TriangleKernel::Avx2) return slabAvx2(*this, boxLo, boxHi, count, mask);
  return slabSse2(*this, boxLo, boxHi, count, mask);
}

void WatertightPairs::test(bool opposingOnly, TriangleKernel kernel) {
  if (count == 0) return;
  // Pad to a whole vector with copies of the last pair (their results are ignored).
  const int width = kernel == TriangleKernel::Avx512 ? 8 : kernel == TriangleKernel::Avx2 ? 4 : 2;
  for (int n = count; n % width != 0; ++n) {
    for (auto* a : {&p[0], &p[1], &p[2], &p[3], &p[4], &p[5], &p[6], &p[7], &p[8], &o[0], &o[1], &o[2], &s[0], &s[1],
                    &s[2], &tMin, &tMax})
      (*a)[n] = (*a)[count - 1];
  }
  if (kernel == TriangleKernel::Avx512)
    testAvx512(*this, opposingOnly);
  else if (kernel == TriangleKernel::Avx2)
    testAvx2(*this, opposingOnly);
  else
    testSse2(*this, opposingOnly);
}

void WatertightPairs::testReach(TriangleKernel kernel) {
  if (count == 0) return;
  const int width = kernel == TriangleKernel::Sse2 ? 2 : 4;
  for (int n = count; n % width != 0; ++n) {
    for (auto* a : {&p[0], &p[1], &p[2], &p[3], &p[4], &p[5], &p[6], &p[7], &p[8], &o[0], &o[1], &o[2], &s[0], &s[1],
                    &s[2], &reach})
      (*a)[n] = (*a)[count - 1];
  }
  if (kernel == TriangleKernel::Sse2)
    reachSse2(*this);
  else
    reachAvx2(*this);
}

void WatertightPairs::reduce(RayHit* best) {
  for (int n = 0; n < count; ++n) {
    if (!hit[n]) continue;
    RayHit& b = best[ray[n]];
    if (!isBetterHit(t[n], triangle[n], b)) continue;
    // As intersectTriangle(): det = u + v + w, weights u / det etc. through one reciprocal.
    const double det = u[n] + v[n] + w[n];
    const double inv = 1.0 / det;
    b.triangle = triangle[n];
    b.t = t[n];
    b.b0 = u[n] * inv;
    b.b1 = v[n] * inv;
    b.b2 = w[n] * inv;
  }
  count = 0;
}

}  // namespace kneesim::geometry
