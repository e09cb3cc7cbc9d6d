// Bad muscle parameters (issue 15): each is an error naming the model file, the line of the property
// and the fix, from `kneesim inspect`, never a crash or a NaN later.
#include "BadInputCase.h"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using kneesim::test::BadInputCase;
using kneesim::test::oneBodyModel;

namespace {

// A Thelen2003Muscle from ground to the body of oneBodyModel, all on the model file's line 12.
std::string muscleModel(const std::string& properties) {
  return oneBodyModel("<mass>1</mass><inertia>0.1 0.1 0.1 0 0 0</inertia>",
                      "<ForceSet name=\"forceset\"><objects><Thelen2003Muscle name=\"mus\"><GeometryPath name=\"geometrypath\"><PathPointSet><objects>"
                      "<PathPoint name=\"p1\"><socket_parent_frame>/ground</socket_parent_frame><location>0 0.2 0</location></PathPoint>"
                      "<PathPoint name=\"p2\"><socket_parent_frame>/bodyset/b</socket_parent_frame><location>0.05 -0.2 0</location></PathPoint>"
                      "</objects></PathPointSet></GeometryPath>" + properties + "</Thelen2003Muscle></objects></ForceSet>");
}

}  // namespace

TEST_CASE("BadMuscleParametersAreErrorsWithTheirLineAndTheFix") {
  const std::string inspect = "inspect model.osim";
  const std::vector<BadInputCase> cases = {
      {"a zero optimal fibre length", {{"model.osim", muscleModel("<optimal_fiber_length>0</optimal_fiber_length>")}}, inspect, 1,
       {"model.osim:12", "optimal_fiber_length must be > 0 m", "fibre length of peak active force"}},
      {"a negative optimal fibre length", {{"model.osim", muscleModel("<optimal_fiber_length>-0.1</optimal_fiber_length>")}}, inspect, 1,
       {"model.osim:12", "optimal_fiber_length must be > 0 m"}},
      {"a zero tendon slack length", {{"model.osim", muscleModel("<tendon_slack_length>0</tendon_slack_length>")}}, inspect, 1,
       {"model.osim:12", "tendon_slack_length must be > 0 m", "slack length in metres"}},
      {"a negative max isometric force", {{"model.osim", muscleModel("<max_isometric_force>-100</max_isometric_force>")}}, inspect, 1,
       {"model.osim:12", "max_isometric_force must be >= 0 N"}},
      {"a pennation angle of 90 degrees", {{"model.osim", muscleModel("<pennation_angle_at_optimal>1.5707963267948966</pennation_angle_at_optimal>")}},
       inspect, 1, {"model.osim:12", "pennation_angle_at_optimal must be in [0, 90 deg)", "radians"}},
      {"a pennation angle given in degrees", {{"model.osim", muscleModel("<pennation_angle_at_optimal>20</pennation_angle_at_optimal>")}}, inspect,
       1, {"model.osim:12", "pennation_angle_at_optimal", "pi/2"}},
      {"a muscle without a path", {{"model.osim", oneBodyModel("<mass>1</mass><inertia>0.1 0.1 0.1 0 0 0</inertia>",
                                                               "<ForceSet name=\"forceset\"><objects><Thelen2003Muscle name=\"mus\"/></objects></ForceSet>")}},
       inspect, 1, {"model.osim:12", "GeometryPath"}},
      {"a Thelen Flen of 1", {{"model.osim", muscleModel("<Flen>1</Flen>")}}, inspect, 1, {"model.osim:12", "Flen must be > 1"}},
  };
  for (const auto& c : cases) kneesim::test::checkBadInput(c, KNEESIM_BINARY);
}
