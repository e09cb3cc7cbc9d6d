#include "paths/WrapGeometry.h"

#include <algorithm>
#include <cmath>

namespace kneesim::paths {

using SimTK::Vec3;

Quadrant quadrantOf(WrapQuadrant q) {
  switch (q) {
    case WrapQuadrant::All: return {};
    case WrapQuadrant::PlusX: return {0, 1};
    case WrapQuadrant::MinusX: return {0, -1};
    case WrapQuadrant::PlusY: return {1, 1};
    case WrapQuadrant::MinusY: return {1, -1};
    case WrapQuadrant::PlusZ: return {2, 1};
    case WrapQuadrant::MinusZ: return {2, -1};
  }
  return {};
}

Quadrant parseQuadrant(const std::string& text) { return quadrantOf(wrapQuadrantChoices().parseOrThrow(text, "quadrant")); }

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2 * kPi;

double wrapTo2Pi(double a) {
  a = std::fmod(a, kTwoPi);
  if (a < 0) a += kTwoPi;
  // A swept angle of "almost 2 pi" is a rounding of a tangent (zero) arc.
  if (a > kTwoPi - 1e-12) a = 0;
  return a;
}

double clamp01(double t) { return std::min(1.0, std::max(0.0, t)); }

// Point of the segment P-S nearest the origin.
Vec3 closestOnSegment(const Vec3& P, const Vec3& S) {
  const Vec3 d = S - P;
  const double dd = d.normSqr();
  const double t = dd > 0 ? clamp01(-SimTK::dot(P, d) / dd) : 0.0;
  return P + t * d;
}

double activeSide(const Vec3& x, Quadrant q) { return q.sign * x[q.axis]; }

// OpenSim's wrap decision from the straight segment (see the header).
bool shouldWrap(bool penetrates, const Vec3& closest, Quadrant q) {
  if (penetrates) return true;
  if (!q.constrained()) return false;
  return activeSide(closest, q) <= 0;
}

// Which of the two ways round (0 or 1) to take, from their swept angles and arc midpoints.
int chooseWay(const double delta[2], const Vec3 mid[2], Quadrant q) {
  const int shorter = delta[0] <= delta[1] ? 0 : 1;
  if (!q.constrained()) return shorter;
  const bool ok0 = activeSide(mid[0], q) > 0, ok1 = activeSide(mid[1], q) > 0;
  if (ok0 && ok1) return shorter;
  if (ok0) return 0;
  if (ok1) return 1;
  return activeSide(mid[0], q) >= activeSide(mid[1], q) ? 0 : 1;
}

// Tangent-arc-tangent round a circle of radius R at the origin of a plane, from p to s.
// dir = +1 goes counter-clockwise (the circle on the left), -1 clockwise.
struct PlaneArc {
  double t1 = 0;     // angle of the first tangent point
  double delta = 0;  // swept angle, >= 0
  int dir = 1;
  double t2() const { return t1 + dir * delta; }
  double mid() const { return t1 + dir * 0.5 * delta; }
};

PlaneArc circleArc(double px, double py, double sx, double sy, double R, int dir) {
  const double phiP = std::atan2(py, px), phiS = std::atan2(sy, sx);
  const double aP = std::acos(std::min(1.0, R / std::hypot(px, py)));
  const double aS = std::acos(std::min(1.0, R / std::hypot(sx, sy)));
  PlaneArc a;
  a.dir = dir;
  if (dir > 0) {
    a.t1 = phiP + aP;
    a.delta = wrapTo2Pi((phiS - aS) - a.t1);
  } else {
    a.t1 = phiP - aP;
    a.delta = wrapTo2Pi(a.t1 - (phiS + aS));
  }
  return a;
}

// A unit vector perpendicular to u (|u| = 1).
Vec3 anyPerpendicular(const Vec3& u) {
  const Vec3 trial = std::abs(u[0]) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  const Vec3 p = trial - SimTK::dot(trial, u) * u;
  return p / p.norm();
}

// The sphere solution with its plane, for the ellipsoid's affine path.
struct SphereWrap {
  bool wrapped = false;
  Vec3 e1{0}, e2{0};  // the wrap plane through the centre: points are R (cos t e1 + sin t e2)
  PlaneArc arc;
};

SphereWrap sphereWrap(const Vec3& P, const Vec3& S, double R, Quadrant q) {
  SphereWrap w;
  const double rp = P.norm(), rs = S.norm();
  if (rp <= R || rs <= R) return w;
  const Vec3 c = closestOnSegment(P, S);
  if (!shouldWrap(c.norm() < R, c, q)) return w;
  w.e1 = P / rp;
  Vec3 inPlane = S - SimTK::dot(S, w.e1) * w.e1;
  if (inPlane.norm() <= 1e-12 * rs) {
    // P, centre and S on one line: every plane through them is as short; prefer the active side.
    inPlane = Vec3(0);
    if (q.constrained()) {
      Vec3 u(0);
      u[q.axis] = q.sign;
      inPlane = u - SimTK::dot(u, w.e1) * w.e1;
    }
    if (inPlane.norm() <= 1e-12) inPlane = anyPerpendicular(w.e1);
  }
  w.e2 = inPlane / inPlane.norm();
  const double sx = SimTK::dot(S, w.e1), sy = SimTK::dot(S, w.e2);
  const PlaneArc ways[2] = {circleArc(rp, 0, sx, sy, R, +1), circleArc(rp, 0, sx, sy, R, -1)};
  const double delta[2] = {ways[0].delta, ways[1].delta};
  Vec3 mid[2];
  for (int k = 0; k < 2; ++k) mid[k] = R * (std::cos(ways[k].mid()) * w.e1 + std::sin(ways[k].mid()) * w.e2);
  w.arc = ways[chooseWay(delta, mid, q)];
  w.wrapped = true;
  return w;
}

Vec3 onCircle(const SphereWrap& w, double R, double t) { return R * (std::cos(t) * w.e1 + std::sin(t) * w.e2); }

Vec3 times(const Vec3& a, const Vec3& b) { return Vec3(a[0] * b[0], a[1] * b[1], a[2] * b[2]); }
Vec3 over(const Vec3& a, const Vec3& b) { return Vec3(a[0] / b[0], a[1] / b[1], a[2] / b[2]); }

// Length of the image, under x -> axes * x, of the unit-circle arc of w (Gauss-Legendre, 5 points
// per panel of at most pi/16; the integrand is smooth, error < 1e-13 relative for DM's shapes).
double affineArcLength(const SphereWrap& w, const Vec3& axes) {
  static constexpr double kNodes[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                       0.9061798459386640};
  static constexpr double kWeights[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                         0.4786286704993665, 0.2369268850561891};
  const double delta = w.arc.delta;
  if (delta <= 0) return 0;
  const int panels = std::max(1, static_cast<int>(std::ceil(delta / (kPi / 16))));
  const double h = delta / panels;
  double sum = 0;
  for (int i = 0; i < panels; ++i)
    for (int k = 0; k < 5; ++k) {
      const double tau = (i + 0.5) * h + 0.5 * h * kNodes[k];
      const double t = w.arc.t1 + w.arc.dir * tau;
      const Vec3 tangent = -std::sin(t) * w.e1 + std::cos(t) * w.e2;
      sum += 0.5 * h * kWeights[k] * times(axes, tangent).norm();
    }
  return sum;
}

// ---- Geodesics on the ellipsoid x^T D x = 1, D = diag(1/a^2, 1/b^2, 1/c^2) ----

struct Ellipsoid {
  Vec3 axes, D;
  explicit Ellipsoid(const Vec3& semiAxes)
      : axes(semiAxes), D(1 / (semiAxes[0] * semiAxes[0]), 1 / (semiAxes[1] * semiAxes[1]), 1 / (semiAxes[2] * semiAxes[2])) {}
  Vec3 normal(const Vec3& x) const {
    const Vec3 g = times(D, x);
    return g / g.norm();
  }
  Vec3 project(const Vec3& x) const { return x / std::sqrt(SimTK::dot(x, times(D, x))); }
};

struct Geo {
  Vec3 x, v;  // point on the surface and unit tangent
};

// x'' = -(v^T D v / |D x|^2) D x keeps the curve on the surface with no tangential acceleration.
Geo geodesicRate(const Ellipsoid& e, const Geo& y) {
  const Vec3 g = times(e.D, y.x);
  return {y.v, -(SimTK::dot(y.v, times(e.D, y.v)) / g.normSqr()) * g};
}

Geo rk4Step(const Ellipsoid& e, const Geo& y, double h) {
  const Geo k1 = geodesicRate(e, y);
  const Geo k2 = geodesicRate(e, {y.x + 0.5 * h * k1.x, y.v + 0.5 * h * k1.v});
  const Geo k3 = geodesicRate(e, {y.x + 0.5 * h * k2.x, y.v + 0.5 * h * k2.v});
  const Geo k4 = geodesicRate(e, {y.x + h * k3.x, y.v + h * k3.v});
  Geo out{y.x + (h / 6) * (k1.x + 2 * k2.x + 2 * k3.x + k4.x), y.v + (h / 6) * (k1.v + 2 * k2.v + 2 * k3.v + k4.v)};
  // Remove the drift off the surface and out of the tangent plane.
  out.x = e.project(out.x);
  const Vec3 n = e.normal(out.x);
  out.v -= SimTK::dot(out.v, n) * n;
  out.v /= out.v.norm();
  return out;
}

// P's horizon: surface points whose tangent plane contains P. In the unit-sphere space it is the
// circle c + rho (cos phi h1 + sin phi h2), c = P'/|P'|^2, rho = sqrt(1 - 1/|P'|^2).
struct Horizon {
  Vec3 centre, h1, h2;
  double rho = 0;
  explicit Horizon(const Vec3& Pn) {
    const double r2 = Pn.normSqr();
    centre = Pn / r2;
    rho = std::sqrt(std::max(0.0, 1 - 1 / r2));
    const Vec3 u = Pn / std::sqrt(r2);
    h1 = anyPerpendicular(u);
    h2 = SimTK::cross(u, h1);
  }
  Vec3 pointN(double phi) const { return centre + rho * (std::cos(phi) * h1 + std::sin(phi) * h2); }
  double angleOf(const Vec3& Tn) const {
    const Vec3 r = Tn - centre;
    return std::atan2(SimTK::dot(r, h2), SimTK::dot(r, h1));
  }
};

struct Shot {
  bool ok = false;
  double residual = 0;  // signed angle between the geodesic's exit direction and the direction to S
  double arc = 0;       // geodesic length from T1 to T2
  double length = 0;    // |T1 - P| + arc + |S - T2|: a feasible path, shortest when residual = 0
  Vec3 T1{0}, T2{0};
};

class GeodesicShooter {
 public:
  GeodesicShooter(const Ellipsoid& e, const Vec3& P, const Vec3& S, double arcGuess)
      : e_(e), P_(P), S_(S), horizon_(over(P, e.axes)) {
    const double amin = std::min({e.axes[0], e.axes[1], e.axes[2]});
    const double amax = std::max({e.axes[0], e.axes[1], e.axes[2]});
    const double rhoMin = amin * amin / amax;  // smallest radius of curvature
    // Steps: at most a twelfth of the expected arc (a half for coarse shots) and a tenth of the
    // smallest radius of curvature, but not so small that a long shot takes thousands of steps.
    h_ = std::max(std::min(arcGuess / 12, 0.1 * rhoMin), 0.01 * rhoMin);
    hCoarse_ = std::max(std::min(arcGuess / 2, 0.5 * rhoMin), 0.1 * rhoMin);
    // No shortest path runs further on the surface than half round it and back.
    maxArc_ = arcGuess + 2 * kPi * amax;
  }

