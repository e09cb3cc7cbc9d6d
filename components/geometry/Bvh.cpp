#include "geometry/Bvh.h"
#include "geometry/BvhFloatRay.h"
#include "geometry/BvhRounding.h"

#include <immintrin.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace kneesim::geometry {

namespace {

constexpr int kStackSize = 256;       // traversal stack entries (build depth stays below kMaxBuildDepth + 32)
constexpr int kMaxBuildDepth = 96;    // past this depth the builders split at the median
constexpr double kMarginRelative = 4e-6;  // box inflation, relative to the mesh diagonal (see Bvh.h)

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

using bvh_rounding::floatDown;
using bvh_rounding::floatUp;
using bvh_float_ray::applyBound;
using bvh_float_ray::FloatRay;
using bvh_float_ray::kTinyDirection;
using bvh_float_ray::makeFloatRay;

struct Box {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::infinity());
  void grow(const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void grow(const Box& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  bool empty() const { return lo[0] > hi[0]; }
  double halfArea() const {
    if (empty()) return 0;
    const Vec3 e = hi - lo;
    return e[0] * e[1] + e[1] * e[2] + e[2] * e[0];
  }
};

double halfArea(const float lo[3], const float hi[3]) {
  const double ex = double(hi[0]) - lo[0], ey = double(hi[1]) - lo[1], ez = double(hi[2]) - lo[2];
  return ex * ey + ey * ez + ez * ex;
}

// ---- traversal helpers ----

// Distance, along the line, from the ray's origin (t = 0, i.e. t' = -tm) to the box's piece [tn, tf] of it.
inline float keyOf(float tn, float tf, float zero) {
  return std::max(0.0f, std::max(tn - zero, zero - tf));
}

inline const float* r_select(int condition, const float* a, const float* b) { return condition ? a : b; }

inline bool slabBox(const float lo[3], const float hi[3], const FloatRay& r, float& tn, float& tf) {
  const float nx = r.neg[0] ? hi[0] : lo[0], fx = r.neg[0] ? lo[0] : hi[0];
  const float ny = r.neg[1] ? hi[1] : lo[1], fy = r.neg[1] ? lo[1] : hi[1];
  const float nz = r.neg[2] ? hi[2] : lo[2], fz = r.neg[2] ? lo[2] : hi[2];
  const float tnx = nx * r.inv[0] + r.oi[0], tfx = fx * r.inv[0] + r.oi[0];
  const float tny = ny * r.inv[1] + r.oi[1], tfy = fy * r.inv[1] + r.oi[1];
  const float tnz = nz * r.inv[2] + r.oi[2], tfz = fz * r.inv[2] + r.oi[2];
  tn = std::max(std::max(tnx, tny), std::max(tnz, r.lo));
  tf = std::min(std::min(tfx, tfy), std::min(tfz, r.hi));
  return tn <= tf;
}

inline bool slabObb(const ObbNode& n, const FloatRay& r, float& tn, float& tf) {
  tn = r.lo;
  tf = r.hi;
  for (int i = 0; i < 3; ++i) {
    const float uo = n.axis[i][0] * r.o[0] + n.axis[i][1] * r.o[1] + n.axis[i][2] * r.o[2] - n.centre[i];
    float ud = n.axis[i][0] * r.d[0] + n.axis[i][1] * r.d[1] + n.axis[i][2] * r.d[2];
    if (std::fabs(ud) < kTinyDirection) ud = std::signbit(ud) ? -kTinyDirection : kTinyDirection;
    const float inv = 1.0f / ud;
    float t0 = (-1.0f - uo) * inv, t1 = (1.0f - uo) * inv;
    if (t0 > t1) std::swap(t0, t1);
    tn = std::max(tn, t0);
    tf = std::min(tf, t1);
  }
  return tn <= tf;
}

struct StackEntry {
  std::int32_t index;
  std::int32_t count;  // > 0: a leaf (index = first triangle position); 0: an inner node
  float key;
};

// Tests the triangles [first, first+count) of a leaf; narrows the segment when the best hit changes.
inline void testLeaf(const LeafTriangle* tris, const std::int32_t* order, std::int32_t first, std::int32_t count,
                     const WatertightRay& wr, double margin, RayHit& best, FloatRay& fr) {
  bool changed = false;
  for (std::int32_t k = first; k < first + count; ++k)
    changed |= intersectTriangle(wr, tris[k].p[0], tris[k].p[1], tris[k].p[2], order[k], best);
  if (changed) applyBound(best, margin, fr);
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------------
// Build

Bvh::Bvh(const TriangleMesh& mesh, const BvhBuildOptions& options) : options_(options), kind_(options.kind) {
  const auto t0 = Clock::now();
  if (mesh.triangles.empty()) throw std::invalid_argument("Bvh: mesh '" + mesh.sourceFile + "' has no triangles");
  if (options.maxLeafSize < 1 || options.maxLeafSize > 64)
    throw std::invalid_argument("Bvh: maxLeafSize must be in [1, 64], got " + std::to_string(options.maxLeafSize));
  if (options.binCount < 2 || options.binCount > 64)
    throw std::invalid_argument("Bvh: binCount must be in [2, 64], got " + std::to_string(options.binCount));
  const std::int32_t n = static_cast<std::int32_t>(mesh.triangles.size());
  const std::int32_t nv = static_cast<std::int32_t>(mesh.vertices_B.size());
  for (std::int32_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k)
      if (mesh.triangles[i][k] < 0 || mesh.triangles[i][k] >= nv)
        throw std::invalid_argument("Bvh: triangle " + std::to_string(i) + " of '" + mesh.sourceFile +
                                    "' has a vertex index out of range");
  vertices_B_ = mesh.vertices_B;
  triangles_ = mesh.triangles;

  // Per-triangle boxes and box centres (the SAH bins centres).
  std::vector<Box> triBox(n);
  std::vector<Vec3> centre(n);
  Box root;
  for (std::int32_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) triBox[i].grow(vertices_B_[triangles_[i][k]]);
    if (!triBox[i].lo.allFinite() || !triBox[i].hi.allFinite())
      throw std::invalid_argument("Bvh: triangle " + std::to_string(i) + " of '" + mesh.sourceFile +
                                  "' has a non-finite vertex");
    centre[i] = 0.5 * (triBox[i].lo + triBox[i].hi);
    root.grow(triBox[i]);
  }
  origin_B_ = 0.5 * (root.lo + root.hi);
  const double diag = (root.hi - root.lo).norm();
  margin_ = std::max(kMarginRelative * diag, 1e-12);
  reach_ = 2 * std::max(diag, 1e-9);
  rootLo_B_ = root.lo - Vec3::Constant(2 * margin_);
  rootHi_B_ = root.hi + Vec3::Constant(2 * margin_);

  std::vector<std::int32_t> idx(n);
  std::iota(idx.begin(), idx.end(), 0);
  nodes_.clear();
  nodes_.reserve(static_cast<std::size_t>(2 * n + 2));
  nodes_.resize(2);
  nodes_[1] = BvhNode{{0, 0, 0}, 0, {0, 0, 0}, -1};  // padding: sibling pairs start at even indices

  const int bins = options.binCount;
  const double ct = options.traversalCost, ci = options.intersectionCost;
  int maxDepth = 0;
  auto setBox = [&](std::int32_t node, const Box& b) {
    for (int a = 0; a < 3; ++a) {
      nodes_[node].lo[a] = floatDown(b.lo[a] - origin_B_[a] - margin_);
      nodes_[node].hi[a] = floatUp(b.hi[a] - origin_B_[a] + margin_);
    }
  };
  // Recursive binned-SAH build; sibling pairs are allocated together.
  auto build = [&](auto&& self, std::int32_t node, std::int32_t begin, std::int32_t end, int depth) -> void {
    maxDepth = std::max(maxDepth, depth);
    Box box, cbox;
    for (std::int32_t k = begin; k < end; ++k) {
      box.grow(triBox[idx[k]]);
      cbox.grow(centre[idx[k]]);
    }
    setBox(node, box);
    const std::int32_t count = end - begin;
    auto makeLeaf = [&] {
      nodes_[node].index = begin;
      nodes_[node].count = count;
    };
    if (count == 1) return makeLeaf();

    // Best SAH split over all axes.
    int bestAxis = -1, bestSplit = 0;
    double bestCost = std::numeric_limits<double>::infinity();
    if (depth < kMaxBuildDepth) {
      for (int a = 0; a < 3; ++a) {
        const double extent = cbox.hi[a] - cbox.lo[a];
        if (!(extent > 0)) continue;
        Box binBox[64];
        std::int32_t binCount[64] = {};
        const double scale = bins / extent;
        for (std::int32_t k = begin; k < end; ++k) {
          const int b = std::min(bins - 1, static_cast<int>((centre[idx[k]][a] - cbox.lo[a]) * scale));
          binBox[b].grow(triBox[idx[k]]);
          ++binCount[b];
        }
        double rightArea[64];
        std::int32_t rightCount[64];
        Box acc;
        std::int32_t accCount = 0;
        for (int b = bins - 1; b > 0; --b) {
          acc.grow(binBox[b]);
          accCount += binCount[b];
          rightArea[b] = acc.halfArea();
          rightCount[b] = accCount;
        }
        acc = Box{};
        accCount = 0;
        for (int b = 1; b < bins; ++b) {
          acc.grow(binBox[b - 1]);
          accCount += binCount[b - 1];
          if (accCount == 0 || rightCount[b] == 0) continue;
          const double cost = acc.halfArea() * accCount + rightArea[b] * rightCount[b];
          if (cost < bestCost) {
            bestCost = cost;
            bestAxis = a;
            bestSplit = b;
          }
        }
      }
    }
    const double area = box.halfArea();
    const double splitCost = area > 0 ? ct + ci * bestCost / area : ct;
    const double leafCost = ci * count;
    if (bestAxis >= 0 && count <= options.maxLeafSize && leafCost <= splitCost) return makeLeaf();
    if (bestAxis < 0 && count <= options.maxLeafSize) return makeLeaf();

    std::int32_t mid = begin;
    if (bestAxis >= 0) {
      const double scale = bins / (cbox.hi[bestAxis] - cbox.lo[bestAxis]);
      const double lo = cbox.lo[bestAxis];
      auto it = std::partition(idx.begin() + begin, idx.begin() + end, [&](std::int32_t t) {
        return std::min(bins - 1, static_cast<int>((centre[t][bestAxis] - lo) * scale)) < bestSplit;
      });
      mid = static_cast<std::int32_t>(it - idx.begin());
    }
    if (mid == begin || mid == end) {
      // No usable SAH split (coincident centres, or too deep): median along the widest centre extent.
      int axis = 0;
      const Vec3 e = cbox.hi - cbox.lo;
      if (e[1] > e[axis]) axis = 1;
      if (e[2] > e[axis]) axis = 2;
      mid = begin + count / 2;
      std::nth_element(idx.begin() + begin, idx.begin() + mid, idx.begin() + end, [&](std::int32_t x, std::int32_t y) {
        return centre[x][axis] < centre[y][axis] || (centre[x][axis] == centre[y][axis] && x < y);
      });
    }
    const std::int32_t first = static_cast<std::int32_t>(nodes_.size());
    nodes_.resize(nodes_.size() + 2);
    nodes_[node].index = first;
    nodes_[node].count = 0;
    self(self, first, begin, mid, depth + 1);
    self(self, first + 1, mid, end, depth + 1);
  };
  build(build, 0, 0, n, 0);

  order_ = idx;
  leafPosition_.resize(n);
  for (std::int32_t k = 0; k < n; ++k) leafPosition_[order_[k]] = k;
  leafTriangles_.resize(n);
  for (std::int32_t k = 0; k < n; ++k)
    for (int v = 0; v < 3; ++v)
      for (int a = 0; a < 3; ++a) leafTriangles_[k].p[v][a] = vertices_B_[triangles_[order_[k]][v]][a];
  // Each triangle's own box, as the nodes' boxes are made (BVH frame, margin, rounded outward): the coherent
  // triangle lists test them (BvhSegmentLists.cpp).
  triangleBoxes_.resize(n);
  double largest = 0;  // of the BVH-frame coordinates
  for (std::int32_t k = 0; k < n; ++k)
    for (int a = 0; a < 3; ++a) {
      const LeafTriangle& l = leafTriangles_[k];
      const double lo = std::min({l.p[0][a], l.p[1][a], l.p[2][a]}) - origin_B_[a];
      const double hi = std::max({l.p[0][a], l.p[1][a], l.p[2][a]}) - origin_B_[a];
      triangleBoxes_[k].lo[a] = floatDown(lo - margin_);
      triangleBoxes_[k].hi[a] = floatUp(hi + margin_);
      largest = std::max({largest, std::fabs(lo - margin_), std::fabs(hi + margin_)});
    }
  largestCoordinate_ = largest;

  stats_.triangles = n;
  stats_.binaryNodes = static_cast<std::int64_t>(nodes_.size()) - 1;
  stats_.binaryDepth = maxDepth;
  stats_.binaryBuildSeconds = secondsSince(t0);
  if (kind_ != BvhKind::Binary) buildLayout(kind_);
}

bool Bvh::hasLayout(BvhKind kind) const {
  switch (kind) {
    case BvhKind::Binary: return true;
    case BvhKind::Wide4: return !nodes4_.empty();
    case BvhKind::Obb: return !obbNodes_.empty();
  }
  return false;
}

void Bvh::buildLayout(BvhKind kind) {
  if (hasLayout(kind)) return;
  if (kind == BvhKind::Wide4) buildWide4();
  if (kind == BvhKind::Obb) buildObb();
}

void Bvh::buildWide4() {
  const auto t0 = Clock::now();
  nodes4_.clear();
  nodes4_.reserve(nodes_.size() / 2 + 1);
  // Collapses binary node `b` (and its descendants) into Bvh4Node `w`.
  auto collapse = [&](auto&& self, std::int32_t w, std::int32_t b) -> void {
    std::int32_t slot[4];
    int used = 0;
    if (nodes_[b].count > 0) {
      slot[used++] = b;
    } else {
      slot[used++] = nodes_[b].index;
      slot[used++] = nodes_[b].index + 1;
      while (used < 4) {
        int pick = -1;
        double pickArea = -1;
        for (int s = 0; s < used; ++s) {
          const BvhNode& c = nodes_[slot[s]];
          if (c.count == 0 && halfArea(c.lo, c.hi) > pickArea) {
            pick = s;
            pickArea = halfArea(c.lo, c.hi);
          }
        }
        if (pick < 0) break;
        const std::int32_t first = nodes_[slot[pick]].index;
        slot[pick] = first;
        slot[used++] = first + 1;
      }
    }
    Bvh4Node out{};
    for (int s = 0; s < 4; ++s) {
      for (int a = 0; a < 3; ++a) {
        out.lo[a][s] = 1.0f;  // empty slots: an inverted box, and count -1
        out.hi[a][s] = -1.0f;
      }
      out.index[s] = 0;
      out.count[s] = -1;
    }
    for (int s = 0; s < used; ++s) {
      const BvhNode& c = nodes_[slot[s]];
      for (int a = 0; a < 3; ++a) {
        out.lo[a][s] = c.lo[a];
        out.hi[a][s] = c.hi[a];
      }
      out.count[s] = c.count;
      out.index[s] = c.index;
    }
    nodes4_[w] = out;
    for (int s = 0; s < used; ++s) {
      if (nodes_[slot[s]].count > 0) continue;
      const std::int32_t child = static_cast<std::int32_t>(nodes4_.size());
      nodes4_.emplace_back();
      nodes4_[w].index[s] = child;
      self(self, child, slot[s]);
    }
  };
  nodes4_.emplace_back();
  collapse(collapse, 0, 0);
  stats_.wide4Nodes = static_cast<std::int64_t>(nodes4_.size());
  stats_.wide4BuildSeconds = secondsSince(t0);
}

void Bvh::buildObb() {
  const auto t0 = Clock::now();
  const std::int32_t n = static_cast<std::int32_t>(triangles_.size());
  const int maxLeaf = options_.maxLeafSize;
  // Triangle data in the BVH frame (double).
  std::vector<Vec3> p0(n), p1(n), p2(n), cen(n);
  std::vector<double> area(n);
  for (std::int32_t i = 0; i < n; ++i) {
    p0[i] = vertices_B_[triangles_[i][0]] - origin_B_;
    p1[i] = vertices_B_[triangles_[i][1]] - origin_B_;
    p2[i] = vertices_B_[triangles_[i][2]] - origin_B_;
    cen[i] = (p0[i] + p1[i] + p2[i]) / 3.0;
    area[i] = 0.5 * (p1[i] - p0[i]).cross(p2[i] - p0[i]).norm();
  }
  std::vector<std::int32_t> idx(n);
  std::iota(idx.begin(), idx.end(), 0);
  obbNodes_.clear();
  obbNodes_.reserve(static_cast<std::size_t>(2 * n + 2));
  obbNodes_.resize(2);
  obbNodes_[1] = ObbNode{};
  obbNodes_[1].count = -1;
  int maxDepth = 0;

  auto build = [&](auto&& self, std::int32_t node, std::int32_t begin, std::int32_t end, int depth) -> void {
    maxDepth = std::max(maxDepth, depth);
    // Area-weighted covariance of the triangles (Gottschalk et al. 1996, eq. for the convex hull surface).
    double totalArea = 0;
    Vec3 mean = Vec3::Zero();
    Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
    for (std::int32_t k = begin; k < end; ++k) {
      const std::int32_t t = idx[k];
      const double a = area[t];
      totalArea += a;
      mean += a * cen[t];
      second += (a / 12.0) * (9.0 * cen[t] * cen[t].transpose() + p0[t] * p0[t].transpose() +
                              p1[t] * p1[t].transpose() + p2[t] * p2[t].transpose());
    }
    Eigen::Matrix3d cov;
    if (totalArea > 0) {
      mean /= totalArea;
      cov = second / totalArea - mean * mean.transpose();
    } else {  // degenerate triangles only: vertex covariance
      mean.setZero();
      for (std::int32_t k = begin; k < end; ++k) mean += cen[idx[k]];
      mean /= (end - begin);
      cov.setZero();
      for (std::int32_t k = begin; k < end; ++k)
        for (const Vec3* p : {&p0[idx[k]], &p1[idx[k]], &p2[idx[k]]}) cov += (*p - mean) * (*p - mean).transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    Eigen::Matrix3d axes = eig.eigenvectors();  // columns, eigenvalues ascending
    if (eig.info() != Eigen::Success || !axes.allFinite()) axes.setIdentity();
    // Rows a_0 (major) .. a_2 (minor), rounded to float; the box is fitted around the rounded axes.
    Eigen::Matrix3d rows;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) rows(i, j) = static_cast<double>(static_cast<float>(axes(j, 2 - i)));
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (std::int32_t k = begin; k < end; ++k) {
      const std::int32_t t = idx[k];
      for (const Vec3* p : {&p0[t], &p1[t], &p2[t]}) {
        const Vec3 q = rows * *p;
        lo = lo.cwiseMin(q);
        hi = hi.cwiseMax(q);
      }
    }
    ObbNode& out = obbNodes_[node];
    for (int i = 0; i < 3; ++i) {
      // Inflated by the margin, which covers the float rounding of axes, centre and ray (see Bvh.h).
      const double half = 0.5 * (hi[i] - lo[i]) + margin_;
      const double mid = 0.5 * (hi[i] + lo[i]);
      for (int j = 0; j < 3; ++j) out.axis[i][j] = static_cast<float>(rows(i, j) / half);
      out.centre[i] = static_cast<float>(mid / half);
    }
    const std::int32_t count = end - begin;
    if (count <= maxLeaf) {
      out.index = begin;
      out.count = count;
      return;
    }
    // Split at the mean centroid along the major axis; fall back to the other axes, then to the median.
    std::int32_t mid = begin;
    for (int i = 0; i < 3 && (mid == begin || mid == end) && depth < kMaxBuildDepth; ++i) {
      const Vec3 axis = rows.row(i).transpose();
      double m = 0;
      for (std::int32_t k = begin; k < end; ++k) m += axis.dot(cen[idx[k]]);
      m /= count;
      auto it = std::partition(idx.begin() + begin, idx.begin() + end,
                               [&](std::int32_t t) { return axis.dot(cen[t]) < m; });
      mid = static_cast<std::int32_t>(it - idx.begin());
    }
    if (mid == begin || mid == end) {
      const Vec3 axis = rows.row(0).transpose();
      mid = begin + count / 2;
      std::nth_element(idx.begin() + begin, idx.begin() + mid, idx.begin() + end, [&](std::int32_t x, std::int32_t y) {
        const double px = axis.dot(cen[x]), py = axis.dot(cen[y]);
        return px < py || (px == py && x < y);
      });
    }
    const std::int32_t first = static_cast<std::int32_t>(obbNodes_.size());
    obbNodes_.resize(obbNodes_.size() + 2);
    obbNodes_[node].index = first;
    obbNodes_[node].count = 0;
    self(self, first, begin, mid, depth + 1);
    self(self, first + 1, mid, end, depth + 1);
  };
  build(build, 0, 0, n, 0);

  obbOrder_ = idx;
  obbLeafTriangles_.resize(n);
  for (std::int32_t k = 0; k < n; ++k)
    for (int v = 0; v < 3; ++v)
      for (int a = 0; a < 3; ++a) obbLeafTriangles_[k].p[v][a] = vertices_B_[triangles_[obbOrder_[k]][v]][a];
  stats_.obbNodes = static_cast<std::int64_t>(obbNodes_.size()) - 1;
  stats_.obbDepth = maxDepth;
  stats_.obbBuildSeconds = secondsSince(t0);
}

// ---------------------------------------------------------------------------------------------------------------
// Queries

RayHit Bvh::intersect(const Ray& ray, FacingFilter facing, const RayHit& seed) const {
  return intersect(kind_, ray, facing, seed);
}

RayHit Bvh::intersect(BvhKind kind, const Ray& ray, FacingFilter facing, const RayHit& seed) const {
  switch (kind) {
    case BvhKind::Binary: return intersectBinary(ray, facing, seed);
    case BvhKind::Wide4:
      if (nodes4_.empty()) throw std::logic_error("Bvh: the Wide4 layout was not built");
      return intersectWide4(ray, facing, seed);
    case BvhKind::Obb:
      if (obbNodes_.empty()) throw std::logic_error("Bvh: the Obb layout was not built");
      return intersectObb(ray, facing, seed);
  }
  return seed;
}

RayHit Bvh::intersectBinary(const Ray& ray, FacingFilter facing, const RayHit& seed) const {
  RayHit best = seed;
  FloatRay fr;
  if (!makeFloatRay(ray, rootLo_B_, rootHi_B_, origin_B_, reach_, fr)) return best;
  applyBound(best, margin_, fr);
  const WatertightRay wr(ray, facing);
  const float zero = static_cast<float>(-fr.tm);
  const BvhNode* nodes = nodes_.data();
  float tn0, tf0, tn1, tf1;
  if (!slabBox(nodes[0].lo, nodes[0].hi, fr, tn0, tf0)) return best;
  StackEntry stack[kStackSize];
  int sp = 0;
  std::int32_t current = 0;
  for (;;) {
    const BvhNode& node = nodes[current];
    if (node.count > 0) {
      testLeaf(leafTriangles_.data(), order_.data(), node.index, node.count, wr, margin_, best, fr);
    } else {
      const BvhNode* c = nodes + node.index;
      const bool h0 = slabBox(c[0].lo, c[0].hi, fr, tn0, tf0);
      const bool h1 = slabBox(c[1].lo, c[1].hi, fr, tn1, tf1);
      if (h0 && h1) {
        const float k0 = keyOf(tn0, tf0, zero), k1 = keyOf(tn1, tf1, zero);
        if (k0 <= k1) {
          stack[sp++] = {node.index + 1, 0, k1};
          current = node.index;
        } else {
          stack[sp++] = {node.index, 0, k0};
          current = node.index + 1;
        }
        continue;
      }
      if (h0) {
        current = node.index;
        continue;
      }
      if (h1) {
        current = node.index + 1;
        continue;
      }
    }
    do {
      if (sp == 0) return best;
      --sp;
    } while (stack[sp].key > fr.bound);
    current = stack[sp].index;
  }
}

RayHit Bvh::intersectWide4(const Ray& ray, FacingFilter facing, const RayHit& seed) const {
  RayHit best = seed;
  FloatRay fr;
  if (!makeFloatRay(ray, rootLo_B_, rootHi_B_, origin_B_, reach_, fr)) return best;
  applyBound(best, margin_, fr);
  const WatertightRay wr(ray, facing);
  const float zero = static_cast<float>(-fr.tm);
  const Bvh4Node* nodes = nodes4_.data();
  StackEntry stack[kStackSize];
  int sp = 0;
  std::int32_t current = 0;
  for (;;) {
    const Bvh4Node& node = nodes[current];
    // The four child boxes at once (SoA; the compiler vectorises the lanes).
    float tn[4], tf[4];
    {
      const float* nx = r_select(fr.neg[0], node.hi[0], node.lo[0]);
      const float* fx = r_select(fr.neg[0], node.lo[0], node.hi[0]);
      const float* ny = r_select(fr.neg[1], node.hi[1], node.lo[1]);
      const float* fy = r_select(fr.neg[1], node.lo[1], node.hi[1]);
      const float* nz = r_select(fr.neg[2], node.hi[2], node.lo[2]);
      const float* fz = r_select(fr.neg[2], node.lo[2], node.hi[2]);
      for (int k = 0; k < 4; ++k) {
        const float a = nx[k] * fr.inv[0] + fr.oi[0], b = ny[k] * fr.inv[1] + fr.oi[1];
        const float c = nz[k] * fr.inv[2] + fr.oi[2];
        const float e = fx[k] * fr.inv[0] + fr.oi[0], f = fy[k] * fr.inv[1] + fr.oi[1];
        const float g = fz[k] * fr.inv[2] + fr.oi[2];
        tn[k] = std::max(std::max(a, b), std::max(c, fr.lo));
        tf[k] = std::min(std::min(e, f), std::min(g, fr.hi));
      }
    }
    // Push the hit children, farthest first, so that the nearest is popped first.
    StackEntry hits[4];
    int nh = 0;
    for (int k = 0; k < 4; ++k) {
      if (node.count[k] < 0 || !(tn[k] <= tf[k])) continue;
      StackEntry e{node.index[k], node.count[k], keyOf(tn[k], tf[k], zero)};
      int j = nh++;
      while (j > 0 && hits[j - 1].key < e.key) {
        hits[j] = hits[j - 1];
        --j;
      }
      hits[j] = e;
    }
    for (int k = 0; k < nh; ++k) stack[sp++] = hits[k];
    // Pop: leaves are tested at once, the first inner node is descended into.
    for (;;) {
      if (sp == 0) return best;
      const StackEntry e = stack[--sp];
      if (e.key > fr.bound) continue;
      if (e.count > 0) {
        testLeaf(leafTriangles_.data(), order_.data(), e.index, e.count, wr, margin_, best, fr);
        continue;
      }
      current = e.index;
      break;
    }
  }
}

RayHit Bvh::intersectObb(const Ray& ray, FacingFilter facing, const RayHit& seed) const {
  RayHit best = seed;
  FloatRay fr;
  if (!makeFloatRay(ray, rootLo_B_, rootHi_B_, origin_B_, reach_, fr)) return best;
  applyBound(best, margin_, fr);
  const WatertightRay wr(ray, facing);
  const float zero = static_cast<float>(-fr.tm);
  const ObbNode* nodes = obbNodes_.data();
  float tn0, tf0, tn1, tf1;
  if (!slabObb(nodes[0], fr, tn0, tf0)) return best;
  StackEntry stack[kStackSize];
  int sp = 0;
  std::int32_t current = 0;
  for (;;) {
    const ObbNode& node = nodes[current];
    if (node.count > 0) {
      testLeaf(obbLeafTriangles_.data(), obbOrder_.data(), node.index, node.count, wr, margin_, best, fr);
    } else {
      const ObbNode* c = nodes + node.index;
      const bool h0 = slabObb(c[0], fr, tn0, tf0);
      const bool h1 = slabObb(c[1], fr, tn1, tf1);
      if (h0 && h1) {
        const float k0 = keyOf(tn0, tf0, zero), k1 = keyOf(tn1, tf1, zero);
        if (k0 <= k1) {
          stack[sp++] = {node.index + 1, 0, k1};
          current = node.index;
        } else {
          stack[sp++] = {node.index, 0, k0};
          current = node.index + 1;
        }
        continue;
      }
      if (h0) {
        current = node.index;
        continue;
      }
      if (h1) {
        current = node.index + 1;
        continue;
      }
    }
    do {
      if (sp == 0) return best;
      --sp;
    } while (stack[sp].key > fr.bound);
    current = stack[sp].index;
  }
}

bool BvhLeafCandidates::add(const float* lo, const float* hi, std::int32_t firstTriangle, std::int32_t triangleCount) {
  if (count == kBvhBatchCandidates) return false;
  for (int a = 0; a < 3; ++a) {
    this->lo[a][count] = lo[a];
    this->hi[a][count] = hi[a];
  }
  first[count] = firstTriangle;
  triangles[count] = triangleCount;
  ++count;
  return true;
}

bool Bvh::collectLeaves(const float gLo[3], const float gHi[3], BvhLeafCandidates& out) const {
  std::int32_t stack[kStackSize];
  int sp = 0;
  if (!nodes4_.empty()) {
    // Wide tree: the four child boxes against the box at once.
    const Bvh4Node* nodes = nodes4_.data();
    stack[sp++] = 0;
    while (sp > 0) {
      const Bvh4Node& n = nodes[stack[--sp]];
      int mask = 0;
      for (int k = 0; k < 4; ++k) {
        const bool hit = (n.lo[0][k] <= gHi[0]) & (n.hi[0][k] >= gLo[0]) & (n.lo[1][k] <= gHi[1]) &
                         (n.hi[1][k] >= gLo[1]) & (n.lo[2][k] <= gHi[2]) & (n.hi[2][k] >= gLo[2]) & (n.count[k] >= 0);
        mask |= static_cast<int>(hit) << k;
      }
      for (int k = 3; k >= 0; --k) {
        if (!(mask >> k & 1)) continue;
        if (n.count[k] > 0) {
          const float lo[3] = {n.lo[0][k], n.lo[1][k], n.lo[2][k]}, hi[3] = {n.hi[0][k], n.hi[1][k], n.hi[2][k]};
          if (!out.add(lo, hi, n.index[k], n.count[k])) return false;
        } else {
          stack[sp++] = n.index[k];
        }
      }
    }
    return true;
  }
  const BvhNode* nodes = nodes_.data();
  if (overlaps(nodes[0], gLo, gHi)) stack[sp++] = 0;
  while (sp > 0) {
    const BvhNode& n = nodes[stack[--sp]];
    if (n.count > 0) {
      if (!out.add(n.lo, n.hi, n.index, n.count)) return false;
      continue;
    }
    if (overlaps(nodes[n.index + 1], gLo, gHi)) stack[sp++] = n.index + 1;
    if (overlaps(nodes[n.index], gLo, gHi)) stack[sp++] = n.index;
  }
  return true;
}

bool Bvh::collectLeaves(const std::int32_t* roots, int rootCount, const float gLo[3], const float gHi[3],
                        BvhLeafCandidates& out, const float* probeLo, const float* probeHi, bool* probeHit,
                        TriangleKernel kernel) const {
  if (kernel != TriangleKernel::Scalar)
    return collectLeavesSse(roots, rootCount, gLo, gHi, out, probeLo, probeHi, probeHit);
  const BvhNode* nodes = nodes_.data();
  // A node is wanted while it overlaps the box, or the probe box as long as no leaf has been found to.
  bool probing = probeHit && probeLo && probeHi;
  if (probeHit) *probeHit = false;
  auto wanted = [&](const BvhNode& n) {
    return overlaps(n, gLo, gHi) || (probing && overlaps(n, probeLo, probeHi));
  };
  std::int32_t stack[kStackSize];
  for (int r = 0; r < rootCount; ++r) {
    if (!wanted(nodes[roots[r]])) continue;
    int sp = 0;
    stack[sp++] = roots[r];
    while (sp > 0) {
      const BvhNode& n = nodes[stack[--sp]];
      if (n.count > 0) {
        if (probing && overlaps(n, probeLo, probeHi)) {
          *probeHit = true;
          probing = false;
        }
        if (overlaps(n, gLo, gHi) && !out.add(n.lo, n.hi, n.index, n.count)) return false;
        continue;
      }
      const bool h0 = wanted(nodes[n.index]), h1 = wanted(nodes[n.index + 1]);
      if (h1) stack[sp++] = n.index + 1;
      if (h0) stack[sp++] = n.index;
    }
  }
  return true;
}

// collectLeaves() with the box overlaps as SSE compares (the same comparisons, four lanes at once; x86-64 baseline).
bool Bvh::collectLeavesSse(const std::int32_t* roots, int rootCount, const float gLo[3], const float gHi[3],
                           BvhLeafCandidates& out, const float* probeLo, const float* probeHi, bool* probeHit) const {
  const BvhNode* nodes = nodes_.data();
  const __m128 qLo = _mm_setr_ps(gLo[0], gLo[1], gLo[2], 0), qHi = _mm_setr_ps(gHi[0], gHi[1], gHi[2], 0);
  bool probing = probeHit && probeLo && probeHi;
  if (probeHit) *probeHit = false;
  const __m128 pLo = probing ? _mm_setr_ps(probeLo[0], probeLo[1], probeLo[2], 0) : qLo;
  const __m128 pHi = probing ? _mm_setr_ps(probeHi[0], probeHi[1], probeHi[2], 0) : qHi;
  // Bits 0-2: the node overlaps the box; bits 4-6: it overlaps the probe box. Lane 3 (index / count) is ignored.
  auto overlapBits = [&](const BvhNode& n) {
    const __m128 lo = _mm_load_ps(n.lo), hi = _mm_load_ps(n.hi);
    const int box = _mm_movemask_ps(_mm_and_ps(_mm_cmple_ps(lo, qHi), _mm_cmpge_ps(hi, qLo)));
    const int probe = _mm_movemask_ps(_mm_and_ps(_mm_cmple_ps(lo, pHi), _mm_cmpge_ps(hi, pLo)));
    return (box & 7) | (probe & 7) << 4;
  };
  auto wanted = [&](int bits) { return (bits & 7) == 7 || (probing && (bits & 0x70) == 0x70); };
  std::int32_t stack[kStackSize];
  for (int r = 0; r < rootCount; ++r) {
    if (!wanted(overlapBits(nodes[roots[r]]))) continue;
    int sp = 0;
    stack[sp++] = roots[r];
    while (sp > 0) {
      const BvhNode& n = nodes[stack[--sp]];
      if (n.count > 0) {
        const int bits = overlapBits(n);
        if (probing && (bits & 0x70) == 0x70) {
          *probeHit = true;
          probing = false;
        }
        if ((bits & 7) == 7 && !out.add(n.lo, n.hi, n.index, n.count)) return false;
        continue;
      }
      const bool h0 = wanted(overlapBits(nodes[n.index])), h1 = wanted(overlapBits(nodes[n.index + 1]));
      if (h1) stack[sp++] = n.index + 1;
      if (h0) stack[sp++] = n.index;
    }
  }
  return true;
}

void Bvh::intersectBatch(const Ray* rays, const RayHit* seeds, int count, FacingFilter facing, RayHit* hits,
                         TriangleKernel kernel) const {
  if (count > kBvhMaxBatch) {
    for (int first = 0; first < count; first += kBvhMaxBatch)
      intersectBatch(rays + first, seeds ? seeds + first : nullptr, std::min(kBvhMaxBatch, count - first), facing,
                     hits + first, kernel);
    return;
  }
  // 1. The group's box around its segments, each narrowed by its seed (BVH frame). Long or far segments are
  // clipped to the root box first.
  double glo[3] = {INFINITY, INFINITY, INFINITY}, ghi[3] = {-INFINITY, -INFINITY, -INFINITY};
  int liveCount = 0;
  for (int i = 0; i < count; ++i) {
    hits[i] = seeds ? seeds[i] : RayHit{};
    const Ray& ray = rays[i];
    const double bound = hits[i].found() ? std::fabs(hits[i].t) : INFINITY;
    double t0 = std::max(ray.tMin, -bound), t1 = std::min(ray.tMax, bound);
    if (!(t0 <= t1)) continue;
    if (!(t1 - t0 <= reach_)) {
      FloatRay fr;
      if (!makeFloatRay(ray, rootLo_B_, rootHi_B_, origin_B_, reach_, fr)) continue;
      t0 = std::max(fr.c0, -bound);
      t1 = std::min(fr.c1, bound);
      if (!(t0 <= t1)) continue;
    }
    ++liveCount;
    for (int a = 0; a < 3; ++a) {
      const double e0 = ray.origin[a] + t0 * ray.direction[a] - origin_B_[a];
      const double e1 = ray.origin[a] + t1 * ray.direction[a] - origin_B_[a];
      glo[a] = std::min(glo[a], std::min(e0, e1));
      ghi[a] = std::max(ghi[a], std::max(e0, e1));
    }
  }
  if (liveCount == 0) return;
  float gLo[3], gHi[3];
  for (int a = 0; a < 3; ++a) {
    gLo[a] = floatDown(glo[a] - margin_);
    gHi[a] = floatUp(ghi[a] + margin_);
  }
  // 2. The leaves whose boxes overlap the group's box; a spread-out group is halved.
  BvhLeafCandidates candidates;
  if (!collectLeaves(gLo, gHi, candidates)) {
    if (count == 1) {
      hits[0] = intersectBinary(rays[0], facing, hits[0]);
      return;
    }
    RayHit seedCopy[kBvhMaxBatch];
    for (int i = 0; i < count; ++i) seedCopy[i] = hits[i];
    const int half = count / 2;
    intersectBatch(rays, seedCopy, half, facing, hits, kernel);
    intersectBatch(rays + half, seedCopy + half, count - half, facing, hits + half, kernel);
    return;
  }
  // 3. Every segment against those leaves only.
  if (candidates.count > 0) intersectCandidates(rays, hits, count, facing, candidates, hits, kernel);
}

void Bvh::intersectCandidates(const Ray* rays, const RayHit* seeds, int count, FacingFilter facing,
                              const BvhLeafCandidates& c, RayHit* hits, TriangleKernel kernel) const {
  const int nc = c.count;
  kernel = resolveTriangleKernel(kernel);
  if (kernel != TriangleKernel::Scalar) return intersectCandidatesVector(rays, seeds, count, facing, c, hits, kernel);
  alignas(64) std::uint8_t crossed[kBvhBatchCandidates];
  for (int i = 0; i < count; ++i) {
    if (seeds != hits) hits[i] = seeds ? seeds[i] : RayHit{};
    FloatRay r;
    if (!makeFloatRay(rays[i], rootLo_B_, rootHi_B_, origin_B_, reach_, r)) continue;
    applyBound(hits[i], margin_, r);
    // The segment against every candidate box (vectorised), then the triangles of the boxes it crosses.
    const float* nx = r_select(r.neg[0], c.hi[0], c.lo[0]);
    const float* fx = r_select(r.neg[0], c.lo[0], c.hi[0]);
    const float* ny = r_select(r.neg[1], c.hi[1], c.lo[1]);
    const float* fy = r_select(r.neg[1], c.lo[1], c.hi[1]);
    const float* nz = r_select(r.neg[2], c.hi[2], c.lo[2]);
    const float* fz = r_select(r.neg[2], c.lo[2], c.hi[2]);
    const float ix = r.inv[0], iy = r.inv[1], iz = r.inv[2], ox = r.oi[0], oy = r.oi[1], oz = r.oi[2];
    const float lo = r.lo, hi = r.hi;
    int any = 0;
    for (int j = 0; j < nc; ++j) {
      const float tn = std::max(std::max(nx[j] * ix + ox, ny[j] * iy + oy), std::max(nz[j] * iz + oz, lo));
      const float tf = std::min(std::min(fx[j] * ix + ox, fy[j] * iy + oy), std::min(fz[j] * iz + oz, hi));
      crossed[j] = tn <= tf;
      any |= crossed[j];
    }
    if (!any) continue;
    const WatertightRay wr(rays[i], facing);
    for (int j = 0; j < nc; ++j) {
      if (!crossed[j]) continue;
      for (std::int32_t k = c.first[j]; k < c.first[j] + c.triangles[j]; ++k)
        intersectTriangle(wr, leafTriangles_[k].p[0], leafTriangles_[k].p[1], leafTriangles_[k].p[2], order_[k], hits[i]);
    }
  }
}

// The same answers as the scalar loop above: blocks of 16 segments, one per lane, against every candidate box at
// once (the same float slab test), then all the (segment, triangle) pairs of the crossed boxes through the vector
// watertight test, reduced in the (total) nearest-hit order.
void Bvh::intersectCandidatesVector(const Ray* rays, const RayHit* seeds, int count, FacingFilter facing,
                                    const BvhLeafCandidates& c, RayHit* hits, TriangleKernel kernel) const {
  const int nc = c.count;
  const bool opposing = facing == FacingFilter::Opposing;
  SegmentBlock block;
  alignas(64) std::uint32_t mask[kBvhBatchCandidates];
  WatertightRay wr[SegmentBlock::kLanes];
  WatertightPairs pairs;
  for (int first = 0; first < count; first += SegmentBlock::kLanes) {
    const int lanes = std::min(SegmentBlock::kLanes, count - first);
    for (int i = 0; i < SegmentBlock::kLanes; ++i) {
      block.clear(i);
      if (i >= lanes) continue;
      RayHit& hit = hits[first + i];
      if (seeds != hits) hit = seeds ? seeds[first + i] : RayHit{};
      FloatRay r;
      if (!makeFloatRay(rays[first + i], rootLo_B_, rootHi_B_, origin_B_, reach_, r)) continue;
      applyBound(hit, margin_, r);
      for (int a = 0; a < 3; ++a) {
        block.inv[a][i] = r.inv[a];
        block.oi[a][i] = r.oi[a];
      }
      block.lo[i] = r.lo;
      block.hi[i] = r.hi;
    }
    std::uint32_t any = block.crossedMasks(c.lo, c.hi, nc, mask, kernel);
    if (!any) continue;
    // Start loading the crossed leaves' triangles (mostly not in cache) while the segments' shears are computed.
    for (int j = 0; j < nc; ++j) {
      if (!mask[j]) continue;
      const char* p = reinterpret_cast<const char*>(leafTriangles_.data() + c.first[j]);
      const char* end = reinterpret_cast<const char*>(leafTriangles_.data() + c.first[j] + c.triangles[j]);
      for (; p < end; p += 64) __builtin_prefetch(p);
    }
    for (std::uint32_t bits = any; bits; bits &= bits - 1) {
      const int i = __builtin_ctz(bits);
      wr[i] = WatertightRay(rays[first + i], facing);
    }
    for (int j = 0; j < nc; ++j) {
      for (std::uint32_t bits = mask[j]; bits; bits &= bits - 1) {
        const int i = __builtin_ctz(bits);
        for (std::int32_t k = c.first[j]; k < c.first[j] + c.triangles[j]; ++k) {
          if (pairs.full()) {
            pairs.test(opposing, kernel);
            pairs.reduce(hits);
          }
          const LeafTriangle& l = leafTriangles_[k];
          pairs.add(wr[i], first + i, l.p[0], l.p[1], l.p[2], order_[k]);
        }
      }
    }
  }
  if (pairs.count > 0) {
    pairs.test(opposing, kernel);
    pairs.reduce(hits);
  }
}

}  // namespace kneesim::geometry
