#include "segmentation/RadialBoundaries.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kneesim::segmentation {

namespace {

// True when an edge pixel lies within `tolerance` pixels of q [mm].
bool nearEdge(const SliceMask& edges, const Eigen::Vector2d& q, double tolerance) {
  if (edges.pixels.empty()) return true;
  const int cu = static_cast<int>(std::lround(q[0] / edges.spacingU)), cv = static_cast<int>(std::lround(q[1] / edges.spacingV));
  const int r = static_cast<int>(std::ceil(tolerance));
  for (int dv = -r; dv <= r; ++dv)
    for (int du = -r; du <= r; ++du)
      if (du * du + dv * dv <= tolerance * tolerance + 1e-9 && edges.inside(cu + du, cv + dv) && edges.at(cu + du, cv + dv)) return true;
  return false;
}

// The boundary position from the area under the profile: between a and b, where the value goes from va to vb,
// the step that has the same integral lies at a + integral(vb - m) / (vb - va). For a partial-volume ramp sampled
// at pixel centres and interpolated linearly this is exact where the crossing of 1/2 is not (up to ~0.09 pixel).
template <class F>
double stepPosition(const F& value, double a, double b, double step) {
  const double va = value(a), vb = value(b);
  if (std::abs(vb - va) < 0.2) return std::numeric_limits<double>::quiet_NaN();
  const int n = std::max(2, static_cast<int>(std::ceil((b - a) / step)));
  const double h = (b - a) / n;
  double integral = 0;
  for (int i = 0; i <= n; ++i) integral += (i == 0 || i == n ? 0.5 : 1.0) * (vb - value(a + i * h));
  return a + integral * h / (vb - va);
}

// The same with the plateau values from the profile's mean over `plateau` at each end of [a, b]; NaN where they
// differ by less than minContrast.
template <class F>
double stepPositionOnPlateaus(const F& value, double a, double b, double step, double plateau, double minContrast) {
  const int m = std::max(1, static_cast<int>(std::lround(plateau / step)));
  double va = 0, vb = 0;
  for (int i = 0; i <= m; ++i) va += value(a + i * step), vb += value(b - i * step);
  va /= m + 1, vb /= m + 1;
  if (!(std::abs(vb - va) >= minContrast) || vb == va) return std::numeric_limits<double>::quiet_NaN();
  const int n = std::max(2, static_cast<int>(std::ceil((b - a) / step)));
  const double h = (b - a) / n;
  double integral = 0;
  for (int i = 0; i <= n; ++i) integral += (i == 0 || i == n ? 0.5 : 1.0) * (vb - value(a + i * h));
  return a + integral * h / (vb - va);
}

// Where two cartilage layers touch (the tibial and femoral), the membership may not fall through 1/2 between
// them: the thin gap between them is partial-volumed into a shallow valley of the intensity profile. Returns the
// valley's deepest point within (tIn, tOut) when it lies more than minContrast (the quarter of the cartilage's
// contrast that marks a tissue boundary, SlicePipeline.cpp) below the mean level on both sides, each side at least
// minThickness of layer; NaN otherwise. The valley's depth is a one-pixel mean (noise), the sides' their means.
double touchingValley(const SliceImage& intensity, const Eigen::Vector2d& c, const Eigen::Vector2d& d, double tIn, double tOut,
                      double step, double px, double minThickness, double minContrast) {
  if (!(minContrast > 0)) return std::numeric_limits<double>::quiet_NaN();
  const double margin = std::max(minThickness, px);  // off the layer's own ramps
  const double a = tIn + margin, b = tOut - margin;
  if (b - a < 2 * minThickness) return std::numeric_limits<double>::quiet_NaN();
  std::vector<double> t, v;
  for (double x = a; x <= b + 1e-9; x += step) {
    const Eigen::Vector2d q = c + x * d;
    t.push_back(x);
    v.push_back(intensity.sample(q[0], q[1]));
  }
  const int w = std::max(1, static_cast<int>(std::lround(0.5 * px / step)));  // +- half a pixel
  double best = std::numeric_limits<double>::infinity();
  std::size_t at = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (t[i] - a < minThickness || b - t[i] < minThickness) continue;
    double sum = 0;
    int n = 0;
    for (int k = -w; k <= w; ++k) {
      const std::ptrdiff_t j = static_cast<std::ptrdiff_t>(i) + k;
      if (j >= 0 && j < static_cast<std::ptrdiff_t>(v.size())) sum += v[static_cast<std::size_t>(j)], ++n;
    }
    if (sum / n < best) best = sum / n, at = i;
  }
  if (!std::isfinite(best)) return std::numeric_limits<double>::quiet_NaN();
  double left = 0, right = 0;
  int nl = 0, nr = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (t[i] < t[at] - 2 * w * step) left += v[i], ++nl;
    else if (t[i] > t[at] + 2 * w * step) right += v[i], ++nr;
  }
  if (nl == 0 || nr == 0) return std::numeric_limits<double>::quiet_NaN();
  return std::min(left / nl, right / nr) - best > minContrast ? t[at] : std::numeric_limits<double>::quiet_NaN();
}

