#pragma once
// The distance of each vertex of a surface to its open boundary (the edges used by one triangle), for the
// elastic-foundation contact's rim fade (ContactEvaluator.h, ContactOptions::rimFade): interpolated linearly over
// a triangle from its corners, it is 0 along every boundary edge and grows inwards, so it is continuous over the
// surface (a ray's hit moving from one triangle to the next sees no jump) and vanishes where the surface ends.
#include "geometry/TriangleMesh.h"

#include <vector>

namespace kneesim::geometry {

// Per vertex of mesh: the Euclidean distance to the nearest open-boundary edge (0 on it), at most cap (vertices
// farther away, and every vertex of a closed surface, get cap). Same units as the mesh. cap > 0.
std::vector<double> distanceToOpenBoundary(const TriangleMesh& mesh, double cap);

}  // namespace kneesim::geometry
