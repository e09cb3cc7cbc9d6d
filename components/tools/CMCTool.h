#pragma once
// Computed muscle control set up as OpenSim's <CMCTool> writes it (tools/KneeCMCController.h has the
// algorithm). The run, window by window from initial_time to final_time:
//   1. the model (ModelTool's prelude, with force_set_files and external_loads_file), the desired
//      kinematics as splines (CoordinateTrajectory, low-pass filtered at lowpass_cutoff_frequency), the
//      tracked coordinates of task_set_file's CMC_Joint tasks;
//   2. the initial coordinates and speeds from the desired kinematics at initial_time; the auxiliary
//      (muscle) states as OpenSim's CMC::computeInitialStates makes them: the controls of one 0.03 s window
//      computed twice (fibres in equilibrium before each), the muscle states integrated over that window along
//      the desired kinematics. OpenSim then starts at initial_time + 0.03 s; we place the window before
//      initial_time, [t0 - 0.03, t0], so the run covers [initial_time, final_time]. Where the desired kinematics
//      do not reach back 0.03 s, the first window of T is computed and integrated at t0 (twice) instead, its
//      muscle states carried back to t0 with the fibres put in equilibrium there;
//   3. per window of cmc_time_window T: the controller computes the controls at t, one row of every
//      output is written at t, and the model is integrated to t+T (muscle excitations held, the other
//      controls ramped, KneeCMCController::control).
// Coordinates (tools/CMCCoordinateRoles.h): tracked (the tasks), prescribed (prescribed_coordinates: they follow the
// desired kinematics exactly, tools/CMCPrescribedCoordinates.h), free (free_coordinates and every other one); a
// non-empty zero_acceleration_coordinates switches on the 6-dof mode (thesis Eq. 8-11, tools/KneeCMCController.h).
// The free coordinates start, like the others, from the desired kinematics at initial_time: for a 6-dof knee that
// pose must be near static equilibrium (contact and ligaments balanced), which an IK with the secondary coordinates
// locked at the model's defaults is not (DM og1 from such an IK: the tibia moved 44 mm and 20 deg in the first window).
// So settle_free_coordinates (default true) first puts the listed free coordinates into quasi-static equilibrium
// at initial_time, before each initial-state pass and after the last (tools/CMCInitialSettle.h; og1: 6 N -> 368 N).
// Each window's plan moves the free coordinates unaccelerated, at their speed at the window's start
// (KneeCMCController::Settings::free; extrapolated with their accelerations they left the joint: DM og1 dislocated).
// The initial-state window's plan (0.03 s) instead takes them to their quasi-static equilibrium at its end
// (Settings::settleFreeInPlan), whatever settle_free_coordinates_in_window_plan says: held over 0.03 s of flexion the
// implant opened on the plan and the optimum was one of a knee hung on its ligaments (DM og1: hamstrings and
// gastrocnemii at 400-550 N at t0, 2.9 kN of contact against 0.44 kN measured; examples/dm_gait_cmc/README.md).
// Control bounds: constraints_file (tools/CMCControlBounds.h), evaluated at each window's start;
// actuators_to_exclude (tools/CMCActuatorSelection.h) takes actuators out of CMC's control.
// Every input is checked before the first output file is opened, the first window's optimisation
// included (control bounds that leave a tracked coordinate's acceleration out of reach at initial_time
// are an InputError naming the time, the coordinate and the bounds).
// Outputs in results_directory, named as OpenSim names them: NAME_controls.sto (excitations and
// controls) and NAME_controls.xml (the same as OpenSim's ControlSet, tools/CMCControlsFile.h),
// NAME_states.sto, NAME_Actuation_force.sto, NAME_pErr.sto (desired minus simulated coordinate, per
// tracked coordinate), NAME_Kinematics_q.sto (rotations in degrees), NAME_log.txt with one line per window
// (time, optimiser status, wall time), and NAME_report.html with its SVG plots (tools/CMCReport.h).
// Rows are flushed every window, so a failure keeps everything computed up to it.
// A window whose optimisation fails: on_failure stop (OpenSim's behaviour) ends the run with an
// InputError naming the time and the reason (and the tracked coordinate out of reach when that is the
// reason); hold keeps the previous window's controls and goes on. Either way the log has the window.
// Pressure maps: pressure_frame_interval n writes every contact's pressure map (tools/CMCOutputs.h) at the start of
// windows 0, n, 2n, ... (the first row at initial_time). Default 5: a frame every 0.05 s at T = 0.01 s, so the knee report
// (tools/KneeGaitReport.h) shows each stance peak at most 0.025 s (2 % of a 1.2 s gait cycle) from it, for a fifth of the
// disk (DM og1's two implant contacts at every window: ~3.3 MB a window, ~390 MB a cycle); 1: every window; 0: none.
// trace_coordinates (a regex; empty: off): the controller's per-window diagnostics on stderr (tools/KneeCMCController.h,
// Settings::trace; examples/dm_gait_cmc/README.md used them).
// Not implemented (each named once in the log when the setup sets it): rra_controls_file,
// desired_points_file, analyses and controllers of the setup, and OpenSim's obsolete options.
#include "framework/EnumProperty.h"
#include "tools/CMCOutputs.h"
#include "tools/ForwardTool.h"
#include "tools/ModelTool.h"

