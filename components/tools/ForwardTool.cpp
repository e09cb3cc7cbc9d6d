#include "tools/ForwardTool.h"

#include "framework/PluginLoader.h"
#include "framework/XmlComponentReader.h"
#include "io/StorageReader.h"
#include "io/StorageStreamWriter.h"
#include "model/Model.h"
#include "simulation/StepIntegrator.h"
#include "tools/ForceOutputs.h"
#include "tools/ModelLoading.h"
#include "tools/PrescribedControls.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace kneesim {

namespace fs = std::filesystem;

void ForwardTool::run(Registry& registry, PluginLoader& plugins, const ToolOptions& options) {
  (void)runForward(*this, registry, plugins, options);
}

void ForwardTool::validate(DiagnosticList& out) const {
  if (finalTime.isSet() && finalTime() <= initialTime())
    out.error(finalTime.location(), describe() + ": final_time " + finalTime.text() + " s is not after initial_time " + initialTime.text() + " s",
              "set final_time > initial_time");
  if (accuracy() <= 0 || accuracy() >= 1)
    out.error(accuracy.location(), describe() + ": integrator_error_tolerance must be in (0, 1)", "1e-5 is a good start");
  if (reportingInterval() <= 0)
    out.error(reportingInterval.location(), describe() + ": reporting_interval must be > 0 s", "e.g. 0.01");
  if (minStepSize() <= 0 || maxStepSize() < minStepSize())
    out.error(minStepSize.location().known() ? minStepSize.location() : location(),
              describe() + ": need 0 < minimum_integrator_step_size <= maximum_integrator_step_size", "e.g. 1e-8 and 1");
  try {
    (void)simulation::parseIntegratorKind(integrator());
  } catch (const std::exception& e) {
    out.error(integrator.location().known() ? integrator.location() : location(), describe() + ": " + e.what());
  }
  if (analysisSet.isSet())
    out.warning(analysisSet.location(), "<AnalysisSet> is not run: KneeSim writes states and all force outputs itself");
}

