#include "geometry/cuda/GpuContactEvaluator.h"

#include "geometry/cuda/CudaCheck.h"
#include "geometry/cuda/DeviceBvhBuilder.h"
#include "geometry/cuda/DeviceMemory.h"
#include "geometry/cuda/GpuKernels.h"
#include "geometry/cuda/GpuSurfaceLayout.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace kneesim::geometry {

using namespace gpu;

bool gpuDeviceUsable(int device, std::string* why, GpuDeviceInfo* info) {
  auto fail = [why](const std::string& reason) {
    if (why) *why = reason;
    return false;
  };
  int count = 0;
  cudaError_t status = cudaGetDeviceCount(&count);
  if (status != cudaSuccess) {
    (void)cudaGetLastError();
    return fail(std::string("no usable CUDA device: cudaGetDeviceCount: ") + cudaGetErrorName(status) + " (" +
                cudaGetErrorString(status) + ")");
  }
  if (count == 0) return fail("no CUDA device found");
  if (device < 0 || device >= count)
    return fail("CUDA device " + std::to_string(device) + " requested, but only " + std::to_string(count) + " exist");
  cudaDeviceProp prop{};
  status = cudaGetDeviceProperties(&prop, device);
  if (status != cudaSuccess) {
    (void)cudaGetLastError();
    return fail(std::string("cudaGetDeviceProperties: ") + cudaGetErrorString(status));
  }
  status = cudaSetDevice(device);
  int registers = 0, localBytes = 0;
  if (status == cudaSuccess) status = probeContactKernel(&registers, &localBytes);
  if (status != cudaSuccess) {
    (void)cudaGetLastError();
    return fail(std::string(prop.name) + " (compute capability " + std::to_string(prop.major) + "." +
                std::to_string(prop.minor) + ") cannot run the contact kernels of this build: " +
                cudaGetErrorName(status) + " (" + cudaGetErrorString(status) + ")");
  }
  if (info) {
    info->name = prop.name;
    info->major = prop.major;
    info->minor = prop.minor;
    info->multiprocessors = prop.multiProcessorCount;
    info->memoryBytes = prop.totalGlobalMem;
    info->contactKernelRegisters = registers;
    info->contactKernelLocalBytes = localBytes;
  }
  if (why) why->clear();
  return true;
}

void checkDeviceAllocation(std::size_t bytes, const std::string& what, int device) {
  checkCuda(cudaSetDevice(device), "cudaSetDevice(" + std::to_string(device) + ")");
  deviceRelease(deviceAllocate(bytes, what));
}

struct GpuContactEvaluator::Impl {
  const ContactSurface& casting;
  const ContactSurface& target;
  ContactOptions options;
  GpuContactOptions gpu;
  GpuDeviceInfo info;
  double setupSeconds = 0;
  int rays = 0;
  int blocks = 0;      // of the contact kernel
  int reduceGrid = 0;  // of the selection and top-sum kernels
  bool haveHits = false;
  long evaluations = 0;

  // Model data on the device (immutable).
  DeviceArray<GpuCastRecord> cast;
  DeviceArray<std::int32_t> castTriangle, castRegion;
  DeviceArray<BvhNode> nodes;
  DeviceArray<GpuLeafTriangle> leaves;
  DeviceArray<double> leafThickness;
  // Per-state device buffers.
  DeviceArray<GpuPose> pose;
  DeviceArray<std::int32_t> seedPosition, hitTriangle;
  DeviceArray<double> depth, pressure;
  DeviceArray<GpuPartial> blockPartials;
  DeviceArray<GpuRegionPartial> regionPartials;
  DeviceArray<unsigned char> totals;  // GpuTotals, then regionCount GpuRegionPartial
  DeviceArray<GpuSelectState> select;
  DeviceArray<double> topBlockSums;
  DeviceArray<GpuTraversalCounters> counters;
  // Pinned host memory for the per-step transfers.
  PinnedArray<GpuPose> hostPose;
  PinnedArray<unsigned char> hostTotals;
  std::size_t totalsBytes = 0;

