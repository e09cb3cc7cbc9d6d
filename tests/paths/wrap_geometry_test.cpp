// Shortest paths over wrapping surfaces: analytic lengths over cylinders and spheres, the
// shortest-path property over ellipsoids, OpenSim's quadrant rules, and no wrap when the straight
// line clears the surface.
#include "paths/WrapGeometry.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace kneesim::paths;
using SimTK::Vec3;

namespace {

// Analytic length over an (infinite) cylinder of radius R about z: unroll the surface. In the x-y
// projection the path is tangent - arc - tangent, the arc being the angle between the projected
// end points less the two tangent angles acos(R/r); z changes linearly along the unrolled length.
double analyticCylinderLength(const Vec3& P, const Vec3& S, double R) {
  const double rp = std::hypot(P[0], P[1]), rs = std::hypot(S[0], S[1]);
  const double between = std::acos((P[0] * S[0] + P[1] * S[1]) / (rp * rs));
  const double xy = std::sqrt(rp * rp - R * R) + std::sqrt(rs * rs - R * R) + R * (between - std::acos(R / rp) - std::acos(R / rs));
  return std::sqrt(xy * xy + (S[2] - P[2]) * (S[2] - P[2]));
}

// Analytic length over a sphere: the great circle in the plane of P, S and the centre.
double analyticSphereLength(const Vec3& P, const Vec3& S, double R) {
  const double rp = P.norm(), rs = S.norm();
  const double between = std::acos(SimTK::dot(P, S) / (rp * rs));
  return std::sqrt(rp * rp - R * R) + std::sqrt(rs * rs - R * R) + R * (between - std::acos(R / rp) - std::acos(R / rs));
}

// End points on opposite sides of the origin whose segment passes within `miss` of it.
void oppositePoints(std::mt19937& rng, double R, bool planarXY, Vec3& P, Vec3& S) {
  std::uniform_real_distribution<double> u(-1, 1), r(1.5, 4);
  for (;;) {
    Vec3 d(u(rng), u(rng), planarXY ? 0 : u(rng));
    if (d.norm() < 0.2) continue;
    d /= d.norm();
    P = r(rng) * R * d + Vec3(0, 0, planarXY ? u(rng) * 2 * R : 0);
    S = -r(rng) * R * d + 0.3 * R * Vec3(u(rng), u(rng), u(rng));
    if (planarXY) S[2] = u(rng) * 3 * R;
    return;
  }
}

}  // namespace

TEST_CASE("CylinderWrapMatchesTheAnalyticHelixLength") {
  // Tolerance 1e-12 relative: both are closed-form.
  std::mt19937 rng(7);
  const double R = 0.02;
  int wrapped = 0;
  for (int i = 0; i < 200; ++i) {
    Vec3 P, S;
    oppositePoints(rng, R, true, P, S);
    const WrapResult w = wrapCylinder(P, S, R, {});
    if (!w.wrapped) continue;
    ++wrapped;
    CHECK(w.totalLength(P, S) == Approx(analyticCylinderLength(P, S, R)).epsilon(1e-12));
    // Tangent points on the surface; the straight parts touch it tangentially.
    CHECK(std::hypot(w.T1_W[0], w.T1_W[1]) == Approx(R).epsilon(1e-12));
    CHECK(std::hypot(w.T2_W[0], w.T2_W[1]) == Approx(R).epsilon(1e-12));
    const Vec3 n1(w.T1_W[0], w.T1_W[1], 0), n2(w.T2_W[0], w.T2_W[1], 0);
    CHECK(std::abs(SimTK::dot((w.T1_W - P).normalize(), n1 / R)) < 1e-12);
    CHECK(std::abs(SimTK::dot((S - w.T2_W).normalize(), n2 / R)) < 1e-12);
    // On the unrolled surface the path is straight: the slope dz/ds is the same on all three parts.
    const double slope1 = (w.T1_W[2] - P[2]) / std::hypot(w.T1_W[0] - P[0], w.T1_W[1] - P[1]);
    const double slope3 = (S[2] - w.T2_W[2]) / std::hypot(S[0] - w.T2_W[0], S[1] - w.T2_W[1]);
    CHECK(slope1 == Approx(slope3).margin(1e-10));
  }
  CHECK(wrapped > 150);
}

