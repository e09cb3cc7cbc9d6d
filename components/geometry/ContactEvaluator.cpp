#include "geometry/ContactEvaluator.h"

#include "geometry/BoundaryDistance.h"
#include "geometry/RayCoherence.h"
#include "geometry/RayQuery.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace kneesim::geometry {

std::vector<std::int32_t> regionLabelsFromPlanes(const TriangleMesh& casting, const std::vector<RegionPlane>& planes) {
  if (planes.size() > 16) throw std::invalid_argument("regionLabelsFromPlanes: at most 16 planes");
  if (casting.centroids_B.size() != casting.triangles.size())
    throw std::invalid_argument("regionLabelsFromPlanes: mesh is not finalized (call finalizeMesh)");
  std::vector<std::int32_t> labels(casting.triangles.size(), 0);
  for (std::size_t i = 0; i < labels.size(); ++i)
    for (std::size_t k = 0; k < planes.size(); ++k)
      if (planes[k].normal_B.dot(casting.centroids_B[i]) > planes[k].offset) labels[i] |= 1 << k;
  return labels;
}

namespace {

// |t| bound of the near parts of the segments t in [-maxProximity, -minProximity] (infinite: one pass). Two passes
// only pay where the target's leaves are small beside the near part (bench/README.md): with larger leaves the near
// parts' boxes meet the same leaves as the whole segments'.
// The mean over the target's leaves of their largest box extent [m].
double meanLeafExtent(const Bvh& target) {
  double extentSum = 0;
  long leaves = 0;
  for (const BvhNode& n : target.nodes()) {
    if (n.count <= 0) continue;
    extentSum += std::max({double(n.hi[0]) - n.lo[0], double(n.hi[1]) - n.lo[1], double(n.hi[2]) - n.lo[2]});
    ++leaves;
  }
  return leaves > 0 ? extentSum / leaves : 0.0;
}

double nearLimitOf(const ContactOptions& o, double leafExtent) {
  const double tMin = -o.maxProximity, tMax = -o.minProximity;
  if (!(o.nearFraction > 0 && o.nearFraction < 1) || !(tMin < tMax)) return std::numeric_limits<double>::infinity();
  const double nearLength = o.nearFraction * (tMax - tMin);
  if (!(leafExtent < nearLength)) return std::numeric_limits<double>::infinity();
  const double nearest = tMin <= 0 && tMax >= 0 ? 0.0 : std::min(std::fabs(tMin), std::fabs(tMax));
  return nearest + nearLength;
}

double slackForLeafExtent(double leafExtent) { return std::clamp(0.2 * leafExtent, 7.5e-5, 1.5e-4); }

}  // namespace

double autoCoherenceSlack(const Bvh& target) { return slackForLeafExtent(meanLeafExtent(target)); }

void checkCommonContactOptions(const ContactOptions& options, const ContactSurface& casting, const std::string& who) {
  if (!std::isfinite(options.minProximity) || !std::isfinite(options.maxProximity) ||
      !(options.maxProximity > options.minProximity))
    throw std::invalid_argument(who + "maxProximity must be finite and > minProximity, got minProximity " +
                                std::to_string(options.minProximity) + " and maxProximity " +
                                std::to_string(options.maxProximity));
  if (!(options.topFraction > 0 && options.topFraction <= 1))
    throw std::invalid_argument(who + "topFraction must be in (0, 1], got " + std::to_string(options.topFraction));
  const std::size_t n = casting.triangleCount();
  for (std::size_t i = 0; i < n; ++i)
    if (!(casting.thickness()[i] > 0))
      throw std::invalid_argument(who + "the casting surface's thickness of triangle " + std::to_string(i) +
                                  " must be > 0 [m] (only a target may be rigid)");
  if (options.regionCount < 0) throw std::invalid_argument(who + "regionCount must be >= 0");
  if (!options.regionLabels.empty() || options.regionCount > 0) {
    if (options.regionLabels.size() != n)
      throw std::invalid_argument(who + "regionLabels has " + std::to_string(options.regionLabels.size()) +
                                  " entries for " + std::to_string(n) + " casting triangles");
    for (std::size_t i = 0; i < n; ++i)
      if (options.regionLabels[i] < 0 || options.regionLabels[i] >= options.regionCount)
        throw std::invalid_argument(who + "regionLabels[" + std::to_string(i) + "] = " +
                                    std::to_string(options.regionLabels[i]) + " is outside [0, regionCount = " +
                                    std::to_string(options.regionCount) + ")");
  }
}

