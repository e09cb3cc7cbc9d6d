#pragma once
// Shortest paths over wrapping surfaces, in the surface's own frame W (no model types here).
//
// Every function takes the two path points around the surface, P_W (the point before) and
// S_W (the point after), and returns whether the path wraps, the tangent point T1 where it meets
// the surface (reached from P) and T2 where it leaves it (towards S), and the length of the
// part on the surface between them. The whole wrapped length is |T1 - P| + arc + |S - T2|.
//
// When a path wraps (OpenSim's rules, see docs of each function):
//   - no wrap if the surface is inactive (the caller's job), or if P or S is inside it;
//   - unconstrained ("all"): wrap only when the straight segment P-S passes through the surface;
//   - constrained quadrant (axis a, sign s; "+x" or "x" is a = 0, s = +1): the path may only lie
//     on the side s * x_a > 0. It wraps when the straight segment passes through the surface,
//     or when it misses the surface but its point nearest the centre (or axis) is on the
//     inactive side (OpenSim's "constrained" wrap: the path is pulled round the active side).
//     Of the two ways round, the one whose arc midpoint is on the active side is used (the
//     shorter if both are).
//
// Surfaces (frame W as OpenSim places it: translation and xyz_body_rotation on the body):
//   Cylinder: radius R, axis W_z, treated as infinite (OpenSim ignores its length for wrapping).
//     Exact shortest path: in the unrolled surface the path is one straight line, so it is a
//     helix on the cylinder; length = sqrt(L_xy^2 + dz^2) with L_xy the tangent-arc-tangent
//     length of the path projected on the x-y plane.
//   Sphere: radius R at the origin. Exact: tangent lines and a great-circle arc in the plane
//     through P, S and the centre.
//   Ellipsoid: semi-axes (a, b, c) along W_x, W_y, W_z. The exact geodesic, found by shooting.
//     A geodesic starts at a tangent point T1 on P's "horizon" (the curve of surface points whose
//     tangent plane contains P), heading away from P; it is integrated (RK4 on the geodesic
//     equation of the implicit surface, steps <= 1/12 of the arc and <= 1/10 of the smallest
//     radius of curvature) until S enters its tangent plane (T2). Every such shot is a feasible
//     path, |T1 - P| + arc + |S - T2|, with a kink at T2 unless the geodesic leaves T2 heading
//     straight at S; the shortest path is the shortest shot. So: 12 coarse shots round the
//     horizon find the best basin (more than one geodesic exists round elongated ellipsoids; the
//     planar path through the centre can be 4 % longer than the shortest one), then the position
//     of T1 is solved (secant, else bracket and Brent) until the kink vanishes (1e-10 rad).
//     With a constrained quadrant the solve starts from the "affine" path instead (the ellipsoid
//     mapped to a unit sphere, the great-circle path mapped back: planar, through the centre,
//     on the active side) and keeps the geodesic near it.
//     Accuracy: ~1e-8 relative in length (tests: an exact in-plane case, and dL/dP = the tangent
//     direction, which only a shortest path satisfies; in development also a 200-node discretized
//     shortest path, agreeing to 5e-9); ~20-40 us per wrap. If the solve fails
//     (not seen on DM or Lenhart), the affine path is returned with `approximate` set.
#include <SimTKcommon.h>

#include "model/WrapObject.h"

#include <string>

namespace kneesim::paths {

// OpenSim's quadrant: "all" (axis = -1), "+x"/"x"/"-x", "+y"/"y"/"-y", "+z"/"z"/"-z".
struct Quadrant {
  int axis = -1;  // 0, 1, 2, or -1 for all
  int sign = 0;   // +1 or -1 (0 for all)
  bool constrained() const { return axis >= 0; }
};
Quadrant quadrantOf(WrapQuadrant quadrant);
// From OpenSim's text ("all", "+x", "x", "-y", ...); throws std::invalid_argument for other text (tests, tools).
Quadrant parseQuadrant(const std::string& text);

struct WrapResult {
  bool wrapped = false;
  SimTK::Vec3 T1_W{0}, T2_W{0};  // where the path meets and leaves the surface
  double arcLength = 0;           // on the surface, from T1 to T2
  bool approximate = false;       // ellipsoid only: the geodesic did not converge (affine path)
  int iterations = 0;             // ellipsoid only: shooting iterations used
  // |T1 - P| + arc + |S - T2|.
  double totalLength(const SimTK::Vec3& P_W, const SimTK::Vec3& S_W) const {
    return (T1_W - P_W).norm() + arcLength + (S_W - T2_W).norm();
  }
};

WrapResult wrapCylinder(const SimTK::Vec3& P_W, const SimTK::Vec3& S_W, double radius, Quadrant quadrant);
WrapResult wrapSphere(const SimTK::Vec3& P_W, const SimTK::Vec3& S_W, double radius, Quadrant quadrant);
WrapResult wrapEllipsoid(const SimTK::Vec3& P_W, const SimTK::Vec3& S_W, const SimTK::Vec3& semiAxes,
                         Quadrant quadrant);
// The planar path through the ellipsoid's centre (the shooting's start guess), for tests.
WrapResult wrapEllipsoidAffine(const SimTK::Vec3& P_W, const SimTK::Vec3& S_W, const SimTK::Vec3& semiAxes,
                               Quadrant quadrant);

}  // namespace kneesim::paths
