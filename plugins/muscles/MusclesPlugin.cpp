// The plugin that gives the host muscles along GeometryPaths (the path types themselves come with
// the ligaments plugin, which the host loads too): Thelen2003Muscle on the PathMuscle base.
#include "Thelen2003Muscle.h"
#include "framework/PluginApi.h"

using namespace kneesim::muscles;

KNEESIM_PLUGIN("muscles") {
  registry.add<Thelen2003Muscle>("Thelen 2003 muscle-tendon unit along a GeometryPath (OpenSim Thelen2003Muscle)");
}