ContactEvaluator::ContactEvaluator(const ContactSurface& casting, const ContactSurface& target, ContactOptions options,
                                   std::shared_ptr<ContactThreadPool> pool)
    : casting_(casting),
      target_(target),
      options_(std::move(options)),
      pool_(std::move(pool)),
      leafExtent_(meanLeafExtent(target.bvh())),
      nearLimit_(nearLimitOf(options_, leafExtent_)),
      rayTree_(casting.mesh(), casting.bvh(), -options_.maxProximity, -options_.minProximity, nearLimit_,
               std::clamp(std::max(options_.batchSize, options_.treeGroupSize), 1, kBvhMaxBatch),
               std::clamp(options_.batchSize, 1, kBvhMaxBatch), kContactChunkSize) {
  const std::string who = "ContactEvaluator(" + casting.mesh().sourceFile + " -> " + target.mesh().sourceFile + "): ";
  checkCommonContactOptions(options_, casting, who);
  const std::size_t n = casting.triangleCount();
  if (options_.batchSize < 1 || options_.batchSize > kBvhMaxBatch)
    throw std::invalid_argument(who + "batchSize must be in [1, " + std::to_string(kBvhMaxBatch) + "], got " +
                                std::to_string(options_.batchSize));
  if (options_.treeGroupSize < options_.batchSize || options_.treeGroupSize > kBvhMaxBatch)
    throw std::invalid_argument(who + "treeGroupSize must be in [batchSize, " + std::to_string(kBvhMaxBatch) +
                                "], got " + std::to_string(options_.treeGroupSize));
  if (!(options_.nearFraction > 0))
    throw std::invalid_argument(who + "nearFraction must be > 0, got " + std::to_string(options_.nearFraction));
  if (!std::isfinite(options_.coherenceSlack))
    throw std::invalid_argument(who + "coherenceSlack must be finite (>= 0 [m], or < 0 for automatic), got " +
                                std::to_string(options_.coherenceSlack));
  slack_ = options_.coherenceSlack >= 0 ? options_.coherenceSlack : slackForLeafExtent(leafExtent_);
  if (!pool_) {
    if (options_.threadCount < 1)
      throw std::invalid_argument(who + "threadCount must be >= 1, got " + std::to_string(options_.threadCount));
    pool_ = std::make_shared<ContactThreadPool>(options_.threadCount);
  }
  chunkCount_ = rayTree_.workCount();
  // Per-segment triangle lists pay where the target's triangles are large beside the slack and the mesh fits in
  // cache: measured faster at 13,000 triangles (leaves ~1.4 mm), equal or slower at 52,000, slower from 130,000.
  listTriangles_ = options_.coherencePlan == CoherencePlan::Triangles ||
                   (options_.coherencePlan == CoherencePlan::Auto && leafExtent_ >= 1e-3);
  const std::vector<std::int32_t>& order = casting.bvh().triangleOrder();
  const TriangleMesh& m = casting.mesh();
  cast_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::int32_t i = order[k];
    cast_[k] = CastTriangle{m.centroids_B[i], m.normals_B[i], m.areas[i], casting.thickness()[i], i,
                            options_.regionCount > 0 ? options_.regionLabels[i] : 0, std::sqrt(m.areas[i])};
  }
  if (options_.rimFade) {
    // Exact distances up to the widest fade and the longest target edge: the corners of a target triangle at the
    // rim are within one edge of it, so the interpolated distance over that triangle is the true one (for a
    // straight rim), and a triangle whose corners are all capped is beyond every fade.
    double cap = 0;
    for (const CastTriangle& c : cast_) cap = std::max(cap, c.fadeWidth);
    const TriangleMesh& t = target.mesh();
    for (const Tri& f : t.triangles)
      for (int c = 0; c < 3; ++c)
        cap = std::max(cap, (t.vertices_B[static_cast<std::size_t>(f[c])] - t.vertices_B[static_cast<std::size_t>(f[(c + 1) % 3])]).norm());
    if (cap > 0) rimDistance_ = distanceToOpenBoundary(t, cap);
  }
  pressureAt_.assign(n, 0.0);
  depthAt_.assign(n, 0.0);
  hitAt_.assign(n, -1);
  clearAt_.assign(n, 0);
  plans_.resize(static_cast<std::size_t>(chunkCount_));
  pressure_.assign(n, 0.0);
  depth_.assign(n, 0.0);
  hitTriangle_.assign(n, -1);
  contactPressures_.assign(n, 0.0);
  partials_.assign(static_cast<std::size_t>(chunkCount_), Partial{});
  regionPartials_.assign(static_cast<std::size_t>(chunkCount_) * options_.regionCount, Partial{});
  result_.regions.assign(static_cast<std::size_t>(options_.regionCount), ContactRegionResult{});
}

void ContactEvaluator::resetCoherence() {
  std::fill(hitAt_.begin(), hitAt_.end(), -1);
  std::fill(clearAt_.begin(), clearAt_.end(), 0);
  haveHits_ = false;
  planValid_ = false;
  unusedRefreshes_ = pauseLeft_ = 0;
}