TEST_CASE("SphereWrapMatchesTheGreatCircleLength") {
  std::mt19937 rng(11);
  const double R = 0.03;
  int wrapped = 0;
  for (int i = 0; i < 200; ++i) {
    Vec3 P, S;
    oppositePoints(rng, R, false, P, S);
    const WrapResult w = wrapSphere(P, S, R, {});
    if (!w.wrapped) continue;
    ++wrapped;
    CHECK(w.totalLength(P, S) == Approx(analyticSphereLength(P, S, R)).epsilon(1e-12));
    CHECK(w.T1_W.norm() == Approx(R).epsilon(1e-12));
    CHECK(std::abs(SimTK::dot((w.T1_W - P).normalize(), w.T1_W / R)) < 1e-12);
    // The arc lies in the plane of P, S and the centre.
    const Vec3 normal = SimTK::cross(P, S).normalize();
    CHECK(std::abs(SimTK::dot(w.T1_W, normal)) < 1e-12);
    CHECK(std::abs(SimTK::dot(w.T2_W, normal)) < 1e-12);
  }
  CHECK(wrapped > 150);
  // An ellipsoid with equal semi-axes is this sphere.
  const Vec3 P(0.07, 0.01, -0.02), S(-0.05, 0.02, 0.03);
  CHECK(wrapEllipsoid(P, S, Vec3(R), {}).totalLength(P, S) == Approx(analyticSphereLength(P, S, R)).epsilon(1e-12));
}

TEST_CASE("NoWrapWhenTheStraightLineClearsTheSurface") {
  const double R = 0.02;
  // The segment passes at 1.5 R from the centre / axis.
  const Vec3 P(0.08, 1.5 * R, 0.01), S(-0.08, 1.5 * R, -0.02);
  CHECK_FALSE(wrapCylinder(P, S, R, {}).wrapped);
  CHECK_FALSE(wrapSphere(P, S, R, {}).wrapped);
  CHECK_FALSE(wrapEllipsoid(P, S, Vec3(0.05, 0.9 * 1.5 * R, 0.02), {}).wrapped);
  // Both points on one side: the segment ends before reaching the surface.
  const Vec3 A(0.08, 0.0, 0.0), B(0.05, 0.001, 0.0);
  CHECK_FALSE(wrapCylinder(A, B, R, {}).wrapped);
  CHECK_FALSE(wrapSphere(A, B, R, {}).wrapped);
  CHECK_FALSE(wrapEllipsoid(A, B, Vec3(0.03, 0.02, 0.02), {}).wrapped);
  // A point inside the surface: no wrap (OpenSim's insideRadius).
  const Vec3 inside(0.5 * R, 0, 0), far(-0.08, 0.001, 0);
  CHECK_FALSE(wrapCylinder(inside, far, R, {}).wrapped);
  CHECK_FALSE(wrapSphere(inside, far, R, {}).wrapped);
  CHECK_FALSE(wrapEllipsoid(inside, far, Vec3(R, R, R), {}).wrapped);
}

TEST_CASE("WrapLengthIsContinuousAsTheLineStartsToTouchTheSurface") {
  // Sliding the segment across the surface: the length leaves |PS| continuously.
  const double R = 0.02;
  const Vec3 axes(0.032, 0.02, 0.019);
  for (int shape = 0; shape < 3; ++shape) {
    const double edge = shape == 2 ? axes[1] : R;
    double previous = -1;
    for (int i = 0; i <= 200; ++i) {
      const double y = edge * (1.01 - 0.02 * i / 200.0);  // from 1 % outside to 1 % inside
      const Vec3 P(0.08, y, 0.001), S(-0.08, y, -0.001);
      const WrapResult w = shape == 0 ? wrapCylinder(P, S, R, {}) : shape == 1 ? wrapSphere(P, S, R, {}) : wrapEllipsoid(P, S, axes, {});
      const double L = w.wrapped ? w.totalLength(P, S) : (S - P).norm();
      if (previous > 0) CHECK(std::abs(L - previous) < 1e-6);
      previous = L;
    }
  }
}

