#pragma once
// Wrapping surfaces: the shapes paths wrap over (the wrapping itself is in WrapGeometry.h and
// GeometryPath.cpp). Registered by the opensim_basics plugin, read in bodies' <WrapObjectSet>.
#include "model/WrapObject.h"

namespace kneesim::paths {

class WrapCylinder : public WrapObject {
  KNEESIM_COMPONENT(WrapCylinder)
 public:
  Property<double> radius{this, "radius", Required{}, "m", "Cylinder radius"};
  Property<double> length{this, "length", 1.0, "m", "Cylinder length along its z axis"};
  void validate(DiagnosticList& out) const override;
};

class WrapEllipsoid : public WrapObject {
  KNEESIM_COMPONENT(WrapEllipsoid)
 public:
  Property<Vec3d> dimensions{this, "dimensions", Required{}, "m", "Semi-axes along x, y, z"};
  void validate(DiagnosticList& out) const override;
};

class WrapSphere : public WrapObject {
  KNEESIM_COMPONENT(WrapSphere)
 public:
  Property<double> radius{this, "radius", Required{}, "m", "Sphere radius"};
  void validate(DiagnosticList& out) const override;
};

class WrapTorus : public WrapObject {
  KNEESIM_COMPONENT(WrapTorus)
 public:
  Property<double> innerRadius{this, "inner_radius", Required{}, "m", "Tube radius"};
  Property<double> outerRadius{this, "outer_radius", Required{}, "m", "Distance from the centre to the tube centre"};
  void validate(DiagnosticList& out) const override;
};

}  // namespace kneesim::paths