const std::vector<double>& ContactEvaluator::pressure() const {
  if (!(gathered_ & 1))
    for (std::size_t k = 0; k < cast_.size(); ++k) pressure_[cast_[k].triangle] = pressureAt_[k];
  gathered_ |= 1;
  return pressure_;
}
const std::vector<double>& ContactEvaluator::depth() const {
  if (!(gathered_ & 2))
    for (std::size_t k = 0; k < cast_.size(); ++k) depth_[cast_[k].triangle] = depthAt_[k];
  gathered_ |= 2;
  return depth_;
}
const std::vector<std::int32_t>& ContactEvaluator::targetTriangle() const {
  if (!(gathered_ & 4))
    for (std::size_t k = 0; k < cast_.size(); ++k) hitTriangle_[cast_[k].triangle] = hitAt_[k];
  gathered_ |= 4;
  return hitTriangle_;
}

struct ContactEvaluator::ChunkState {
  ContactEvaluator* self;
  Partial sum;
  Partial* regionSum;
  double* pressures;  // this unit's in-contact pressures
  ChunkPlan* record = nullptr;  // a refresh: the coherent plan recorded for this unit
  Ray rays[kBvhMaxBatch];
  RayHit hits[kBvhMaxBatch];
  Ray parts[kBvhMaxBatch];        // the part of each segment searched in a pass
  RayHit partHits[kBvhMaxBatch];
  int index[kBvhMaxBatch];        // pass 2: which segments
  std::int32_t listFirst[kBvhMaxBatch], listCount[kBvhMaxBatch];  // listed triangles of each segment's part
  std::int32_t nearCounts[kBvhMaxBatch], farCounts[kBvhMaxBatch];  // a collection: list lengths per segment
  BvhLeafCandidates candidates;     // near parts (or whole segments)
  BvhLeafCandidates farCandidates;  // far parts
};

inline Ray ContactEvaluator::segmentAt(std::int32_t position) const {
  const CastTriangle& tri = cast_[position];
  Ray ray;
  ray.origin = R_TC_ * tri.c_C + p_TC_;
  ray.direction = R_TC_ * tri.n_C;
  ray.tMin = -options_.maxProximity;
  ray.tMax = -options_.minProximity;
  return ray;
}

inline Ray ContactEvaluator::nearPartOf(const Ray& segment) const {
  Ray part = segment;
  part.tMin = std::max(-options_.maxProximity, -nearLimit_);
  part.tMax = std::min(-options_.minProximity, nearLimit_);
  return part;
}

inline Ray ContactEvaluator::farPartOf(const Ray& segment) const {
  Ray part = segment;
  // Reaching beyond one end of the near part only: the far part is that piece; beyond both: the whole segment.
  if (!(-options_.minProximity > nearLimit_)) part.tMax = -nearLimit_;
  if (!(-options_.maxProximity < -nearLimit_)) part.tMin = nearLimit_;
  return part;
}

void ContactEvaluator::batchCallback(void* context, const ContactRayTree::Batch& batch) {
  ChunkState& state = *static_cast<ChunkState*>(context);
  state.self->evaluateGroup(state, batch.begin, batch.end, &batch);
}

// A batch's segments in two parts: first the near parts, |t| <= nearLimit_, then, for the segments with no hit
// there, the far parts. Exact: a hit found in the first pass has |t| <= nearLimit_, and every triangle that could
// come before it (smaller |t|) lies on the near part too. near: every target leaf near the near parts (nullptr:
// query from the root); far: where the far parts' leaves come from.
void ContactEvaluator::castNearThenFar(ChunkState& state, int m, const BvhLeafCandidates* near, const FarSearch& far) {
  const Bvh& bvh = target_.bvh();
  const Ray* rays = state.rays;
  RayHit* hits = state.hits;
  Ray* parts = state.parts;
  for (int q = 0; q < m; ++q) parts[q] = nearPartOf(rays[q]);
  if (!near)
    bvh.intersectBatch(parts, nullptr, m, FacingFilter::Opposing, hits, options_.triangleKernel);
  else if (near->count > 0)
    bvh.intersectCandidates(parts, nullptr, m, FacingFilter::Opposing, *near, hits, options_.triangleKernel);
  else
    for (int q = 0; q < m; ++q) hits[q] = RayHit{};
  if (far.kind == FarSearch::None) return;
  int count = 0;
  for (int q = 0; q < m; ++q) {
    if (hits[q].found()) continue;
    parts[count] = farPartOf(rays[q]);
    state.index[count++] = q;
  }
  if (count == 0) return;
  const BvhLeafCandidates* leaves = &state.farCandidates;
  if (far.kind == FarSearch::Root || (far.kind == FarSearch::Frontier && !collectFarLeaves(state, *far.batch)))
    leaves = nullptr;
  if (!leaves)
    bvh.intersectBatch(parts, nullptr, count, FacingFilter::Opposing, state.partHits, options_.triangleKernel);
  else if (leaves->count > 0)
    bvh.intersectCandidates(parts, nullptr, count, FacingFilter::Opposing, *leaves, state.partHits,
                            options_.triangleKernel);
  else
    return;
  for (int j = 0; j < count; ++j) hits[state.index[j]] = state.partHits[j];
}