namespace {

// Column labels as OpenSim 4 writes states: /jointset/JOINT/COORD/value and /speed.
std::vector<std::string> stateLabels(const Model& model) {
  std::vector<std::string> labels{"time"};
  for (Coordinate* c : model.coordinates()) labels.push_back(c->path() + "/value");
  for (Coordinate* c : model.coordinates()) labels.push_back(c->path() + "/speed");
  return labels;
}

void setInitialStateFromFile(const Model& model, SimTK::State& s, const std::string& file, double t0) {
  const io::StorageTable table = io::readStorage(file);
  const auto time = table.time();
  std::size_t row = 0;
  while (row + 1 < time.size() && time[row + 1] <= t0) ++row;
  for (Coordinate* c : model.coordinates()) {
    for (const std::string& label : {c->path() + "/value", c->name()}) {
      if (int col = table.columnIndex(label); col >= 0) {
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
}

}  // namespace

ForwardRunResult runForwardTool(const std::string& setupFile, Registry& registry, PluginLoader& plugins,
                                const ForwardRunOptions& options) {
  XmlComponentReader setupReader(registry);
  ReadResult setupRead = setupReader.readFile(setupFile, "ForwardTool");
  if (setupRead.diagnostics.hasErrors()) throw InputError("setup file " + setupFile + " has errors:", setupRead.diagnostics);
  for (const auto& d : setupRead.diagnostics.all())
    if (d.severity == Severity::Warning) options.say(d.format());
  return runForward(dynamic_cast<ForwardTool&>(*setupRead.root), registry, plugins, options);
}

ForwardRunResult runForward(ForwardTool& tool, Registry& registry, PluginLoader& plugins, const ForwardRunOptions& options) {
  const auto wallStart = std::chrono::steady_clock::now();
  auto say = [&](const std::string& msg) { options.say(msg); };
  const std::string setupFile = tool.location().file;
  for (const auto& p : tool.plugins()) plugins.load(tool.resolve(p));

  // 2. The model, with the forces, loads and controls the setup adds.
  ModelLoadOptions loadOptions;
  loadOptions.skipTypes.insert(tool.skipTypes().begin(), tool.skipTypes().end());
  loadOptions.skipTypes.insert(options.extraSkipTypes.begin(), options.extraSkipTypes.end());
  LoadedModel loaded = loadModel(tool.resolve(tool.modelFile()), registry, loadOptions);
  Model& model = *loaded.model;
  for (const auto& d : loaded.diagnostics.all())
    if (d.severity == Severity::Warning) say(d.format());
  if (!loaded.skipped.empty()) say(describeSkipped(loaded.skipped));

  addForceSetFiles(model, tool.forceSetFiles(), tool.replaceForceSet(), registry, [&](const std::string& f) { return tool.resolve(f); });
  if (!tool.externalLoadsFile().empty()) addExternalLoads(model, tool.resolve(tool.externalLoadsFile()), registry);

  std::string controls = tool.resolve(tool.controlsFile());
  if (tool.controllerSet)
    for (auto& c : tool.controllerSet.get()->objects)
      if (auto* csc = dynamic_cast<ControlSetController*>(c.get()); csc && !csc->isDisabled() && !csc->controlsFile().empty())
        controls = tool.resolve(csc->controlsFile());
  std::shared_ptr<PrescribedControls> controlSource;
  if (!controls.empty()) {
    controlSource = std::make_shared<PrescribedControls>(controls, model.actuators());
    if (!controlSource->actuatorsWithoutControls().empty())
      say("note: " + std::to_string(controlSource->actuatorsWithoutControls().size()) + " actuator(s) have no column in " +
          controls + " and get zero control (first: " + controlSource->actuatorsWithoutControls().front() + ")");
    model.setControlSource(controlSource);
  }
  model.build(options.build);

  // 3. Initial state and integrator.
  SimTK::State s0 = model.initialState();
  s0.setTime(tool.initialTime());
  if (!tool.statesFile().empty()) setInitialStateFromFile(model, s0, tool.resolve(tool.statesFile()), tool.initialTime());
  const std::string integratorName = options.integratorOverride.empty() ? tool.integrator() : options.integratorOverride;
  simulation::IntegratorSettings settings;
  settings.accuracy = tool.accuracy();
  settings.minStep = tool.minStepSize();
  settings.maxStep = tool.maxStepSize();
  settings.maxSteps = tool.maxSteps();
  auto integrator = simulation::makeIntegrator(simulation::parseIntegratorKind(integratorName), model.system(), settings);

  // 4. Outputs, written row by row.
  const std::string outDir = options.resultsDirectoryOverride.empty() ? tool.resolve(tool.resultsDirectory())
                                                                      : options.resultsDirectoryOverride;
  fs::create_directories(outDir);
  const std::string base = (fs::path(outDir) / (tool.name().empty() ? "forward" : tool.name())).string();
  ForwardRunResult result{base + "_states.sto", base + "_forces.sto", base + "_log.txt"};
  io::StreamWriterOptions writerOptions;
  writerOptions.precision = tool.outputPrecision();
  writerOptions.name = "states";
  io::StorageStreamWriter states(result.statesFile, stateLabels(model), writerOptions);
  const ForceOutputs forceOutputs(model);
  std::vector<std::string> forceLabels{"time"};
  forceLabels.insert(forceLabels.end(), forceOutputs.labels().begin(), forceOutputs.labels().end());
  writerOptions.name = "forces";
  io::StorageStreamWriter forces(result.forcesFile, forceLabels, writerOptions);
  std::ofstream log(result.logFile);
  log << "KneeSim forward simulation\nsetup: " << setupFile << "\nmodel: " << model.location().file << "\nintegrator: "
      << integrator->name() << ", accuracy " << settings.accuracy << "\n";

  const auto coords = model.coordinates();
  std::vector<double> stateRow(2 * coords.size()), forceRow;
  auto record = [&](const SimTK::State& s) {
    for (std::size_t i = 0; i < coords.size(); ++i) {
      stateRow[i] = model.coordinateValue(s, *coords[i]);
      stateRow[coords.size() + i] = model.coordinateSpeed(s, *coords[i]);
    }
    states.appendRow(s.getTime(), stateRow);
    forceOutputs.compute(s, forceRow);
    forces.appendRow(s.getTime(), forceRow);
    if (tool.visualizationInterval() > 0 && result.reportedRows % tool.visualizationInterval() == 0)
      for (const Force* f : forceOutputs.forces()) f->writeFrame(s, base);
    ++result.reportedRows;
  };

  // 5. The simulation: report, advance, repeat. Progress every second of wall time.
  const double t0 = tool.initialTime(), tf = tool.finalTime(), dt = tool.reportingInterval();
  const long intervals = std::max<long>(1, static_cast<long>(std::ceil((tf - t0) / dt - 1e-9)));
  auto lastProgress = std::chrono::steady_clock::now();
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
    result.reachedTime = integrator->getState().getTime();
    log << "FAILED: " << failure.what() << "\nrows written: " << result.reportedRows << "\n";
    throw InputError(std::string(failure.what()) + "\nresults up to t = " + std::to_string(result.reachedTime) + " s are in " +
                     result.statesFile + " and " + result.forcesFile);
  }
  states.close();
  forces.close();
  result.reachedTime = integrator->getState().getTime();
  result.steps = integrator->stepsTaken();
  result.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  log << "steps: " << result.steps << "\nright-hand-side evaluations: " << integrator->rhsEvaluations()
      << "\nrows: " << result.reportedRows << "\nwall time: " << result.wallSeconds << " s\n";
  say("done: " + std::to_string(result.steps) + " steps, " + std::to_string(result.reportedRows) + " rows in " + result.statesFile);
  return result;
}

void registerToolTypes(Registry& registry) {
  registry.add<ForwardTool>("Forward simulation setup (OpenSim ForwardTool)");
  registry.add<ControlSetController>("Controls from a .sto file");
}

}  // namespace kneesim
