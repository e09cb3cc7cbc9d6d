#pragma once
// Inverse dynamics set up as in OpenSim's InverseDynamicsTool XML (setup Version 20302 and OpenSim 4):
// the generalized forces that reproduce a motion, with gravity, the external loads and the model's
// included forces. Per frame of coordinates_file within time_range:
//   1. coordinates filtered and splined (CoordinateTrajectory.h: OpenSim's Butterworth and quintic splines);
//   2. q, q', q'' from the splines; tau = M q'' + C - G - external - included forces (InverseDynamicsSolver.h);
//   3. one row of output_gen_force_file, written at once (columns COORD_moment / COORD_force, as OpenSim).
// Then NAME_id_moments.svg and NAME_id_report.html beside it: the moments over time and the peak sagittal
// moments per body mass against the published range of walking.
// Accepted but not computed (one log line each): joints_to_report_body_forces (and output_body_forces_file),
// input_directory.
// Differences from OpenSim, on purpose: a forces_to_exclude entry that names nothing is an error (OpenSim warns
// and keeps the force); a negative cutoff other than -1, or 0, is an error (OpenSim: any negative is "none");
// a time_range reaching beyond the file is clamped to the file's own frames (OpenSim clamps to its padded
// copy and so can solve frames of the padding); ForceSet groups are not read, so only force names and the
// keywords select forces; a file without a column for a free coordinate is an error (CoordinateTrajectory.h).
#include "tools/CoordinateTrajectory.h"
#include "tools/ModelTool.h"

#include <limits>

namespace kneesim {

struct InverseDynamicsResult {
  std::string forcesFile, plotFile, reportFile;
  std::vector<std::string> labels;         // "time", then COORD_moment / COORD_force in tree order
  std::vector<double> times;               // s
  std::vector<std::vector<double>> forces;  // forces[frame][column - 1], N m or N
  double bodyMass = 0;                      // kg, the model's
  double solveSeconds = 0;                  // wall time of the per-frame solutions alone
  double wallSeconds = 0;                   // the whole run
};

class InverseDynamicsTool : public ModelTool {
  KNEESIM_COMPONENT(InverseDynamicsTool)
 public:
  InverseDynamicsTool() : ModelTool("./") {}  // OpenSim's default results_directory
  Property<std::string> coordinatesFile{this, "coordinates_file", Required{}, "",
                                        "Coordinates over time (.mot or .sto; inDegrees honoured), relative to the setup file"};
  Property<double> lowpassCutoff{this, "lowpass_cutoff_frequency_for_coordinates", -1.0, "Hz",
                                 "Low-pass cutoff for the coordinates; -1: no filtering"};
  Property<std::vector<double>> timeRange{this, "time_range",
                                          {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()}, "s",
                                          "First and last time solved (clamped to the file's)"};
  Property<std::vector<std::string>> forcesToExclude{this, "forces_to_exclude", std::vector<std::string>{}, "",
                                                     "Forces left out, by name or keyword (All, Actuators, Muscles; case-insensitive)"};
  Property<std::string> externalLoadsFile{this, "external_loads_file", "", "", "ExternalLoads XML, relative to the setup file"};
  Property<std::string> outputGenForceFile{this, "output_gen_force_file", "inverse_dynamics.sto", "",
                                           "Generalized forces (.sto), in results_directory"};
  Property<std::string> inputDirectory{this, "input_directory", "", "", "Not used: inputs are relative to the setup file"};
  Property<std::vector<std::string>> jointsToReportBodyForces{this, "joints_to_report_body_forces", std::vector<std::string>{}, "",
                                                              "Not computed yet (OpenSim: equivalent body forces at joints)"};
  Property<std::string> outputBodyForcesFile{this, "output_body_forces_file", "body_forces_at_joints.sto", "",
                                             "Not written yet (goes with joints_to_report_body_forces)"};

  void validate(DiagnosticList& out) const override;
  void run(Registry& registry, PluginLoader& plugins, const ToolOptions& options) override;
  InverseDynamicsResult solve(Registry& registry, PluginLoader& plugins, const ToolOptions& options);

  // The model as the tool uses it (external loads added, excluded forces off), built.
  std::unique_ptr<Model> loadModel(Registry& registry, PluginLoader& plugins, const ToolOptions& options) const {
    return loadAndBuildModel(registry, plugins, options);
  }
  // The filtered, splined coordinates of coordinates_file for `model`.
  CoordinateTrajectory trajectory(const Model& model, const ToolOptions& options) const;

 private:
  void addToModel(Model& model, const Registry& registry, const ToolOptions& options) const override;
};

// Reads the setup and runs it. Throws InputError for bad input.
InverseDynamicsResult runInverseDynamicsTool(const std::string& setupFile, Registry& registry, PluginLoader& plugins,
                                             const ToolOptions& options = {});

}  // namespace kneesim
