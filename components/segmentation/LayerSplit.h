#pragma once
// Two segmented cartilage layers that touch on the image split between their bones. Where the femoral and tibial
// cartilage touch there is no edge between them, so each layer's rays run on through the other cartilage to the
// other bone (RadialBoundaries.h), and the two articular surfaces overlap by about the other layer's thickness. The
// tissue between the two bone sides is shared out by distance: every articular vertex of a layer that lies nearer
// the other layer's bone side than its own moves, along the segment to the nearest point of its own bone side, to
// where it is equally far from both, and its thickness becomes its distance to its own bone side there. The two
// surfaces then meet on the surface equidistant from the bones (the medial surface of the joint space), as two
// layers pressed together at rest would.
//
// Why (examples/mr_to_model): at full extension, the pose of the scan, the overlap put the tibial layer's rim up to
// 7.5 mm deep into the femoral layer beside the condyles, where the femoral surface folds and turns away from the
// tibial rays; the hits there switched newtons on and off and the passive solve stalled at 0 deg.
#include "geometry/TriangleMesh.h"
#include "segmentation/ThicknessMap.h"

#include <cstddef>

namespace kneesim::segmentation {

struct LayerSplitResult {
  std::size_t moved = 0;   // articular vertices moved
  double largestMove = 0;  // [the meshes' units]
};

// Splits layer's articular surface (and its nearest-point thickness) against otherBone, the other layer's bone side
// (ThicknessMap::inner), in the same frame and units. The bone sides are not changed, nor alongNormal (mr-model reads
// the nearest-point thickness).
LayerSplitResult splitAgainstOtherBone(ThicknessMap& layer, const geometry::TriangleMesh& otherBone);

}  // namespace kneesim::segmentation
