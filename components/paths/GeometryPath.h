#pragma once
// OpenSim's GeometryPath: a path through points on bodies that wraps over surfaces. Shared by
// ligaments (and, later, muscles). Read as OpenSim 4 writes it:
//
//   <GeometryPath name="geometrypath">
//     <PathPointSet><objects>
//       <PathPoint name="p1"><socket_parent_frame>/bodyset/femur_r</socket_parent_frame>
//                            <location>x y z</location></PathPoint>
//       <ConditionalPathPoint> ... <socket_coordinate>/jointset/knee_r/knee_angle_r</socket_coordinate>
//                                  <range>min max</range></ConditionalPathPoint>
//       <MovingPathPoint> ... <socket_x_coordinate>..</socket_x_coordinate>
//                             <x_location><SimmSpline>..</SimmSpline></x_location> (y, z alike)
//     </objects></PathPointSet>
//     <PathWrapSet><objects>
//       <PathWrap><wrap_object>Med_Lig_r</wrap_object><method>hybrid</method><range>-1 -1</range></PathWrap>
//     </objects></PathWrapSet>
//     <Appearance>..</Appearance>   (ignored)
//   </GeometryPath>
//
// At a state (one step of the path, all in ground G):
//   1. points: each point's station in its body (a ConditionalPathPoint only while its coordinate
//      is within range; a MovingPathPoint's location from its functions of coordinates);
//   2. wrapping: each PathWrap in order, over its active WrapObject (cylinder, sphere, ellipsoid;
//      see WrapGeometry.h), is tried on every straight segment within its range; where it wraps
//      (on the segment it lengthens most, once per PathWrap) the tangent points T1, T2 are inserted
//      as points fixed on the wrap surface's body, with the surface arc between them;
//   3. length L = sum of straight segments + arcs.
// The path is cached in the state (Position stage), in the cache entry of the BuiltPath that the
// owning force's element holds (the component holds declarations only). Its lengthening speed and the applied tension
// use the straight segments only: a tension T pulls each segment's two end points towards each
// other (T u at the first, -T u at the second). At a wrap, the forces at T1 and T2 act on the
// surface's body; for a frictionless surface they are exactly the resultant of the contact
// pressure, and since the path is a shortest path, dL/dt = sum over straight segments of
// u . (v_end - v_start), so the applied forces do work -T dL. A MovingPathPoint also gets the
// generalized forces T u . dp/dq on its coordinates.
#include "paths/WrapGeometry.h"
#include "model/ComponentSet.h"
#include "model/Coordinate.h"
#include "model/Frame.h"
#include "model/Function.h"
#include "model/ModelBuildContext.h"
#include "model/ModelElement.h"

#include <Simbody.h>

#include <array>
#include <memory>
#include <vector>

