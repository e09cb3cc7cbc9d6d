#pragma once
// Elastic-foundation contact between a casting and a target cartilage surface (thesis ch. 4, Eq. 1 and 2).
//
// For every casting triangle i (centroid C1, unit outward normal n1, area A, thickness h1), in the target frame:
//   1. a segment is cast from C1 along n1, double-sided: t in [-maxProximity, -minProximity];
//   2. the nearest target triangle j that faces it (n1·n2 < 0) is found (RayQuery.h order; BVH, optionally
//      seeded by the previous step's hit, see RayCoherence.h);
//   3. the overlap depth is Eq. 1 with C2 the hit point on triangle j (any point of its plane gives the same):
//        d = -((C2 - C1)·n2) / (n1·n2) = -t,
//      with outward normals on both surfaces, so d > 0 means the surfaces overlap (C1 lies inside the target's
//      cartilage) and d < 0 is a gap (searched only when minProximity < 0; it carries no pressure);
//   4. p = contactPressure(law, formulation, K1, h1, K2, h2[j], d) (PressureLaw.h);
//   5. the force on the casting body is f = -p A n1 at C1; the target body gets -f at the same point.
// A triangle is "in contact" when p > 0. Totals: force and moment about each body's origin (frame G),
// contact area (sum of A in contact), centre of pressure (the p A weighted mean of C1), mean pressure
// (sum p A / sum A), maximum pressure, the top-fraction mean pressure (the mean of the highest
// ceil(topFraction * n) triangle pressures of the n triangles in contact; thesis ch. 6 uses the top 5%), and the
// same force / area / centre of pressure per region of the casting surface (a label per casting triangle;
// regionLabelsFromPlanes() makes them from planes, e.g. medial/lateral).
//
// Order, determinism and cost: casting triangles are visited in the leaf order of the casting surface's own BVH
// (neighbours in space are neighbours in the list). A dual traversal of the casting segments' tree and the target
// BVH (ContactRayTree) skips casting regions far from the target without casting their rays, down to groups of
// treeGroupSize segments; each group's batches of at most batchSize segments then share the target leaves near
// them, first for the segments' near parts (|t| <= nearLimit()) and, where a target leaf is near the far parts, for
// the segments with no near hit. The answers are those of single queries (the tests check this against brute
// force and single queries). Work units are fixed casting subtrees of at most kContactChunkSize triangles, run on a
// persistent thread pool; each sums its own triangles in order and the unit sums are added in unit order, so the
// results are bitwise identical for any thread count. After construction, evaluate() allocates nothing (with
// coherent: except when a collection of the lists needs more room than any before).
//
// Temporal coherence (coherent, with the dual traversal): an evaluation that collects grows every box of the dual
// traversal by coherenceSlack and keeps, per work unit, either the batches with target leaves near them and those
// leaves (CoherencePlan::Leaves), or the segments with target triangles within reach and, per segment, those
// triangles (CoherencePlan::Triangles: the crossed leaves' triangles whose boxes, grown by the slack, the segment
// crosses, and that pass a reach test in the segment's sheared plane, BatchKernels.h). Later evaluations skip the
// dual traversal and the collection and test only what was kept, as long as no casting segment has moved by more
// than the slack relative to the target since (bounded over the segments' box from the change of pose). Every leaf
// or triangle a segment can then meet was kept, so the answers are exactly those of a fresh traversal (extra
// candidates only cost tests). Where every step moves further than the slack, the collections are paused now and
// then (they cost more than they save when never reused).
//
// Frames: X_G_cast and X_G_target place each surface's mesh frame in the common frame G. Rays are cast in the
// target frame; sums are formed in the casting frame and rotated into G at the end.
#include "geometry/ContactRayTree.h"
#include "geometry/ContactSurface.h"
#include "geometry/ContactThreadPool.h"
#include "geometry/ElasticFoundation.h"
#include "geometry/TriangleMesh.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <vector>

