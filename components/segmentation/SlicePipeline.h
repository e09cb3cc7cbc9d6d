#pragma once
// One sagittal slice through the thesis' pipeline (ch. 3), the stages in order:
//   1. crop to the region the rays can reach (centre +- reach), so the cost follows the cartilage, not the image;
//   2. bone: a geodesic active contour grown from the bone centre P2 (SliceFilters.h), then cleared less a rim;
//   3. fuzzy C-means of the pixels outside the bone (FuzzyCMeans.h); the cartilage membership image, 0 in the bone;
//   4. Canny edges of that cleaned image (SliceFilters.h);
//   5. rays from P2 between P1 and P3, inner and outer boundaries on each (RadialBoundaries.h);
//   6. the closed contours, filled as pixel coverage (SliceContour.h).
// A slice where too few rays find cartilage is reported (found = false) and contributes nothing.
#include "segmentation/FuzzyCMeans.h"
#include "segmentation/KeySliceInterpolation.h"
#include "segmentation/RadialBoundaries.h"
#include "segmentation/SliceContour.h"
#include "segmentation/SliceFilters.h"

#include <string>
#include <vector>

namespace kneesim::segmentation {

struct SliceParameters {
  DiffusionParameters smoothing;  // before everything else (SliceFilters.h)
  GeodesicContourParameters bone;
  FuzzyCMeansParameters classes;
  int cartilageClassRank = 1;     // 1: the brightest class is cartilage; on DESS, whose fluid is brighter, 2
  CannyParameters edges;
  RayParameters rays;
  double minHitFraction = 0.2;    // fewer rays with cartilage than this: the slice has none
  bool intensityBoundaries = true;  // boundaries by the area under the intensity profile (RadialBoundaries.h)
  double marginMm = 2.0;          // [mm] around the rays' reach in the crop
  double boneRimMm = 1.0;         // [mm] the rim of the contour's bone left uncleared (the contour may pass the
                                  //   edge by ~0.6 mm on a 0.3 mm grid: our synthetic slice test)
};

struct SliceOutcome {
  int slice = 0;
  bool found = false;
  int rays = 0, hits = 0;
  std::vector<Polygon2> contours;  // in-slice [mm], whole-slice coordinates
  std::vector<RayBoundary> boundaries;  // whole-slice coordinates
  SliceImage coverage;             // the crop's coverage of cartilage [0, 1]
  int u0 = 0, v0 = 0;              // the crop's first pixel in the slice
  std::vector<double> classCentres;
  std::string note;                // why no cartilage, when found is false
};

SliceOutcome segmentSlice(const SliceImage& slice, const SlicePoints& points, const SliceParameters& parameters);

}  // namespace kneesim::segmentation
