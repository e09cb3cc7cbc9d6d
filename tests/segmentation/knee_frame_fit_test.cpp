// The knee frame from the femoral condyles: two spherical condyle caps give the frame midway between their centres,
// z along the line of centres to the subject's right, x anterior.
#include "framework/Diagnostics.h"
#include "segmentation/KneeFrameFit.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace kneesim;
using namespace kneesim::segmentation;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;

namespace {

constexpr double kPi = 3.14159265358979323846;

// The outward-wound cap of a sphere (centre c, radius r, LPS mm) whose directions d have d.superior < 0.2: the distal and
// posterior condyle and a little of its anterior face, as cartilage covers a condyle.
void addCondyleCap(geometry::TriangleMesh& m, const Eigen::Vector3d& c, double r) {
  const int nTheta = 40, nPhi = 80;  // polar angle from inferior, azimuth
  const double thetaMax = std::acos(-0.2) - 1e-9;  // d.S = -cos(theta) < 0.2
  const int base = static_cast<int>(m.vertices_B.size());
  for (int i = 0; i <= nTheta; ++i)
    for (int j = 0; j < nPhi; ++j) {
      const double t = thetaMax * i / nTheta, ph = 2 * kPi * j / nPhi;
      m.vertices_B.push_back(c + r * Eigen::Vector3d(std::sin(t) * std::cos(ph), std::sin(t) * std::sin(ph), -std::cos(t)));
    }
  auto id = [&](int i, int j) { return base + i * nPhi + (j % nPhi); };
  for (int i = 0; i < nTheta; ++i)
    for (int j = 0; j < nPhi; ++j)
      for (const geometry::Tri& t : {geometry::Tri(id(i, j), id(i + 1, j), id(i + 1, j + 1)), geometry::Tri(id(i, j), id(i + 1, j + 1), id(i, j + 1))}) {
        const Eigen::Vector3d a = m.vertices_B[static_cast<std::size_t>(t[0])], b = m.vertices_B[static_cast<std::size_t>(t[1])],
                              d = m.vertices_B[static_cast<std::size_t>(t[2])];
        const bool outward = (b - a).cross(d - a).dot((a + b + d) / 3 - c) > 0;
        m.triangles.push_back(outward ? t : geometry::Tri(t[0], t[2], t[1]));
      }
}

}  // namespace

TEST_CASE("KneeFrameOfTwoSphericalCondylesLiesMidwayOnTheLineOfTheirCentres", "[segmentation][registration]") {
  // Condyles 44 mm apart (the generated knee's), radii 21 and 19 mm, the line of centres turned 6 deg about superior.
  const double turn = 6 * kPi / 180;
  const Eigen::Vector3d mid(12, -30, 40), half = 22 * Eigen::Vector3d(std::cos(turn), std::sin(turn), 0);
  geometry::TriangleMesh m;
  addCondyleCap(m, mid + half, 21);  // +L: the subject's left
  addCondyleCap(m, mid - half, 19);
  const KneeFrameFit f = fitKneeFrame(m);
  CHECK_THAT(f.left.radius, WithinAbs(21, 1e-6));
  CHECK_THAT(f.right.radius, WithinAbs(19, 1e-6));
  CHECK((f.X_IK.translation() - mid).norm() < 1e-6);
  const Eigen::Matrix3d R = f.X_IK.linear();
  CHECK((R.col(2) - (-half.normalized())).norm() < 1e-9);          // z: left to right centre
  CHECK((R.col(1) - Eigen::Vector3d(0, 0, 1)).norm() < 1e-9);       // y: superior (already orthogonal here)
  CHECK(R.col(0).dot(Eigen::Vector3d(0, -1, 0)) > std::cos(turn) - 1e-9);  // x: anterior (-P), turned with the axis
  CHECK((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-12);
  CHECK(R.determinant() > 0);
  // The frame maps the right condyle's centre to z = +22 mm.
  CHECK((f.toKneeMetres(mid - half) - Eigen::Vector3d(0, 0, 0.022)).norm() < 1e-9);
}

TEST_CASE("KneeFrameOfOneCondyleIsRefusedNamingTheFix", "[segmentation][registration][bad_input]") {
  geometry::TriangleMesh m;
  addCondyleCap(m, {0, 0, 0}, 20);
  // One sphere split in two halves gives two hemispheres of the same centre: no axis.
  CHECK_THROWS_WITH(fitKneeFrame(m), Contains("flexion axis") || Contains("both condyles"));
}
