#include "geometry/BvhComparisonLayouts.h"

#include "geometry/BvhFloatRay.h"
#include "geometry/BvhTraversalKernels.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>

namespace kneesim::geometry {

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

using bvh_float_ray::FloatRay;
using bvh_float_ray::kTinyDirection;
using bvh_traversal::keyOf;
using bvh_traversal::kMaxBuildDepth;
using bvh_traversal::kStackSize;
using bvh_traversal::StackEntry;
using bvh_traversal::testLeaf;

double halfArea(const float lo[3], const float hi[3]) {
  const double ex = double(hi[0]) - lo[0], ey = double(hi[1]) - lo[1], ez = double(hi[2]) - lo[2];
  return ex * ey + ey * ez + ez * ex;
}

// The segment's piece [tn, tf] inside the oriented box (its [-1, 1]^3 after the node's axis map).
bool slabObb(const ObbNode& n, const FloatRay& r, float& tn, float& tf) {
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

}  // namespace

// ---- 4-wide ----

WideBvh4::WideBvh4(const Bvh& binary) : binary_(binary) {
  const auto t0 = Clock::now();
  const CacheLineVector<BvhNode>& nodes = binary.nodes();
  nodes_.reserve(nodes.size() / 2 + 1);
  // Collapses binary node `b` (and its descendants) into Bvh4Node `w`.
  auto collapse = [&](auto&& self, std::int32_t w, std::int32_t b) -> void {
    std::int32_t slot[4];
    int used = 0;
    if (nodes[b].count > 0) {
      slot[used++] = b;
    } else {
      slot[used++] = nodes[b].index;
      slot[used++] = nodes[b].index + 1;
      while (used < 4) {
        int pick = -1;
        double pickArea = -1;
        for (int s = 0; s < used; ++s) {
          const BvhNode& c = nodes[slot[s]];
          if (c.count == 0 && halfArea(c.lo, c.hi) > pickArea) {
            pick = s;
            pickArea = halfArea(c.lo, c.hi);
          }
        }
        if (pick < 0) break;
        const std::int32_t first = nodes[slot[pick]].index;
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
      const BvhNode& c = nodes[slot[s]];
      for (int a = 0; a < 3; ++a) {
        out.lo[a][s] = c.lo[a];
        out.hi[a][s] = c.hi[a];
      }
      out.count[s] = c.count;
      out.index[s] = c.index;
    }
    nodes_[w] = out;
    for (int s = 0; s < used; ++s) {
      if (nodes[slot[s]].count > 0) continue;
      const std::int32_t child = static_cast<std::int32_t>(nodes_.size());
      nodes_.emplace_back();
      nodes_[w].index[s] = child;
      self(self, child, slot[s]);
    }
  };
  nodes_.emplace_back();
  collapse(collapse, 0, 0);
  buildSeconds_ = secondsSince(t0);
}

RayHit WideBvh4::intersect(const Ray& ray, FacingFilter facing, const RayHit& seed) const {
  const Bvh& B = binary_;
  RayHit best = seed;
  FloatRay fr;
  if (!bvh_traversal::startSegment(B, ray, best, fr)) return best;
  const WatertightRay wr(ray, facing);
  const float zero = static_cast<float>(-fr.tm);
  const Bvh4Node* nodes = nodes_.data();
  StackEntry stack[kStackSize];
  int sp = 0;
  std::int32_t current = 0;
  for (;;) {
    const Bvh4Node& node = nodes[current];
    // The four child boxes at once (SoA; the compiler vectorises the lanes).
    float tn[4], tf[4];
    bvh_traversal::slabBoxes(node.lo, node.hi, 4, fr, tn, tf);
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
        testLeaf(B.leafTriangles().data(), B.triangleOrder().data(), e.index, e.count, wr, B.margin(), best, fr);
        continue;
      }
      current = e.index;
      break;
    }
  }
}