namespace kneesim::paths {

class AbstractPathPoint : public ModelComponent {
 public:
  static constexpr const char* ClassTypeName = "AbstractPathPoint";
  Socket<PhysicalFrame> parentFrame{this, "parent_frame", "The frame the point is defined in"};
};

// A point fixed in a frame.
class PathPoint : public AbstractPathPoint {
  KNEESIM_COMPONENT(PathPoint)
 public:
  Property<Vec3d> location{this, "location", {0, 0, 0}, "m", "Location in the parent frame"};
};

// A point that is part of the path only while a coordinate is within a range.
class ConditionalPathPoint : public PathPoint {
  KNEESIM_COMPONENT(ConditionalPathPoint)
 public:
  Socket<Coordinate> coordinate{this, "coordinate", "The coordinate whose value switches the point on and off"};
  Property<std::vector<double>> range{this, "range", {-0.1, 0.1}, "rad or m",
                                      "The point is in the path while min <= coordinate <= max"};
  void validate(DiagnosticList& out) const override;
};

// A point whose x, y, z in the parent frame are functions of one coordinate each.
class MovingPathPoint : public AbstractPathPoint {
  KNEESIM_COMPONENT(MovingPathPoint)
 public:
  Socket<Coordinate> xCoordinate{this, "x_coordinate", "Argument of x_location", false};
  Socket<Coordinate> yCoordinate{this, "y_coordinate", "Argument of y_location", false};
  Socket<Coordinate> zCoordinate{this, "z_coordinate", "Argument of z_location", false};
  ObjectProperty<Function> xLocation{this, "x_location", "x in the parent frame [m] as a function of x_coordinate (0 if absent)"};
  ObjectProperty<Function> yLocation{this, "y_location", "y in the parent frame [m] as a function of y_coordinate (0 if absent)"};
  ObjectProperty<Function> zLocation{this, "z_location", "z in the parent frame [m] as a function of z_coordinate (0 if absent)"};
  void validate(DiagnosticList& out) const override;
};

// OpenSim's methods for wrapping over an ellipsoid. KneeSim computes the geodesic for all three.
enum class WrapMethod : std::uint8_t { Hybrid, Midpoint, Axial };
const Choices<WrapMethod>& wrapMethodChoices();

// The path wraps over a WrapObject (named; it may be on any body).
class PathWrap : public ModelComponent {
  KNEESIM_COMPONENT(PathWrap)
 public:
  Property<std::string> wrapObject{this, "wrap_object", Required{}, "", "Name of a WrapObject of the model"};
  EnumProperty<WrapMethod> method{this, "method", WrapMethod::Hybrid, wrapMethodChoices(),
                                  "OpenSim's ellipsoid wrapping method (KneeSim uses the geodesic for each)"};
  Property<std::vector<double>> range{this, "range", {-1, -1}, "",
                                      "First and last path point (1-based) between which it may wrap; -1 -1 for all"};
  void validate(DiagnosticList& out) const override;
};

KNEESIM_DEFINE_SET(PathPointSet, AbstractPathPoint)
KNEESIM_DEFINE_SET(PathWrapSet, PathWrap)

// One point of the path at a state.
struct PathPointState {
  SimTK::MobilizedBodyIndex body;  // the body it moves with
  SimTK::Vec3 p_B{0};              // station in that body's frame
  SimTK::Vec3 p_G{0};              // location in ground
  int point = -1;                  // index into the GeometryPath's points (-1 for a wrap tangent point)
  int segment = 0;                 // the last original point at or before it (for PathWrap ranges)
  double arcToNext = -1;           // >= 0: the path runs on a wrap surface, this long, to the next point
};

struct PathState {
  std::vector<PathPointState> points;  // capacity reserved once: no allocation per step
  double length = 0;
  int wrapsApproximate = 0;  // ellipsoid wraps that fell back to the planar path (see WrapGeometry.h)
};

class BuiltPath;

class GeometryPath : public ModelComponent {
  KNEESIM_COMPONENT(GeometryPath)
 public:
  GeometryPath();
  ~GeometryPath() override;

  ObjectProperty<PathPointSet> pathPoints{this, "pathpointset", "The points of the path, in order"};
  ObjectProperty<PathWrapSet> pathWraps{this, "pathwrapset", "Surfaces the path wraps over, in order"};
  IgnoredProperty appearance{this, "Appearance", "display only"};
  IgnoredProperty defaultColor{this, "default_color", "display only"};

  void validate(DiagnosticList& out) const override;

  // Topology time, from the owning force's addToSystem(): resolves frames, coordinates and wrap
  // surfaces into the path as built in this system. The owner keeps it in its Simbody element and
  // registers it (context.addElement(path, built)). Throws InputError naming the path if
  // something cannot be resolved.
  std::unique_ptr<BuiltPath> build(ModelBuildContext& context) const;

  // Per state, through the BuiltPath the owner registered (a lookup in the model: for outputs
  // and tests; the owner's element uses its BuiltPath directly). Throws std::logic_error before
  // build. pathAt and length need the state realized to Position, lengtheningSpeed to Velocity.
  const PathState& pathAt(const SimTK::State& state) const;
  double length(const SimTK::State& state) const { return pathAt(state).length; }
  double lengtheningSpeed(const SimTK::State& state) const;
};

// A GeometryPath as built into one Simbody system: the bodies, frames, coordinates and wrap
// surfaces it resolved, and the index of the cache entry that holds its per-state path.
class BuiltPath : public ModelElement {
 public:
  ~BuiltPath() override;
  // From the owning Simbody force element's realizeTopology(): allocates the path cache.
  void allocateCache(SimTK::State& state) const;

  const PathState& pathAt(const SimTK::State& state) const;  // Position
  double length(const SimTK::State& state) const { return pathAt(state).length; }
  double lengtheningSpeed(const SimTK::State& state) const;  // Velocity
  // The path at `state` into its cache (ModelElement::computeAhead; the lengthening speed, a Velocity-stage entry
  // and a tenth of the path's cost, stays lazy).
  void computeAhead(const SimTK::State& state) const override { pathAt(state); }
  // Pulls the path's points together with `tension` [N] (see the top of this file).
  void applyTension(const SimTK::State& state, double tension, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                    SimTK::Vector& mobilityForces) const;

 private:
  friend class GeometryPath;
  struct Resolved;
  explicit BuiltPath(std::unique_ptr<Resolved> resolved);
  void computePath(const SimTK::State& state, PathState& out) const;
  SimTK::Vec3 pointVelocity(const SimTK::State& state, const PathPointState& p) const;
  // Resolved at build; its cache index is set in allocateCache (Simbody's realizeTopology is const).
  const std::unique_ptr<Resolved> r_;
};

}  // namespace kneesim::paths