  GpuContactParams params{};
  cudaStream_t stream = nullptr;
  cudaGraph_t graph = nullptr;
  cudaGraphExec_t graphExec = nullptr;
  cudaEvent_t events[5] = {};  // timeStages: before the pose copy, after it, after the contact kernel,
                               // after the reductions, after the download
  GpuStageTimes stageTimes;

  ContactResult result;
  // Per-triangle results, copied on request.
  mutable std::vector<double> hostPressure, hostDepth;
  mutable std::vector<std::int32_t> hostHitTriangle;
  mutable bool pressureFresh = false, depthFresh = false, hitFresh = false;

  Impl(const ContactSurface& c, const ContactSurface& t, ContactOptions o, GpuContactOptions g)
      : casting(c), target(t), options(std::move(o)), gpu(g) {}
  ~Impl() {
    if (graphExec) (void)cudaGraphExecDestroy(graphExec);
    if (graph) (void)cudaGraphDestroy(graph);
    for (cudaEvent_t e : events)
      if (e) (void)cudaEventDestroy(e);
    if (stream) (void)cudaStreamDestroy(stream);
  }
  void mark(int i) {
    if (gpu.timeStages && !capturing) checkCuda(cudaEventRecord(events[i], stream), "cudaEventRecord");
  }
  bool capturing = false;

  void validate() const;
  void allocateAndUpload();
  void enqueue();  // one evaluation's device work on `stream`
  void captureGraph();
  void finishResult(const Eigen::Isometry3d& X_G_cast, const Eigen::Isometry3d& X_G_target);
};

void GpuContactEvaluator::Impl::validate() const {
  const std::string who =
      "GpuContactEvaluator(" + casting.mesh().sourceFile + " -> " + target.mesh().sourceFile + "): ";
  if (casting.triangleCount() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max() / 2) ||
      target.triangleCount() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max() / 2))
    throw std::invalid_argument(who + "meshes of more than 2^30 triangles are not supported");
  if (options.regionCount > kGpuMaxRegions)
    throw std::invalid_argument(who + "regionCount " + std::to_string(options.regionCount) + " exceeds the " +
                                std::to_string(kGpuMaxRegions) + " regions the GPU reduces; use the CPU evaluator");
  checkCommonContactOptions(options, casting, who);
  if (gpu.blockSize < 32 || gpu.blockSize > kGpuMaxBlockSize || gpu.blockSize % 32 != 0)
    throw std::invalid_argument(who + "GpuContactOptions::blockSize must be a multiple of 32 in [32, " +
                                std::to_string(kGpuMaxBlockSize) + "], got " + std::to_string(gpu.blockSize));
}

