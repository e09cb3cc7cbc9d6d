// Generated meshes: vertex rings or grids, then quads split into two counter-clockwise triangles.
#include "geometry/MeshGenerators.h"

#include "geometry/MeshTopology.h"

#include <Eigen/Dense>

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

namespace kneesim::geometry {

namespace {

constexpr double kPi = 3.14159265358979323846;

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("mesh generator: ") + what);
}

// Quad (a, b, c, d) counter-clockwise seen from outside -> triangles (a, b, c), (a, c, d).
void addQuad(TriangleMesh& m, std::int32_t a, std::int32_t b, std::int32_t c, std::int32_t d) {
  m.triangles.emplace_back(a, b, c);
  m.triangles.emplace_back(a, c, d);
}

}  // namespace

TriangleMesh makeGridPatch(int nx, int ny, double sizeX, double sizeY, double z) {
  require(nx >= 1 && ny >= 1, "grid needs nx, ny >= 1");
  require(sizeX > 0 && sizeY > 0, "grid needs positive sizes");
  TriangleMesh m;
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      m.vertices_B.emplace_back(-0.5 * sizeX + sizeX * i / nx, -0.5 * sizeY + sizeY * j / ny, z);
    }
  }
  auto id = [nx](int i, int j) { return static_cast<std::int32_t>(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) addQuad(m, id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
  }
  finalizeMesh(m);
  return m;
}

TriangleMesh makeUvSphere(double radius, int nStacks, int nSlices) {
  require(radius > 0, "sphere needs a positive radius");
  require(nStacks >= 2 && nSlices >= 3, "UV sphere needs nStacks >= 2 and nSlices >= 3");
  TriangleMesh m;
  m.vertices_B.emplace_back(0, 0, radius);  // north pole
  for (int i = 1; i < nStacks; ++i) {
    const double theta = kPi * i / nStacks;
    for (int j = 0; j < nSlices; ++j) {
      const double phi = 2 * kPi * j / nSlices;
      m.vertices_B.emplace_back(radius * std::sin(theta) * std::cos(phi), radius * std::sin(theta) * std::sin(phi),
                                radius * std::cos(theta));
    }
  }
  m.vertices_B.emplace_back(0, 0, -radius);  // south pole
  const auto south = static_cast<std::int32_t>(m.vertices_B.size() - 1);
  auto ring = [nSlices](int i, int j) { return static_cast<std::int32_t>(1 + (i - 1) * nSlices + (j % nSlices)); };
  for (int j = 0; j < nSlices; ++j) m.triangles.emplace_back(0, ring(1, j), ring(1, j + 1));
  for (int i = 1; i + 1 < nStacks; ++i) {
    for (int j = 0; j < nSlices; ++j) addQuad(m, ring(i, j), ring(i + 1, j), ring(i + 1, j + 1), ring(i, j + 1));
  }
  for (int j = 0; j < nSlices; ++j) m.triangles.emplace_back(south, ring(nStacks - 1, j + 1), ring(nStacks - 1, j));
  finalizeMesh(m);
  return m;
}