TEST_CASE("QuadrantPutsTheWrapOnTheActiveSide") {
  const double R = 0.02;
  // The segment passes just on the +y side of the axis: the short way round is over +y.
  const Vec3 P(0.06, 0.004, 0.0), S(-0.06, 0.004, 0.01);
  const WrapResult all = wrapCylinder(P, S, R, parseQuadrant("all"));
  const WrapResult plusY = wrapCylinder(P, S, R, parseQuadrant("+y"));
  const WrapResult minusY = wrapCylinder(P, S, R, parseQuadrant("-y"));
  REQUIRE(all.wrapped);
  REQUIRE(plusY.wrapped);
  REQUIRE(minusY.wrapped);
  CHECK(all.T1_W[1] > 0);
  CHECK(plusY.totalLength(P, S) == Approx(all.totalLength(P, S)).epsilon(1e-14));
  CHECK(minusY.T1_W[1] < 0);
  CHECK(minusY.T2_W[1] < 0);
  CHECK(minusY.totalLength(P, S) > all.totalLength(P, S));
  // The long way round is still the analytic helix over the -y side.
  {
    const double rp = std::hypot(P[0], P[1]), rs = std::hypot(S[0], S[1]);
    const double between = 2 * SimTK::Pi - std::acos((P[0] * S[0] + P[1] * S[1]) / (rp * rs));
    const double xy = std::sqrt(rp * rp - R * R) + std::sqrt(rs * rs - R * R) + R * (between - std::acos(R / rp) - std::acos(R / rs));
    CHECK(minusY.totalLength(P, S) == Approx(std::hypot(xy, S[2] - P[2])).epsilon(1e-12));
  }
  // "y" is "+y" (OpenSim).
  CHECK(wrapCylinder(P, S, R, parseQuadrant("y")).totalLength(P, S) == Approx(plusY.totalLength(P, S)).epsilon(1e-14));

  // A segment that misses the cylinder on the -y side: no wrap unless +y is required, which pulls
  // the path round the +y side (OpenSim's constrained wrap).
  const Vec3 A(0.06, -0.03, 0.0), B(-0.06, -0.03, 0.0);
  CHECK_FALSE(wrapCylinder(A, B, R, parseQuadrant("all")).wrapped);
  CHECK_FALSE(wrapCylinder(A, B, R, parseQuadrant("-y")).wrapped);
  const WrapResult forced = wrapCylinder(A, B, R, parseQuadrant("+y"));
  REQUIRE(forced.wrapped);
  CHECK(forced.T1_W[1] > 0);
  CHECK(forced.T2_W[1] > 0);

  // The same rules on a sphere and an ellipsoid.
  for (int shape = 0; shape < 2; ++shape) {
    auto wrap = [&](const Vec3& a, const Vec3& b, const char* q) {
      return shape == 0 ? wrapSphere(a, b, R, parseQuadrant(q)) : wrapEllipsoid(a, b, Vec3(0.025, R, 0.018), parseQuadrant(q));
    };
    INFO((shape == 0 ? "sphere" : "ellipsoid"));
    CHECK(wrap(P, S, "all").T1_W[1] > 0);
    const WrapResult m = wrap(P, S, "-y");
    REQUIRE(m.wrapped);
    CHECK(m.T1_W[1] < 0);
    CHECK(m.totalLength(P, S) > wrap(P, S, "all").totalLength(P, S));
    CHECK_FALSE(wrap(A, B, "all").wrapped);
    CHECK_FALSE(wrap(A, B, "-y").wrapped);
    REQUIRE(wrap(A, B, "+y").wrapped);
    CHECK(wrap(A, B, "+y").T1_W[1] > 0);
  }
}

TEST_CASE("EllipsoidWrapInASymmetryPlaneIsThePlaneSectionPath") {
  // With P and S in the symmetry plane z = 0, the path round the x end of a thin ellipsoid (x and
  // y semi-axes smaller than z) stays in that plane: the section x^2/a^2 + y^2/b^2 = 1 is a geodesic
  // and going over the z rim instead is longer. Reference: tangent points found by bisection on
  // the ellipse, the arc by Simpson's rule (independent of the library's code); tolerance 1e-8
  // relative (the geodesic's integration error).
  const double a = 0.015, b = 0.01, c = 0.03;
  const Vec3 P(-0.002, 0.05, 0), S(-0.006, -0.04, 0);
  const WrapResult w = wrapEllipsoid(P, S, Vec3(a, b, c), {});
  REQUIRE(w.wrapped);
  CHECK_FALSE(w.approximate);
  auto E = [&](double t) { return Vec3(a * std::cos(t), b * std::sin(t), 0); };
  auto dE = [&](double t) { return Vec3(-a * std::sin(t), b * std::cos(t), 0); };
  // Tangent parameter from a point X: cross(E(t) - X, E'(t)) = 0, on the side the path uses.
  auto tangent = [&](const Vec3& X, double lo, double hi) {
    auto f = [&](double t) { return SimTK::cross(E(t) - X, dE(t))[2]; };
    for (int i = 0; i < 200; ++i) {
      const double m = 0.5 * (lo + hi);
      ((f(m) > 0) == (f(lo) > 0) ? lo : hi) = m;
    }
    return 0.5 * (lo + hi);
  };
  // The path goes round the -x end (the segment crosses y = 0 at x < 0).
  const double t1 = tangent(P, SimTK::Pi / 2, SimTK::Pi), t2 = tangent(S, SimTK::Pi, 1.5 * SimTK::Pi);
  double arc = 0;
  const int n = 20000;
  for (int i = 0; i <= n; ++i) {
    const double t = t1 + (t2 - t1) * i / n;
    arc += (i == 0 || i == n ? 1 : (i % 2 ? 4 : 2)) * dE(t).norm();
  }
  arc *= std::abs(t2 - t1) / n / 3;
  const double reference = (E(t1) - P).norm() + arc + (S - E(t2)).norm();
  CHECK(w.totalLength(P, S) == Approx(reference).epsilon(1e-8));
  CHECK(std::abs(w.T1_W[2]) < 1e-9);
}

