#pragma once
// The knee frame K of a segmented femur, found in the image: where a knee model's femur frame lies in the image's
// physical LPS frame I (issue 18 point 5, the MR-to-model path).
//
// K is the generated knee's femur frame (models/generated_knee/README.md): origin on the flexion axis midway between
// the condyle centres, x anterior, y superior, z to the subject's right (OpenSim's axes; lateral in a right knee).
// The flexion axis passes through the centres of the posterior condyles' circular profiles (Hollister et al. 1993;
// Churchill et al. 1998), the construction the generated knee's condyles are built on. So:
//   1. the condylar part of the femoral articular surface: vertices whose (area-weighted) normal faces neither
//      anterior (the trochlea) nor superior, more than cos 72.5 deg (0.3) along either of the image's anatomical axes
//      (I: anterior -y, superior +z);
//   2. split into the left and right condyle: two clusters along the left-right axis;
//   3. a sphere fitted to each (algebraic least squares: |p|^2 = 2 c.p + d);
//   4. z from the left centre to the right centre; y the image's superior axis made orthogonal to z; x = y x z;
//      origin midway between the centres.
// Assumption, stated in every output that uses it: the image's LPS axes are the subject's anatomical axes (the leg
// lies along the scanner's bore, knee extended, as knee MR is acquired); only the flexion axis is measured. The tibia
// is taken at the image's pose (its frame coincides with K at the model's reference pose, as in the generated knee).
#include "geometry/TriangleMesh.h"

#include <Eigen/Geometry>

#include <string>

namespace kneesim::segmentation {

struct CondyleSphere {
  Eigen::Vector3d centre_I = Eigen::Vector3d::Zero();  // [mm]
  double radius = 0;                                   // [mm]
  double rms = 0;                                      // radial residual [mm]
  std::size_t points = 0;
};

struct KneeFrameFit {
  Eigen::Isometry3d X_IK = Eigen::Isometry3d::Identity();  // K in I, translation [mm]
  CondyleSphere left, right;                               // the subject's left and right condyle
  std::string description;                                 // one line: centres, radii, axis angles (for logs)
  // p_K [m] of a point p_I [mm].
  Eigen::Vector3d toKneeMetres(const Eigen::Vector3d& p_I) const { return 1e-3 * (X_IK.inverse() * p_I); }
};

// femoralArticular_I: the femoral articular (outer) surface in physical LPS [mm], outward wound.
// Throws InputError (naming what failed and the fix) when a condyle has too few points, a sphere radius outside
// 5..60 mm, or the fitted flexion axis is more than 45 degrees from the image's left-right axis.
KneeFrameFit fitKneeFrame(const geometry::TriangleMesh& femoralArticular_I);

}  // namespace kneesim::segmentation
