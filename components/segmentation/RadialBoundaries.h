#pragma once
// The thesis' radial projection (ch. 3, Figs. 16-17): from the bone centre P2 of a slice, rays at equal angles
// over the sector from the anterior start P1 to the posterior end P3; on each ray, going outwards, the inner
// (bone-cartilage) boundary is where the cartilage membership rises through 1/2 and the outer (cartilage-soft
// tissue) boundary where it falls through 1/2 again, each refined to a fraction of a pixel (Catmull-Rom values
// every quarter pixel, linear between them), and each accepted only where a Canny edge lies within edgeTolerance of it.
// A candidate layer thinner than minThickness is noise and the search goes on outwards; a ray whose first layer
// is thicker than maxThickness, or that finds none, is a miss.
// Where the slice's intensities are given, each boundary is then placed by the area under the intensity profile
// rather than the membership's: the partial-volume model is linear in intensity (a pixel's value is the
// fraction-weighted sum of its tissues'), not in the classes' membership, which saturates inside a class and moves
// the membership's area step off the half-fraction point by a share of the ramp's width (ramps are wide where the
// layer crosses the 1.5 mm slice obliquely). The window's plateau values are the intensity over half a pixel at
// each end; a window whose ends differ by less than minContrast does not span a tissue boundary (where the
// femoral and tibial layers touch), and the membership's step is kept.
// All positions are in-slice [mm] (SliceImage.h).
#include "segmentation/SliceImage.h"

#include <Eigen/Core>

#include <vector>

namespace kneesim::segmentation {

enum class SweepArc { Auto, Short, Long };  // Auto: of the two arcs from P1 to P3, the one with more hits

struct RayParameters {
  int rays = 90;                 // rays over the sector; the thesis leaves the count to the user (Fig. 16)
  SweepArc arc = SweepArc::Auto;
  double minThickness = 0.3;     // [mm] thinner layers are noise (knee cartilage: 1-6 mm; Eckstein et al. 2006)
  double maxThickness = 8.0;     // [mm] thicker first layers are not cartilage
  double reachFactor = 1.5;      // rays reach reachFactor * max(|P1 - P2|, |P3 - P2|)
  double edgeTolerance = 1.5;    // [pixels] distance from a boundary to the nearest Canny edge pixel
  // With intensities: a layer whose profile dips between two cartilage levels (two layers touching, their gap
  // partial-volumed) ends at the dip (RadialBoundaries.cpp, touchingValley); the thesis corrected such rays by hand.
  bool splitTouchingLayers = true;
};

struct RayBoundary {
  double angle = 0;        // [rad] in-slice, from +u towards +v
  bool found = false;
  double tInner = 0, tOuter = 0;  // [mm] from the centre along the ray
  Eigen::Vector2d inner = Eigen::Vector2d::Zero(), outer = Eigen::Vector2d::Zero();  // in-slice [mm]
};

struct RadialResult {
  std::vector<RayBoundary> rays;  // in order from P1 to P3
  int hits = 0;
};

// membership: the cartilage membership (0 in the bone); edges: Canny's edge mask (may be empty: no edge check);
// intensity: the slice's intensities on the same grid (null: boundaries placed on the membership alone), with
// minContrast in its units.
RadialResult castRadialRays(const SliceImage& membership, const SliceMask& edges, const Eigen::Vector2d& anterior,
                            const Eigen::Vector2d& centre, const Eigen::Vector2d& posterior, const RayParameters& parameters,
                            const SliceImage* intensity = nullptr, double minContrast = 0);

}  // namespace kneesim::segmentation