// The target leaves near the batch's far parts, below its frontier, into state.farCandidates (false: too many).
bool ContactEvaluator::collectFarLeaves(ChunkState& state, const ContactRayTree::Batch& batch) const {
  state.farCandidates.count = 0;
  return target_.bvh().collectLeaves(batch.frontier.nodes, batch.frontier.count, batch.farLo, batch.farHi,
                                     state.farCandidates, nullptr, nullptr, nullptr, options_.triangleKernel);
}

void ContactEvaluator::evaluateChunk(int chunk) {
  const int regions = options_.regionCount;
  ChunkState state;
  state.self = this;
  state.regionSum = regions > 0 ? &regionPartials_[static_cast<std::size_t>(chunk) * regions] : nullptr;
  state.pressures = contactPressures_.data() + rayTree_.workBegin(chunk);
  for (int r = 0; r < regions; ++r) state.regionSum[r] = Partial{};
  const std::int32_t begin = rayTree_.workBegin(chunk), end = rayTree_.workEnd(chunk);
  if (options_.method == ContactQueryMethod::Bvh && options_.rayTree) {
    if (planUse_ == PlanUse::Reuse) {
      const ChunkPlan& plan = plans_[chunk];
      for (const PlannedBatch& b : plan.batches) evaluatePlanned(state, plan, b);
    } else {
      const bool record = planUse_ == PlanUse::Record;
      if (record) {
        state.record = &plans_[chunk];
        state.record->batches.clear();
        state.record->segments.clear();
        state.record->triangles.clear();
        state.record->leaves.clear();
      }
      rayTree_.traverse(chunk, target_.bvh(), R_TC_, p_TC_, &ContactEvaluator::batchCallback, &state,
                        record ? slack_ : 0.0);
    }
  } else {
    const int batch = options_.method == ContactQueryMethod::Bvh ? options_.batchSize : 1;
    for (std::int32_t first = begin; first < end; first += batch)
      evaluateGroup(state, first, std::min<std::int32_t>(end, first + batch), nullptr);
  }
  partials_[chunk] = state.sum;
}

// Step 1: the casting segments [begin, begin + count) in the target frame, and their seeds from the previous hits
// (seeded) or none.
void ContactEvaluator::makeRays(ChunkState& state, std::int32_t begin, int count, bool seeded) {
  for (int q = 0; q < count; ++q) {
    const Ray& ray = state.rays[q] = segmentAt(begin + q);
    state.hits[q] = seeded ? coherentSeed(target_.bvh(), target_.mesh(), ray, FacingFilter::Opposing,
                                          hitAt_[begin + q])
                           : RayHit{};
  }
}

// Casting positions [begin, end) (at most kBvhMaxBatch). batch: from the dual traversal (its frontier empty: no
// target leaf near, nothing to cast); nullptr: query the BVH from its root.
void ContactEvaluator::evaluateGroup(ChunkState& state, std::int32_t begin, std::int32_t end,
                                     const ContactRayTree::Batch* batch) {
  const int m = end - begin;
  const Bvh& bvh = target_.bvh();
  // From the dual traversal: the target leaves near the segments' near parts, and whether any is near their far
  // parts (the batch's boxes need no rays yet).
  bool collected = false, farNear = false;
  if (batch && batch->frontier.count > 0) {
    state.candidates.count = 0;
    collected = bvh.collectLeaves(batch->frontier.nodes, batch->frontier.count, batch->nearLo, batch->nearHi,
                                  state.candidates, batch->hasFar ? batch->farLo : nullptr,
                                  batch->hasFar ? batch->farHi : nullptr, &farNear, options_.triangleKernel);
  }
  if (batch && (batch->frontier.count == 0 || (collected && state.candidates.count == 0 && !farNear)))
    return clearBatch(begin, m);  // nothing near: no hits
  if (batch && state.record) return recordBatch(state, *batch, collected, farNear);
  clearAt_[begin] = 0;
  // Seeds for the per-group BVH queries only: in the dual traversal a seed saves no triangle test (bench/README.md).
  const bool seeded = options_.coherent && haveHits_ && options_.method == ContactQueryMethod::Bvh && !batch;
  makeRays(state, begin, m, seeded);
  // 2. Nearest facing target triangles.
  RayHit* hits = state.hits;
  if (options_.method == ContactQueryMethod::BruteForce) {
    for (int q = 0; q < m; ++q) hits[q] = castRayBruteForce(target_.mesh(), state.rays[q], FacingFilter::Opposing);
  } else if (batch) {
    FarSearch far;
    if (!collected) farNear = batch->hasFar;  // too many leaves: the near parts from the root
    if (farNear) {
      far.kind = FarSearch::Frontier;
      far.batch = batch;
    }
    castNearThenFar(state, m, collected ? &state.candidates : nullptr, far);
  } else if (m == 1) {
    hits[0] = bvh.intersect(state.rays[0], FacingFilter::Opposing, hits[0]);
  } else {
    bvh.intersectBatch(state.rays, hits, m, FacingFilter::Opposing, hits, options_.triangleKernel);
  }
  accumulate(state, begin, m);
}