void GpuContactEvaluator::Impl::allocateAndUpload() {
  const GpuCastingLayout castLayout = makeCastingLayout(casting, options);
  // The target tree: the CPU-built one uploaded (default), or one built on the device (buildTargetOnDevice).
  double treeOrigin[3], treeRootLo[3], treeRootHi[3], treeMargin = 0;
  int treeDepth = 0;
  if (gpu.buildTargetOnDevice && target.mesh().triangles.size() >= 2) {
    DeviceBuiltTarget built = buildTargetOnDevice(target, stream);
    nodes = std::move(built.nodes);
    leaves = std::move(built.leaves);
    leafThickness = std::move(built.leafThickness);
    std::copy(built.origin, built.origin + 3, treeOrigin);
    std::copy(built.rootLo, built.rootLo + 3, treeRootLo);
    std::copy(built.rootHi, built.rootHi + 3, treeRootHi);
    treeMargin = built.margin;
    treeDepth = built.depth;
  } else {
    const GpuTargetLayout targetLayout = makeTargetLayout(target);
    nodes = makeDeviceArray<BvhNode>(targetLayout.nodeCount, "target BVH nodes");
    upload(nodes, targetLayout.nodes, targetLayout.nodeCount, "target BVH nodes");
    leaves = makeDeviceArray<GpuLeafTriangle>(targetLayout.leaves.size(), "target leaf triangles");
    upload(leaves, targetLayout.leaves.data(), targetLayout.leaves.size(), "target leaf triangles");
    leafThickness = makeDeviceArray<double>(targetLayout.leafThickness.size(), "target thickness");
    upload(leafThickness, targetLayout.leafThickness.data(), targetLayout.leafThickness.size(), "target thickness");
    std::copy(targetLayout.bvhOrigin, targetLayout.bvhOrigin + 3, treeOrigin);
    std::copy(targetLayout.rootLo, targetLayout.rootLo + 3, treeRootLo);
    std::copy(targetLayout.rootHi, targetLayout.rootHi + 3, treeRootHi);
    treeMargin = targetLayout.margin;
    treeDepth = targetLayout.depth;
  }
  if (treeDepth >= kGpuMaxStack)
    throw std::invalid_argument("GpuContactEvaluator: the target BVH of " + target.mesh().sourceFile + " is " +
                                std::to_string(treeDepth) + " levels deep; the GPU traversal stack holds " +
                                std::to_string(kGpuMaxStack));
  rays = static_cast<int>(castLayout.records.size());
  blocks = (rays + gpu.blockSize - 1) / gpu.blockSize;
  reduceGrid = std::max(1, std::min((rays + kGpuReduceThreads - 1) / kGpuReduceThreads, 2 * info.multiprocessors));
  const std::size_t nc = static_cast<std::size_t>(rays), regions = static_cast<std::size_t>(options.regionCount);

  cast = makeDeviceArray<GpuCastRecord>(nc, "casting triangle records");
  upload(cast, castLayout.records.data(), nc, "casting triangle records");
  castTriangle = makeDeviceArray<std::int32_t>(nc, "casting triangle order");
  upload(castTriangle, castLayout.triangle.data(), nc, "casting triangle order");
  if (regions > 0) {
    castRegion = makeDeviceArray<std::int32_t>(nc, "casting region labels");
    upload(castRegion, castLayout.region.data(), nc, "casting region labels");
  }
  pose = makeDeviceArray<GpuPose>(1, "pose");
  seedPosition = makeDeviceArray<std::int32_t>(nc, "coherence seeds");
  hitTriangle = makeDeviceArray<std::int32_t>(nc, "per-triangle hit triangles");
  depth = makeDeviceArray<double>(nc, "per-triangle depths");
  pressure = makeDeviceArray<double>(nc, "per-triangle pressures");
  blockPartials = makeDeviceArray<GpuPartial>(static_cast<std::size_t>(blocks), "block partial sums");
  regionPartials = makeDeviceArray<GpuRegionPartial>(static_cast<std::size_t>(blocks) * regions,
                                                     "regional block partial sums");
  totalsBytes = sizeof(GpuTotals) + regions * sizeof(GpuRegionPartial);
  totals = makeDeviceArray<unsigned char>(totalsBytes, "totals");
  select = makeDeviceArray<GpuSelectState>(1, "top-fraction selection state");
  topBlockSums = makeDeviceArray<double>(2 * static_cast<std::size_t>(reduceGrid), "top-fraction block sums");
  if (gpu.countTraversal) {
    counters = makeDeviceArray<GpuTraversalCounters>(1, "traversal counters");
    checkCuda(cudaMemsetAsync(counters.data(), 0, sizeof(GpuTraversalCounters), stream),
              "cudaMemsetAsync of the traversal counters");
  }
  checkCuda(cudaMemsetAsync(seedPosition.data(), 0xff, nc * sizeof(std::int32_t), stream),
            "cudaMemsetAsync of the coherence seeds");
  checkCuda(cudaMemsetAsync(select.data(), 0, sizeof(GpuSelectState), stream), "cudaMemsetAsync of the selection state");
  hostPose = makePinnedArray<GpuPose>(1, "pose staging");
  hostTotals = makePinnedArray<unsigned char>(totalsBytes, "totals staging");

  GpuContactParams& P = params;
  P.cast = cast.data();
  P.castTriangle = castTriangle.data();
  P.castRegion = regions > 0 ? castRegion.data() : nullptr;
  P.rayCount = rays;
  P.regionCount = options.regionCount;
  P.nodes = nodes.data();
  P.leaves = leaves.data();
  P.leafThickness = leafThickness.data();
  for (int a = 0; a < 3; ++a) {
    P.bvhOrigin[a] = treeOrigin[a];
    P.rootLo[a] = treeRootLo[a];
    P.rootHi[a] = treeRootHi[a];
  }
  P.margin = treeMargin;
  P.stackDepth = treeDepth;
  P.tMin = -options.maxProximity;
  P.tMax = -options.minProximity;
  P.K1 = casting.confinedModulus();
  P.K2 = target.confinedModulus();
  P.law = options.law == PressureLaw::Linear ? kGpuLawLinear : kGpuLawLogarithmic;
  P.formulation = options.formulation == ContactFormulation::Lumped ? kGpuFormulationLumped
                                                                     : kGpuFormulationVariableThickness;
  P.pose = pose.data();
  P.seedPosition = seedPosition.data();
  P.depth = depth.data();
  P.pressure = pressure.data();
  P.hitTriangle = hitTriangle.data();
  P.blockPartials = blockPartials.data();
  P.regionPartials = regions > 0 ? regionPartials.data() : nullptr;
  P.counters = gpu.countTraversal ? counters.data() : nullptr;
}

