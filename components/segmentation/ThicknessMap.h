#pragma once
// Cartilage thickness per vertex of the articular (outer) surface: the distance to the bone-cartilage (inner)
// surface, two ways (thesis ch. 3 uses the first):
//   nearest      the distance to the nearest point of the inner surface;
//   alongNormal  the distance along minus the vertex normal (area-weighted) to the inner surface (0 on a miss,
//                counted in normalMisses).
// The closed cartilage surface is split into its sides by a function of each vertex and its normal: for a segmented
// layer, the labels its rays gave each slice's contour (LayerSides.h); for a shell about a known centre, the radial
// cone (radialSides). A triangle with three outer corners is articular, one with three inner corners is bone-side;
// the others are neither.
#include "geometry/TriangleMesh.h"
#include "segmentation/LayerSides.h"

#include <functional>
#include <vector>

namespace kneesim::segmentation {

struct ThicknessMap {
  std::vector<char> outer;                   // per vertex of the closed surface
  geometry::TriangleMesh articular;          // the outer triangles, vertices renumbered
  geometry::TriangleMesh inner;              // the inner triangles
  std::vector<double> nearest, alongNormal;  // per articular vertex [the mesh's units]
  std::vector<double> vertexArea;            // per articular vertex: a third of its triangles' area
  std::size_t normalMisses = 0;
};

// The side of a vertex p of the closed surface with outward unit normal n.
using SideOf = std::function<SurfaceSide(const geometry::Vec3& p, const geometry::Vec3& n)>;

// closed: the cartilage surface (any units).
ThicknessMap computeThickness(const geometry::TriangleMesh& closed, const SideOf& sideOf);

// The sides of a segmented layer from its rays' labelled contours (LayerSides.h).
SideOf raySides(const LayerSides& sides);

// For a shell about a known centre (centreAt(p), same units): outer when the normal points away from the centre
// (within 60 degrees of p - c), inner when towards it, else the rim. Only right where the layer faces its centre
// everywhere (spheres, a slice's annulus): a flat plate off to one side is seen edge-on and counted as rim.
SideOf radialSides(const std::function<geometry::Vec3(const geometry::Vec3&)>& centreAt);

// The volume enclosed by a closed, outward-wound surface (divergence theorem) [units^3].
double enclosedVolume(const geometry::TriangleMesh& mesh);
double surfaceArea(const geometry::TriangleMesh& mesh);

}  // namespace kneesim::segmentation