namespace kneesim::geometry {

constexpr int kContactChunkSize = 1024;  // casting triangles per work chunk (fixed: results do not depend on threads)

enum class ContactQueryMethod : std::uint8_t {
  Bvh,         // BVH traversal of the target surface (default)
  BruteForce,  // every target triangle for every casting triangle (reference, benchmarks)
};

// What a coherent evaluation keeps for reuse (same answers either way).
enum class CoherencePlan : std::uint8_t {
  Auto,       // Triangles where the target's leaves are 1 mm or larger on average, else Leaves (bench/README.md:
              // per-segment lists measured faster on coarse meshes, slower on fine ones)
  Triangles,  // per casting segment, the target triangles its near and far parts can reach (box, then sheared-plane
              // reach tests with the slack); later evaluations test only those
  Leaves,     // per batch of segments, the target leaves near their parts; later evaluations test those leaves
};

struct ContactOptions {
  double minProximity = 0.0;    // smallest depth searched [m]; < 0 also finds gaps (no pressure)
  double maxProximity = 0.005;  // largest depth searched [m], > minProximity; 5 mm, near a 6 mm total thickness
  PressureLaw law = PressureLaw::Logarithmic;  // thesis Eq. 2
  ContactFormulation formulation = ContactFormulation::Lumped;
  ContactQueryMethod method = ContactQueryMethod::Bvh;
  bool coherent = false;        // temporal coherence (same answers). With rayTree: each batch's target leaves are
                                // collected with boxes grown by coherenceSlack and reused, without the dual
                                // traversal, while the casting frame has moved by less than that since. Without
                                // rayTree: each query is seeded with the previous evaluation's hit
  double coherenceSlack = -1;   // [m]; with coherent and rayTree: >= 0 that slack (0: the dual traversal every
                                // evaluation); < 0 (default): autoCoherenceSlack() of the target
  int batchSize = 16;           // segments per batch sharing one set of target leaves (without rayTree: per BVH
                                // query from the root), [1, 64]; 1 without rayTree: single queries
  int treeGroupSize = 64;       // with rayTree: segments per dual-traversal group (each group's target frontier is
                                // shared by its batches of batchSize), [batchSize, 64]
  bool rayTree = true;          // dual traversal with the casting segments' tree (ContactRayTree); false: one
                                // target traversal per group (Bvh::intersectBatch)
  double nearFraction = 0.25;   // with rayTree: the near part of each segment, |t| <= nearFraction x the segment
                                // length (beyond the smallest |t|), is searched first and the rest only for segments
                                // with no hit there (same answers; smaller boxes, fewer candidate leaves). Used only
                                // when the target's mean leaf extent is below that length; >= 1: always one pass. > 0
  CoherencePlan coherencePlan = CoherencePlan::Auto;  // with coherent and rayTree: what the plan keeps
  TriangleKernel triangleKernel = TriangleKernel::Auto;  // how a batch's triangle tests run: vectorised over its
                                // (segment, triangle) pairs (Auto: widest the CPU has) or Scalar; same bits
  bool rimFade = false;         // true: a casting triangle whose hit lies within its own width w = sqrt(A) of the
                                // target's open boundary carries the fraction s / w of its force and area, s the hit's
                                // distance to that boundary (BoundaryDistance.h, linear over each target triangle), so
                                // the load goes to 0 where the hit leaves the surface instead of jumping by p A
                                // (the centroid rule's share of the triangle over the target, one-sided). CPU only
  bool computeLoads = true;     // false: proximity only (per-triangle hits and depths; pressures 0, no totals), e.g.
                                // for proximity maps, or to time the ray queries alone (bench/contact)
  int threadCount = 1;          // threads of the internal pool (ignored when a pool is given), >= 1
  double topFraction = 0.05;    // fraction of the in-contact triangles averaged for the peak pressure, (0, 1]
  std::vector<std::int32_t> regionLabels;  // per casting triangle, in [0, regionCount); empty: no regions
  int regionCount = 0;
};

// The load on one body: force and moment about the body's origin, both in G.
struct ContactLoad {
  Vec3 force_G = Vec3::Zero();   // [N]
  Vec3 moment_G = Vec3::Zero();  // [N m]
};

struct ContactRegionResult {
  Vec3 force_G = Vec3::Zero();  // on the casting body [N]
  double normalForce = 0;       // sum of p A [N]
  double area = 0;              // [m^2]
  Vec3 centreOfPressure_G = Vec3::Zero();  // [m]; zero when no triangle of the region is in contact
  std::int32_t triangles = 0;   // in contact
};

struct ContactResult {
  ContactLoad onCasting, onTarget;
  std::int32_t contactTriangles = 0;
  double contactArea = 0;                  // [m^2]
  double normalForce = 0;                  // sum of p A [N]
  Vec3 centreOfPressure_G = Vec3::Zero();  // [m]; zero when nothing is in contact
  double meanPressure = 0;                 // [Pa]
  double maxPressure = 0;                  // [Pa]
  double topFractionMeanPressure = 0;      // [Pa]
  std::vector<ContactRegionResult> regions;  // regionCount entries
};

// A plane n·x = offset in the casting mesh frame.
struct RegionPlane {
  Vec3 normal_B = Vec3::UnitX();
  double offset = 0;  // [m]
};
// Label of each triangle: bit k set when its centroid is on the positive side of plane k (n·c > offset).
// 2^planes.size() regions. One plane x = 0 splits medial (label 0, x < 0) from lateral (label 1).
std::vector<std::int32_t> regionLabelsFromPlanes(const TriangleMesh& casting, const std::vector<RegionPlane>& planes);

// The slack a coherent evaluation uses unless told: 0.2 x the mean extent of the target's BVH leaves, within
// [0.075, 0.15] mm (bench/README.md, "Automatic slack": measured best or near it from 13,000 to 1.3 million
// triangles for steps of 1e-5 m and 1e-4 rad; the slack changes no answer, only the time).
double autoCoherenceSlack(const Bvh& target);

// The checks of `options` that every backend makes for this casting surface: the proximity range, topFraction,
// a casting thickness > 0 everywhere, the region count and labels. Throws std::invalid_argument whose message
// starts with `who` and names the option.
void checkCommonContactOptions(const ContactOptions& options, const ContactSurface& casting, const std::string& who);

class ContactEvaluator {
 public:
  // The surfaces must outlive the evaluator. Throws std::invalid_argument on bad options or a casting surface
  // with a non-positive thickness. `pool` may be shared between evaluators that are not evaluated concurrently.
  ContactEvaluator(const ContactSurface& casting, const ContactSurface& target, ContactOptions options = {},
                   std::shared_ptr<ContactThreadPool> pool = nullptr);

