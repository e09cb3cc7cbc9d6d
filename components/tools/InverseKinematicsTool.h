#pragma once
// Inverse kinematics set up as in OpenSim's InverseKinematicsTool XML (Version 30000 and 40000 files):
// per frame of a .trc file, the pose that best fits the markers in the weighted least-squares sense, with
// the coordinate tasks and the model's constraints (InverseKinematicsSolver.h), warm-started from the
// frame before.
// Outputs, rows written as they are solved:
//   output_motion_file   the coordinates per frame, Rotational ones in degrees (inDegrees=yes; Coupled ones, e.g.
//                        lenhart2015's knee_flex_l, stay in radians as OpenSim 4 writes them), columns named
//                        after the coordinates, as OpenSim writes its .mot
//   NAME_ik_marker_errors.sto           total_squared_error (m^2), marker_error_RMS, marker_error_max (m)
//                                       over the markers seen in each frame (report_errors)
//   NAME_ik_model_marker_locations.sto  the model's markers in ground, MARKER_tx/_ty/_tz (m)
//                                       (report_marker_locations)
// all in the results folder (results_directory, or kneesim --results-dir).
// Policy on markers: a task marker with no data in a frame (blank .trc cells, or exactly 0 0 0 as capture
// software writes gaps) is left out of that frame (and said once per marker),
// which is solved with the rest; a task (apply=true) naming a marker that the model or the .trc lacks is an
// error at the task's line, as is a coordinate task naming no coordinate. Markers without a task are not used.
// KneeSim extensions: <marker_set_file> (markers kept apart from the model, e.g. DM_markers.xml) and
// <locked_coordinates> (held at their default values, e.g. a 6-dof knee's secondary coordinates).
#include "tools/IKTasks.h"
#include "tools/ModelTool.h"

namespace kneesim {

struct InverseKinematicsResult {
  std::string motionFile, errorsFile, markerLocationsFile;  // "" when not written
  long frames = 0;
  double firstTime = 0, lastTime = 0;  // s, of the frames solved
  double meanRms = 0, worstMax = 0;  // m, over the frames solved
  double solveSeconds = 0;           // wall time of the frames' solves and rows
  double solveCpuSeconds = 0;        // the process's CPU time over the same (robust on a shared machine)
};

class InverseKinematicsTool : public ModelTool {
  KNEESIM_COMPONENT(InverseKinematicsTool)
 public:
  InverseKinematicsTool() : ModelTool(".") {}
  Property<std::string> constraintWeight{this, "constraint_weight", "Infinity", "",
                                         "Weight of the model's constraint errors; Infinity (or Inf) enforces them exactly"};
  Property<double> accuracy{this, "accuracy", 1e-5, "", "Assembler accuracy of the solution"};
  ObjectProperty<IKTaskSet> ikTaskSet{this, "ik_task_set", "Marker and coordinate tasks (OpenSim's <IKTaskSet>)"};
  Property<std::string> markerFile{this, "marker_file", Required{}, "", "Marker trajectories (.trc), relative to the setup file; units from its header"};
  Property<std::string> coordinateFile{this, "coordinate_file", "", "", "Coordinate values (.sto/.mot) for tasks with value_type from_file"};
  Property<std::vector<double>> timeRange{this, "time_range", std::vector<double>{}, "s", "First and last time solved (all frames if not given)"};
  Property<bool> reportErrors{this, "report_errors", true, "", "Write NAME_ik_marker_errors.sto"};
  Property<std::string> outputMotionFile{this, "output_motion_file", "", "", "Coordinates (.mot) in the results folder; NAME_ik.mot if not given"};
  Property<bool> reportMarkerLocations{this, "report_marker_locations", false, "", "Write NAME_ik_model_marker_locations.sto"};
  Property<std::string> markerSetFile{this, "marker_set_file", "", "",
                                      "KneeSim: a <MarkerSet> file whose markers replace or add to the model's, relative to the setup file"};
  Property<std::vector<std::string>> lockedCoordinates{this, "locked_coordinates", std::vector<std::string>{}, "",
                                                       "KneeSim: coordinates held at their default values, besides the model's locked ones"};
  IgnoredProperty inputDirectory{this, "input_directory", "not used: files are relative to the setup file"};

  void validate(DiagnosticList& out) const override;
  void run(Registry& registry, PluginLoader& plugins, const ToolOptions& options) override;
  InverseKinematicsResult solve(Registry& registry, PluginLoader& plugins, const ToolOptions& options);
  // constraint_weight as a number (Infinity for Infinity/Inf); NaN when it is neither.
  double constraintWeightValue() const;

 private:
  void addToModel(Model& model, const Registry& registry, const ToolOptions& options) const override;
};

void registerInverseKinematicsTypes(Registry& registry);

}  // namespace kneesim