// A collecting evaluation: what the batch's segments will reuse goes into the unit's plan, and this evaluation already
// uses it (the answers of the plain traversal). A batch whose leaves overflowed the candidate sets is planned as a
// root query.
void ContactEvaluator::recordBatch(ChunkState& state, const ContactRayTree::Batch& batch, bool collected,
                                   bool farNear) {
  ChunkPlan& plan = *state.record;
  if (!collected) farNear = batch.hasFar;
  if (!collected || (farNear && !collectFarLeaves(state, batch))) {
    plan.batches.push_back(PlannedBatch{PlannedBatch::Root, batch.begin, batch.end, 0, 0, 0, 0, farNear});
    return evaluatePlanned(state, plan, plan.batches.back());
  }
  if (listTriangles_) return recordLists(state, batch, farNear);
  recordLeaves(state, batch, farNear);
}

namespace {

void appendLeaves(const BvhLeafCandidates& c, std::vector<BvhNode>& out) {
  for (int j = 0; j < c.count; ++j)
    out.push_back(BvhNode{{c.lo[0][j], c.lo[1][j], c.lo[2][j]}, c.first[j], {c.hi[0][j], c.hi[1][j], c.hi[2][j]},
                          c.triangles[j]});
}

// Recorded leaf records back into a candidate set (they came from one, so they fit).
void fillCandidates(const BvhNode* leaves, int count, BvhLeafCandidates& c) {
  c.count = 0;
  for (int j = 0; j < count; ++j) c.add(leaves[j].lo, leaves[j].hi, leaves[j].index, leaves[j].count);
}

}  // namespace

// CoherencePlan::Leaves: the batch's near leaves (state.candidates) and, where a leaf is near its far parts, its far
// leaves (state.farCandidates), both collected with boxes grown by the slack.
void ContactEvaluator::recordLeaves(ChunkState& state, const ContactRayTree::Batch& batch, bool farNear) {
  ChunkPlan& plan = *state.record;
  PlannedBatch planned{PlannedBatch::Leaves, batch.begin, batch.end, static_cast<std::int32_t>(plan.leaves.size()),
                       state.candidates.count, 0, 0, farNear};
  appendLeaves(state.candidates, plan.leaves);
  if (farNear) {
    planned.farFirst = static_cast<std::int32_t>(plan.leaves.size());
    planned.farCount = state.farCandidates.count;
    appendLeaves(state.farCandidates, plan.leaves);
  }
  plan.batches.push_back(planned);
  evaluatePlanned(state, plan, plan.batches.back());
}