void WideBvh4::intersectBatch(const Ray* rays, const RayHit* seeds, int count, FacingFilter facing,
                              RayHit* hits) const {
  if (count > kBvhMaxBatch) {
    for (int first = 0; first < count; first += kBvhMaxBatch)
      intersectBatch(rays + first, seeds ? seeds + first : nullptr, std::min(kBvhMaxBatch, count - first), facing,
                     hits + first);
    return;
  }
  for (int i = 0; i < count; ++i) hits[i] = seeds ? seeds[i] : RayHit{};
  float lo[3], hi[3];
  if (!binary_.segmentsBox(rays, hits, count, lo, hi)) return;
  BvhLeafCandidates candidates;
  if (!collectLeaves(lo, hi, candidates)) {
    if (count == 1) {
      hits[0] = binary_.intersect(rays[0], facing, hits[0]);
      return;
    }
    RayHit seedCopy[kBvhMaxBatch];
    for (int i = 0; i < count; ++i) seedCopy[i] = hits[i];
    const int half = count / 2;
    intersectBatch(rays, seedCopy, half, facing, hits);
    intersectBatch(rays + half, seedCopy + half, count - half, facing, hits + half);
    return;
  }
  if (candidates.count > 0) binary_.intersectCandidates(rays, hits, count, facing, candidates, hits);
}

bool WideBvh4::collectLeaves(const float gLo[3], const float gHi[3], BvhLeafCandidates& out) const {
  std::int32_t stack[kStackSize];
  int sp = 0;
  {
    const Bvh4Node* nodes = nodes_.data();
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
}

// ---- OBB ----

ObbTree::ObbTree(const TriangleMesh& mesh, const Bvh& frame) : frame_(frame) {
  const auto t0 = Clock::now();
  const std::vector<Vec3>& vertices_B = mesh.vertices_B;
  const std::vector<Tri>& triangles = mesh.triangles;
  const Vec3& origin_B = frame.origin();
  const double margin = frame.margin();
  const std::int32_t n = static_cast<std::int32_t>(triangles.size());
  const int maxLeaf = frame.options().maxLeafSize;
  // Triangle data in the BVH frame (double).
  std::vector<Vec3> p0(n), p1(n), p2(n), cen(n);
  std::vector<double> area(n);
  for (std::int32_t i = 0; i < n; ++i) {
    p0[i] = vertices_B[triangles[i][0]] - origin_B;
    p1[i] = vertices_B[triangles[i][1]] - origin_B;
    p2[i] = vertices_B[triangles[i][2]] - origin_B;
    cen[i] = (p0[i] + p1[i] + p2[i]) / 3.0;
    area[i] = 0.5 * (p1[i] - p0[i]).cross(p2[i] - p0[i]).norm();
  }
  std::vector<std::int32_t> idx(n);
  std::iota(idx.begin(), idx.end(), 0);
  nodes_.clear();
  nodes_.reserve(static_cast<std::size_t>(2 * n + 2));
  nodes_.resize(2);
  nodes_[1] = ObbNode{};
  nodes_[1].count = -1;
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
    ObbNode& out = nodes_[node];
    for (int i = 0; i < 3; ++i) {
      // Inflated by the margin, which covers the float rounding of axes, centre and ray (see Bvh.h).
      const double half = 0.5 * (hi[i] - lo[i]) + margin;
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
    const std::int32_t first = static_cast<std::int32_t>(nodes_.size());
    nodes_.resize(nodes_.size() + 2);
    nodes_[node].index = first;
    nodes_[node].count = 0;
    self(self, first, begin, mid, depth + 1);
    self(self, first + 1, mid, end, depth + 1);
  };
  build(build, 0, 0, n, 0);

  order_ = idx;
  leafTriangles_.resize(n);
  for (std::int32_t k = 0; k < n; ++k)
    for (int v = 0; v < 3; ++v)
      for (int a = 0; a < 3; ++a) leafTriangles_[k].p[v][a] = vertices_B[triangles[order_[k]][v]][a];
  depth_ = maxDepth;
  buildSeconds_ = secondsSince(t0);
}

RayHit ObbTree::intersect(const Ray& ray, FacingFilter facing, const RayHit& seed) const {
  RayHit best = seed;
  FloatRay fr;
  if (!bvh_traversal::startSegment(frame_, ray, best, fr)) return best;
  bvh_traversal::nearestHitBinary(nodes_.data(), slabObb, leafTriangles_.data(), order_.data(), WatertightRay(ray, facing),
                                  frame_.margin(), best, fr);
  return best;
}

}  // namespace kneesim::geometry
