#include "geometry/ContactTestSurfaces.h"

#include "geometry/MeshTopology.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace kneesim::geometry {

namespace {

// Smooth minimum with blending width k [m]: min(a, b) - k ln(1 + exp(-|a - b| / k)).
double smoothMin(double a, double b, double k) {
  return std::min(a, b) - k * std::log1p(std::exp(-std::fabs(a - b) / k));
}

constexpr double kCompartmentX = 0.020;  // condyle / dish centres at x = -/+20 mm

}  // namespace

TriangleMesh makeHeightField(int nx, int ny, double x0, double x1, double y0, double y1,
                             const std::function<double(double, double)>& f, bool normalUp) {
  if (nx < 1 || ny < 1) throw std::invalid_argument("makeHeightField: nx and ny must be >= 1");
  if (!(x1 > x0) || !(y1 > y0)) throw std::invalid_argument("makeHeightField: empty domain");
  TriangleMesh m;
  m.vertices_B.reserve(static_cast<std::size_t>(nx + 1) * (ny + 1));
  for (int j = 0; j <= ny; ++j) {
    const double y = y0 + (y1 - y0) * j / ny;
    for (int i = 0; i <= nx; ++i) {
      const double x = x0 + (x1 - x0) * i / nx;
      m.vertices_B.emplace_back(x, y, f(x, y));
    }
  }
  auto id = [nx](int i, int j) { return static_cast<std::int32_t>(j * (nx + 1) + i); };
  m.triangles.reserve(static_cast<std::size_t>(2) * nx * ny);
  auto add = [&](std::int32_t a, std::int32_t b, std::int32_t c) {
    if (normalUp) m.triangles.emplace_back(a, b, c);
    else m.triangles.emplace_back(a, c, b);
  };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const std::int32_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if ((i + j) % 2 == 0) {
        add(a, b, c);
        add(a, c, d);
      } else {
        add(a, b, d);
        add(b, c, d);
      }
    }
  }
  finalizeMesh(m);
  return m;
}

std::array<int, 2> gridForTriangleCount(int triangles, double width, double height) {
  if (triangles < 2 || triangles % 2 != 0)
    throw std::invalid_argument("gridForTriangleCount: triangles must be even and >= 2, got " +
                                std::to_string(triangles));
  const int cells = triangles / 2;
  const double aspect = width / height;
  std::array<int, 2> best{cells, 1};
  double bestScore = 1e300;
  for (int ny = 1; ny <= cells; ++ny) {
    if (cells % ny != 0) continue;
    const int nx = cells / ny;
    const double score = std::fabs(std::log((static_cast<double>(nx) / ny) / aspect));
    if (score < bestScore) {
      bestScore = score;
      best = {nx, ny};
    }
  }
  return best;
}

namespace {
// Two paraboloid compartments (radii frontal, sagittal [m]) centred at x = -/+kCompartmentX, joined by a smooth
// minimum, over a w x h [m] grid of `triangles` triangles; `lowest` [m] shifts the surface along z.
TriangleMesh compartmentSurface(int triangles, double w, double h, double frontal, double sagittal, double lowest,
                                bool normalUp, const std::string& name) {
  const auto g = gridForTriangleCount(triangles, w, h);
  auto f = [&](double x, double y) {
    const double ry = y * y / (2 * sagittal);
    const double medial = (x + kCompartmentX) * (x + kCompartmentX) / (2 * frontal) + ry;
    const double lateral = (x - kCompartmentX) * (x - kCompartmentX) / (2 * frontal) + ry;
    const double z = smoothMin(medial, lateral, 0.0005);
    return lowest == 0 ? z : lowest + z;
  };
  TriangleMesh m = makeHeightField(g[0], g[1], -w / 2, w / 2, -h / 2, h / 2, f, normalUp);
  m.sourceFile = "<" + name + " surface, " + std::to_string(triangles) + " triangles>";
  return m;
}
}  // namespace

TriangleMesh makeTibialLikeSurface(int triangles) {
  return compartmentSurface(triangles, 0.070, 0.044, 0.050, 0.080, 0.0, true, "tibial-like");
}

TriangleMesh makeFemoralLikeSurface(int triangles) {
  return compartmentSurface(triangles, 0.080, 0.060, 0.020, 0.035, -0.020, false, "femoral-like");
}

Eigen::Isometry3d kneeContactPose() {
  // Condyle bottoms at z = -0.9 mm -/+ 0.2 mm (medial lower): a 0.01 rad varus tilt about y.
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(-0.010, Vec3::UnitY()).toRotationMatrix();
  X.translation() = Vec3(0, 0, 0.020 - 0.0009);
  return X;
}

}  // namespace kneesim::geometry
