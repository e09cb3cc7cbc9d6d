#pragma once
// The part of an articular surface that faces a direction: the triangles whose unit normal is within a cone about
// `axis`, with the vertices they use and those vertices' values (e.g. a thickness map) carried along.
//
// Why (examples/mr_to_model): the sides of a segmented layer (LayerSides.h) become articular where the rays' labels
// say outer, so a tibial articular surface also holds the layer's steep sides and ends. As a contact mesh those
// triangles cast their rays sideways, graze the femoral surface near its rim and carry large forces that switch on
// and off as the pose moves: on the SNR 40 phantom, 165 of the 327 tibial triangles in contact at the image pose, 589
// of its 950 N, came from triangles more than 45 deg from superior, and the passive solve stalled at 1-4 N jumps.
#include "geometry/TriangleMesh.h"

#include <vector>

namespace kneesim::segmentation {

struct FacingSurface {
  geometry::TriangleMesh mesh;  // the facing triangles, vertices renumbered
  std::vector<double> values;   // per vertex of mesh: the input values of its vertices
  std::size_t dropped = 0;      // triangles left out
};

// Keeps the triangles of `mesh` whose normal n satisfies n . axis >= minCosine (axis: unit vector in mesh's frame).
// values: one per vertex of mesh (may be empty).
FacingSurface facingSurface(const geometry::TriangleMesh& mesh, const std::vector<double>& values, const geometry::Vec3& axis,
                            double minCosine);

}  // namespace kneesim::segmentation
