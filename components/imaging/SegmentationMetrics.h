#pragma once
// How close a segmentation is to a reference (issue 18's judge): Dice overlap of two masks on one grid, the
// symmetric surface distance of two surfaces, and the thickness error of two thickness maps. Units are the
// inputs' (mm for everything the segmentation writes).
//
//   Dice = 2 |A and B| / (|A| + |B|)                                   (Dice 1945; 1 for identical masks)
//   symmetric surface distance = (sum_a d(a, B) w_a + sum_b d(b, A) w_b) / (sum w_a + sum w_b)
//     over area-weighted samples (triangle centroids, weight = area) of each surface, d the exact
//     point-to-triangle distance to the other surface (the ASSD of Heimann et al. 2009, IEEE TMI 28:1251,
//     on meshes rather than voxel faces);
//   mean absolute thickness error = mean over the reference's articular vertices r of |t_seg(s(r)) - t_ref(r)|,
//     s(r) the segmented articular vertex nearest to r (within maxMatchDistance; the others are counted apart).
#include "geometry/TriangleMesh.h"
#include "imaging/ImageVolume.h"

#include <itkImage.h>

#include <vector>

namespace kneesim::imaging {

using Mask3 = itk::Image<unsigned char, 3>;  // nonzero: inside

// Dice of two masks on the same grid (size, spacing, origin, direction); throws InputError otherwise.
// Two empty masks give 1.
double diceCoefficient(const Mask3& a, const Mask3& b);

// The voxels of `grid` whose centres lie inside the closed surface `surface` (same physical frame as the
// grid, e.g. LPS mm): parity of the surface's crossings along voxel axis 0 through each centre.
Mask3::Pointer voxelizeClosedSurface(const geometry::TriangleMesh& surface, const Image3f& grid);

struct SurfaceDistance {
  double aToB = 0;        // area-weighted mean distance from A to B
  double bToA = 0;        // from B to A
  double symmetric = 0;   // both together, weighted by area (the ASSD)
  double maximum = 0;     // the largest sample distance either way (a Hausdorff distance of the samples)
};

// Surfaces need not be closed; their vertices_B and triangles are used (finalize() need not have run).
SurfaceDistance symmetricSurfaceDistance(const geometry::TriangleMesh& a, const geometry::TriangleMesh& b);

struct ThicknessError {
  double meanAbsolute = 0;     // [mm] over matched reference vertices
  double meanSigned = 0;       // [mm] segmented minus reference
  std::size_t matched = 0;     // reference vertices with a segmented vertex within maxMatchDistance
  std::size_t unmatched = 0;   // reference vertices without one (cartilage the segmentation missed)
};

// Per reference vertex, the segmented vertex nearest to it within `maxMatchDistance`. perReferenceVertex, if given,
// receives each reference vertex's error (segmented minus reference; NaN where unmatched), for breakdowns by region.
ThicknessError compareThickness(const std::vector<geometry::Vec3>& segmentedVertices,
                                const std::vector<double>& segmentedThickness,
                                const std::vector<geometry::Vec3>& referenceVertices,
                                const std::vector<double>& referenceThickness, double maxMatchDistance,
                                std::vector<double>* perReferenceVertex = nullptr);

}  // namespace kneesim::imaging
