// The plugin that gives the host OpenSim's joint, function, constraint, force and
// wrapping types. It is loaded by default from the host's plugin directory.
#include "BodyActuators.h"
#include "CoordinateCouplerConstraint.h"
#include "CoordinateForces.h"
#include "CustomJoint.h"
#include "ExternalLoads.h"
#include "FunctionComponents.h"
#include "SimpleJoints.h"
#include "framework/PluginApi.h"
#include "paths/WrapSurfaces.h"

using namespace kneesim::osim;
using kneesim::paths::WrapCylinder;
using kneesim::paths::WrapEllipsoid;
using kneesim::paths::WrapSphere;
using kneesim::paths::WrapTorus;

KNEESIM_PLUGIN("opensim_basics") {
  registry.add<WeldJoint>("No relative motion");
  registry.add<PinJoint>("One rotation about the common Z axis");
  registry.add<SliderJoint>("One translation along the common X axis");
  registry.add<BallJoint>("Three rotations (body-fixed X-Y-Z)");
  registry.add<FreeJoint>("Three rotations then three translations");
  registry.add<CustomJoint>("Six transform axes, each a function of the joint's coordinates");
  registry.add<SpatialTransform>("The six axes of a CustomJoint");
  registry.add<TransformAxis>("One axis of a CustomJoint");

  registry.add<Constant>("f = value");
  registry.add<LinearFunction>("f = slope x + intercept");
  registry.add<PolynomialFunction>("Polynomial, highest order first");
  registry.add<SimmSpline>("SIMM's interpolating cubic spline");
  // OpenSim itself reads <NaturalCubicSpline> as a SimmSpline (its old class was not a natural spline).
  registry.addAlias("NaturalCubicSpline", "SimmSpline");
  registry.add<PiecewiseLinearFunction>("Linear interpolation");
  registry.add<MultiplierFunction>("scale times another function");

  registry.add<CoordinateCouplerConstraint>("dependent = scale f(independent)");

  registry.add<SpringGeneralizedForce>("Linear spring and damper on a coordinate");
  registry.add<CoordinateActuator>("Generalized force = optimal_force * control");
  registry.add<PointActuator>("Force at a point = optimal_force * control");
  registry.add<TorqueActuator>("Torque between two bodies = optimal_force * control");
  registry.add<ExternalLoads>("Measured loads from a data file");
  registry.add<ExternalForce>("One measured force (and torque) on a body");

  registry.add<WrapCylinder>("Cylindrical wrapping surface");
  registry.add<WrapEllipsoid>("Ellipsoidal wrapping surface");
  registry.add<WrapSphere>("Spherical wrapping surface");
  registry.add<WrapTorus>("Toroidal wrapping surface");
}