  // The contact at this pose. The reference stays valid until the next call.
  const ContactResult& evaluate(const Eigen::Isometry3d& X_G_cast, const Eigen::Isometry3d& X_G_target);

  // Per casting triangle (mesh order), from the last evaluate(); gathered on request into buffers allocated at
  // construction. The references stay valid until the next evaluate().
  const std::vector<double>& pressure() const;               // [Pa], 0 out of contact
  const std::vector<double>& depth() const;                  // [m], 0 without a hit
  const std::vector<std::int32_t>& targetTriangle() const;   // -1 without a hit

  // Forgets the previous hits and the reused leaf lists (the next evaluation traverses afresh; same results).
  void resetCoherence();
  // Evaluations so far that (re)collected the coherent leaf lists (coherent with rayTree); the others reused them.
  long coherenceRefreshes() const { return refreshes_; }
  const ContactOptions& options() const { return options_; }
  double nearLimit() const { return nearLimit_; }  // |t| bound of the first pass (infinite: one pass) [m]
  double coherenceSlack() const { return slack_; }  // in use (options().coherenceSlack resolved) [m]
  int threadCount() const { return pool_->threadCount(); }

 private:
  struct Partial {
    Vec3 force_C = Vec3::Zero();
    Vec3 moment_C = Vec3::Zero();  // about the casting origin
    Vec3 weightedCentroid_C = Vec3::Zero();  // sum p A C1
    double normalForce = 0;
    double area = 0;
    double maxPressure = 0;
    std::int32_t triangles = 0;
  };
  struct ChunkState;
  // How a batch's far parts are searched (castNearThenFar).
  struct FarSearch {
    enum Kind { None, Frontier, Candidates, Root } kind = None;  // Candidates: state.farCandidates as filled
    const ContactRayTree::Batch* batch = nullptr;  // Frontier: collect below the batch's frontier, if needed
  };
  // Temporal coherence of the dual traversal: per work unit, a plan that holds while the casting frame stays within
  // coherenceSlack of the pose it was collected at. Its batches are, in casting position order: runs of listed
  // segments (CoherencePlan::Triangles: each segment with the target triangles, as leaf positions, that its near and
  // far parts can reach); batches with the target leaves near their parts (CoherencePlan::Leaves); and batches whose
  // leaves overflowed the candidate sets, queried from the root.
  struct PlannedSegment {
    std::int32_t position;              // casting position
    std::int32_t nearFirst, nearCount;  // its near part's triangles in ChunkPlan::triangles
    std::int32_t farFirst, farCount;    // its far part's
  };
  struct PlannedBatch {
    enum Kind : std::uint8_t { Root, Listed, Leaves } kind;
    std::int32_t begin, end;            // Root, Leaves: casting positions; Listed: indices into ChunkPlan::segments
    std::int32_t nearFirst, nearCount;  // Leaves: the near parts' leaves in ChunkPlan::leaves
    std::int32_t farFirst, farCount;    // Leaves: the far parts' leaves
    bool farNear;                       // Root, Leaves: some leaf is near the far parts (else no far pass)
  };
  struct ChunkPlan {
    std::vector<PlannedBatch> batches;
    std::vector<PlannedSegment> segments;  // Listed batches'
    std::vector<std::int32_t> triangles;   // leaf positions of the target BVH
    std::vector<BvhNode> leaves;           // Leaves batches': leaf records (box, first position, triangle count)
  };
  void evaluateChunk(int chunk);
  void evaluateGroup(ChunkState& state, std::int32_t begin, std::int32_t end, const ContactRayTree::Batch* batch);
  void evaluatePlanned(ChunkState& state, const ChunkPlan& plan, const PlannedBatch& planned);
  void evaluateListed(ChunkState& state, const ChunkPlan& plan, std::int32_t first, std::int32_t end);
  void recordBatch(ChunkState& state, const ContactRayTree::Batch& batch, bool collected, bool farNear);
  void recordLists(ChunkState& state, const ContactRayTree::Batch& batch, bool farNear);
  void recordLeaves(ChunkState& state, const ContactRayTree::Batch& batch, bool farNear);
  void makeRays(ChunkState& state, std::int32_t begin, int count, bool seeded);
  Ray segmentAt(std::int32_t position) const;  // casting segment at `position`, in the target frame
  Ray nearPartOf(const Ray& segment) const;    // |t| <= nearLimit_
  Ray farPartOf(const Ray& segment) const;     // the rest (the whole segment when it reaches beyond both ends)
  void castNearThenFar(ChunkState& state, int count, const BvhLeafCandidates* near, const FarSearch& far);
  bool collectFarLeaves(ChunkState& state, const ContactRayTree::Batch& batch) const;
  double planMotionBound() const;
  void choosePlanUse();
  void accumulate(ChunkState& state, std::int32_t begin, int count);
  void accumulateOne(ChunkState& state, std::int32_t position, const RayHit& hit);
  void clearBatch(std::int32_t begin, int count);
  static void batchCallback(void* context, const ContactRayTree::Batch& batch);