TriangleMesh makeIcosphere(double radius, int subdivisions) {
  require(radius > 0, "sphere needs a positive radius");
  require(subdivisions >= 0 && subdivisions <= 8, "icosphere needs 0 <= subdivisions <= 8");
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  TriangleMesh m;
  const double base[12][3] = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                              {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (const auto& b : base) m.vertices_B.push_back(Vec3(b[0], b[1], b[2]).normalized());
  const int faces[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                            {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                            {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (const auto& f : faces) m.triangles.emplace_back(f[0], f[1], f[2]);
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<std::int32_t, std::int32_t>, std::int32_t> midpoint;
    auto mid = [&](std::int32_t a, std::int32_t b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      const auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      const auto index = static_cast<std::int32_t>(m.vertices_B.size());
      m.vertices_B.push_back((m.vertices_B[static_cast<std::size_t>(a)] + m.vertices_B[static_cast<std::size_t>(b)]).normalized());
      midpoint.emplace(key, index);
      return index;
    };
    std::vector<Tri> next;
    next.reserve(4 * m.triangles.size());
    for (const Tri& tri : m.triangles) {
      const std::int32_t ab = mid(tri[0], tri[1]), bc = mid(tri[1], tri[2]), ca = mid(tri[2], tri[0]);
      next.emplace_back(tri[0], ab, ca);
      next.emplace_back(tri[1], bc, ab);
      next.emplace_back(tri[2], ca, bc);
      next.emplace_back(ab, bc, ca);
    }
    m.triangles.swap(next);
  }
  // The base faces are listed counter-clockwise from outside; make sure (convex, centred at the origin).
  for (Tri& tri : m.triangles) {
    const Vec3& a = m.vertices_B[static_cast<std::size_t>(tri[0])];
    const Vec3& b = m.vertices_B[static_cast<std::size_t>(tri[1])];
    const Vec3& c = m.vertices_B[static_cast<std::size_t>(tri[2])];
    if ((b - a).cross(c - a).dot(a + b + c) < 0) std::swap(tri[1], tri[2]);
  }
  for (Vec3& v : m.vertices_B) v *= radius;
  finalizeMesh(m);
  return m;
}

TriangleMesh makeSphericalCap(double radius, double halfAngle, int nRings, int nSlices) {
  require(radius > 0, "cap needs a positive radius");
  require(halfAngle > 0 && halfAngle < kPi, "cap needs 0 < halfAngle < pi");
  require(nRings >= 1 && nSlices >= 3, "cap needs nRings >= 1 and nSlices >= 3");
  TriangleMesh m;
  m.vertices_B.emplace_back(0, 0, radius);
  for (int i = 1; i <= nRings; ++i) {
    const double theta = halfAngle * i / nRings;
    for (int j = 0; j < nSlices; ++j) {
      const double phi = 2 * kPi * j / nSlices;
      m.vertices_B.emplace_back(radius * std::sin(theta) * std::cos(phi), radius * std::sin(theta) * std::sin(phi),
                                radius * std::cos(theta));
    }
  }
  auto ring = [nSlices](int i, int j) { return static_cast<std::int32_t>(1 + (i - 1) * nSlices + (j % nSlices)); };
  for (int j = 0; j < nSlices; ++j) m.triangles.emplace_back(0, ring(1, j), ring(1, j + 1));
  for (int i = 1; i < nRings; ++i) {
    for (int j = 0; j < nSlices; ++j) addQuad(m, ring(i, j), ring(i + 1, j), ring(i + 1, j + 1), ring(i, j + 1));
  }
  finalizeMesh(m);
  return m;
}

TriangleMesh makeCylinder(double radius, double height, int nAround, int nAlong, bool capped) {
  require(radius > 0 && height > 0, "cylinder needs a positive radius and height");
  require(nAround >= 3 && nAlong >= 1, "cylinder needs nAround >= 3 and nAlong >= 1");
  TriangleMesh m;
  for (int k = 0; k <= nAlong; ++k) {
    const double z = -0.5 * height + height * k / nAlong;
    for (int j = 0; j < nAround; ++j) {
      const double phi = 2 * kPi * j / nAround;
      m.vertices_B.emplace_back(radius * std::cos(phi), radius * std::sin(phi), z);
    }
  }
  auto id = [nAround](int k, int j) { return static_cast<std::int32_t>(k * nAround + (j % nAround)); };
  for (int k = 0; k < nAlong; ++k) {
    for (int j = 0; j < nAround; ++j) addQuad(m, id(k, j), id(k, j + 1), id(k + 1, j + 1), id(k + 1, j));
  }
  if (capped) {
    const auto bottom = static_cast<std::int32_t>(m.vertices_B.size());
    m.vertices_B.emplace_back(0, 0, -0.5 * height);
    const auto top = static_cast<std::int32_t>(m.vertices_B.size());
    m.vertices_B.emplace_back(0, 0, 0.5 * height);
    for (int j = 0; j < nAround; ++j) {
      m.triangles.emplace_back(bottom, id(0, j + 1), id(0, j));
      m.triangles.emplace_back(top, id(nAlong, j), id(nAlong, j + 1));
    }
  }
  finalizeMesh(m);
  return m;
}

void transformMesh(TriangleMesh& mesh, const Eigen::Matrix3d& R_AB, const Vec3& p_AB) {
  for (Vec3& v : mesh.vertices_B) v = R_AB * v + p_AB;
  const bool finalized = !mesh.centroids_B.empty();
  if (R_AB.determinant() < 0) {
    for (Tri& t : mesh.triangles) std::swap(t[1], t[2]);
  }
  if (finalized) finalizeMesh(mesh);
}

void flipOrientation(TriangleMesh& mesh) {
  for (Tri& t : mesh.triangles) std::swap(t[1], t[2]);
  if (!mesh.centroids_B.empty()) finalizeMesh(mesh);
}

}  // namespace kneesim::geometry