  const Horizon& horizon() const { return horizon_; }

  // The geodesic leaving P's horizon at angle phi, followed until S is in its tangent plane.
  // Coarse shots (steps of half the arc, the exit interpolated) only rank start points.
  // A shot whose length is sure to exceed `bound` is abandoned (not ok).
  Shot shoot(double phi, bool coarse = false, double bound = SimTK::Infinity) const {
    const double h = coarse ? hCoarse_ : h_;
    const int maxSteps = 2 + static_cast<int>(maxArc_ / h);
    Shot shot;
    const Vec3 T = e_.project(times(e_.axes, horizon_.pointN(phi)));
    Vec3 n = e_.normal(T);
    Vec3 d = T - P_;
    d -= SimTK::dot(d, n) * n;
    if (d.norm() <= 0) return shot;
    Geo y{T, d / d.norm()};
    const double lead = (T - P_).norm();
    double g = height(y.x);
    double s = 0;
    if (g < 0) {
      bool found = false;
      for (int k = 0; k < maxSteps && !found; ++k) {
        if (lead + s + (S_ - y.x).norm() > bound) return shot;
        const Geo next = rk4Step(e_, y, h);
        const double gNext = height(next.x);
        if (gNext >= 0) {
          if (coarse) {
            const double delta = h * (-g) / (gNext - g);
            y = rk4Step(e_, y, delta);
            s += delta;
          } else {
            s += locate(y, next, g, gNext, h);  // y becomes the exit point
          }
          found = true;
        } else {
          y = next;
          g = gNext;
          s += h;
        }
      }
      if (!found) return shot;
    }
    n = e_.normal(y.x);
    Vec3 toS = S_ - y.x;
    const double tail = toS.norm();
    toS /= tail;
    shot.residual = std::atan2(SimTK::dot(SimTK::cross(y.v, toS), n), SimTK::dot(y.v, toS));
    shot.arc = s;
    shot.length = (T - P_).norm() + s + tail;
    shot.T1 = T;
    shot.T2 = y.x;
    shot.ok = true;
    return shot;
  }