// CoherencePlan::Triangles: each segment's lists, from the leaves near its parts; the segments with nothing within
// reach are cleared now and left alone by the reusing evaluations.
void ContactEvaluator::recordLists(ChunkState& state, const ContactRayTree::Batch& batch, bool farNear) {
  ChunkPlan& plan = *state.record;
  const Bvh& bvh = target_.bvh();
  const int m = batch.end - batch.begin;
  clearAt_[batch.begin] = 0;
  makeRays(state, batch.begin, m, false);
  Ray* parts = state.parts;
  for (int q = 0; q < m; ++q) {
    parts[q] = nearPartOf(state.rays[q]);
    state.nearCounts[q] = state.farCounts[q] = 0;
  }
  const std::int32_t nearFirst = static_cast<std::int32_t>(plan.triangles.size());
  if (state.candidates.count > 0)
    bvh.listCandidateTriangles(parts, m, state.candidates, slack_, plan.triangles, state.nearCounts);
  const std::int32_t farFirst = static_cast<std::int32_t>(plan.triangles.size());
  if (farNear && state.farCandidates.count > 0) {
    for (int q = 0; q < m; ++q) parts[q] = farPartOf(state.rays[q]);
    bvh.listCandidateTriangles(parts, m, state.farCandidates, slack_, plan.triangles, state.farCounts);
  }
  const std::int32_t segmentsBegin = static_cast<std::int32_t>(plan.segments.size());
  std::int32_t nearAt = nearFirst, farAt = farFirst;
  for (int q = 0; q < m; ++q) {
    const std::int32_t k = batch.begin + q;
    if (state.nearCounts[q] + state.farCounts[q] > 0) {
      plan.segments.push_back(PlannedSegment{k, nearAt, state.nearCounts[q], farAt, state.farCounts[q]});
    } else {  // nothing within reach while the plan holds: cleared now, left alone by the reusing evaluations
      accumulateOne(state, k, RayHit{});
    }
    nearAt += state.nearCounts[q];
    farAt += state.farCounts[q];
  }
  const std::int32_t segmentsEnd = static_cast<std::int32_t>(plan.segments.size());
  if (segmentsEnd == segmentsBegin) {
    clearAt_[batch.begin] = 1;  // every position cleared above
    return;
  }
  plan.batches.push_back(PlannedBatch{PlannedBatch::Listed, segmentsBegin, segmentsEnd, 0, 0, 0, 0, false});
  evaluateListed(state, plan, segmentsBegin, segmentsEnd);
}

// Positions [begin, begin + count) have no hit. Outputs already cleared by the previous evaluation are left alone.
void ContactEvaluator::clearBatch(std::int32_t begin, int count) {
  if (clearAt_[begin]) return;
  std::fill_n(hitAt_.data() + begin, count, -1);
  std::fill_n(depthAt_.data() + begin, count, 0.0);
  std::fill_n(pressureAt_.data() + begin, count, 0.0);
  clearAt_[begin] = 1;
}

// A batch of the coherent plan. The plan holds while the casting frame has moved by less than the slack since its
// collection, so every target leaf or triangle a segment's part can meet is in its batch's leaves or its own lists
// (and the answers depend neither on extra candidates nor on their order).
void ContactEvaluator::evaluatePlanned(ChunkState& state, const ChunkPlan& plan, const PlannedBatch& planned) {
  if (planned.kind == PlannedBatch::Listed) return evaluateListed(state, plan, planned.begin, planned.end);
  const int m = planned.end - planned.begin;
  const BvhLeafCandidates* near = nullptr;
  FarSearch far;
  if (planned.kind == PlannedBatch::Leaves) {
    fillCandidates(plan.leaves.data() + planned.nearFirst, planned.nearCount, state.candidates);
    near = &state.candidates;
    if (planned.farNear) {
      fillCandidates(plan.leaves.data() + planned.farFirst, planned.farCount, state.farCandidates);
      far.kind = FarSearch::Candidates;
    }
  } else if (planned.farNear) {
    far.kind = FarSearch::Root;
  }
  clearAt_[planned.begin] = 0;
  makeRays(state, planned.begin, m, false);
  castNearThenFar(state, m, near, far);
  accumulate(state, planned.begin, m);
}

// Listed segments [first, end) of the plan, in groups: the near parts against their lists, then the far parts of the
// segments with no near hit, as castNearThenFar does with leaves.
void ContactEvaluator::evaluateListed(ChunkState& state, const ChunkPlan& plan, std::int32_t first, std::int32_t end) {
  const Bvh& bvh = target_.bvh();
  const std::int32_t* triangles = plan.triangles.data();
  for (std::int32_t g = first; g < end; g += kBvhMaxBatch) {
    const int m = static_cast<int>(std::min<std::int32_t>(kBvhMaxBatch, end - g));
    const PlannedSegment* seg = plan.segments.data() + g;
    for (int q = 0; q < m; ++q) {
      state.rays[q] = segmentAt(seg[q].position);
      state.parts[q] = nearPartOf(state.rays[q]);
      state.listFirst[q] = seg[q].nearFirst;
      state.listCount[q] = seg[q].nearCount;
    }
    bvh.intersectListed(state.parts, m, FacingFilter::Opposing, triangles, state.listFirst, state.listCount,
                        state.hits, options_.triangleKernel);
    int count = 0;
    for (int q = 0; q < m; ++q) {
      if (state.hits[q].found() || seg[q].farCount == 0) continue;
      state.parts[count] = farPartOf(state.rays[q]);
      state.listFirst[count] = seg[q].farFirst;
      state.listCount[count] = seg[q].farCount;
      state.index[count++] = q;
    }
    if (count > 0) {
      bvh.intersectListed(state.parts, count, FacingFilter::Opposing, triangles, state.listFirst, state.listCount,
                          state.partHits, options_.triangleKernel);
      for (int j = 0; j < count; ++j) state.hits[state.index[j]] = state.partHits[j];
    }
    for (int q = 0; q < m; ++q) accumulateOne(state, seg[q].position, state.hits[q]);
  }
}

