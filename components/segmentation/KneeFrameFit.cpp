#include "segmentation/KneeFrameFit.h"

#include "framework/Diagnostics.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace kneesim::segmentation {

using Eigen::Vector3d;

namespace {

constexpr double kPi = 3.14159265358979323846;
// The image's anatomical axes in LPS: anterior is -P, superior is +S, the subject's right is -L.
const Vector3d kAnterior_I(0, -1, 0), kSuperior_I(0, 0, 1), kRight_I(-1, 0, 0);
// A vertex is condylar when its normal is within 72.5 deg of neither anterior nor superior (cos 72.5 = 0.3): the
// posterior and distal condyles; the trochlea faces anterior, the posterior condyles' tops superior.
constexpr double kFacingCosine = 0.3;
constexpr std::size_t kMinimumPoints = 20;              // a sphere has 4 unknowns; a condyle patch far more vertices
constexpr double kMinimumRadius = 5, kMaximumRadius = 60;  // [mm]: femoral condyles are 15-30 mm (Iwaki et al. 2000)
// [mm]: the condyle centres lie ~40-50 mm apart (the generated knee: 44 mm); half of the smallest, so that one condyle
// split in two is refused.
constexpr double kMinimumCentreDistance = 15;

CondyleSphere fitSphere(const std::vector<Vector3d>& p, const char* which) {
  CondyleSphere s;
  s.points = p.size();
  if (p.size() < kMinimumPoints)
    throw InputError(std::string("knee frame: the ") + which + " femoral condyle has " + std::to_string(p.size()) +
                     " articular vertices facing posterior or inferior (need " + std::to_string(kMinimumPoints) +
                     "); segment the femoral cartilage over both condyles (key slices through each condyle)");
  // |p|^2 = 2 c.p + d, d = r^2 - |c|^2: linear in (c, d). Centred on the mean for conditioning.
  Vector3d mean = Vector3d::Zero();
  for (const auto& q : p) mean += q;
  mean /= static_cast<double>(p.size());
  Eigen::MatrixXd A(p.size(), 4);
  Eigen::VectorXd b(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vector3d q = p[i] - mean;
    A.row(static_cast<Eigen::Index>(i)) << 2 * q[0], 2 * q[1], 2 * q[2], 1;
    b[static_cast<Eigen::Index>(i)] = q.squaredNorm();
  }
  const Eigen::Vector4d x = A.colPivHouseholderQr().solve(b);
  const Vector3d c = x.head<3>();
  s.centre_I = c + mean;
  s.radius = std::sqrt(std::max(0.0, x[3] + c.squaredNorm()));
  double sum = 0;
  for (const auto& q : p) sum += std::pow((q - s.centre_I).norm() - s.radius, 2);
  s.rms = std::sqrt(sum / static_cast<double>(p.size()));
  if (!(s.radius >= kMinimumRadius && s.radius <= kMaximumRadius)) {
    char line[256];
    std::snprintf(line, sizeof line, "knee frame: the sphere fitted to the %s femoral condyle has radius %.1f mm (expected %.0f to %.0f mm)",
                  which, s.radius, kMinimumRadius, kMaximumRadius);
    throw InputError(std::string(line) + "; check the femoral segmentation (femoral_articular.vtp) covers that condyle's distal and posterior surface");
  }
  return s;
}

}  // namespace