 private:
  // How far S is above the tangent plane at x: negative while the path must stay on the surface.
  double height(const Vec3& x) const { return SimTK::dot(S_ - x, e_.normal(x)); }
  // d(height)/ds along the geodesic: (S - x) . dn/ds, dn/ds = (I - n n^T) D v / |D x|.
  double heightRate(const Geo& y) const {
    const Vec3 g = times(e_.D, y.x);
    const double gn = g.norm();
    const Vec3 n = g / gn;
    Vec3 dn = times(e_.D, y.v) / gn;
    dn -= SimTK::dot(dn, n) * n;
    return SimTK::dot(S_ - y.x, dn);
  }

  // The step length in (0, h] at which the height reaches zero, from y (height gLo < 0) whose full step of h reached
  // `next` (height gHi >= 0); y becomes the geodesic's point there. Newton, each trial one RK4 step from y, kept inside
  // the bracket, from the root of the cubic Hermite interpolant of the height (its values and rates at both ends):
  // that start is O(h^4) off where the linear one is O(h^2), which saves about one RK4 step per shot.
  double locate(Geo& y, const Geo& next, double gLo, double gHi, double h) const {
    double lo = 0, hi = h;
    double delta = hermiteRoot(gLo, gHi, h * heightRate(y), h * heightRate(next)) * h;
    if (!(delta > lo && delta < hi)) delta = h * (-gLo) / (gHi - gLo);
    for (int it = 0; it < 20; ++it) {
      const Geo at = rk4Step(e_, y, delta);
      const double gAt = height(at.x);
      if (gAt < 0) lo = delta; else hi = delta;
      const double rate = heightRate(at);
      double nextDelta = rate > 0 ? delta - gAt / rate : 0.5 * (lo + hi);
      if (nextDelta <= lo || nextDelta >= hi) nextDelta = 0.5 * (lo + hi);
      const bool done = std::abs(nextDelta - delta) < 1e-14 * h;
      delta = nextDelta;
      if (done) break;
    }
    y = rk4Step(e_, y, delta);
    return delta;
  }