namespace kneesim {

enum class CMCOnFailure { Stop, Hold };
const Choices<CMCOnFailure>& cmcOnFailureChoices();


class CMCTool : public ModelTool {
  KNEESIM_COMPONENT(CMCTool)
 public:
  CMCTool() : ModelTool("ResultsCMC") {}
  Property<bool> replaceForceSet{this, "replace_force_set", false, "", "Replace the model's forces by those of force_set_files"};
  Property<std::vector<std::string>> forceSetFiles{this, "force_set_files", std::vector<std::string>{}, "",
                                                   "ForceSet files to add (residual and reserve actuators)"};
  Property<int> outputPrecision{this, "output_precision", 8, "", "Digits after the decimal point"};
  Property<double> initialTime{this, "initial_time", 0.0, "s", "Start time"};
  Property<double> finalTime{this, "final_time", Required{}, "s", "End time"};
  Property<bool> solveForEquilibrium{this, "solve_for_equilibrium_for_auxiliary_states", false, "",
                                     "Equilibrate the muscle states at initial_time (OpenSim's equilibrateMuscles)"};
  Property<int> maxSteps{this, "maximum_number_of_integrator_steps", 20000, "", "Integrator step limit per window"};
  Property<double> maxStepSize{this, "maximum_integrator_step_size", 1.0, "s", "Largest step"};
  Property<double> minStepSize{this, "minimum_integrator_step_size", 1e-8, "s", "Smallest step"};
  Property<double> accuracy{this, "integrator_error_tolerance", 1e-5, "", "Integrator accuracy"};
  EnumProperty<simulation::IntegratorKind> integrator{this, "integrator", simulation::IntegratorKind::RungeKuttaMerson, integratorChoices(),
                                                      "KneeSim: integration method (kneesim --integrator overrides)"};
  Property<std::string> externalLoadsFile{this, "external_loads_file", "", "", "ExternalLoads XML, relative to the setup file"};
  Property<std::string> desiredKinematicsFile{this, "desired_kinematics_file", Required{}, "",
                                              "Coordinates to track over time (.mot or .sto), relative to the setup file"};
  Property<std::string> taskSetFile{this, "task_set_file", Required{}, "", "CMC_TaskSet file: which coordinates are tracked, with their gains"};
  Property<double> lowpassCutoff{this, "lowpass_cutoff_frequency", -1.0, "Hz", "Low-pass filter of the desired kinematics; < 0: none"};
  Property<double> window{this, "cmc_time_window", 0.01, "s", "T: controls are computed every T, reaching the desired accelerations at t+T"};
  Property<bool> useFastTarget{this, "use_fast_optimization_target", true, "",
                               "Fast target: tracked accelerations as equality constraints; false: as penalties weighted by the task weights (slower)"};
  Property<std::string> optimizerAlgorithm{this, "optimizer_algorithm", "ipopt", "", "ipopt (SimTK::Optimizer InteriorPoint); cfsqp is not available"};
  Property<double> convergenceTolerance{this, "optimization_convergence_tolerance", 1e-3, "", "Optimiser convergence tolerance (OpenSim 3 name)"};
  Property<double> convergenceCriterion{this, "optimizer_convergence_criterion", 1e-3, "",
                                        "Optimiser convergence tolerance (OpenSim 4 name; wins when both are given)"};
  Property<int> maxIterations{this, "optimizer_max_iterations", 1000, "", "Optimiser iteration limit per window"};
  IgnoredProperty analysisSet{this, "AnalysisSet", "KneeSim writes the CMC outputs itself"};
  IgnoredProperty controllerSet{this, "ControllerSet", "CMC is the controller"};
  Property<std::vector<std::string>> actuatorsToExclude{this, "actuators_to_exclude", std::vector<std::string>{}, "",
                                                        "Actuators (names, ForceSet group names or Muscles) CMC does not control"};
  Property<std::string> constraintsFile{this, "constraints_file", "", "", "ControlSet of control bounds over time, relative to the setup file"};
  // The coordinates' roles (tools/CMCCoordinateRoles.h): names or globs, space-separated; tracked = the active tasks.
  Property<std::vector<std::string>> prescribedCoordinates{this, "prescribed_coordinates", std::vector<std::string>{}, "",
      "KneeSim: coordinates that follow the desired kinematics exactly (prescribed motion; e.g. the pelvis and upper body)"};
  Property<std::vector<std::string>> freeCoordinates{this, "free_coordinates", std::vector<std::string>{}, "",
      "KneeSim: coordinates neither tracked nor prescribed, driven by the loads (e.g. knee_add_r knee_rot_r knee_t?_r pf_*_r)"};
  Property<std::vector<std::string>> zeroAccelerationCoordinates{this, "zero_acceleration_coordinates", std::vector<std::string>{}, "",
      "KneeSim: the free coordinates held at zero acceleration in the potentials (q_x, thesis Eq. 8-11); non-empty: 6-dof mode"};
  Property<bool> settleFreeInPlan{this, "settle_free_coordinates_in_window_plan", false, "",
      "KneeSim: each window's plan takes free_coordinates to their quasi-static equilibrium at its end (tools/KneeCMCController.h)"};
  Property<bool> planZeroAccelerationAtEquilibrium{this, "plan_zero_acceleration_coordinates_at_equilibrium", false, "",
      "KneeSim: each window's plan moves zero_acceleration_coordinates with their quasi-static equilibrium as the tracked coordinates move (tools/KneeCMCController.h)"};
  Property<bool> settleFreeCoordinates{this, "settle_free_coordinates", true, "",
      "KneeSim: put free_coordinates into quasi-static equilibrium at initial_time, the others held (tools/CMCInitialSettle.h), and at the end of the initial-state window's plan"};
  Property<int> pressureFrameInterval{this, "pressure_frame_interval", 5, "",
      "KneeSim: a pressure map frame (VTP, NAME_CONTACT.pvd) of every contact at every n-th window's start; 0: none (the header says why 5)"};
  Property<std::vector<std::string>> predictionFreeCoordinates{this, "prediction_free_coordinates", std::vector<std::string>{}, "",
      "KneeSim: coordinates the excitations' force prediction integrates under the model's forces instead of prescribing (e.g. the foot's: ankle_angle_r subtalar_angle_r mtp_angle_r); empty: none (tools/KneeCMCController.h)"};
  Property<double> predictionEndStateWeight{this, "prediction_end_state_weight", 1e4, "N/rad",
      "KneeSim: weight of prediction_free_coordinates' position (and speed x T) at t+T against the plan's, against the coupled muscles' force misses; 0: forces alone (tools/KneeCMCController.h)"};
  Property<std::string> traceCoordinates{this, "trace_coordinates", "", "",
      "KneeSim diagnostic: coordinates (an ECMAScript regex, e.g. knee_.*_r|pf_.*_r) traced per window to stderr; empty: off"};
  EnumProperty<CMCOnFailure> onFailure{this, "on_failure", CMCOnFailure::Stop, cmcOnFailureChoices(),
                                       "KneeSim: a window whose optimisation fails stops the run (stop) or keeps the previous controls (hold)"};
  IgnoredProperty desiredPointsFile{this, "desired_points_file", "point tasks are not implemented"};
  IgnoredProperty rraControlsFile{this, "rra_controls_file", "not implemented"};
  IgnoredProperty numericalDerivativeStep{this, "numerical_derivative_step_size", "the fast target's derivatives are exact"};
  IgnoredProperty optimizerDerivativeDx{this, "optimizer_derivative_dx", "OpenSim 2's numerical_derivative_step_size; the targets' derivatives are exact"};
  IgnoredProperty loadKinematicsFile{this, "external_loads_model_kinematics_file", "obsolete in OpenSim 3 (the loads are applied as given)"};
  IgnoredProperty loadKinematicsCutoff{this, "lowpass_cutoff_frequency_for_load_kinematics", "obsolete in OpenSim 3"};
  IgnoredProperty optimizerPrintLevel{this, "optimizer_print_level", "the log has one line per window"};
  IgnoredProperty verbosePrinting{this, "use_verbose_printing", "the log has one line per window"};
  IgnoredProperty adjustCom{this, "adjust_com_to_reduce_residuals", "RRA only"};
  IgnoredProperty computeAverageResiduals{this, "compute_average_residuals", "RRA only"};
  IgnoredProperty useCurvatureFilter{this, "use_curvature_filter", "obsolete in OpenSim"};
  IgnoredProperty outputModelFile{this, "output_model_file", "RRA only"};
  IgnoredProperty adjustedComBody{this, "adjusted_com_body", "RRA only"};

  void validate(DiagnosticList& out) const override;
  void run(Registry& registry, PluginLoader& plugins, const ToolOptions& options) override;
  CMCRunResult simulate(Registry& registry, PluginLoader& plugins, const ToolOptions& options);

 private:
  void addToModel(Model& model, const Registry& registry, const ToolOptions& options) const override;
};

void registerCMCTypes(Registry& registry);

}  // namespace kneesim