TEST_CASE("EllipsoidWrapIsAShortestPathItsLengthGradientIsTheTangentDirection") {
  // For a shortest path, moving an end point changes the length by the unit vector along its
  // straight part (first-order optimality): dL/dP = -(T1 - P)/|T1 - P|, dL/dS = (S - T2)/|S - T2|.
  // This holds for the geodesic and fails for the planar (affine) path, so it tells them apart.
  // Central differences with h = 1e-6 m; tolerance 1e-5 (the geodesic's error is ~1e-8 relative).
  const Vec3 axes(0.032, 0.02, 0.019);  // DM's Med_Lig_r
  const Vec3 cases[][2] = {{Vec3(0.05, 0.01, 0.01), Vec3(-0.045, 0.005, -0.012)},
                           {Vec3(0.01, 0.04, 0.02), Vec3(0.005, -0.035, -0.01)},
                           {Vec3(0.02, 0.0, 0.05), Vec3(0.01, 0.005, -0.06)},
                           {Vec3(0.0227, 0.0536, -0.0023), Vec3(-0.0034, -0.0501, -0.0031)}};
  double affineMismatch = 0;
  for (const auto& c : cases) {
    const Vec3 P = c[0], S = c[1];
    const WrapResult w = wrapEllipsoid(P, S, axes, {});
    REQUIRE(w.wrapped);
    CHECK_FALSE(w.approximate);
    CHECK(w.totalLength(P, S) <= wrapEllipsoidAffine(P, S, axes, {}).totalLength(P, S) * (1 + 1e-8));
    const Vec3 uP = (w.T1_W - P).normalize(), uS = (S - w.T2_W).normalize();
    const WrapResult aff = wrapEllipsoidAffine(P, S, axes, {});
    const Vec3 uPaff = (aff.T1_W - P).normalize();
    const double h = 1e-6;
    for (int k = 0; k < 3; ++k) {
      Vec3 dk(0);
      dk[k] = h;
      const double dLdP = (wrapEllipsoid(P + dk, S, axes, {}).totalLength(P + dk, S) -
                           wrapEllipsoid(P - dk, S, axes, {}).totalLength(P - dk, S)) / (2 * h);
      const double dLdS = (wrapEllipsoid(P, S + dk, axes, {}).totalLength(P, S + dk) -
                           wrapEllipsoid(P, S - dk, axes, {}).totalLength(P, S - dk)) / (2 * h);
      CHECK(dLdP == Approx(-uP[k]).margin(1e-5));
      CHECK(dLdS == Approx(uS[k]).margin(1e-5));
      const double dLdPaff = (wrapEllipsoidAffine(P + dk, S, axes, {}).totalLength(P + dk, S) -
                              wrapEllipsoidAffine(P - dk, S, axes, {}).totalLength(P - dk, S)) / (2 * h);
      affineMismatch = std::max(affineMismatch, std::abs(dLdPaff + uPaff[k]));
    }
    // The surface points: on the ellipsoid, and reached tangentially.
    auto onSurface = [&](const Vec3& x) {
      return x[0] * x[0] / (axes[0] * axes[0]) + x[1] * x[1] / (axes[1] * axes[1]) + x[2] * x[2] / (axes[2] * axes[2]);
    };
    CHECK(onSurface(w.T1_W) == Approx(1).epsilon(1e-12));
    CHECK(onSurface(w.T2_W) == Approx(1).epsilon(1e-12));
  }
  CHECK(affineMismatch > 1e-3);  // the planar path is not a shortest path
}
