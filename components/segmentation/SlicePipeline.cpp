#include "segmentation/SlicePipeline.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kneesim::segmentation {

namespace {

SliceImage crop(const SliceImage& s, int u0, int v0, int w, int h) {
  SliceImage out(w, h, s.spacingU, s.spacingV);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) out.at(u, v) = s.at(u0 + u, v0 + v);
  return out;
}

// The mask eroded by a square of half-width r pixels along u and v (a separable minimum).
SliceMask erode(const SliceMask& m, int ru, int rv) {
  SliceMask rows = m, out = m;
  for (int v = 0; v < m.height; ++v)
    for (int u = 0; u < m.width; ++u) {
      std::uint8_t x = 1;
      for (int d = -ru; d <= ru && x; ++d) x = m.inside(u + d, v) ? m.at(u + d, v) : 0;
      rows.at(u, v) = x;
    }
  for (int v = 0; v < m.height; ++v)
    for (int u = 0; u < m.width; ++u) {
      std::uint8_t x = 1;
      for (int d = -rv; d <= rv && x; ++d) x = rows.inside(u, v + d) ? rows.at(u, v + d) : 0;
      out.at(u, v) = x;
    }
  return out;
}

}  // namespace

SliceOutcome segmentSlice(const SliceImage& slice, const SlicePoints& points, const SliceParameters& prm) {
  SliceOutcome out;
  out.slice = points.slice;
  // 1. The crop: the square the rays reach, plus a margin.
  const Eigen::Vector2d& c = points.q[1];
  const double reach = prm.rays.reachFactor * std::max((points.q[0] - c).norm(), (points.q[2] - c).norm()) + prm.marginMm;
  const int u0 = std::max(0, static_cast<int>(std::floor((c[0] - reach) / slice.spacingU)));
  const int v0 = std::max(0, static_cast<int>(std::floor((c[1] - reach) / slice.spacingV)));
  const int u1 = std::min(slice.width - 1, static_cast<int>(std::ceil((c[0] + reach) / slice.spacingU)));
  const int v1 = std::min(slice.height - 1, static_cast<int>(std::ceil((c[1] + reach) / slice.spacingV)));
  if (u1 - u0 < 4 || v1 - v0 < 4) {
    out.note = "the points span less than 4 pixels";
    return out;
  }
  out.u0 = u0;
  out.v0 = v0;
  const SliceImage roi = smoothPreservingEdges(crop(slice, u0, v0, u1 - u0 + 1, v1 - v0 + 1), prm.smoothing);
  const Eigen::Vector2d offset(u0 * slice.spacingU, v0 * slice.spacingV);
  const Eigen::Vector2d p1 = points.q[0] - offset, p2 = c - offset, p3 = points.q[2] - offset;

  // 2. Bone, grown from P2 and cleared.
  const SliceMask bone = boneByGeodesicActiveContour(roi, p2[0], p2[1], prm.bone);
  // Cleared: the bone less a rim of boneRimMm, so that a contour that crept past the bone-cartilage edge clears
  // no cartilage; the rays' inner boundary is found at the edge itself.
  const SliceMask cleared = erode(bone, static_cast<int>(std::lround(prm.boneRimMm / roi.spacingU)),
                                  static_cast<int>(std::lround(prm.boneRimMm / roi.spacingV)));

  // 3. Fuzzy C-means of the pixels outside the bone; the cartilage membership, 0 in the bone.
  std::vector<float> samples;
  samples.reserve(roi.pixels.size());
  for (std::size_t i = 0; i < roi.pixels.size(); ++i)
    if (!cleared.pixels[i]) samples.push_back(roi.pixels[i]);
  FuzzyCMeansResult classes;
  try {
    classes = fuzzyCMeans(samples, prm.classes);
  } catch (const std::invalid_argument& e) {
    out.note = std::string("no classes outside the bone (") + e.what() + ")";
    return out;
  }
  out.classCentres = classes.centres;
  const int cartilage = std::clamp(prm.classes.classes - prm.cartilageClassRank, 0, prm.classes.classes - 1);
  SliceImage membership(roi.width, roi.height, roi.spacingU, roi.spacingV);
  for (std::size_t i = 0; i < roi.pixels.size(); ++i)
    membership.pixels[i] = cleared.pixels[i] ? 0.0f : static_cast<float>(classes.membership(roi.pixels[i], cartilage));

  // 4. Canny edges of the cleaned image.
  const SliceMask edges = cannyEdges(membership, prm.edges);

  // 5. Rays from P2 between P1 and P3.
  // Boundaries placed on the intensities (RadialBoundaries.h) where a window spans at least a quarter of the
  // cartilage's contrast to its nearest class: a quarter, so that half-pixel plateau means at SNR 10 (noise a tenth
  // of the cartilage's intensity) still tell a boundary from a layer's interior.
  double contrast = std::numeric_limits<double>::infinity();
  for (int k = 0; k < prm.classes.classes; ++k)
    if (k != cartilage) contrast = std::min(contrast, std::abs(classes.centres[static_cast<std::size_t>(k)] - classes.centres[static_cast<std::size_t>(cartilage)]));
  const RadialResult rays = prm.intensityBoundaries && std::isfinite(contrast)
                                ? castRadialRays(membership, edges, p1, p2, p3, prm.rays, &roi, 0.25 * contrast)
                                : castRadialRays(membership, edges, p1, p2, p3, prm.rays);
  out.rays = static_cast<int>(rays.rays.size());
  out.hits = rays.hits;
  if (rays.hits < prm.minHitFraction * static_cast<double>(rays.rays.size())) {
    out.note = std::to_string(rays.hits) + " of " + std::to_string(rays.rays.size()) + " rays found cartilage";
    return out;
  }

  // 6. Contours, filled as coverage of the crop.
  out.contours = cartilageContours(rays);
  out.coverage = SliceImage(roi.width, roi.height, roi.spacingU, roi.spacingV, 0.0f);
  fillCoverage(out.contours, out.coverage);
  for (auto& polygon : out.contours)
    for (auto& q : polygon) q += offset;
  out.boundaries = rays.rays;
  for (auto& b : out.boundaries) b.inner += offset, b.outer += offset;
  out.found = !out.contours.empty();
  if (!out.found) out.note = "no run of 3 neighbouring rays found cartilage";
  return out;
}

}  // namespace kneesim::segmentation