void GpuContactEvaluator::Impl::enqueue() {
  mark(0);
  checkCuda(cudaMemcpyAsync(pose.data(), hostPose.data(), sizeof(GpuPose), cudaMemcpyHostToDevice, stream),
            "cudaMemcpyAsync of the pose");
  mark(1);
  checkCuda(launchContactKernel(params, gpu.blockSize, gpu.limitRegisters, stream), "launch of the contact kernel");
  mark(2);
  GpuTotals* t = reinterpret_cast<GpuTotals*>(totals.data());
  checkCuda(launchTotalsKernel(blockPartials.data(), params.regionPartials, blocks, options.regionCount,
                               options.topFraction, t, select.data(), stream),
            "launch of the totals kernel");
  for (int shift = 56; shift >= 0; shift -= 8)
    checkCuda(launchSelectPass(pressure.data(), rays, select.data(), shift, reduceGrid, stream),
              "launch of a top-fraction selection pass");
  checkCuda(launchTopSum(pressure.data(), rays, select.data(), topBlockSums.data(), reduceGrid, t, stream),
            "launch of the top-fraction sum");
  mark(3);
  checkCuda(cudaMemcpyAsync(hostTotals.data(), totals.data(), totalsBytes, cudaMemcpyDeviceToHost, stream),
            "cudaMemcpyAsync of the totals");
  mark(4);
}

void GpuContactEvaluator::Impl::captureGraph() {
  checkCuda(cudaStreamBeginCapture(stream, cudaStreamCaptureModeThreadLocal), "cudaStreamBeginCapture");
  capturing = true;
  try {
    enqueue();
    capturing = false;
  } catch (...) {
    capturing = false;
    cudaGraph_t broken = nullptr;
    (void)cudaStreamEndCapture(stream, &broken);
    if (broken) (void)cudaGraphDestroy(broken);
    throw;
  }
  checkCuda(cudaStreamEndCapture(stream, &graph), "cudaStreamEndCapture");
  checkCuda(cudaGraphInstantiate(&graphExec, graph, 0), "cudaGraphInstantiate");
}