  // The root in (0, 1) of the cubic Hermite interpolant with values g0 < 0 <= g1 and slopes d0, d1 (per unit of the
  // interval) at 0 and 1: Newton from the linear root; -1 if it leaves the interval.
  static double hermiteRoot(double g0, double g1, double d0, double d1) {
    double t = -g0 / (g1 - g0);
    for (int it = 0; it < 8; ++it) {
      const double t2 = t * t, t3 = t2 * t;
      const double value = (2 * t3 - 3 * t2 + 1) * g0 + (t3 - 2 * t2 + t) * d0 + (-2 * t3 + 3 * t2) * g1 + (t3 - t2) * d1;
      const double slope = (6 * t2 - 6 * t) * g0 + (3 * t2 - 4 * t + 1) * d0 + (-6 * t2 + 6 * t) * g1 + (3 * t2 - 2 * t) * d1;
      if (!(slope > 0)) return -1;
      t -= value / slope;
      if (!(t > 0 && t < 1)) return -1;
    }
    return t;
  }

  const Ellipsoid& e_;
  Vec3 P_, S_;
  Horizon horizon_;
  double h_ = 0, hCoarse_ = 0, maxArc_ = 0;
};

constexpr double kResidualTol = 1e-10;  // rad

// Brent's method (Brent 1973) for the root of the shot residual between a and b, whose
// residuals fa and fb have opposite signs: inverse quadratic or secant steps while they stay
// well inside the bracket, bisection otherwise.
bool brentRoot(const GeodesicShooter& shooter, double a, double fa, double b, double fb, Shot& best, int& iterations) {
  double c = a, fc = fa, d = b - a, e = d;
  for (int it = 0; it < 100; ++it) {
    if ((fb < 0) == (fc < 0)) {
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::abs(fc) < std::abs(fb)) {
      a = b; b = c; c = a;
      fa = fb; fb = fc; fc = fa;
    }
    const double tol = 1e-14 + 1e-15 * std::abs(b);
    const double m = 0.5 * (c - b);
    if (std::abs(fb) < kResidualTol || std::abs(m) <= tol) break;
    if (std::abs(e) >= tol && std::abs(fa) > std::abs(fb)) {
      double p, q;
      const double s = fb / fa;
      if (a == c) {
        p = 2 * m * s;
        q = 1 - s;
      } else {
        const double qa = fa / fc, r = fb / fc;
        p = s * (2 * m * qa * (qa - r) - (b - a) * (r - 1));
        q = (qa - 1) * (r - 1) * (s - 1);
      }
      if (p > 0) q = -q; else p = -p;
      if (2 * p < std::min(3 * m * q - std::abs(tol * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = e = m;
      }
    } else {
      d = e = m;
    }
    a = b;
    fa = fb;
    b += std::abs(d) > tol ? d : (m > 0 ? tol : -tol);
    ++iterations;
    const Shot at = shooter.shoot(b);
    if (!at.ok) return false;
    fb = at.residual;
    best = at;
  }
  ++iterations;
  best = shooter.shoot(b);
  return best.ok && std::abs(best.residual) < 1e-7;
}

// Root of the shot residual near phi0: secant steps while they make the residual smaller (a few
// when phi0 is close); otherwise a bracket, found by stepping from phi0 the way the path gets
// shorter with doubling steps, then Brent.
bool solveLocal(const GeodesicShooter& shooter, double phi0, Shot& best, int& iterations) {
  auto shoot = [&](double phi) {
    ++iterations;
    return shooter.shoot(phi);
  };
  const Shot first = shoot(phi0);
  if (!first.ok) return false;
  best = first;
  if (std::abs(first.residual) < kResidualTol) return true;
  {
    double phiA = phi0, phiB = phi0 + 1e-4;
    Shot a = first, b = shoot(phiB);
    for (int it = 0; it < 12 && b.ok && std::abs(b.residual) < std::abs(a.residual) * 1.2; ++it) {
      if (std::abs(b.residual) < std::abs(best.residual)) best = b;
      if (std::abs(b.residual) < kResidualTol) return true;
      const double dr = b.residual - a.residual;
      if (dr == 0) break;
      const double step = std::max(-0.5, std::min(0.5, -b.residual * (phiB - phiA) / dr));
      phiA = phiB;
      a = b;
      phiB += step;
      b = shoot(phiB);
    }
  }
  const double d0 = 0.02;
  const Shot plus = shoot(phi0 + d0), minus = shoot(phi0 - d0);
  const int preferred = (plus.ok && (!minus.ok || plus.length < minus.length)) ? +1 : -1;
  for (int dir : {preferred, -preferred}) {
    double a = phi0, fa = first.residual;
    for (double step = d0; step < kPi; step *= 2) {
      const double phi = phi0 + dir * step;
      const Shot here = shoot(phi);
      if (!here.ok) break;
      if ((here.residual < 0) != (fa < 0)) return brentRoot(shooter, a, fa, phi, here.residual, best, iterations);
      a = phi;
      fa = here.residual;
    }
  }
  return false;
}

// The shortest of the geodesics from P's horizon: since every shot is a feasible path (a kink
// where it leaves the surface), the shortest path is the global minimum of the shot length over
// the horizon. Coarse shots from 12 start points round it find the best basin; a parabola through
// the best one and its neighbours starts the local solve.
bool solveGlobal(const GeodesicShooter& shooter, double phi0, Shot& best, int& iterations) {
  constexpr int kScan = 12;
  const double spacing = 2 * kPi / kScan;
  double length[kScan];
  int bestK = -1;
  for (int k = 0; k < kScan; ++k) {
    ++iterations;
    const Shot coarse = shooter.shoot(phi0 + k * spacing, true, bestK < 0 ? SimTK::Infinity : length[bestK]);
    length[k] = coarse.ok ? coarse.length : SimTK::Infinity;
    if (coarse.ok && (bestK < 0 || coarse.length < length[bestK])) bestK = k;
  }
  if (bestK < 0) return solveLocal(shooter, phi0, best, iterations);
  const double lm = length[(bestK + kScan - 1) % kScan], l0 = length[bestK], lp = length[(bestK + 1) % kScan];
  double offset = 0;
  const double curvature = lm - 2 * l0 + lp;
  if (std::isfinite(curvature) && curvature > 0) offset = std::max(-0.5, std::min(0.5, 0.5 * (lm - lp) / curvature));
  const double start = phi0 + (bestK + offset) * spacing;
  if (solveLocal(shooter, start, best, iterations)) return true;
  return solveLocal(shooter, phi0 + bestK * spacing, best, iterations);
}

}  // namespace

WrapResult wrapCylinder(const Vec3& P_W, const Vec3& S_W, double R, Quadrant q) {
  WrapResult out;
  if (q.axis == 2) q = {};  // a side along the axis means nothing for a cylinder
  const double rp = std::hypot(P_W[0], P_W[1]), rs = std::hypot(S_W[0], S_W[1]);
  if (rp <= R || rs <= R) return out;
  const Vec3 p(P_W[0], P_W[1], 0), s(S_W[0], S_W[1], 0);
  const Vec3 c = closestOnSegment(p, s);
  if (!shouldWrap(c.norm() < R, c, q)) return out;

  const PlaneArc ways[2] = {circleArc(p[0], p[1], s[0], s[1], R, +1), circleArc(p[0], p[1], s[0], s[1], R, -1)};
  const double delta[2] = {ways[0].delta, ways[1].delta};
  Vec3 mid[2];
  for (int k = 0; k < 2; ++k) mid[k] = Vec3(R * std::cos(ways[k].mid()), R * std::sin(ways[k].mid()), 0);
  const PlaneArc& a = ways[chooseWay(delta, mid, q)];

  // Unrolled, the path is straight: z grows in proportion to the length projected on x-y.
  const double lp = std::sqrt(rp * rp - R * R), ls = std::sqrt(rs * rs - R * R);
  const double arcXY = R * a.delta, lengthXY = lp + arcXY + ls;
  const double dz = S_W[2] - P_W[2];
  out.T1_W = Vec3(R * std::cos(a.t1), R * std::sin(a.t1), P_W[2] + dz * lp / lengthXY);
  out.T2_W = Vec3(R * std::cos(a.t2()), R * std::sin(a.t2()), P_W[2] + dz * (lp + arcXY) / lengthXY);
  out.arcLength = arcXY * std::sqrt(1 + (dz / lengthXY) * (dz / lengthXY));
  out.wrapped = true;
  return out;
}

WrapResult wrapSphere(const Vec3& P_W, const Vec3& S_W, double R, Quadrant q) {
  WrapResult out;
  const SphereWrap w = sphereWrap(P_W, S_W, R, q);
  if (!w.wrapped) return out;
  out.T1_W = onCircle(w, R, w.arc.t1);
  out.T2_W = onCircle(w, R, w.arc.t2());
  out.arcLength = R * w.arc.delta;
  out.wrapped = true;
  return out;
}

WrapResult wrapEllipsoidAffine(const Vec3& P_W, const Vec3& S_W, const Vec3& axes, Quadrant q) {
  WrapResult out;
  // x -> x / axes maps the ellipsoid to the unit sphere, lines to lines and tangents to tangents;
  // it keeps the signs of coordinates, so the quadrant tests carry over.
  const SphereWrap w = sphereWrap(over(P_W, axes), over(S_W, axes), 1.0, q);
  if (!w.wrapped) return out;
  out.T1_W = times(axes, onCircle(w, 1.0, w.arc.t1));
  out.T2_W = times(axes, onCircle(w, 1.0, w.arc.t2()));
  out.arcLength = affineArcLength(w, axes);
  out.wrapped = true;
  return out;
}

WrapResult wrapEllipsoid(const Vec3& P_W, const Vec3& S_W, const Vec3& axes, Quadrant q) {
  const WrapResult affine = wrapEllipsoidAffine(P_W, S_W, axes, q);
  if (!affine.wrapped) return affine;
  if (axes[0] == axes[1] && axes[1] == axes[2]) return affine;  // a sphere: already the geodesic

  const Ellipsoid e(axes);
  const GeodesicShooter shooter(e, P_W, S_W, affine.arcLength);
  const double phi0 = shooter.horizon().angleOf(over(affine.T1_W, axes));
  Shot shot;
  int iterations = 0;
  // Unconstrained: the globally shortest geodesic. Constrained: the one near the planar path,
  // which is on the active side.
  const bool converged = q.constrained() ? solveLocal(shooter, phi0, shot, iterations)
                                         : solveGlobal(shooter, phi0, shot, iterations);
  WrapResult out;
  out.wrapped = true;
  out.T1_W = shot.T1;
  out.T2_W = shot.T2;
  out.arcLength = shot.arc;
  out.iterations = iterations;
  // The geodesic is a shortest path: it cannot be longer than the planar path (beyond the
  // integration error, ~1e-8 relative).
  const double planar = affine.totalLength(P_W, S_W);
  if (!converged || out.totalLength(P_W, S_W) > planar * (1 + 1e-7)) {
    WrapResult fallback = affine;
    fallback.approximate = true;
    fallback.iterations = iterations;
    return fallback;
  }
  return out;
}

}  // namespace kneesim::paths