  const ContactSurface& casting_;
  const ContactSurface& target_;
  ContactOptions options_;
  std::shared_ptr<ContactThreadPool> pool_;
  double leafExtent_ = 0;   // mean largest extent of the target's BVH leaves [m]
  double nearLimit_ = 0;    // |t| bound of the segments' near parts [m] (infinite: one pass)
  double slack_ = 0;        // coherence slack in use [m]
  bool listTriangles_ = false;  // the coherent plan lists triangles per segment (else leaves per batch)
  ContactRayTree rayTree_;  // also defines the work units
  int chunkCount_ = 0;
  // Pose of this evaluation (casting frame C in target frame T).
  Eigen::Matrix3d R_TC_ = Eigen::Matrix3d::Identity();
  Vec3 p_TC_ = Vec3::Zero();
  bool haveHits_ = false;  // hitTriangle_ holds a previous evaluation's hits
  // Coherent leaf lists (ContactOptions::coherent with rayTree): one plan per work unit, valid for casting frames
  // within coherenceSlack of the pose they were recorded at.
  std::vector<ChunkPlan> plans_;
  bool planValid_ = false;
  enum class PlanUse : std::uint8_t { None, Record, Reuse };
  PlanUse planUse_ = PlanUse::None;  // this evaluation: the plain traversal, or records / reuses the plans
  Eigen::Matrix3d planR_TC_ = Eigen::Matrix3d::Identity();
  Vec3 planP_TC_ = Vec3::Zero();
  long refreshes_ = 0;
  // Back-off when the pose moves by more than the slack at every step: after kCoherenceTries collections in a row
  // that no evaluation reused, kCoherencePause evaluations run the plain traversal.
  static constexpr int kCoherenceTries = 3, kCoherencePause = 8;
  int unusedRefreshes_ = 0, pauseLeft_ = 0;
  // Casting triangles in visiting order (the casting BVH's leaf order), so that a step reads memory in order.
  struct CastTriangle {
    Vec3 c_C;            // centroid [m]
    Vec3 n_C;            // unit outward normal
    double area;         // [m^2]
    double thickness;    // h1 [m]
    std::int32_t triangle;  // index in the casting mesh
    std::int32_t region;    // label, or 0
    double fadeWidth;       // sqrt(area) [m]: the rim fade's width (ContactOptions::rimFade)
  };
  std::vector<double> rimDistance_;  // with rimFade: per target vertex, its distance to the target's open boundary [m]
  std::vector<CastTriangle> cast_;
  // Per-state buffers, sized once; by visiting position.
  std::vector<double> pressureAt_, depthAt_;
  std::vector<std::int32_t> hitAt_;  // also the coherence cache
  std::vector<std::uint8_t> clearAt_;  // at a batch's first position: its outputs are all cleared
  // Mesh-order copies for the accessors, gathered from the visiting-order buffers only when asked (a step
  // needs the totals alone). The geometry core has no Simbody state to hold them in.
  mutable std::vector<double> pressure_, depth_;     // mutable: gathered lazily by the const accessors
  mutable std::vector<std::int32_t> hitTriangle_;    // mutable: gathered lazily by the const accessors
  mutable int gathered_ = 0;  // mutable: which copies are current (bit 0 pressure_, 1 depth_, 2 hitTriangle_)
  std::vector<double> contactPressures_;  // work unit k's in-contact pressures from its first position on
  std::vector<Partial> partials_;         // per chunk
  std::vector<Partial> regionPartials_;   // per chunk and region
  ContactResult result_;
};

}  // namespace kneesim::geometry
