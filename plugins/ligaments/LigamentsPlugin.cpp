// The plugin that gives the host ligament bundles and the paths they run along: OpenSim's
// GeometryPath with its path points and wrapping, and Blankevoort1991Ligament as LigamentBundle.
#include "paths/GeometryPath.h"
#include "LigamentBundle.h"
#include "framework/PluginApi.h"

using namespace kneesim::ligaments;
using namespace kneesim::paths;

KNEESIM_PLUGIN("ligaments") {
  registry.add<GeometryPath>("A path through points on bodies, wrapping over surfaces");
  registry.add<PathPointSet>("The points of a GeometryPath");
  registry.add<PathWrapSet>("The wrapping surfaces of a GeometryPath");
  registry.add<PathPoint>("A path point fixed in a frame");
  registry.add<ConditionalPathPoint>("A path point that is in the path while a coordinate is within a range");
  registry.add<MovingPathPoint>("A path point whose location is a function of coordinates");
  registry.add<PathWrap>("Wrapping of a path over a WrapObject");
  registry.add<LigamentBundle>("Ligament bundle: Blankevoort 1991 force-strain law along a wrapping path (thesis Eq. 3-4)");
  registry.addAlias("Blankevoort1991Ligament", "LigamentBundle");
}
