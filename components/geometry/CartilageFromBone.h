#pragma once
// An articular cartilage surface grown on an open subchondral-bone patch (the bone under the cartilage, as
// the subchondral-bone meshes of Lenhart et al. 2015 are): every vertex v of the patch is moved along its
// outward vertex normal n_v by its thickness h_v,
//     p_v = v + h_v n_v,     n_v = normalised sum of the area-weighted normals of the triangles at v,
// with the patch's winding pointing out of the bone (flip it otherwise). The thickness map is either a map
// given per vertex, or a thickness h_0 in the interior that falls smoothly to h_edge at the patch's border:
//     h_v = h_edge + (h_0 - h_edge) s(d_v / w),   s(x) = 3x^2 - 2x^3 for x < 1, 1 beyond,
// d_v the distance from v to the nearest border vertex along the mesh's edges (Dijkstra) and w the taper
// width: cartilage thins towards its margins, and a step of h_0 at the border would leave a cliff that the
// opposing surface's rays fall off. The result has the patch's triangles and vertex order, so a per-vertex
// map of the bone is a per-vertex map of the cartilage (readVertexThickness, CartilageThickness.h).
#include "geometry/TriangleMesh.h"

#include <vector>

namespace kneesim::geometry {

struct TaperedThickness {
  double interior = 3e-3;  // h_0 [m]
  double edge = 1.5e-3;    // h_edge [m], at the border vertices
  double width = 5e-3;     // w [m]; 0: h_0 everywhere but at the border itself
};

// The taper of real cartilage, measured on the one cartilage of Lenhart et al. 2015 whose bone is given too
// (the tibia; tests/geometry/cartilage_from_bone_test.cpp): 0.96 mm at the rim, 0.94-1.33 mm 1-5 mm in,
// 1.91 mm beyond 5 mm. So the rim is half the interior and the taper 5 mm wide.
inline constexpr double kRimThicknessFraction = 0.5;
inline constexpr double kTaperWidth = 5e-3;  // [m]
inline TaperedThickness measuredTaper(double interior) { return {interior, kRimThicknessFraction * interior, kTaperWidth}; }

// Distance [m] from each vertex to the nearest vertex of the patch's border (vertices of edges used by one
// triangle), along the mesh's edges; 0 on the border, +infinity on a closed part without border and for
// vertices no triangle uses.
std::vector<double> distanceFromBorder(const TriangleMesh& patch);

// Unit outward vertex normals (sum of the area-weighted triangle normals; zero for an unused vertex).
std::vector<Vec3> vertexNormals(const TriangleMesh& patch);

// h_v of the tapered map, from distanceFromBorder. Throws std::invalid_argument unless 0 < edge <= interior
// (finite) and width >= 0.
std::vector<double> taperedThickness(const std::vector<double>& borderDistance, const TaperedThickness& taper);

// The cartilage surface: the patch with every vertex moved by h_v along n_v (flipped: along -n_v, the
// triangles' winding reversed, so the result's normals point out of the cartilage). vertexThickness has
// one finite value > 0 per vertex (std::invalid_argument otherwise, naming the vertex). Finalized.
TriangleMesh grownCartilage(const TriangleMesh& patch, const std::vector<double>& vertexThickness, bool flipNormals = false);

}  // namespace kneesim::geometry
