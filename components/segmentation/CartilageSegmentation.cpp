#include "segmentation/CartilageSegmentation.h"

#include "framework/Diagnostics.h"
#include "segmentation/IsoSurface.h"
#include "segmentation/MeshDecimation.h"

#include <Eigen/Dense>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

namespace kneesim::segmentation {

using geometry::Vec3;
using Clock = std::chrono::steady_clock;

Vec3 CartilageResult::centreAt(const SlicedVolume& volume, const Vec3& p) const {
  if (points.empty()) return p;
  const double k = volume.toSlice(p)[0];
  // points are per consecutive slice, ascending.
  const double first = points.front().slice, last = points.back().slice;
  const double kk = std::clamp(k, first, last);
  const std::size_t i = std::min(points.size() - 1, static_cast<std::size_t>(std::floor(kk - first)));
  const std::size_t j = std::min(points.size() - 1, i + 1);
  const double w = std::clamp(kk - first - static_cast<double>(i), 0.0, 1.0);
  const Eigen::Vector2d c = (1 - w) * points[i].q[1] + w * points[j].q[1];
  return volume.toPhysical({k, c[0], c[1]});
}

CartilageResult segmentCartilage(const SlicedVolume& volume, CartilageKind kind, const std::vector<KeySlicePoints>& keys,
                                 const SegmentationParameters& prm) {
  CartilageResult r;
  r.kind = kind;
  r.points = interpolateKeySlices(keys, volume);
  const std::size_t n = r.points.size();

  // Every slice through the per-slice pipeline, prm.threads at a time.
  const auto t0 = Clock::now();
  std::vector<SliceOutcome> outcomes(n);
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failureMutex;
  auto worker = [&] {
    for (std::size_t i = next++; i < n; i = next++) {
      try {
        outcomes[i] = segmentSlice(volume.slice(r.points[i].slice), r.points[i], prm.slice);
      } catch (const std::exception& e) {  // a filter that fails on one slice (ITK's exceptions): that slice is missed
        outcomes[i] = SliceOutcome{};
        outcomes[i].slice = r.points[i].slice;
        outcomes[i].note = std::string("failed: ") + e.what();
      } catch (...) {
        std::lock_guard<std::mutex> lock(failureMutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::max(1, prm.threads); ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  r.sliceSeconds = std::chrono::duration<double>(Clock::now() - t0).count();

  const auto t1 = Clock::now();
  int uMin = 1 << 30, vMin = 1 << 30, uMax = -1, vMax = -1, kMin = 1 << 30, kMax = -1;
  for (std::size_t i = 0; i < n; ++i) {
    const SliceOutcome& o = outcomes[i];
    r.slices.push_back({r.points[i].slice, r.points[i].key, o.found, o.rays, o.hits, o.note});
    if (!o.found) {
      r.missedSlices.push_back(r.points[i].slice);
      continue;
    }
    uMin = std::min(uMin, o.u0), vMin = std::min(vMin, o.v0);
    uMax = std::max(uMax, o.u0 + o.coverage.width - 1), vMax = std::max(vMax, o.v0 + o.coverage.height - 1);
    kMin = std::min(kMin, o.slice), kMax = std::max(kMax, o.slice);
  }
  if (kMax < 0)
    throw InputError(std::string("no ") + cartilageName(kind) + " cartilage was found on any of its " + std::to_string(n) +
                     " slices; check its points (anterior start, bone centre, posterior end, on the cartilage's slices) and the image contrast (cartilage_class_rank)");

  // The 3D label: the slices' coverage in one grid with an empty layer around it, so the surface closes.
  ScalarGrid grid;
  grid.size = {uMax - uMin + 3, vMax - vMin + 3, kMax - kMin + 3};
  grid.values.assign(static_cast<std::size_t>(grid.size[0]) * static_cast<std::size_t>(grid.size[1]) * static_cast<std::size_t>(grid.size[2]), 0.0f);
  for (const SliceOutcome& o : outcomes) {
    if (!o.found) continue;
    for (int v = 0; v < o.coverage.height; ++v)
      for (int u = 0; u < o.coverage.width; ++u)
        grid.at(o.u0 + u - uMin + 1, o.v0 + v - vMin + 1, o.slice - kMin + 1) = o.coverage.at(u, v);
  }
  // Grid index (i, j, k) -> slice coordinates (kMin - 1 + k, (uMin - 1 + i) su, (vMin - 1 + j) sv) -> physical.
  const SliceImage any = volume.slice(kMin);
  const Vec3 base = volume.toPhysical({kMin - 1.0, (uMin - 1) * any.spacingU, (vMin - 1) * any.spacingV});
  grid.b = base;
  grid.A.col(0) = volume.toPhysical({kMin - 1.0, uMin * any.spacingU, (vMin - 1) * any.spacingV}) - base;
  grid.A.col(1) = volume.toPhysical({kMin - 1.0, (uMin - 1) * any.spacingU, vMin * any.spacingV}) - base;
  grid.A.col(2) = volume.toPhysical({static_cast<double>(kMin), (uMin - 1) * any.spacingU, (vMin - 1) * any.spacingV}) - base;

  const auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  r.surfaceMm = extractIsoSurface(grid, 0.5f);
  r.extractedTriangles = r.surfaceMm.triangles.size();
  r.extractSeconds = since(t1);
  auto t = Clock::now();
  smoothTaubin(r.surfaceMm, prm.smoothing);
  r.smoothSeconds = since(t);
  t = Clock::now();
  decimateMesh(r.surfaceMm, prm.targetTriangles);
  r.decimateSeconds = since(t);
  t = Clock::now();
  const auto centre = [&](const Vec3& p) { return r.centreAt(volume, p); };
  // The surface's sides from the rays' labelled boundaries of every found slice (LayerSides.h).
  LayerSides sides(volume);
  for (const SliceOutcome& o : outcomes)
    if (o.found) sides.addSlice(o.slice, o.boundaries);
  r.thickness = computeThickness(r.surfaceMm, raySides(sides));
  r.summary = summariseThickness(kind, prm.side, r.surfaceMm, r.thickness, centre);
  r.thicknessSeconds = since(t);
  r.surfaceSeconds = since(t1);
  return r;
}

}  // namespace kneesim::segmentation