KneeFrameFit fitKneeFrame(const geometry::TriangleMesh& m) {
  // Area-weighted vertex normals of the outward-wound surface.
  std::vector<Vector3d> n(m.vertices_B.size(), Vector3d::Zero());
  for (const auto& t : m.triangles) {
    const Vector3d a = m.vertices_B[static_cast<std::size_t>(t[0])], b = m.vertices_B[static_cast<std::size_t>(t[1])],
                   c = m.vertices_B[static_cast<std::size_t>(t[2])];
    const Vector3d w = (b - a).cross(c - a);  // twice the area, along the normal
    for (int k = 0; k < 3; ++k) n[static_cast<std::size_t>(t[k])] += w;
  }
  std::vector<Vector3d> condylar;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const double len = n[i].norm();
    if (len <= 0) continue;
    const Vector3d u = n[i] / len;
    if (u.dot(kAnterior_I) < kFacingCosine && u.dot(kSuperior_I) < kFacingCosine) condylar.push_back(m.vertices_B[i]);
  }
  if (condylar.empty())
    throw InputError("knee frame: the femoral articular surface has no vertex facing posterior or inferior; segment the femoral cartilage "
                     "(its distal and posterior condyles) from a knee image in LPS orientation");
  // Two clusters along the left-right axis (1D k-means from the middle of the extent): the split settles between the
  // condyles even where one condyle is larger than the other.
  double lo = 1e300, hi = -1e300;
  for (const auto& p : condylar) lo = std::min(lo, p.dot(kRight_I)), hi = std::max(hi, p.dot(kRight_I));
  double middle = 0.5 * (lo + hi);
  std::vector<Vector3d> left, right;
  for (int iteration = 0; iteration < 50; ++iteration) {
    left.clear(), right.clear();
    double sumLeft = 0, sumRight = 0;
    for (const auto& p : condylar) {
      const double x = p.dot(kRight_I);
      if (x > middle) right.push_back(p), sumRight += x;
      else left.push_back(p), sumLeft += x;
    }
    if (left.empty() || right.empty()) break;
    const double next = 0.5 * (sumLeft / static_cast<double>(left.size()) + sumRight / static_cast<double>(right.size()));
    if (next == middle) break;
    middle = next;
  }

  KneeFrameFit f;
  f.left = fitSphere(left, "left");
  f.right = fitSphere(right, "right");
  const Vector3d axis = f.right.centre_I - f.left.centre_I;
  if (!(axis.norm() >= kMinimumCentreDistance)) {
    char line[200];
    std::snprintf(line, sizeof line, "knee frame: the two condyle spheres' centres are %.1f mm apart (expected >= %.0f mm)", axis.norm(),
                  kMinimumCentreDistance);
    throw InputError(std::string(line) + "; the femoral segmentation must cover both condyles (key slices through each)");
  }
  const Vector3d z = axis.normalized();
  const double axisAngle = std::acos(std::clamp(z.dot(kRight_I), -1.0, 1.0)) * 180 / kPi;
  if (!(axisAngle <= 45)) {
    char line[200];
    std::snprintf(line, sizeof line, "knee frame: the flexion axis through the condyle centres is %.0f deg from the image's left-right axis", axisAngle);
    throw InputError(std::string(line) + "; the image must be in the subject's anatomical axes (LPS, leg along the bore) and the femoral "
                     "segmentation must cover both condyles");
  }
  const Vector3d y = (kSuperior_I - kSuperior_I.dot(z) * z).normalized();
  const Vector3d x = y.cross(z);
  Eigen::Matrix3d R_IK;
  R_IK.col(0) = x, R_IK.col(1) = y, R_IK.col(2) = z;
  f.X_IK.linear() = R_IK;
  f.X_IK.translation() = 0.5 * (f.left.centre_I + f.right.centre_I);
  const double flexionTilt = std::acos(std::clamp(x.dot(kAnterior_I), -1.0, 1.0)) * 180 / kPi;
  char line[512];
  std::snprintf(line, sizeof line,
                "knee frame from the femoral condyles (LPS mm): left centre (%.2f, %.2f, %.2f) R %.2f (rms %.2f, %zu vertices), "
                "right centre (%.2f, %.2f, %.2f) R %.2f (rms %.2f, %zu vertices), %.1f mm apart; flexion axis %.1f deg from left-right, "
                "x %.1f deg from the image's anterior",
                f.left.centre_I[0], f.left.centre_I[1], f.left.centre_I[2], f.left.radius, f.left.rms, f.left.points, f.right.centre_I[0],
                f.right.centre_I[1], f.right.centre_I[2], f.right.radius, f.right.rms, f.right.points, axis.norm(), axisAngle, flexionTilt);
  f.description = line;
  return f;
}

}  // namespace kneesim::segmentation