void GpuContactEvaluator::Impl::finishResult(const Eigen::Isometry3d& X_G_cast, const Eigen::Isometry3d& X_G_target) {
  // As ContactEvaluator::evaluate(): the sums were formed in the casting frame; rotate them into G.
  const GpuTotals& t = *reinterpret_cast<const GpuTotals*>(hostTotals.data());
  const GpuRegionPartial* regionTotals = reinterpret_cast<const GpuRegionPartial*>(hostTotals.data() + sizeof(GpuTotals));
  const GpuPartial& s = t.total;
  const Vec3 force_C(s.force[0], s.force[1], s.force[2]);
  const Vec3 moment_C(s.moment[0], s.moment[1], s.moment[2]);
  const Vec3 weighted_C(s.weightedCentroid[0], s.weightedCentroid[1], s.weightedCentroid[2]);
  const Eigen::Matrix3d R_GC = X_G_cast.linear();
  const Vec3 p_GC = X_G_cast.translation(), p_GT = X_G_target.translation();
  ContactResult& r = result;
  r.onCasting.force_G = R_GC * force_C;
  r.onCasting.moment_G = R_GC * moment_C;
  r.onTarget.force_G = -r.onCasting.force_G;
  r.onTarget.moment_G = -r.onCasting.moment_G - (p_GC - p_GT).cross(r.onCasting.force_G);
  r.contactTriangles = s.triangles;
  r.contactArea = s.area;
  r.normalForce = s.normalForce;
  r.maxPressure = s.maxPressure;
  r.meanPressure = s.area > 0 ? s.normalForce / s.area : 0.0;
  r.centreOfPressure_G = s.normalForce > 0 ? Vec3(X_G_cast * (weighted_C / s.normalForce)) : Vec3::Zero();
  r.topFractionMeanPressure = t.topFractionMeanPressure;
  for (int g = 0; g < options.regionCount; ++g) {
    const GpuRegionPartial& q = regionTotals[g];
    ContactRegionResult& out = r.regions[static_cast<std::size_t>(g)];
    out.force_G = R_GC * Vec3(q.force[0], q.force[1], q.force[2]);
    out.normalForce = q.normalForce;
    out.area = q.area;
    out.triangles = q.triangles;
    const Vec3 w(q.weightedCentroid[0], q.weightedCentroid[1], q.weightedCentroid[2]);
    out.centreOfPressure_G = q.normalForce > 0 ? Vec3(X_G_cast * (w / q.normalForce)) : Vec3::Zero();
  }
}

GpuContactEvaluator::GpuContactEvaluator(const ContactSurface& casting, const ContactSurface& target,
                                         ContactOptions options, GpuContactOptions gpu)
    : impl_(std::make_unique<Impl>(casting, target, std::move(options), gpu)) {
  const auto t0 = std::chrono::steady_clock::now();
  Impl& m = *impl_;
  m.validate();
  std::string why;
  if (!gpuDeviceUsable(gpu.device, &why, &m.info)) throw GpuError("GpuContactEvaluator: " + why);
  checkCuda(cudaSetDevice(gpu.device), "cudaSetDevice(" + std::to_string(gpu.device) + ")");
  checkCuda(cudaStreamCreateWithFlags(&m.stream, cudaStreamNonBlocking), "cudaStreamCreateWithFlags");
  if (gpu.timeStages)
    for (cudaEvent_t& e : m.events) checkCuda(cudaEventCreate(&e), "cudaEventCreate");
  m.allocateAndUpload();
  m.result.regions.assign(static_cast<std::size_t>(m.options.regionCount), ContactRegionResult{});
  m.hostPressure.assign(static_cast<std::size_t>(m.rays), 0.0);
  m.hostDepth.assign(static_cast<std::size_t>(m.rays), 0.0);
  m.hostHitTriangle.assign(static_cast<std::size_t>(m.rays), -1);
  m.pressureFresh = m.depthFresh = m.hitFresh = true;  // nothing evaluated yet: zeros and -1, as the CPU
  // The uploads ran on the legacy default stream and the memsets on ours: finish both before the first step.
  checkCuda(cudaDeviceSynchronize(), "cudaDeviceSynchronize after the upload");
  if (gpu.useGraph) m.captureGraph();
  m.setupSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

GpuContactEvaluator::~GpuContactEvaluator() = default;

const ContactResult& GpuContactEvaluator::evaluate(const Eigen::Isometry3d& X_G_cast,
                                                   const Eigen::Isometry3d& X_G_target) {
  Impl& m = *impl_;
  // The casting frame in the target frame, computed exactly as the CPU does (same Eigen expression).
  const Eigen::Isometry3d X_TC = X_G_target.inverse(Eigen::Isometry) * X_G_cast;
  GpuPose& p = *m.hostPose.data();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) p.R[3 * i + j] = X_TC.linear()(i, j);
    p.p[i] = X_TC.translation()[i];
  }
  p.seeded = m.options.coherent && m.haveHits ? 1 : 0;
  p.pad = 0;
  checkCuda(cudaSetDevice(m.gpu.device), "cudaSetDevice");
  if (m.graphExec) {
    m.mark(0);
    checkCuda(cudaGraphLaunch(m.graphExec, m.stream), "cudaGraphLaunch");
    m.mark(4);
  } else {
    m.enqueue();
  }
  checkCuda(cudaStreamSynchronize(m.stream), "the contact evaluation on the device (cudaStreamSynchronize)");
  if (m.gpu.timeStages) {
    auto between = [&m](int a, int b) {
      float ms = 0;
      checkCuda(cudaEventElapsedTime(&ms, m.events[a], m.events[b]), "cudaEventElapsedTime");
      return static_cast<double>(ms);
    };
    m.stageTimes.total = between(0, 4);
    if (!m.graphExec) {
      m.stageTimes.poseUpload = between(0, 1);
      m.stageTimes.contactKernel = between(1, 2);
      m.stageTimes.reductions = between(2, 3);
      m.stageTimes.download = between(3, 4);
    }
  }
  m.haveHits = true;
  ++m.evaluations;
  m.pressureFresh = m.depthFresh = m.hitFresh = false;
  m.finishResult(X_G_cast, X_G_target);
  return m.result;
}

