#pragma once
// A forward simulation set up as in OpenSim's ForwardTool XML, plus KneeSim's choices:
// <integrator> (RungeKuttaMerson, CPodes or CVODE), <reporting_interval>, and ModelTool's <plugins>, <skip_types>.
// Outputs in results_directory: NAME_states.sto (coordinates, speeds and the auxiliary muscle states,
// with OpenSim 4's labels), NAME_forces.sto (each force's outputs),
// NAME_controls.sto (if there are actuators) and NAME_log.txt. Rows are written as the
// simulation goes, so a failure keeps everything computed up to it.
#include "framework/EnumProperty.h"
#include "model/Model.h"
#include "tools/ModelTool.h"

namespace kneesim {

class Registry;
class PluginLoader;

class ControlSetController : public ModelComponent {
  KNEESIM_COMPONENT(ControlSetController)
 public:
  Property<bool> isDisabled{this, "isDisabled", false, "", "true turns it off"};
  Property<std::vector<std::string>> actuatorList{this, "actuator_list", std::vector<std::string>{}, "", "Actuators it controls (all if empty)"};
  Property<std::string> controlsFile{this, "controls_file", "", "", "Controls (.sto), relative to the setup file"};
};

struct ForwardRunResult {
  std::string statesFile, forcesFile, logFile;
  double reachedTime = 0;
  long steps = 0;
  long reportedRows = 0;
  double wallSeconds = 0;
};

// The integrator names of setup files (<integrator>) and the command line (--integrator).
const Choices<simulation::IntegratorKind>& integratorChoices();

class ForwardTool : public ModelTool {
  KNEESIM_COMPONENT(ForwardTool)
 public:
  ForwardTool() : ModelTool("results") {}
  Property<bool> replaceForceSet{this, "replace_force_set", false, "", "Replace the model's forces by those of force_set_files"};
  Property<std::vector<std::string>> forceSetFiles{this, "force_set_files", std::vector<std::string>{}, "", "ForceSet files to add"};
  Property<int> outputPrecision{this, "output_precision", 8, "", "Digits after the decimal point"};
  Property<double> initialTime{this, "initial_time", 0.0, "s", "Start time"};
  Property<double> finalTime{this, "final_time", Required{}, "s", "End time"};
  Property<bool> solveForEquilibrium{this, "solve_for_equilibrium_for_auxiliary_states", false, "",
                                     "Equilibrate the auxiliary (muscle) states at initial_time, after the states file (OpenSim's "
                                     "equilibrateMuscles: tendon force = fibre force x cos(pennation))"};
  Property<int> maxSteps{this, "maximum_number_of_integrator_steps", 100000, "", "Integrator step limit per reporting interval"};
  Property<double> maxStepSize{this, "maximum_integrator_step_size", 1.0, "s", "Largest step"};
  Property<double> minStepSize{this, "minimum_integrator_step_size", 1e-8, "s", "Smallest step"};
  Property<double> accuracy{this, "integrator_error_tolerance", 1e-5, "", "Integrator accuracy"};
  EnumProperty<simulation::IntegratorKind> integrator{this, "integrator", simulation::IntegratorKind::RungeKuttaMerson, integratorChoices(),
                                                      "Integration method (kneesim --integrator overrides)"};
  Property<double> reportingInterval{this, "reporting_interval", 0.01, "s", "Time between output rows"};
  Property<std::string> externalLoadsFile{this, "external_loads_file", "", "", "ExternalLoads XML, relative to the setup file"};
  Property<std::string> controlsFile{this, "controls_file", "", "", "Controls (.sto) for the actuators"};
  ObjectProperty<ControllerSet> controllerSet{this, "controllerset", "Controllers (ControlSetController)"};
  Property<std::string> statesFile{this, "states_file", "", "", "Initial coordinates, speeds and muscle states at initial_time (.sto)"};
  Property<bool> useSpecifiedDt{this, "use_specified_dt", false, "", "Not used (OpenSim option)"};
  Property<int> visualizationInterval{this, "visualization_interval", 1, "", "Write visual frames (e.g. contact VTP) every n-th report; 0: none"};
  IgnoredProperty analysisSet{this, "AnalysisSet", "KneeSim always writes states and force outputs"};

  void validate(DiagnosticList& out) const override;
  void run(Registry& registry, PluginLoader& plugins, const ToolOptions& options) override;
  // run(), with what it did.
  ForwardRunResult simulate(Registry& registry, PluginLoader& plugins, const ToolOptions& options);

 private:
  // Force set files, external loads and controls.
  void addToModel(Model& model, const Registry& registry, const ToolOptions& options) const override;
};

using ForwardRunOptions = ToolOptions;

// Reads the setup, loads plugins, model, loads and controls, simulates and writes the results.
// Throws InputError for bad input; on an integrator failure the rows so far are written and
// the thrown error says when and why, and where the results are.
ForwardRunResult runForwardTool(const std::string& setupFile, Registry& registry, PluginLoader& plugins,
                                const ForwardRunOptions& options = {});
// The same for a ForwardTool already read.
ForwardRunResult runForward(ForwardTool& tool, Registry& registry, PluginLoader& plugins, const ToolOptions& options);

// Column labels as OpenSim 4 writes states: time, /jointset/JOINT/COORD/value and /speed, then the
// auxiliary (muscle) states, /forceset/MUSCLE/activation and /fiber_length (the forward and CMC tools).
std::vector<std::string> stateLabels(const Model& model, const std::vector<AuxiliaryState>& auxiliary);

void registerToolTypes(Registry& registry);

}  // namespace kneesim
