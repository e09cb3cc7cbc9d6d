#include "CustomJoint.h"
#include "FunctionComponents.h"

#include "functions/ConstantFunction.h"
#include "functions/LinearFunction.h"
#include "FunctionComponents.h"
#include "model/SimTKFunctionAdapter.h"

#include <Simbody.h>

#include <cmath>

namespace kneesim::osim {

namespace {

// Below this sine of the angle between two moving axes (0.06 degrees), or this volume of three unit axes,
// the mobilizer's axis matrix is numerically singular: Simbody would abort building it.
constexpr double kParallelAxesSine = 1e-3;
constexpr double kCoplanarAxesVolume = 1e-6;

SimTK::Vec3 unitAxis(const TransformAxis& ax) {
  const Vec3d& a = ax.axis();
  return SimTK::Vec3(a[0], a[1], a[2]).normalize();
}

}  // namespace

void TransformAxis::validate(DiagnosticList& out) const {
  const Vec3d& a = axis();
  const double norm = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  if (!std::isfinite(norm))
    out.error(locationOf(axis), describe() + " has a non-finite axis (" + axis.text() + ")",
              "give three finite numbers");
  else if (norm < 1e-12)
    out.error(locationOf(axis), describe() + " has a zero axis", "give a nonzero direction");
  if (!function && coordinateNames().size() > 1)
    out.error(location(), describe() + " takes several coordinates but has no function", "add a function of those coordinates");
}

std::array<const TransformAxis*, 6> SpatialTransform::axes() const {
  return {rotation1.get(), rotation2.get(), rotation3.get(), translation1.get(), translation2.get(), translation3.get()};
}

void SpatialTransform::validate(DiagnosticList& out) const {
  const auto all = axes();
  for (int group = 0; group < 2; ++group) {
    // The axes of this group (rotations, then translations) that carry a coordinate and have a usable direction;
    // zero and non-finite axes are reported by TransformAxis::validate.
    std::vector<const TransformAxis*> moving;
    for (int i = 3 * group; i < 3 * group + 3; ++i) {
      const TransformAxis* ax = all[i];
      if (!ax || ax->coordinateNames().empty()) continue;
      const Vec3d& a = ax->axis();
      const double norm = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
      if (std::isfinite(norm) && norm >= 1e-12) moving.push_back(ax);
    }
    const char* kind = group == 0 ? "rotation" : "translation";
    const std::string joint = parent() ? parent()->describe() : describe();
    bool parallel = false;
    for (std::size_t i = 0; i < moving.size(); ++i)
      for (std::size_t j = i + 1; j < moving.size(); ++j)
        if (SimTK::cross(unitAxis(*moving[i]), unitAxis(*moving[j])).norm() < kParallelAxesSine) {
          parallel = true;
          const TransformAxis& second = *moving[j];
          out.error(second.locationOf(second.axis),
                    joint + ": " + kind + " axes " + moving[i]->name() + " (" + moving[i]->axis.text() + ") and " + second.name() +
                        " (" + second.axis.text() + ") are parallel, so their coordinates move the joint the same way",
                    "give each moving " + std::string(kind) + " axis its own direction (e.g. 1 0 0, 0 1 0, 0 0 1)");
        }
    if (!parallel && moving.size() == 3 &&
        std::abs(~unitAxis(*moving[0]) * SimTK::cross(unitAxis(*moving[1]), unitAxis(*moving[2]))) < kCoplanarAxesVolume)
      out.error(moving[2]->locationOf(moving[2]->axis),
                joint + ": the three " + kind + " axes lie in one plane, so they cannot span three directions",
                "give three independent axes (e.g. 1 0 0, 0 1 0, 0 0 1)");
  }
}

int CustomJoint::coordinateIndex(const std::string& name) const {
  for (std::size_t i = 0; i < coordinates.size(); ++i)
    if (coordinates[i].name() == name) return static_cast<int>(i);
  return -1;
}

void CustomJoint::validate(DiagnosticList& out) const {
  Joint::validate(out);
  if (!spatialTransform) return;  // reported as a missing required property
  for (const TransformAxis* ax : spatialTransform.get()->axes()) {
    if (!ax) continue;
    for (const auto& n : ax->coordinateNames())
      if (coordinateIndex(n) < 0)
        out.error(ax->locationOf(ax->coordinateNames),
                  describe() + ": " + ax->describe() + " names coordinate '" + n + "', which is not one of the joint's coordinates",
                  "add it to the joint's <coordinates> or correct the name");
  }
  if (coordinates.size() > 6)
    out.error(location(), describe() + " has " + std::to_string(coordinates.size()) + " coordinates; at most 6", "remove the extra ones");
}

// OpenSim 4's rule (CustomJoint's coordinate motion types, which decide the columns written in degrees): an
// axis that moves with the coordinate through a LinearFunction of slope +-1 makes it Rotational (rotation axes)
// or Translational (translation axes), the last such axis deciding; a coordinate that moves axes only through
// other functions is Coupled. gait2354's knee_angle_r (rotation1 linear, translations splines) is Rotational;
// lenhart2015's knee_flex_l (every axis a spline) is Coupled, and OpenSim writes it in radians.
void CustomJoint::assignMotionTypes() const {
  // OpenSim's rule (CustomJoint::constructCoordinates): an axis whose function is the coordinate itself
  // (a LinearFunction of slope +-1) makes it Rotational (rotation axes) or Translational (translation axes),
  // the last such axis deciding; a coordinate that only scales or bends axes is Coupled. So gait2354's knee
  // angle, a pure rotation that also drives spline translations, is Rotational (OpenSim's knee_angle_r_moment).
  if (!spatialTransform) return;
  enum class Kind { Undefined, Rotational, Translational, Coupled };
  std::vector<Kind> kind(coordinates.size(), Kind::Undefined);
  const auto axes = spatialTransform.get()->axes();
  for (int i = 0; i < 6; ++i) {
    if (!axes[i]) continue;
    const auto* linear = axes[i]->function ? dynamic_cast<const LinearFunction*>(axes[i]->function.get()) : nullptr;
    const bool pure = linear && axes[i]->coordinateNames().size() == 1 && linear->coefficients().size() >= 1 &&
                      std::abs(std::abs(linear->coefficients()[0]) - 1.0) == 0.0;
    for (const auto& n : axes[i]->coordinateNames())
      if (int k = coordinateIndex(n); k >= 0) {
        if (pure) kind[k] = i < 3 ? Kind::Rotational : Kind::Translational;
        else if (!pure && kind[k] == Kind::Undefined) kind[k] = Kind::Coupled;
      }
  }
  for (std::size_t k = 0; k < coordinates.size(); ++k)
    coordinates[k].setMotionType(kind[k] == Kind::Translational ? Coordinate::MotionType::Translational
                                 : kind[k] == Kind::Coupled     ? Coordinate::MotionType::Coupled
                                                                : Coordinate::MotionType::Rotational);
}

namespace {

// Replaces axes that carry no motion by directions independent of the others, so Simbody gets
// three independent rotation (and translation) axes, as OpenSim does for partial transforms.
void makeIndependent(std::array<SimTK::Vec3, 3>& axes, const std::array<bool, 3>& moves) {
  const SimTK::Vec3 basis[3] = {SimTK::Vec3(1, 0, 0), SimTK::Vec3(0, 1, 0), SimTK::Vec3(0, 0, 1)};
  // Triple product = determinant of the three axes.
  if (std::abs(~axes[0] * SimTK::cross(axes[1], axes[2])) > 1e-9) return;
  // Keep the moving axes; rebuild the others from Gram-Schmidt over the world basis.
  std::vector<SimTK::Vec3> kept;
  for (int i = 0; i < 3; ++i)
    if (moves[i]) kept.push_back(axes[i].normalize());
  for (int i = 0; i < 3; ++i) {
    if (moves[i]) continue;
    for (const auto& b : basis) {
      SimTK::Vec3 v = b;
      for (const auto& k : kept) v -= (~v * k) * k;
      if (v.norm() > 1e-6) { axes[i] = v.normalize(); kept.push_back(axes[i]); break; }
    }
  }
}

}  // namespace

SimTK::MobilizedBody CustomJoint::createMobilizedBody(const MobilizerRequest& r) const {
  const auto axes = spatialTransform.get()->axes();
  std::vector<const SimTK::Function*> functions;
  std::vector<std::vector<int>> coordIndices;
  std::array<SimTK::Vec3, 3> rot, trans;
  std::array<bool, 3> rotMoves{}, transMoves{};
  for (int i = 0; i < 6; ++i) {
    const TransformAxis* ax = axes[i];
    std::vector<int> indices;
    for (const auto& n : ax->coordinateNames()) indices.push_back(coordinateIndex(n));
    std::unique_ptr<functions::ScalarFunction> f;
    if (ax->function)
      f = ax->function.get()->createFunction();
    else if (indices.size() == 1)
      f = std::make_unique<functions::LinearFunction>(1.0, 0.0);  // the coordinate itself
    else
      f = std::make_unique<functions::ConstantFunction>(0.0, static_cast<int>(indices.size()));
    const int n = static_cast<int>(indices.size());
    // An axis without coordinates is constant: the function's value at 0 (OpenSim writes
    // such axes as Constant, or as a MultiplierFunction of a Constant).
    const bool constantAxis = n == 0 && f->argumentCount() <= 1;
    if (f->argumentCount() != n && !constantAxis && !dynamic_cast<functions::ConstantFunction*>(f.get()))
      throw InputError(ax->location().str() + ": " + ax->describe() + " function takes " + std::to_string(f->argumentCount()) +
                       " argument(s) but the axis lists " + std::to_string(n) + " coordinate(s)");
    (i < 3 ? rotMoves[i] : transMoves[i - 3]) = n > 0;
    const Vec3d& a = ax->axis();
    (i < 3 ? rot[i] : trans[i - 3]) = SimTK::Vec3(a[0], a[1], a[2]).normalize();
    functions.push_back(new SimTKFunctionAdapter(std::move(f), n));
    coordIndices.push_back(indices);
  }
  if (coordinates.size() == 0) {
    // No coordinates: the transform is constant, so the joint is a weld at that offset.
    SimTK::Transform X_FM;
    SimTK::Vector none(0);
    for (int i = 0; i < 3; ++i) X_FM.updR() = X_FM.R() * SimTK::Rotation(functions[i]->calcValue(none), SimTK::UnitVec3(rot[i]));
    for (int i = 0; i < 3; ++i) X_FM.updP() += functions[3 + i]->calcValue(none) * trans[i];
    for (auto* f : functions) delete f;
    return SimTK::MobilizedBody::Weld(r.parent, r.X_PF * X_FM, r.body, r.X_BM);
  }
  makeIndependent(rot, rotMoves);
  makeIndependent(trans, transMoves);
  std::vector<SimTK::Vec3> allAxes{rot[0], rot[1], rot[2], trans[0], trans[1], trans[2]};
  return SimTK::MobilizedBody::FunctionBased(r.parent, r.X_PF, r.body, r.X_BM, static_cast<int>(coordinates.size()),
                                              functions, coordIndices, allAxes, r.direction);
}

}  // namespace kneesim::osim
