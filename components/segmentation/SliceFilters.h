#pragma once
// The ITK stages of one slice (thesis ch. 3), behind ITK-free types so that only SliceFilters.cpp compiles ITK:
//   boneByGeodesicActiveContour: the bone region grown from a small disc at the bone centre by a geodesic active
//     contour (Caselles, Kimmel and Sapiro 1997; itk::GeodesicActiveContourLevelSetImageFilter) on the speed image
//     g = sigmoid(|grad G_sigma * I|), which is ~1 inside homogeneous bone and ~0 on its boundary;
//   cannyEdges: Canny's edges (Canny 1986; itk::CannyEdgeDetectionImageFilter), 1 on an edge, else 0;
//   smoothPreservingEdges: noise reduction before the classes and edges by the modified curvature diffusion
//     equation (Whitaker and Xue 2001; itk::CurvatureAnisotropicDiffusionImageFilter), which smooths within tissues and
//     not across their boundaries, and, unlike Perona-Malik diffusion, never sharpens an edge (so the area under a
//     partial-volume ramp, where the rays place boundaries, is kept).
#include "segmentation/SliceImage.h"

namespace kneesim::segmentation {

struct GeodesicContourParameters {
  double gradientSigma = 0.6;        // [mm] Gaussian of the gradient magnitude: ~2 pixels of a 0.3 mm slice
  double initialRadius = 2.0;        // [mm] the seed disc, "slightly smaller than the bony region" (thesis): a few mm
  double propagationScaling = 1.0;   // ITK's example values (ITK Software Guide 4.3.3, GeodesicActiveContour)
  double curvatureScaling = 1.0;
  double advectionScaling = 1.0;
  double maximumRmsError = 0.02;     // ITK's example value
  int iterations = 400;              // enough to fill a bone of ~25 mm radius at 0.3 mm pixels
};

struct CannyParameters {
  double variance = 0.09;       // [mm^2] Gaussian variance (sigma 0.3 mm, one pixel of a 0.3 mm slice)
  double lowerThreshold = 0.0;  // hysteresis thresholds on the gradient magnitude; <= 0: chosen from the image
  double upperThreshold = 0.0;  //   (upper: 70th percentile of the non-zero gradient, lower: half of it)
};

struct DiffusionParameters {
  int iterations = 5;        // ITK Software Guide's CurvatureAnisotropicDiffusionImageFilter example: 5, 0.125, 3
  double timeStep = 0.125;   // the stability limit of a 2D explicit scheme (ITK: 1/2^(N+1))
  double conductance = 3.0;  // relative to the image's mean gradient magnitude (ITK scales it so)
};

// The image smoothed within regions (iterations 0: a copy).
SliceImage smoothPreservingEdges(const SliceImage& image, const DiffusionParameters& parameters);

// The bone region (1) grown from the disc of initialRadius around (qu, qv) [mm].
SliceMask boneByGeodesicActiveContour(const SliceImage& image, double qu, double qv, const GeodesicContourParameters& parameters);

SliceMask cannyEdges(const SliceImage& image, const CannyParameters& parameters);

}  // namespace kneesim::segmentation
