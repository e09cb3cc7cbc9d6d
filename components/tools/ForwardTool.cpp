#include "tools/ForwardTool.h"

#include "tools/CartilageFromBoneTool.h"

#include "framework/XmlComponentReader.h"
#include "io/StorageReader.h"
#include "io/StorageStreamWriter.h"
#include "io/FileErrors.h"
#include "io/TextStreamWriter.h"
#include "model/Model.h"
#include "simulation/StepIntegrator.h"
#include "tools/CMCTool.h"
#include "tools/CartilageFromBoneTool.h"
#include "tools/ForceOutputs.h"
#include "tools/InverseDynamicsTool.h"
#include "tools/InverseKinematicsTool.h"
#include "tools/MassDiagnosis.h"
#include "tools/ModelLoading.h"
#include "tools/PrescribedControls.h"
#include "tools/TibiofemoralForceReplay.h"

#include <chrono>
#include <cmath>
#include <iostream>
#include <sstream>

namespace kneesim {

const Choices<simulation::IntegratorKind>& integratorChoices() {
  using simulation::IntegratorKind;
  static const Choices<IntegratorKind> choices{
      {{IntegratorKind::RungeKuttaMerson, toString(IntegratorKind::RungeKuttaMerson), {}},
       {IntegratorKind::CPodes, toString(IntegratorKind::CPodes), {}},
       {IntegratorKind::CVODE, toString(IntegratorKind::CVODE), {}}},
      [](const std::string& name) {
        return simulation::isOpenSimOnlyIntegrator(name) ? std::string("is an OpenSim integrator that KneeSim does not provide") : std::string();
      }};
  return choices;
}

namespace {
// More rows than any study writes (1e8 rows of a 50-coordinate model are ~80 GB of text); above it the
// count is a typo (final_time 1e300) and would overflow the step counting.
constexpr double kMaxReportedRows = 1e8;
// An explicit integrator still below this mean step after ToolOptions::stiffHintAfterSeconds of wall time is
// fighting stiffness (contact and ligaments give steps of 1e-7..1e-6 s with RK-Merson, against 1e-4..1e-3 s
// with CVODE).
constexpr double kStiffHintMeanStep = 1e-5;
}  // namespace

void ForwardTool::run(Registry& registry, PluginLoader& plugins, const ToolOptions& options) {
  (void)simulate(registry, plugins, options);
}

void ForwardTool::validate(DiagnosticList& out) const {
  if (finalTime.isSet() && finalTime() <= initialTime())
    out.error(finalTime.location(), describe() + ": final_time " + finalTime.text() + " s is not after initial_time " + initialTime.text() + " s",
              "set final_time > initial_time");
  if (accuracy() <= 0 || accuracy() >= 1)
    out.error(accuracy.location(), describe() + ": integrator_error_tolerance must be in (0, 1)", "1e-5 is a good start");
  if (!std::isfinite(initialTime()) || !std::isfinite(finalTime()))
    out.error(locationOf(finalTime), describe() + ": initial_time and final_time must be finite",
              "give times in seconds, e.g. 0 and 1");
  if (!(reportingInterval() > 0) || !std::isfinite(reportingInterval()))
    out.error(reportingInterval.location(), describe() + ": reporting_interval must be > 0 s", "e.g. 0.01");
  else if (std::isfinite(initialTime()) && std::isfinite(finalTime()) &&
           (finalTime() - initialTime()) / reportingInterval() > kMaxReportedRows)
    out.error(locationOf(finalTime),
              describe() + ": " + initialTime.text() + " to " + finalTime.text() + " s every " + reportingInterval.text() +
                  " s would write more than " + std::to_string(static_cast<long long>(kMaxReportedRows)) + " rows",
              "shorten the time range or lengthen reporting_interval");
  if (minStepSize() <= 0 || maxStepSize() < minStepSize())
    out.error(locationOf(minStepSize),
              describe() + ": need 0 < minimum_integrator_step_size <= maximum_integrator_step_size", "e.g. 1e-8 and 1");
  if (analysisSet.isSet())
    out.warning(analysisSet.location(), "<AnalysisSet> is not run: KneeSim writes states and all force outputs itself");
}

std::vector<std::string> stateLabels(const Model& model, const std::vector<AuxiliaryState>& auxiliary) {
  std::vector<std::string> labels{"time"};
  for (Coordinate* c : model.coordinates()) labels.push_back(c->path() + "/value");
  for (Coordinate* c : model.coordinates()) labels.push_back(c->path() + "/speed");
  for (const AuxiliaryState& a : auxiliary) labels.push_back(a.label);
  return labels;
}

namespace {

void setInitialStateFromFile(const Model& model, SimTK::State& s, const std::string& file, double t0,
                             const std::function<void(const std::string&)>& say) {
  const io::StorageTable table = io::readStorage(file);
  for (const auto& w : table.warnings) say("warning: " + w);
  const auto time = table.time();
  if (time.empty()) throw InputError(file + ": the states file has no data rows; give at least the row at initial_time");
  std::size_t row = 0;
  while (row + 1 < time.size() && time[row + 1] <= t0) ++row;
  int matched = 0;
  for (Coordinate* c : model.coordinates()) {
    for (const std::string& label : {c->path() + "/value", c->name()}) {
      if (int col = table.columnIndex(label); col >= 0) {
        ++matched;
        double v = table.rows[row][col];
        if (table.inDegrees && c->motionType() != Coordinate::MotionType::Translational) v *= SimTK::Pi / 180;
        model.setCoordinateValue(s, *c, v);
        break;
      }
    }
    for (const std::string& label : {c->path() + "/speed", c->name() + "_u"})
      if (int col = table.columnIndex(label); col >= 0) {
        model.setCoordinateSpeed(s, *c, table.rows[row][col]);
        break;
      }
  }
  // Auxiliary states: OpenSim 4 labels, or OpenSim 3's NAME.STATE (e.g. soleus_r.activation).
  for (const AuxiliaryState& a : model.auxiliaryStates()) {
    const std::string name = a.label.substr(a.label.find_last_of('/') + 1);
    for (const std::string& label : {a.label, a.component->name() + "." + name})
      if (int col = table.columnIndex(label); col >= 0) {
        a.setValue(s, table.rows[row][col]);
        break;
      }
  }
  if (matched == 0 && !model.coordinates().empty())
    throw InputError(file + ": no column of the states file names a coordinate of the model (e.g. " +
                     model.coordinates().front()->path() + "/value or " + model.coordinates().front()->name() +
                     "); the file may belong to another model");
}

}  // namespace

ForwardRunResult runForwardTool(const std::string& setupFile, Registry& registry, PluginLoader& plugins,
                                const ForwardRunOptions& options) {
  XmlComponentReader setupReader(registry);
  ReadResult setupRead = setupReader.readFile(setupFile, "ForwardTool");
  if (setupRead.diagnostics.hasErrors()) throw InputError("setup file " + setupFile + " has errors:", setupRead.diagnostics);
  for (const auto& d : setupRead.diagnostics.all())
    if (d.severity == Severity::Warning) options.say(d.format());
  return static_cast<ForwardTool&>(*setupRead.root).simulate(registry, plugins, options);
}

ForwardRunResult runForward(ForwardTool& tool, Registry& registry, PluginLoader& plugins, const ForwardRunOptions& options) {
  return tool.simulate(registry, plugins, options);
}

void ForwardTool::addToModel(Model& model, const Registry& registry, const ToolOptions& options) const {
  addForceSetFiles(model, forceSetFiles(), replaceForceSet(), registry, [&](const std::string& f) { return resolve(f); });
  if (!externalLoadsFile().empty()) addExternalLoads(model, resolve(externalLoadsFile()), registry);

  std::string controls = resolve(controlsFile());
  if (controllerSet)
    for (auto& c : controllerSet.get()->objects)
      if (auto* csc = dynamic_cast<ControlSetController*>(c.get()); csc && !csc->isDisabled() && !csc->controlsFile().empty())
        controls = resolve(csc->controlsFile());
  if (controls.empty()) return;
  auto controlSource = std::make_shared<PrescribedControls>(controls, model.actuators());
  if (!controlSource->actuatorsWithoutControls().empty())
    options.say("note: " + std::to_string(controlSource->actuatorsWithoutControls().size()) + " actuator(s) have no column in " +
                controls + " and get zero control (first: " + controlSource->actuatorsWithoutControls().front() + ")");
  for (const auto& w : controlSource->warnings()) options.say("warning: " + w);
  if (!controlSource->unusedColumns().empty()) {
    std::string names;
    for (const auto& c : controlSource->unusedColumns()) names += (names.empty() ? "" : ", ") + c;
    options.say("warning: " + controls + ": " + std::to_string(controlSource->unusedColumns().size()) +
                " column(s) name no actuator and are not used: " + names);
  }
  model.setControlSource(controlSource);
}

ForwardRunResult ForwardTool::simulate(Registry& registry, PluginLoader& plugins, const ToolOptions& options) {
  const auto wallStart = std::chrono::steady_clock::now();
  auto say = [&](const std::string& msg) { options.say(msg); };
  const std::string setupFile = location().file;

  // 1-2. Plugins, the model, and the forces, loads and controls the setup adds (ModelTool's prelude).
  const std::unique_ptr<Model> built = loadAndBuildModel(registry, plugins, options);
  Model& model = *built;
  const std::vector<AuxiliaryState> auxiliary = model.auxiliaryStates();

  // 3. Initial state (defaults, the states file, then muscle equilibrium) and integrator.
  SimTK::State s0 = model.initialState();
  s0.setTime(initialTime());
  if (!statesFile().empty()) setInitialStateFromFile(model, s0, resolve(statesFile()), initialTime(), say);
  if (solveForEquilibrium()) {
    if (auxiliary.empty()) {
      say("solve_for_equilibrium_for_auxiliary_states: " + model.name() +
          " has no auxiliary (muscle) states to equilibrate; starting from the initial state as it is");
    } else {
      model.equilibrateAuxiliaryStates(s0);
      say("solve_for_equilibrium_for_auxiliary_states: " + std::to_string(auxiliary.size()) +
          " auxiliary (muscle) states equilibrated at t = " + std::to_string(initialTime()) + " s");
    }
  }
  simulation::IntegratorSettings settings;
  settings.accuracy = accuracy();
  settings.minStep = minStepSize();
  settings.maxStep = maxStepSize();
  settings.maxSteps = maxSteps();
  const simulation::IntegratorKind integratorKind = options.integrator.value_or(this->integrator());
  auto integrator = simulation::makeIntegrator(integratorKind, model.system(), settings);

  // 4. Outputs, written row by row.
  const std::string base = outputBase(options, "forward");
  ForwardRunResult result{base + "_states.sto", base + "_forces.sto", base + "_log.txt"};
  io::StreamWriterOptions writerOptions;
  writerOptions.precision = outputPrecision();
  writerOptions.name = "states";
  io::StorageStreamWriter states(result.statesFile, stateLabels(model, auxiliary), writerOptions);
  const ForceOutputs forceOutputs(model);
  std::vector<std::string> forceLabels{"time"};
  forceLabels.insert(forceLabels.end(), forceOutputs.labels().begin(), forceOutputs.labels().end());
  writerOptions.name = "forces";
  io::StorageStreamWriter forces(result.forcesFile, forceLabels, writerOptions);
  io::TextStreamWriter log(result.logFile);  // each piece reaches the file at once, whole: a killed run keeps its log
  {
    std::ostringstream head;
    head << "KneeSim forward simulation\nsetup: " << setupFile << "\nmodel: " << model.location().file << "\nintegrator: "
         << integrator->name() << ", accuracy " << settings.accuracy << "\n";
    log.write(head.str());
  }

  const auto coords = model.coordinates();
  std::vector<double> stateRow(2 * coords.size() + auxiliary.size()), forceRow;
  auto record = [&](const SimTK::State& s) {
    for (std::size_t i = 0; i < coords.size(); ++i) {
      stateRow[i] = model.coordinateValue(s, *coords[i]);
      stateRow[coords.size() + i] = model.coordinateSpeed(s, *coords[i]);
    }
    for (std::size_t i = 0; i < auxiliary.size(); ++i) stateRow[2 * coords.size() + i] = auxiliary[i].value(s);
    states.appendRow(s.getTime(), stateRow);
    forceOutputs.compute(s, forceRow);
    forces.appendRow(s.getTime(), forceRow);
    if (visualizationInterval() > 0 && result.reportedRows % visualizationInterval() == 0)
      for (const Force* f : forceOutputs.forces()) f->writeFrame(s, base);
    ++result.reportedRows;
  };

  // 5. The simulation: report, advance, repeat. Progress every second of wall time.
  const double t0 = initialTime(), tf = finalTime(), dt = reportingInterval();
  const long intervals = std::max<long>(1, static_cast<long>(std::ceil((tf - t0) / dt - 1e-9)));
  auto lastProgress = std::chrono::steady_clock::now();
  bool stiffnessHinted = false;
  {
    std::ostringstream line;  // default stream precision: "0.3", not the property's round-trip "0.29999999999999999"
    line << "simulating " << model.name() << " from t = " << t0 << " to " << tf << " s with " << integrator->name();
    say(line.str());
  }
  try {
    integrator->initialize(s0);
    record(integrator->getState());
    for (long k = 1; k <= intervals; ++k) {
      const double t = (k == intervals) ? tf : t0 + k * dt;
      integrator->stepTo(t);
      record(integrator->getState());
      const auto now = std::chrono::steady_clock::now();
      if (!stiffnessHinted && integratorKind == simulation::IntegratorKind::RungeKuttaMerson &&
          std::chrono::duration<double>(now - wallStart).count() >= options.stiffHintAfterSeconds && integrator->stepsTaken() > 0 &&
          (t - t0) / integrator->stepsTaken() < kStiffHintMeanStep) {
        stiffnessHinted = true;
        std::ostringstream hint;
        hint << "note: RungeKuttaMerson is taking tiny steps (mean " << (t - t0) / integrator->stepsTaken()
             << " s): the model is stiff; CVODE or CPodes (<integrator>CVODE</integrator> or --integrator CVODE) is usually far faster";
        say(hint.str());
        log.write(hint.str() + "\n");
      }
      if (now - lastProgress > std::chrono::seconds(1)) {
        lastProgress = now;
        std::ostringstream p;
        p << "  t = " << t << " s of " << tf << " (" << static_cast<int>(100 * (t - t0) / (tf - t0)) << "%), "
          << integrator->stepsTaken() << " steps, " << std::chrono::duration<double>(now - wallStart).count() << " s elapsed";
        say(p.str());
        states.flush();
        forces.flush();
      }
    }
  } catch (const simulation::IntegrationFailure& failure) {
    states.close();
    forces.close();
    // The failure's time is the last one reached; the integrator has no state when initialize() failed.
    result.reachedTime = failure.time;
    std::string message = failure.what();
    if (result.reportedRows == 0)
      if (const std::string masses = describeMassProblems(model); !masses.empty()) message += "\nlikely cause:\n" + masses;
    try {
      log.write("FAILED: " + message + "\nrows written: " + std::to_string(result.reportedRows) + "\n");
    } catch (const io::FileAccessError& e) {
      message += "\n(and the log could not be written: " + std::string(e.what()) + ")";
    }
    throw InputError(message + "\nresults up to t = " + std::to_string(result.reachedTime) + " s (" + std::to_string(result.reportedRows) +
                     " rows) are in " + result.statesFile + " and " + result.forcesFile + "; the log is " + result.logFile);
  }
  states.close();
  forces.close();
  result.reachedTime = integrator->getState().getTime();
  result.steps = integrator->stepsTaken();
  result.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  {
    std::ostringstream tail;
    tail << "steps: " << result.steps << "\nright-hand-side evaluations: " << integrator->rhsEvaluations()
         << "\nrows: " << result.reportedRows << "\nwall time: " << result.wallSeconds << " s\n";
    log.write(tail.str());
  }
  log.close();
  say("done: " + std::to_string(result.steps) + " steps, " + std::to_string(result.reportedRows) + " rows in " + result.statesFile);
  return result;
}

void registerToolTypes(Registry& registry) {
  registry.add<ForwardTool>("Forward simulation setup (OpenSim ForwardTool)");
  registry.add<ControlSetController>("Controls from a .sto file");
  registry.add<InverseDynamicsTool>("Inverse dynamics setup (OpenSim InverseDynamicsTool)");
  registerInverseKinematicsTypes(registry);
  registerCMCTypes(registry);
  registerCartilageFromBoneTypes(registry);
  registerTibiofemoralForcesTypes(registry);
}

}  // namespace kneesim
