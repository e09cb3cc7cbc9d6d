#pragma once
// Poses a model at each frame of a coordinates file (.sto/.mot) and records every force's
// outputs (contact force, area, pressures, regions; ligament and spring forces), plus a VTP
// time series of each contact's pressure map for ParaView. Kinematics only: no dynamics.
//
// coordinate_map entries "COLUMN:COORDINATE[:SCALE[:OFFSET]]" map file columns onto model
// coordinates (value = SCALE * column + OFFSET); OFFSET "first" shifts the series so that its
// first frame lands on the coordinate's default value. Columns not mapped but named like a
// coordinate (or its /jointset/.../value path) are used as they are.
#include "CoordinateMap.h"
#include "framework/EnumProperty.h"
#include "tools/ModelTool.h"

namespace kneesim::contact {

// coordinates_in_degrees: whether the file's angles are degrees.
enum class AngleUnitsChoice { FromFileHeader, Degrees, Radians };
const Choices<AngleUnitsChoice>& angleUnitsChoices();

class JointMechanicsTool : public ModelTool {
  KNEESIM_COMPONENT(JointMechanicsTool)
 public:
  JointMechanicsTool() : ModelTool("joint_mechanics") {}
  Property<std::string> coordinatesFile{this, "coordinates_file", Required{}, "", "Coordinates (.sto/.mot) to pose the model"};
  Property<double> startTime{this, "start_time", -1e30, "s", "First frame time used"};
  Property<double> stopTime{this, "stop_time", 1e30, "s", "Last frame time used"};
  Property<int> frameStep{this, "frame_step", 1, "", "Use every n-th frame"};
  CoordinateMapProperty coordinateMap{this, "coordinate_map", "Columns onto coordinates: COLUMN:COORDINATE[:SCALE[:OFFSET|first]] ... (CoordinateMap.h)"};
  EnumProperty<AngleUnitsChoice> inDegrees{this, "coordinates_in_degrees", AngleUnitsChoice::FromFileHeader, angleUnitsChoices(),
                                           "auto (from the file header), yes or no"};
  Property<bool> writeVtp{this, "write_vtp", true, "", "Write a VTP pressure map per frame and contact, and a PVD series"};

  void validate(DiagnosticList& out) const override;
  void run(Registry& registry, PluginLoader& plugins, const ToolOptions& options) override;
};

}  // namespace kneesim::contact
