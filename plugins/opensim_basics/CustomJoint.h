#pragma once
// OpenSim's CustomJoint: six transform axes (three rotations, then three translations), each
// a function of some of the joint's coordinates. Rotations are applied in order about their
// axes as body-fixed rotations; translations are along axes of the parent frame. This is the
// form of a 6-dof knee with coupled (spline) translations.
#include "model/Function.h"
#include "model/Joint.h"

namespace kneesim::osim {

class TransformAxis : public ModelComponent {
  KNEESIM_COMPONENT(TransformAxis)
 public:
  Property<std::vector<std::string>> coordinateNames{this, "coordinates", std::vector<std::string>{}, "", "Coordinates the function takes, in order"};
  Property<Vec3d> axis{this, "axis", {1, 0, 0}, "", "Axis of rotation or translation"};
  ObjectProperty<Function> function{this, "function", "Angle [rad] or displacement [m] as a function of the coordinates"};
  void validate(DiagnosticList& out) const override;
};

class SpatialTransform : public ModelComponent {
  KNEESIM_COMPONENT(SpatialTransform)
 public:
  ObjectProperty<TransformAxis> rotation1{this, "rotation1", "First rotation", true};
  ObjectProperty<TransformAxis> rotation2{this, "rotation2", "Second rotation", true};
  ObjectProperty<TransformAxis> rotation3{this, "rotation3", "Third rotation", true};
  ObjectProperty<TransformAxis> translation1{this, "translation1", "First translation", true};
  ObjectProperty<TransformAxis> translation2{this, "translation2", "Second translation", true};
  ObjectProperty<TransformAxis> translation3{this, "translation3", "Third translation", true};
  // The six axes in mobilizer order; nullptr where one is missing.
  std::array<const TransformAxis*, 6> axes() const;
  // The moving rotation axes, and the moving translation axes, must be independent directions:
  // Simbody's function-based mobilizer cannot be built on parallel ones.
  void validate(DiagnosticList& out) const override;
};

class CustomJoint : public Joint {
  KNEESIM_COMPONENT(CustomJoint)
 public:
  ObjectProperty<SpatialTransform> spatialTransform{this, "spatial_transform", "The six transform axes", true};
  int requiredCoordinateCount() const override { return -1; }
  SimTK::MobilizedBody createMobilizedBody(const MobilizerRequest& r) const override;
  void assignMotionTypes() const override;
  void validate(DiagnosticList& out) const override;

 private:
  int coordinateIndex(const std::string& name) const;
};

}  // namespace kneesim::osim