// Steps 3 to 5 for casting positions [begin, begin + count), from state.hits.
void ContactEvaluator::accumulate(ChunkState& state, std::int32_t begin, int count) {
  for (int q = 0; q < count; ++q) accumulateOne(state, begin + q, state.hits[q]);
}

// Steps 3 to 5 for casting position k.
inline void ContactEvaluator::accumulateOne(ChunkState& state, std::int32_t k, const RayHit& hit) {
  hitAt_[k] = hit.triangle;
  if (!hit.found()) {
    depthAt_[k] = 0;
    pressureAt_[k] = 0;
    return;
  }
  // 3. Depth (Eq. 1), 4. pressure.
  const CastTriangle& tri = cast_[k];
  const double d = -hit.t;
  if (!options_.computeLoads) {
    depthAt_[k] = d;
    pressureAt_[k] = 0;
    return;
  }
  const double p = contactPressure(options_.law, options_.formulation, casting_.confinedModulus(), tri.thickness,
                                   target_.confinedModulus(), target_.thickness()[hit.triangle], d);
  depthAt_[k] = d;
  pressureAt_[k] = p;
  if (!(p > 0)) return;
  // 5. Force on the casting body, summed in the casting frame.
  Partial& sum = state.sum;
  const Vec3& c_C = tri.c_C;
  double area = tri.area;
  if (!rimDistance_.empty()) {  // the rim fade (ContactOptions::rimFade)
    const Tri& f = target_.mesh().triangles[static_cast<std::size_t>(hit.triangle)];
    const double s = hit.b0 * rimDistance_[static_cast<std::size_t>(f[0])] + hit.b1 * rimDistance_[static_cast<std::size_t>(f[1])] +
                     hit.b2 * rimDistance_[static_cast<std::size_t>(f[2])];
    if (s < tri.fadeWidth) area *= std::max(0.0, s) / tri.fadeWidth;
    if (!(area > 0)) return;  // the hit is on the rim: no share of the triangle over the target
  }
  const double pA = p * area;
  const Vec3 f_C = -pA * tri.n_C;
  sum.force_C += f_C;
  sum.moment_C += c_C.cross(f_C);
  sum.weightedCentroid_C += pA * c_C;
  sum.normalForce += pA;
  sum.area += area;
  sum.maxPressure = std::max(sum.maxPressure, p);
  state.pressures[sum.triangles++] = p;
  if (state.regionSum) {
    Partial& r = state.regionSum[tri.region];
    r.force_C += f_C;
    r.weightedCentroid_C += pA * c_C;
    r.normalForce += pA;
    r.area += area;
    ++r.triangles;
  }
}

// How far (at most) a casting segment has moved in the target frame since the plan was recorded. A point x_C moves by
// |dR x_C + dp| <= |dR c + dp| + |dR| |x_C - c|, with c the centre of the segments' box, |x_C - c| at most its half
// diagonal, and |dR| = |R - R0| = 2 sin(phi / 2) for the angle phi of R0^T R (sin phi from the skew part, accurate
// for small angles). Infinite (or NaN) at 90 degrees and beyond, or for a NaN pose.
double ContactEvaluator::planMotionBound() const {
  const Eigen::Matrix3d M = planR_TC_.transpose() * R_TC_;
  const double cosPhi = 0.5 * (M.trace() - 1);
  if (!(cosPhi > 0)) return std::numeric_limits<double>::infinity();
  const double sinPhi = 0.5 * Vec3(M(2, 1) - M(1, 2), M(0, 2) - M(2, 0), M(1, 0) - M(0, 1)).norm();
  const double rotation = sinPhi * std::sqrt(2 / (1 + cosPhi)) + 1e-12;  // + rounding of M
  return ((R_TC_ - planR_TC_) * rayTree_.segmentsCentre_C() + (p_TC_ - planP_TC_)).norm() +
         rotation * rayTree_.segmentsHalf_C().norm();
}

// Whether this evaluation reuses the coherent leaf lists, records new ones, or runs the plain traversal.
void ContactEvaluator::choosePlanUse() {
  planUse_ = PlanUse::None;
  if (!(options_.coherent && options_.rayTree && options_.method == ContactQueryMethod::Bvh &&
        slack_ > 0))
    return;
  if (planValid_ && planMotionBound() <= slack_) {  // false for a NaN pose
    planUse_ = PlanUse::Reuse;
    unusedRefreshes_ = 0;
  } else if (pauseLeft_ > 0) {
    --pauseLeft_;  // the plain traversal, without growing or recording
  } else if (unusedRefreshes_ >= kCoherenceTries) {
    // Steps larger than the slack: the lists were collected kCoherenceTries times in a row and never reused (each
    // collection costs ~15% more than a plain evaluation). Pause, then try once more.
    pauseLeft_ = kCoherencePause - 1;
    unusedRefreshes_ = kCoherenceTries - 1;
    planValid_ = false;
  } else {
    planUse_ = PlanUse::Record;
    ++unusedRefreshes_;
    planR_TC_ = R_TC_;
    planP_TC_ = p_TC_;
    ++refreshes_;
  }
}

