#include "geometry/ContactRayTree.h"

#include "geometry/BoundingBox.h"
#include "geometry/BvhRounding.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace kneesim::geometry {

namespace {

constexpr int kFrontierSize = 8192;  // target nodes held by one traversal's frontiers at most
constexpr int kLocalStack = 256;

using bvh_rounding::floatDown;
using bvh_rounding::floatUp;

inline float extent(const BvhNode& n) {
  return std::max(std::max(n.hi[0] - n.lo[0], n.hi[1] - n.lo[1]), n.hi[2] - n.lo[2]);
}

struct Traversal {
  const ContactRayTree::Node* nodes;
  const ContactRayTree::PartBoxes* parts;
  bool hasFar;
  const Bvh* target;
  Eigen::Matrix3d R, absR;
  Vec3 p;  // p_TC - target origin: casting origin in the target's BVH frame
  double margin;
  ContactRayTree::BatchFunction fn;
  void* context;
  std::int32_t frontier[kFrontierSize];

  void boxOf(const Vec3& centre_C, const Vec3& half_C, float lo[3], float hi[3]) const {
    const Vec3 c = R * centre_C + p;
    const Vec3 h = absR * half_C;
    for (int i = 0; i < 3; ++i) {
      lo[i] = floatDown(c[i] - h[i] - margin);
      hi[i] = floatUp(c[i] + h[i] + margin);
    }
  }

  // Visits casting node a with the target frontier [fBegin, fEnd).
  void visit(std::int32_t a, int fBegin, int fEnd) {
    const ContactRayTree::Node& cn = nodes[a];
    float lo[3], hi[3];
    boxOf(cn.centre_C, cn.half_C, lo, hi);
    const float size = std::max(std::max(hi[0] - lo[0], hi[1] - lo[1]), hi[2] - lo[2]);
    const BvhNode* tn = target->nodes().data();
    // Refine the frontier against this box: drop what misses it, open target nodes larger than it.
    int top = fEnd;
    std::int32_t stack[kLocalStack];
    for (int f = fBegin; f < fEnd; ++f) {
      int sp = 0;
      stack[sp++] = frontier[f];
      while (sp > 0) {
        const std::int32_t g = stack[--sp];
        const BvhNode& n = tn[g];
        if (!overlaps(n, lo, hi)) continue;
        if (n.count > 0 || extent(n) <= size) {
          if (top == kFrontierSize) return report(a, Root);
          frontier[top++] = g;
          continue;
        }
        if (sp + 2 > kLocalStack) return report(a, Root);
        stack[sp++] = n.index + 1;
        stack[sp++] = n.index;
      }
    }
    if (top == fEnd) return report(a, Nothing);
    if (cn.group) return batches(a, ContactRayTree::Frontier{frontier + fEnd, top - fEnd});
    visit(a + 1, fEnd, top);
    visit(cn.second, fEnd, top);
  }

  enum Report { Nothing, Root };
  // Every batch below casting node a, with no frontier (nothing near) or the target root (buffers too small).
  void report(std::int32_t a, Report what) {
    static const std::int32_t kRoot = 0;
    batches(a, what == Root ? ContactRayTree::Frontier{&kRoot, 1} : ContactRayTree::Frontier{});
  }

  // Every batch below casting node a, with the frontier f.
  void batches(std::int32_t a, const ContactRayTree::Frontier& f) {
    const ContactRayTree::Node& cn = nodes[a];
    if (cn.second >= 0) {
      batches(a + 1, f);
      batches(cn.second, f);
      return;
    }
    ContactRayTree::Batch b;
    b.begin = cn.begin;
    b.end = cn.end;
    b.frontier = f;
    if (f.count > 0) {
      const ContactRayTree::PartBoxes& pb = parts[a];
      boxOf(pb.nearCentre_C, pb.nearHalf_C, b.nearLo, b.nearHi);
      b.hasFar = hasFar;
      if (b.hasFar) boxOf(pb.farCentre_C, pb.farHalf_C, b.farLo, b.farHi);
    }
    fn(context, b);
  }
};

}  // namespace