RayBoundary castOne(const SliceImage& m, const SliceMask& edges, const Eigen::Vector2d& c, double angle, double reach,
                    const RayParameters& prm, const SliceImage* intensity, double minContrast) {
  RayBoundary b;
  b.angle = angle;
  const Eigen::Vector2d d(std::cos(angle), std::sin(angle));
  const double step = 0.25 * std::min(m.spacingU, m.spacingV);  // a quarter pixel
  auto value = [&](double t) { const Eigen::Vector2d q = c + t * d; return m.sample(q[0], q[1]); };
  double previous = value(0);
  double tIn = -1;
  const double tolerance = prm.edgeTolerance;
  for (double t = step; t <= reach; t += step) {
    const double now = value(t);
    if (tIn < 0 && previous < 0.5 && now >= 0.5) {
      const double ti = t - step + step * (0.5 - previous) / (now - previous);
      if (nearEdge(edges, c + ti * d, tolerance)) tIn = ti;
    } else if (tIn >= 0 && previous >= 0.5 && now < 0.5) {
      double to = t - step + step * (previous - 0.5) / (previous - now);
      if (!nearEdge(edges, c + to * d, tolerance)) {
        previous = now;
        continue;  // an inner fold of the layer, not its outer boundary: the layer goes on
      }
      if (to - tIn < prm.minThickness) {
        tIn = -1;  // noise: search on
      } else {
        bool touching = false;
        if (intensity && prm.splitTouchingLayers) {
          const double split = touchingValley(*intensity, c, d, tIn, to, step, std::max(m.spacingU, m.spacingV), prm.minThickness, minContrast);
          if (std::isfinite(split)) to = split, touching = true;
        }
        if (to - tIn <= prm.maxThickness) {
          // Refine both by their areas, over 1.5 pixels each side but within the layer's half and the ray.
          const double px = std::max(m.spacingU, m.spacingV);
          const double w = std::min(1.5 * px, 0.5 * (to - tIn));
          double ri, ro;
          if (intensity) {
            auto level = [&](double t) { const Eigen::Vector2d q = c + t * d; return intensity->sample(q[0], q[1]); };
            ri = stepPositionOnPlateaus(level, std::max(0.0, tIn - 1.5 * px), tIn + w, step, 0.5 * px, minContrast);
            ro = stepPositionOnPlateaus(level, to - w, std::min(reach, to + 1.5 * px), step, 0.5 * px, minContrast);
            if (!std::isfinite(ri)) ri = stepPosition(value, std::max(0.0, tIn - 1.5 * px), tIn + w, step);
            if (!std::isfinite(ro)) ro = stepPosition(value, to - w, std::min(reach, to + 1.5 * px), step);
          } else {
            ri = stepPosition(value, std::max(0.0, tIn - 1.5 * px), tIn + w, step);
            ro = stepPosition(value, to - w, std::min(reach, to + 1.5 * px), step);
          }
          if (std::isfinite(ri) && std::abs(ri - tIn) < px) tIn = ri;
          if (!touching && std::isfinite(ro) && std::abs(ro - to) < px) to = ro;
          b.found = true;
          b.tInner = tIn;
          b.tOuter = to;
          b.inner = c + tIn * d;
          b.outer = c + to * d;
        }
        return b;
      }
    }
    if (tIn >= 0 && t - tIn > prm.maxThickness) return b;  // too thick: not cartilage
    previous = now;
  }
  return b;
}

RadialResult sweep(const SliceImage& m, const SliceMask& edges, const Eigen::Vector2d& c, double a1, double span, double reach,
                   const RayParameters& prm, const SliceImage* intensity, double minContrast) {
  RadialResult r;
  const int n = std::max(2, prm.rays);
  r.rays.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    r.rays.push_back(castOne(m, edges, c, a1 + span * i / (n - 1), reach, prm, intensity, minContrast));
    r.hits += r.rays.back().found ? 1 : 0;
  }
  return r;
}

}  // namespace

RadialResult castRadialRays(const SliceImage& membership, const SliceMask& edges, const Eigen::Vector2d& anterior,
                            const Eigen::Vector2d& centre, const Eigen::Vector2d& posterior, const RayParameters& prm,
                            const SliceImage* intensity, double minContrast) {
  const Eigen::Vector2d e1 = anterior - centre, e3 = posterior - centre;
  const double reach = prm.reachFactor * std::max(e1.norm(), e3.norm());
  const double a1 = std::atan2(e1[1], e1[0]);
  double ccw = std::atan2(e3[1], e3[0]) - a1;  // the counter-clockwise angle from P1 to P3, in (0, 2 pi]
  while (ccw <= 0) ccw += 2 * M_PI;
  while (ccw > 2 * M_PI) ccw -= 2 * M_PI;
  const double cw = ccw - 2 * M_PI;  // the other arc, clockwise (negative)
  const double shortSpan = ccw <= M_PI ? ccw : cw, longSpan = ccw <= M_PI ? cw : ccw;
  switch (prm.arc) {
    case SweepArc::Short: return sweep(membership, edges, centre, a1, shortSpan, reach, prm, intensity, minContrast);
    case SweepArc::Long: return sweep(membership, edges, centre, a1, longSpan, reach, prm, intensity, minContrast);
    case SweepArc::Auto: break;
  }
  RadialResult s = sweep(membership, edges, centre, a1, shortSpan, reach, prm, intensity, minContrast);
  RadialResult l = sweep(membership, edges, centre, a1, longSpan, reach, prm, intensity, minContrast);
  return l.hits > s.hits ? l : s;
}

}  // namespace kneesim::segmentation
