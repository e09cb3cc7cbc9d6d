#pragma once
// Frames. A PhysicalFrame is rigidly fixed to a base frame, which is a Body or Ground;
// X_BF() is its pose there. Notation: X_AB is frame B's pose in frame A.
#include "model/ComponentSet.h"
#include "model/Geometry.h"
#include "model/WrapObject.h"

#include <SimTKcommon.h>

namespace kneesim {

KNEESIM_DEFINE_SET(WrapObjectSet, WrapObject)

class Frame : public ModelComponent {
 public:
  static constexpr const char* ClassTypeName = "Frame";
  ObjectProperty<FrameGeometry> frameGeometry{this, "frame_geometry", "Axes display"};
  ListProperty<Geometry> attachedGeometry{this, "attached_geometry", "Display geometry"};
};

class PhysicalFrame : public Frame {
 public:
  static constexpr const char* ClassTypeName = "PhysicalFrame";
  ObjectProperty<WrapObjectSet> wrapObjects{this, "wrap_object_set", "Wrapping surfaces fixed on this frame"};
  // The Body or Ground B this frame F is fixed to, and F's pose in B.
  virtual const PhysicalFrame& baseFrame() const = 0;
  virtual SimTK::Transform X_BF() const = 0;
};

class Ground : public PhysicalFrame {
  KNEESIM_COMPONENT(Ground)
 public:
  const PhysicalFrame& baseFrame() const override { return *this; }
  SimTK::Transform X_BF() const override { return SimTK::Transform(); }
};

class Body : public PhysicalFrame {
  KNEESIM_COMPONENT(Body)
 public:
  Property<double> mass{this, "mass", Required{}, "kg", "Mass of the body"};
  Property<Vec3d> massCenter{this, "mass_center", {0, 0, 0}, "m", "Centre of mass in the body frame"};
  Property<std::vector<double>> inertia{this, "inertia", {0, 0, 0, 0, 0, 0}, "kg m^2",
                                        "Inertia about the centre of mass in body axes: Ixx Iyy Izz Ixy Ixz Iyz"};
  const PhysicalFrame& baseFrame() const override { return *this; }
  SimTK::Transform X_BF() const override { return SimTK::Transform(); }
  SimTK::MassProperties massProperties() const;
  void validate(DiagnosticList& out) const override;
};

// A frame at a fixed offset from another physical frame.
class PhysicalOffsetFrame : public PhysicalFrame {
  KNEESIM_COMPONENT(PhysicalOffsetFrame)
 public:
  Socket<PhysicalFrame> parentFrame{this, "parent", "The frame this one is offset from"};
  Property<Vec3d> translation{this, "translation", {0, 0, 0}, "m", "Origin in the parent frame"};
  Property<Vec3d> orientation{this, "orientation", {0, 0, 0}, "rad", "Body-fixed X-Y-Z rotation from the parent frame"};
  const PhysicalFrame& baseFrame() const override;
  SimTK::Transform X_BF() const override;
  SimTK::Transform X_PF() const;  // this frame F in its parent frame P (translation, orientation)
  void validate(DiagnosticList& out) const override;
};

SimTK::Vec3 toVec3(const Vec3d& v);
// Body-fixed X-Y-Z rotation, as OpenSim writes orientations.
SimTK::Rotation bodyFixedXYZ(const Vec3d& angles);

}  // namespace kneesim
