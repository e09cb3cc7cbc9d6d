#pragma once
// Deterministic test meshes with analytic references. Every generator returns a finalized mesh
// (finalizeMesh already called), counter-clockwise seen from outside, so normals point outward.
// Shared by the geometry tests: the mesh I/O, validation and thickness tests and the BVH/ray/contact
// tests. Add new generators here rather than in a test file.
#include "geometry/TriangleMesh.h"

#include <Eigen/Core>

namespace kneesim::geometry {

// Flat rectangle in the plane z = z, centred on the z axis: sizeX by sizeY [m], nx by ny cells, each split
// along its (i,j)-(i+1,j+1) diagonal. (nx+1)(ny+1) vertices, 2*nx*ny triangles, normal +z, open boundary.
TriangleMesh makeGridPatch(int nx, int ny, double sizeX, double sizeY, double z = 0.0);

// Full UV sphere of the given radius [m] about the origin: nStacks >= 2 bands from pole to pole, nSlices >= 3
// around. 2 + (nStacks-1)*nSlices vertices, 2*nSlices*(nStacks-1) triangles, closed.
TriangleMesh makeUvSphere(double radius, int nStacks, int nSlices);

// Icosphere of the given radius [m] about the origin: an icosahedron split `subdivisions` times, vertices
// projected onto the sphere. 20*4^s triangles, 10*4^s + 2 vertices, closed, nearly uniform triangles.
TriangleMesh makeIcosphere(double radius, int subdivisions);

// Spherical cap about the +z pole of a sphere of the given radius [m] centred at the origin, from the pole
// to the polar angle halfAngle [rad] (< pi): nRings >= 1 rings, nSlices >= 3 around.
// 1 + nRings*nSlices vertices, nSlices*(2*nRings - 1) triangles, open (one boundary loop).
TriangleMesh makeSphericalCap(double radius, double halfAngle, int nRings, int nSlices);

// Cylinder about the z axis, radius [m], height [m] centred on z = 0: nAround >= 3 segments, nAlong >= 1 bands.
// Open side surface (two boundary loops) unless capped (then closed with a centre vertex per cap).
TriangleMesh makeCylinder(double radius, double height, int nAround, int nAlong, bool capped = false);

// Moves the mesh: p_A = R_AB * p_B + p_AB for every vertex. A reflection (det R < 0) also reverses the
// winding so normals stay outward. Re-finalizes the mesh if it was finalized.
void transformMesh(TriangleMesh& mesh, const Eigen::Matrix3d& R_AB, const Vec3& p_AB);

// Reverses every triangle's winding (normals point the other way). Re-finalizes if it was finalized.
void flipOrientation(TriangleMesh& mesh);

}  // namespace kneesim::geometry