namespace {
template <typename T>
void download(std::vector<T>& host, const DeviceArray<T>& device, const char* what) {
  if (host.empty()) return;
  const cudaError_t status =
      cudaMemcpy(host.data(), device.data(), host.size() * sizeof(T), cudaMemcpyDeviceToHost);
  if (status != cudaSuccess) checkCuda(status, std::string("cudaMemcpy of the per-triangle ") + what);
}
}  // namespace

const std::vector<double>& GpuContactEvaluator::pressure() const {
  if (!impl_->pressureFresh) download(impl_->hostPressure, impl_->pressure, "pressures");
  impl_->pressureFresh = true;
  return impl_->hostPressure;
}

const std::vector<double>& GpuContactEvaluator::depth() const {
  if (!impl_->depthFresh) download(impl_->hostDepth, impl_->depth, "depths");
  impl_->depthFresh = true;
  return impl_->hostDepth;
}

const std::vector<std::int32_t>& GpuContactEvaluator::targetTriangle() const {
  if (!impl_->hitFresh) download(impl_->hostHitTriangle, impl_->hitTriangle, "hit triangles");
  impl_->hitFresh = true;
  return impl_->hostHitTriangle;
}

void GpuContactEvaluator::resetCoherence() { impl_->haveHits = false; }
const ContactOptions& GpuContactEvaluator::options() const { return impl_->options; }
const GpuContactOptions& GpuContactEvaluator::gpuOptions() const { return impl_->gpu; }
const GpuDeviceInfo& GpuContactEvaluator::deviceInfo() const { return impl_->info; }
double GpuContactEvaluator::setupSeconds() const { return impl_->setupSeconds; }
GpuStageTimes GpuContactEvaluator::lastStageTimes() const { return impl_->stageTimes; }

GpuTraversalStats GpuContactEvaluator::traversalStats() const {
  GpuTraversalStats s;
  s.evaluations = impl_->evaluations;
  if (!impl_->gpu.countTraversal || impl_->evaluations == 0 || impl_->rays == 0) return s;
  GpuTraversalCounters c{};
  checkCuda(cudaMemcpy(&c, impl_->counters.data(), sizeof c, cudaMemcpyDeviceToHost), "cudaMemcpy of the counters");
  const double per = 1.0 / (static_cast<double>(impl_->evaluations) * impl_->rays);
  s.nodesPerRay = c.nodesVisited * per;
  s.trianglesPerRay = c.trianglesTested * per;
  s.seedTestsPerRay = c.seedTests * per;
  return s;
}

std::size_t GpuContactEvaluator::deviceBytes() const {
  const Impl& m = *impl_;
  return m.cast.bytes() + m.castTriangle.bytes() + m.castRegion.bytes() + m.nodes.bytes() + m.leaves.bytes() +
         m.leafThickness.bytes() + m.pose.bytes() + m.seedPosition.bytes() + m.hitTriangle.bytes() + m.depth.bytes() +
         m.pressure.bytes() + m.blockPartials.bytes() + m.regionPartials.bytes() + m.totals.bytes() +
         m.select.bytes() + m.topBlockSums.bytes() + m.counters.bytes();
}

}  // namespace kneesim::geometry