ContactRayTree::ContactRayTree(const TriangleMesh& casting, const Bvh& castingBvh, double tMin, double tMax,
                               double nearLimit, int groupSize, int batchSize, int workSize) {
  if (groupSize < 1 || groupSize > kBvhMaxBatch || batchSize < 1 || batchSize > groupSize)
    throw std::invalid_argument("ContactRayTree: need 1 <= batchSize <= groupSize <= " + std::to_string(kBvhMaxBatch));
  if (workSize < 1) throw std::invalid_argument("ContactRayTree: workSize must be >= 1");
  if (!(tMin <= tMax) || !std::isfinite(tMin) || !std::isfinite(tMax))
    throw std::invalid_argument("ContactRayTree: the segment interval must be finite with tMin <= tMax");
  const double nearMin = std::max(tMin, -nearLimit), nearMax = std::min(tMax, nearLimit);
  if (!(nearLimit > 0) || !(nearMin <= nearMax))
    throw std::invalid_argument("ContactRayTree: nearLimit must be > 0 and leave a near part of the segments");
  const bool farBelow = tMin < -nearLimit, farAbove = tMax > nearLimit;
  hasFar_ = farBelow || farAbove;
  const auto& nodes = castingBvh.nodes();
  const auto& order = castingBvh.triangleOrder();
  if (order.size() != casting.triangles.size() || casting.centroids_B.size() != casting.triangles.size())
    throw std::invalid_argument("ContactRayTree: the BVH does not belong to this (finalized) mesh");
  const std::size_t nn = nodes.size();
  // Boxes (whole segments, near parts, far parts) and ranges of every casting node, bottom-up.
  struct Box : BoundingBox {
    Vec3 centre() const { return 0.5 * (lo + hi); }
    Vec3 half() const {  // padded to cover the rounding of the centre and half extents
      return 0.5 * (hi - lo) + Vec3::Constant(1e-12 * (1 + hi.cwiseAbs().maxCoeff()));
    }
  };
  std::vector<Box> whole(nn), nearPart(nn), farPart(nn);
  std::vector<std::int32_t> begin(nn, 0), end(nn, 0);
  auto build = [&](auto&& self, std::int32_t a) -> void {
    const BvhNode& n = nodes[a];
    if (n.count > 0) {
      begin[a] = n.index;
      end[a] = n.index + n.count;
      for (std::int32_t k = n.index; k < n.index + n.count; ++k) {
        const std::int32_t i = order[k];
        auto at = [&](double t) { return Vec3(casting.centroids_B[i] + t * casting.normals_B[i]); };
        whole[a].grow(at(tMin));
        whole[a].grow(at(tMax));
        nearPart[a].grow(at(nearMin));
        nearPart[a].grow(at(nearMax));
        if (farBelow) farPart[a].grow(at(tMin)), farPart[a].grow(at(-nearLimit));
        if (farAbove) farPart[a].grow(at(nearLimit)), farPart[a].grow(at(tMax));
      }
    } else {
      self(self, n.index);
      self(self, n.index + 1);
      begin[a] = begin[n.index];
      end[a] = end[n.index + 1];
      for (std::int32_t c : {n.index, n.index + 1}) {
        whole[a].grow(whole[c]);
        nearPart[a].grow(nearPart[c]);
        farPart[a].grow(farPart[c]);
      }
    }
  };
  build(build, 0);
  // The nodes down to the batches, depth-first; work units: the highest subtrees of at most workSize segments.
  auto flatten = [&](auto&& self, std::int32_t a, bool inWork) -> void {
    const std::int32_t k = static_cast<std::int32_t>(nodes_.size());
    const std::int32_t count = end[a] - begin[a];
    const bool leaf = nodes[a].count > 0;
    const bool batch = leaf || count <= batchSize;
    if (!inWork && (leaf || count <= workSize)) {
      work_.push_back(k);
      inWork = true;
    }
    nodes_.push_back(Node{whole[a].centre(), whole[a].half(), begin[a], end[a], -1, leaf || count <= groupSize});
    parts_.push_back(PartBoxes{nearPart[a].centre(), nearPart[a].half(), Vec3::Zero(), Vec3::Zero()});
    if (hasFar_) {
      parts_.back().farCentre_C = farPart[a].centre();
      parts_.back().farHalf_C = farPart[a].half();
    }
    if (batch) return;
    self(self, nodes[a].index, inWork);
    nodes_[k].second = static_cast<std::int32_t>(nodes_.size());
    self(self, nodes[a].index + 1, inWork);
  };
  flatten(flatten, 0, false);
}

void ContactRayTree::traverse(int k, const Bvh& target, const Eigen::Matrix3d& R_TC, const Vec3& p_TC,
                              BatchFunction fn, void* context, double inflation) const {
  Traversal t;
  t.nodes = nodes_.data();
  t.parts = parts_.data();
  t.hasFar = hasFar_;
  t.target = &target;
  t.R = R_TC;
  t.absR = R_TC.cwiseAbs();
  t.p = p_TC - target.origin();
  t.margin = target.margin() + inflation;
  t.fn = fn;
  t.context = context;
  t.frontier[0] = 0;  // the target root
  t.visit(work_[k], 0, 1);
}

}  // namespace kneesim::geometry