const ContactResult& ContactEvaluator::evaluate(const Eigen::Isometry3d& X_G_cast, const Eigen::Isometry3d& X_G_target) {
  // Pose: casting frame in the target frame.
  const Eigen::Isometry3d X_TC = X_G_target.inverse(Eigen::Isometry) * X_G_cast;
  R_TC_ = X_TC.linear();
  p_TC_ = X_TC.translation();

  choosePlanUse();

  // Per-triangle queries and per-chunk sums, on the pool.
  auto chunkFn = [this](int k) { evaluateChunk(k); };
  pool_->forEachChunk(chunkCount_, chunkFn);
  haveHits_ = true;
  if (planUse_ == PlanUse::Record) planValid_ = true;
  gathered_ = 0;

  // Fixed-order reduction of the chunk sums.
  Partial total;
  std::int32_t contactCount = 0;
  for (int k = 0; k < chunkCount_; ++k) {
    const Partial& s = partials_[k];
    total.force_C += s.force_C;
    total.moment_C += s.moment_C;
    total.weightedCentroid_C += s.weightedCentroid_C;
    total.normalForce += s.normalForce;
    total.area += s.area;
    total.maxPressure = std::max(total.maxPressure, s.maxPressure);
    // Gather the in-contact pressures to the front, in chunk order.
    const std::int32_t from = rayTree_.workBegin(k);
    if (s.triangles > 0 && contactCount != from)
      std::copy_n(contactPressures_.data() + from, s.triangles, contactPressures_.data() + contactCount);
    contactCount += s.triangles;
  }

  const Eigen::Matrix3d R_GC = X_G_cast.linear();
  const Vec3 p_GC = X_G_cast.translation(), p_GT = X_G_target.translation();
  ContactResult& r = result_;
  r.onCasting.force_G = R_GC * total.force_C;
  r.onCasting.moment_G = R_GC * total.moment_C;
  r.onTarget.force_G = -r.onCasting.force_G;
  // -f at the same points, about the target origin: -M_cast - (p_GC - p_GT) x F_cast.
  r.onTarget.moment_G = -r.onCasting.moment_G - (p_GC - p_GT).cross(r.onCasting.force_G);
  r.contactTriangles = contactCount;
  r.contactArea = total.area;
  r.normalForce = total.normalForce;
  r.maxPressure = total.maxPressure;
  r.meanPressure = total.area > 0 ? total.normalForce / total.area : 0.0;
  r.centreOfPressure_G = total.normalForce > 0 ? Vec3(X_G_cast * (total.weightedCentroid_C / total.normalForce))
                                               : Vec3::Zero();
  // Top-fraction mean: the ceil(f n) largest pressures, summed largest first.
  r.topFractionMeanPressure = 0;
  if (contactCount > 0) {
    const std::int32_t k = std::max<std::int32_t>(
        1, std::min<std::int32_t>(contactCount, static_cast<std::int32_t>(std::ceil(options_.topFraction * contactCount))));
    double* first = contactPressures_.data();
    std::nth_element(first, first + (k - 1), first + contactCount, std::greater<double>());
    std::sort(first, first + k, std::greater<double>());
    double s = 0;
    for (std::int32_t i = 0; i < k; ++i) s += first[i];
    r.topFractionMeanPressure = s / k;
  }
  // Regions.
  for (int g = 0; g < options_.regionCount; ++g) {
    Partial t;
    for (int k = 0; k < chunkCount_; ++k) {
      const Partial& s = regionPartials_[static_cast<std::size_t>(k) * options_.regionCount + g];
      t.force_C += s.force_C;
      t.weightedCentroid_C += s.weightedCentroid_C;
      t.normalForce += s.normalForce;
      t.area += s.area;
      t.triangles += s.triangles;
    }
    ContactRegionResult& out = r.regions[g];
    out.force_G = R_GC * t.force_C;
    out.normalForce = t.normalForce;
    out.area = t.area;
    out.triangles = t.triangles;
    out.centreOfPressure_G = t.normalForce > 0 ? Vec3(X_G_cast * (t.weightedCentroid_C / t.normalForce)) : Vec3::Zero();
  }
  return r;
}

}  // namespace kneesim::geometry
