// The plugin that gives the host muscles along GeometryPaths (the path types themselves come with
// the ligaments plugin, which the host loads too): Thelen2003Muscle on the PathMuscle base.
#include "Millard2012EquilibriumMuscle.h"
#include "Thelen2003Muscle.h"
#include "framework/PluginApi.h"

using namespace kneesim::muscles;

KNEESIM_PLUGIN("muscles") {
  registry.add<Thelen2003Muscle>("Thelen 2003 muscle-tendon unit along a GeometryPath (OpenSim Thelen2003Muscle)");
  registry.add<Millard2012EquilibriumMuscle>("Millard 2012 damped equilibrium muscle along a GeometryPath (OpenSim Millard2012EquilibriumMuscle)");
  registry.add<osim::ActiveForceLengthCurve>("Millard 2012 active force-length curve f_L (of a Millard2012EquilibriumMuscle)");
  registry.add<osim::ForceVelocityCurve>("Millard 2012 force-velocity curve f_V (of a Millard2012EquilibriumMuscle)");
  registry.add<osim::FiberForceLengthCurve>("Millard 2012 passive fibre force-length curve f_PE (of a Millard2012EquilibriumMuscle)");
  registry.add<osim::TendonForceLengthCurve>("Millard 2012 tendon force-length curve f_T (of a Millard2012EquilibriumMuscle)");
}
