#include "tools/CMCTool.h"

#include "framework/Registry.h"
#include "framework/XmlComponentReader.h"
#include "io/FileErrors.h"
#include "io/StorageReader.h"
#include "io/StorageStreamWriter.h"
#include "io/TextStreamWriter.h"
#include "model/ModelBuildContext.h"
#include "simulation/CvodeStepIntegrator.h"
#include "simulation/StepIntegrator.h"
#include "tools/CMCActuatorSelection.h"
#include "tools/CMCCoordinateRoles.h"
#include "tools/CMCControlBounds.h"
#include "tools/CMCInitialSettle.h"
#include "tools/CMCOutputs.h"
#include "tools/CMCPrescribedCoordinates.h"
#include "tools/CMCTaskSet.h"
#include "tools/CoordinateTrajectory.h"
#include "tools/KneeCMCController.h"
#include "tools/ModelLoading.h"

#include <chrono>
#include <cmath>
#include <regex>
#include <sstream>

namespace kneesim {

void CMCTool::validate(DiagnosticList& out) const {
  if (finalTime.isSet() && !(finalTime() > initialTime()))
    out.error(finalTime.location(), describe() + ": final_time " + finalTime.text() + " s is not after initial_time " + initialTime.text() + " s",
              "set final_time > initial_time");
  if (!(window() > 0) || !std::isfinite(window()))
    out.error(locationOf(window), describe() + ": cmc_time_window must be > 0 s, got " + window.text(),
              "OpenSim recommends 0.01 s for CMC");
  if (accuracy() <= 0 || accuracy() >= 1)
    out.error(accuracy.location(), describe() + ": integrator_error_tolerance must be in (0, 1)", "1e-5 is a good start");
  if (minStepSize() <= 0 || maxStepSize() < minStepSize())
    out.error(locationOf(minStepSize),
              describe() + ": need 0 < minimum_integrator_step_size <= maximum_integrator_step_size", "e.g. 1e-8 and 1");
  if (maxIterations() < 1) out.error(maxIterations.location(), describe() + ": optimizer_max_iterations must be >= 1", "e.g. 1000");
  if (pressureFrameInterval() < 0)
    out.error(pressureFrameInterval.location(), describe() + ": pressure_frame_interval must be >= 0 windows, got " + pressureFrameInterval.text(),
              "0 writes no pressure map, n one every n-th window (default 5)");
  if (!traceCoordinates().empty()) {
    try {
      (void)std::regex(traceCoordinates());
    } catch (const std::regex_error& e) {
      out.error(traceCoordinates.location(), describe() + ": trace_coordinates '" + traceCoordinates() + "' is not a regular expression (" + e.what() + ")",
                "give an ECMAScript regex of coordinate names, e.g. knee_.*_r|pf_.*_r, or leave it empty (off)");
    }
  }
}

namespace {

// Passes of the initial-state computation (OpenSim's CMC::computeInitialStates does one; the second
// starts from muscle states already near equilibrium, where the first window's optimisation is feasible).
constexpr int kInitialPasses = 2;
// The initial-state window (OpenSim's CMC::computeInitialStates: 0.030 s).
constexpr double kInitialWindow = 0.03;

// The tracked coordinates of a task file, checked against the model.
std::vector<KneeCMCController::Task> readTasks(const std::string& file, const Registry& registry, const Model& model) {
  XmlComponentReader reader(registry);
  ReadResult read = reader.readFile(file, "CMC_TaskSet");
  if (read.diagnostics.hasErrors()) throw InputError("task set file " + file + " has errors:", read.diagnostics);
  const auto coords = model.coordinates();
  std::vector<KneeCMCController::Task> tasks;
  for (const auto& task : static_cast<const CMC_TaskSet&>(*read.root).objects) {
    if (!task->tracked()) continue;
    const Coordinate* c = model.findCoordinate(task->coordinateName());
    if (!c)
      throw InputError(task->location().str() + ": " + task->describe() + " tracks coordinate '" + task->coordinateName() + "', which the model " +
                       model.name() + " lacks; name a coordinate of the model in <coordinate>");
    const std::size_t index = static_cast<std::size_t>(std::find(coords.begin(), coords.end(), c) - coords.begin());
    tasks.push_back({index, task->kp().front(), task->kv().front(), task->ka().front(), c->name(), task->weight().front()});
  }
  return tasks;
}

// The desired kinematics file as a table, with an error naming the setup's element.
io::StorageTable readDesiredKinematics(const CMCTool& tool, const std::string& path) {
  try {
    return io::readStorage(path);
  } catch (const io::FileAccessError& e) {
    throw InputError(tool.desiredKinematicsFile.location().str() + ": desired_kinematics_file: " + e.what() +
                     "\n(the coordinates to track over time: the output of inverse kinematics, RRA or a forward run; "
                     "a relative path is relative to the setup file)");
  }
}

// The coordinates' roles from the setup's three lists and the tasks (tools/CMCCoordinateRoles.h).
CMCCoordinateRoles coordinateRoles(const CMCTool& tool, const Model& model, const std::vector<KneeCMCController::Task>& tasks) {
  auto list = [&](const Property<std::vector<std::string>>& p) {
    return CMCCoordinateList{p(), tool.locationOf(p), p.name()};
  };
  std::vector<std::size_t> tracked;
  for (const KneeCMCController::Task& task : tasks) tracked.push_back(task.coordinate);
  return resolveCoordinateRoles(model, tracked, list(tool.prescribedCoordinates), list(tool.freeCoordinates), list(tool.zeroAccelerationCoordinates));
}


// The window integrations' counters for the log's last line (the integrator resets its own at every initialize(),
// i.e. every window): the cost of a cycle's integration in steps, for bench/README.md's DM figures.
struct IntegrationCounts {
  long steps = 0, rhs = 0;
  bool cvode = false;
  simulation::CvodeStatistics cv;  // summed over the windows
  void add(const simulation::StepIntegrator& integrator) {
    steps += integrator.stepsTaken();
    rhs += integrator.rhsEvaluations();
    if (const auto* c = dynamic_cast<const simulation::CvodeStepIntegrator*>(&integrator)) {
      const simulation::CvodeStatistics w = c->statistics();
      cvode = true;
      cv.rhsWithNewPositions += w.rhsWithNewPositions;
      cv.jacobiansReused += w.jacobiansReused;
      cv.addSolverCounters(w);
    }
  }
  std::string str(const std::string& name) const {
    std::ostringstream o;
    o << "integrator: " << name << ", " << steps << " steps, " << rhs << " right-hand sides";
    if (cvode)
      o << " (" << cv.rhsWithNewPositions << " with new positions), " << cv.jacobianEvaluations << " Jacobians (" << cv.rhsForJacobians
        << " right-hand sides, " << cv.jacobiansReused << " kept across windows), " << cv.newtonIterations << " Newton iterations, "
        << cv.newtonFailures << " Newton failures, " << cv.errorTestFailures << " error-test failures";
    return o.str();
  }
};
}  // namespace

void CMCTool::addToModel(Model& model, const Registry& registry, const ToolOptions&) const {
  addForceSetFiles(model, forceSetFiles(), replaceForceSet(), registry, [&](const std::string& f) { return resolve(f); });
  if (!externalLoadsFile().empty()) addExternalLoads(model, resolve(externalLoadsFile()), registry);
  // Prescribed coordinates follow the desired kinematics (tools/CMCPrescribedCoordinates.h): their functions are set
  // before the model is built. The joints assign their coordinates' motion types now (build does it again), so that
  // the desired kinematics convert the rotations given in degrees; the roles are checked here first.
  if (prescribedCoordinates().empty()) return;
  for (const Joint* joint : model.joints()) joint->assignMotionTypes();
  const CMCCoordinateRoles roles = coordinateRoles(*this, model, readTasks(resolve(taskSetFile()), registry, model));
  const io::StorageTable table = readDesiredKinematics(*this, resolve(desiredKinematicsFile()));
  auto desired = std::make_shared<const CoordinateTrajectory>(table, model, lowpassCutoff(), [](const std::string&) {});  // notes: said by simulate
  prescribeDesiredKinematics(model, desired, roles.prescribed);
}

void CMCTool::run(Registry& registry, PluginLoader& plugins, const ToolOptions& options) { (void)simulate(registry, plugins, options); }


CMCRunResult CMCTool::simulate(Registry& registry, PluginLoader& plugins, const ToolOptions& options) {
  const auto wallStart = std::chrono::steady_clock::now();
  auto say = [&](const std::string& msg) { options.say(msg); };

  // 1. Model, desired kinematics, tasks, control bounds; every input is checked before any output exists.
  const std::unique_ptr<Model> built = loadAndBuildModel(registry, plugins, options);
  Model& model = *built;
  const auto coords = model.coordinates();
  const std::vector<AuxiliaryState> auxiliary = model.auxiliaryStates();
  const double t0 = initialTime(), tf = finalTime(), T = window();
  const std::string kinematicsPath = resolve(desiredKinematicsFile());
  const io::StorageTable table = readDesiredKinematics(*this, kinematicsPath);
  for (const auto& w : table.warnings) say("warning: " + w);
  const CoordinateTrajectory desired(table, model, lowpassCutoff(), say);
  const auto& times = desired.sampleTimes();
  if (times.empty() || times.front() > t0 + 1e-12 || times.back() < std::min(t0 + T, tf) - 1e-12)
    throw InputError(kinematicsPath + ": the desired kinematics cover " + (times.empty() ? std::string("no time") :
                     std::to_string(times.front()) + " to " + std::to_string(times.back()) + " s") +
                     ", not initial_time " + std::to_string(t0) + " s + cmc_time_window " + std::to_string(T) +
                     " s (" + desiredKinematicsFile.location().str() + "); give kinematics over the whole run or move initial_time");
  if (times.back() < tf - 1e-12)
    say("note: the desired kinematics end at " + std::to_string(times.back()) + " s, before final_time; the spline is extrapolated");
  const std::vector<KneeCMCController::Task> tasks = readTasks(resolve(taskSetFile()), registry, model);
  const CMCCoordinateRoles roles = coordinateRoles(*this, model, tasks);
  const auto actuators = model.actuators();

  // Actuators excluded from CMC, and the control bounds over time (tools/CMCControlBounds.h).
  std::vector<std::string> groupFiles{model.location().file};
  for (const std::string& f : forceSetFiles()) groupFiles.push_back(resolve(f));
  const auto groups = readForceSetGroups(groupFiles);
  const std::vector<bool> excluded = excludedActuators(actuatorsToExclude(), actuators, groups, actuatorsToExclude.location());
  const bool hasConstraints = !constraintsFile().empty() && constraintsFile() != "Unassigned";
  const std::string constraintsPath = hasConstraints ? resolve(constraintsFile()) : std::string();
  const std::unique_ptr<ControlSet> constraints = hasConstraints ? readControlSet(constraintsPath, registry) : nullptr;
  auto bounds = std::make_shared<CMCControlBounds>(actuators, constraints.get(), excluded);
  {
    double when = 0;
    std::size_t which = 0;
    if (bounds->firstEmptyBound(t0, tf, T, when, which)) {
      std::vector<double> lo, hi;
      bounds->at(when, lo, hi);
      const ControlLinear* c = bounds->controlOf(which);
      std::ostringstream msg;
      msg << (c ? c->location().str() + ": " + c->describe() : model.location().str() + ": " + actuators[which]->describe()) << ": at t = " << when
          << " s the lower bound " << lo[which] << " of actuator " << actuators[which]->name() << " exceeds its upper bound " << hi[which]
          << " (the control set's bound intersected with the actuator's min_control " << actuators[which]->minControl() << " and max_control "
          << actuators[which]->maxControl() << "); no control can meet both: give min <= max over the whole run";
      throw InputError(msg.str());
    }
  }
  // Where a failed window's limiting bounds come from, for its message: each bounded actuator's element.
  auto boundSources = [&](const std::string& diagnosis) {
    std::string where;
    for (std::size_t i = 0; i < actuators.size(); ++i)
      if (const ControlLinear* c = bounds->controlOf(i); c && diagnosis.find(" " + actuators[i]->name() + " (") != std::string::npos)
        where += (where.empty() ? "" : ", ") + c->name() + " at " + c->location().str();
    return where.empty() ? std::string() : " The bounds named are those of " + where + ".";
  };

  KneeCMCController::Settings settings;
  settings.window = T;
  settings.maxIterations = maxIterations();
  settings.tolerance = convergenceCriterion.isSet() ? convergenceCriterion() : convergenceTolerance();
  settings.integrator = options.integrator.value_or(this->integrator());
  settings.integratorSettings.accuracy = accuracy();
  settings.integratorSettings.minStep = minStepSize();
  settings.integratorSettings.maxStep = std::min(maxStepSize(), T);
  settings.integratorSettings.maxSteps = maxSteps();
  settings.fastTarget = useFastTarget();
  settings.bounds = [bounds](double t, std::vector<double>& lo, std::vector<double>& hi) { bounds->at(t, lo, hi); };
  settings.excluded = excluded;
  for (std::size_t i : roles.zeroAcceleration) settings.zeroAcceleration.push_back(coords[i]->name());
  for (std::size_t i : roles.free) settings.free.push_back(coords[i]->name());
  settings.settleFreeInPlan = settleFreeInPlan();
  settings.planHeldAtEquilibrium = planZeroAccelerationAtEquilibrium();
  settings.trace = traceCoordinates();
  for (std::size_t i : matchCoordinates(model, CMCCoordinateList{predictionFreeCoordinates(), locationOf(predictionFreeCoordinates), predictionFreeCoordinates.name()}))
    settings.predictionFree.push_back(coords[i]->name());
  settings.predictionEndStateWeight = predictionEndStateWeight();
  auto controller = std::make_shared<KneeCMCController>(model, desired, tasks, settings);
  model.setControlSource(controller);

  // The options KneeSim reads but does not act on, once, by name.
  std::string ignored;
  for (const PropertyBase* p : properties())
    if (p->kind() == PropertyKind::Ignored && p->isSet()) ignored += (ignored.empty() ? "" : ", ") + p->name();
  if (optimizerAlgorithm() != "ipopt") ignored += (ignored.empty() ? "" : ", ") + std::string("optimizer_algorithm=") + optimizerAlgorithm() + " (ipopt is used)";

  // 2. Initial state: the desired kinematics at t0, then the muscle states.
  SimTK::State s0 = model.initialState();
  s0.setTime(t0);
  for (std::size_t i = 0; i < coords.size(); ++i) {
    model.setCoordinateValue(s0, *coords[i], desired.value(i, t0));
    model.setCoordinateSpeed(s0, *coords[i], desired.speed(i, t0));
  }
  if (solveForEquilibrium() && !auxiliary.empty()) model.equilibrateAuxiliaryStates(s0);
  // The free coordinates into quasi-static equilibrium at t0, the others held (tools/CMCInitialSettle.h): before each
  // pass below and after the last, with the muscle states each pass reaches (their forces move the knee's equilibrium).
  const std::vector<std::size_t> free = settleFreeCoordinates() ? roles.free : std::vector<std::size_t>{};
  std::string initialLog;
  auto settleFree = [&](SimTK::State& s, const std::string& when) {
    if (free.empty()) return;
    const std::string text = "(" + when + ") " + settleInitialFreeCoordinates(model, s, free).text();
    say("CMC: " + text.substr(0, text.find('\n')));
    initialLog += text;
  };
  simulation::IntegratorSettings integratorSettings;
  integratorSettings.accuracy = accuracy();
  integratorSettings.minStep = minStepSize();
  integratorSettings.maxStep = std::min(maxStepSize(), T);
  integratorSettings.maxSteps = maxSteps();
  auto integrator = simulation::makeIntegrator(options.integrator.value_or(this->integrator()), model.system(), integratorSettings);
  IntegrationCounts integrationCounts;  // the windows' integrations (the log's last line)

  // Initial auxiliary states (CMCTool.h, step 2). With the desired kinematics from t0 - 0.03 s: the pre-roll over
  // [t0 - 0.03, t0], whose muscle states follow the desired kinematics to t0 (starting them in equilibrium at t0
  // instead, the first window's accelerations missed q''_des by up to 4000 rad/s^2 on gait2354's toes and the run
  // never recovered: examples/cmc_gait2354/README.md). Otherwise the first window is computed and
  // integrated, and the muscle states it reaches at t0+T start the run at t0, with q and u from the
  // desired kinematics (a default fibre length out of equilibrium would otherwise jerk the first windows).
  // Before each pass the fibre lengths are put in equilibrium at t0 with the activations they have (OpenSim
  // brings the actuator states to equilibrium with the coordinates held at t0 before and between its passes):
  // the window's force prediction starts from a state it can integrate, and the fibre lengths carried from
  // t0+T do not sit on the path of t0 (the hanging block with two twin muscles: from the default fibre lengths
  // the predicted force at the lowest excitation was 12995 N; without the equilibrium between the passes the
  // second pass started at twice the force needed, no excitation could bring it down within T, and the
  // first window failed). Without auxiliary states the first window is computed once, as the check below.
  // With free coordinates, the settle (above) puts them in equilibrium before every pass and at t0 after the last;
  // its fibre lengths are in equilibrium with the settled pose (the pre-roll's would sit on the unsettled one).
  KneeCMCController::WindowReport firstReport;
  const double tInit = t0 - kInitialWindow;
  if (!auxiliary.empty() && times.front() <= tInit + 1e-12) {
    // The pre-roll (CMCTool.h, step 2): its own controller with a 0.03 s window; the run's controller starts from
    // the controls found (the non-muscle ramps of the first window start there).
    KneeCMCController::Settings initialSettings = settings;
    initialSettings.window = kInitialWindow;
    // Its muscle states are carried to t0 on the desired kinematics (followDesiredKinematics), every coordinate
    // prescribed: its force solve predicts on the same, whatever prediction_free_coordinates says.
    initialSettings.predictionFree.clear();
    // Its plan takes the free coordinates to their equilibrium at t0 (KneeCMCController::Settings::settleFreeInPlan),
    // whatever settle_free_coordinates_in_window_plan says: held at their pose of t0 - 0.03 s while the tracked flexion
    // moves 0.03 s on, the implant opens (DM og1: 2.5 deg of knee flexion, 313 N of tibiofemoral contact at t0 - 0.03 s,
    // 0 N on the plan at t0), the potentials are those of a knee hung on its ligaments, and the optimum drove the
    // hamstrings and gastrocnemii to their bounds (biceps femoris 550 N each head at t0; examples/dm_gait_cmc/README.md).
    if (!settings.free.empty() && settleFreeCoordinates()) initialSettings.settleFreeInPlan = true;
    auto initial = std::make_shared<KneeCMCController>(model, desired, tasks, initialSettings);
    model.setControlSource(initial);
    SimTK::State si = s0;
    si.setTime(tInit);
    for (std::size_t i = 0; i < coords.size(); ++i) {
      model.setCoordinateValue(si, *coords[i], desired.value(i, tInit));
      model.setCoordinateSpeed(si, *coords[i], desired.speed(i, tInit));
    }
    for (int pass = 0; pass < kInitialPasses; ++pass) {
      settleFree(si, "initial states at t0 - " + std::to_string(kInitialWindow) + " s, pass " + std::to_string(pass + 1));
      model.equilibrateAuxiliaryStates(si);
      SimTK::State trial = si;
      model.system().realize(trial, SimTK::Stage::Acceleration);
      firstReport = initial->computeControls(trial);
      initialLog += "initial states, pass " + std::to_string(pass + 1) + ": " +
                    (firstReport.converged ? "optimizer ok" : "optimizer failed (" + firstReport.status + ")") + "\n";
      if (!firstReport.converged) break;
      SimTK::State end = si;
      initial->followDesiredKinematics(end, t0);
      if (pass + 1 < kInitialPasses) {
        for (const AuxiliaryState& a : auxiliary) a.setValue(si, a.value(end));
      } else {
        for (const AuxiliaryState& a : auxiliary) a.setValue(s0, a.value(end));
      }
    }
    settleFree(s0, "initial states reached");
    controller->setControls(initial->controls());
    model.setControlSource(controller);
  } else {
    for (int pass = 0; pass < (auxiliary.empty() ? 1 : kInitialPasses); ++pass) {
      settleFree(s0, "initial states, pass " + std::to_string(pass + 1));
      if (!auxiliary.empty()) model.equilibrateAuxiliaryStates(s0);
      SimTK::State trial = s0;
      model.system().realize(trial, SimTK::Stage::Acceleration);
      firstReport = controller->computeControls(trial);
      if (!auxiliary.empty()) {
        trial.invalidateAllCacheAtOrAbove(SimTK::Stage::Velocity);
        integrator->initialize(trial);
        integrator->stepTo(std::min(t0 + T, tf));
        for (const AuxiliaryState& a : auxiliary) a.setValue(s0, a.value(integrator->getState()));
      }
      initialLog += "initial states, pass " + std::to_string(pass + 1) + ": " +
                    (firstReport.converged ? "optimizer ok" : "optimizer failed (" + firstReport.status + ")") + "\n";
    }
    if (!auxiliary.empty()) settleFree(s0, "initial states reached");
    if (!auxiliary.empty()) model.equilibrateAuxiliaryStates(s0);
  }
  // Secondary coordinates that nothing holds at t0 (6-dof mode), or bounds that leave a tracked acceleration out of
  // reach at t0: input errors, before any output.
  if (!firstReport.converged && firstReport.unheldSecondary)
    throw InputError(zeroAccelerationCoordinates.location().str() + ": <zero_acceleration_coordinates> at initial_time: " + firstReport.diagnosis);
  if (!firstReport.converged && !firstReport.diagnosis.empty()) {
    std::ostringstream msg;
    msg << (hasConstraints ? constraintsFile.location().str() + ": constraints_file " + constraintsPath : location().str() + ": the actuators' min/max_control")
        << ": at t = " << firstReport.time << " s (" << (firstReport.time < t0 ? "the initial-state window before initial_time" : "initial_time")
        << ") the control bounds make the tracking infeasible: " << firstReport.diagnosis << boundSources(firstReport.diagnosis)
        << " Widen those bounds at initial_time, or check the desired kinematics there (" << kinematicsPath << ")";
    throw InputError(msg.str());
  }

  // 3. Outputs.
  CMCOutputs outputs(outputBase(options, "cmc"), name().empty() ? model.name() : name(), model, tasks, desired, t0, outputPrecision(), groups);
  outputs.setPressureMapInterval(pressureFrameInterval());
  CMCRunResult result = outputs.files();
  io::TextStreamWriter& log = outputs.log();
  int excludedCount = 0;
  std::string excludedNames;
  for (std::size_t i = 0; i < actuators.size(); ++i)
    if (excluded[i]) excludedNames += (excludedCount++ ? ", " : "") + actuators[i]->name();
  log.write("KneeSim computed muscle control\nsetup: " + location().file + "\nmodel: " + model.location().file + "\ndesired kinematics: " +
            kinematicsPath + "\ntracked: " + std::to_string(tasks.size()) + " coordinate(s), " + std::to_string(actuators.size() - excludedCount) +
            " actuator(s), " + (useFastTarget() ? "fast" : "slow") + " target, SimTK::Optimizer InteriorPoint (IPOPT)\n" +
            (hasConstraints ? "control bounds: " + constraintsPath + "\n" : std::string("control bounds: the actuators' min_control, max_control\n")) +
            (excludedCount ? "excluded from CMC (control 0): " + excludedNames + "\n" : std::string()) +
            "on_failure: " + onFailure.text() + "\n");
  {
    auto names = [&](const std::vector<std::size_t>& indices) {
      std::string out;
      for (std::size_t i : indices) out += " " + coords[i]->name();
      return out.empty() ? std::string(" (none)") : out;
    };
    log.write("prescribed (follow the desired kinematics exactly):" + names(roles.prescribed) + "\nfree (declared):" + names(roles.free) + "\n" +
              (roles.sixDof() ? "6-dof mode: q_x held at zero acceleration in the potentials (thesis Eq. 8-11):" + names(roles.zeroAcceleration) + "\n"
                              : std::string("6-dof mode: off (zero_acceleration_coordinates empty)\n")));
  }
  for (const std::string& unused : bounds->unusedControls()) log.write("note: constraints_file control '" + unused + "' names no actuator of the model\n");
  if (!ignored.empty()) {
    log.write("ignored (not implemented): " + ignored + "\n");
    say("CMC: ignored (not implemented): " + ignored);
  }
  log.write(initialLog);

  // 4. Window by window: controls at t, a row at t, integrate to t+T.
  {
    std::ostringstream line;
    line << "CMC of " << model.name() << " from t = " << t0 << " to " << tf << " s, window " << T << " s";
    say(line.str());
  }
  // The controls applied at a state (a non-muscle actuator's ramp starts at the previous window's value).
  auto appliedControls = [&](const SimTK::State& at) {
    std::vector<double> u(actuators.size());
    for (std::size_t i = 0; i < u.size(); ++i) u[i] = controller->control(static_cast<int>(i), at);
    return u;
  };
  SimTK::State s = s0;
  model.system().realize(s, SimTK::Stage::Acceleration);
  const long windows = std::max<long>(1, static_cast<long>(std::ceil((tf - t0) / T - 1e-9)));
  try {
    for (long k = 0; k < windows; ++k) {
      const KneeCMCController::WindowReport report = controller->computeControls(s);
      ++result.windows;
      result.optimiseSeconds += report.optimiseSeconds;
      result.excitationSeconds += report.excitationSeconds;
      result.optimiserIterations.push_back(report.optimiserIterations);
      std::ostringstream line;
      line << "window t = " << report.time << " s: " << (report.converged ? "optimizer ok" : "optimizer FAILED: " + report.status)
           << ", " << report.seconds * 1e3 << " ms";
      line << ", " << report.optimiserIterations << " optimiser it. (" << report.optimiseSeconds * 1e3 << " ms), excitations " << report.excitationSeconds * 1e3 << " ms";
      line << ", acceleration residual " << report.accelerationResidual << ", force solve " << report.forceIterations << " it., residual " << report.forceResidual << " N";
      if (report.excitationsAtBound) line << ", " << report.excitationsAtBound << " excitation(s) at a bound";
      if (report.coupledIterations > 0)
        line << ", free prediction " << report.coupledIterations << " windows, residual " << report.coupledResidual << " N";
      if (report.planSettleEvaluations > 0)
        line << ", plan's settle " << (report.planSettleConverged ? "" : "NOT converged, ") << report.planSettleEvaluations << " evaluations";
      if (!report.diagnosis.empty()) line << "; " << report.diagnosis << boundSources(report.diagnosis);
      log.write(line.str() + "\n");
      if (!report.converged) {
        ++result.failedWindows;
        if (onFailure() == CMCOnFailure::Stop) {
          log.write("stopped (on_failure stop): results up to t = " + std::to_string(report.time) + " s are kept\n");
          // The first window: the state at initial_time is the one row (the report reads the files back).
          if (k == 0) {
            s.invalidateAllCacheAtOrAbove(SimTK::Stage::Velocity);
            outputs.record(s, controller->controls());
          }
          outputs.close(result.windows, result.failedWindows);
          log.close();
          throw InputError("computed muscle control failed at t = " + std::to_string(report.time) + " s: " + report.status +
                           (report.diagnosis.empty() ? std::string("\nNo tracked coordinate's desired acceleration is out of reach on its own within "
                                                                   "the bounds: the tracked accelerations conflict jointly, or the optimiser stopped for "
                                                                   "the reason above (optimizer_max_iterations, optimizer_convergence_criterion)")
                                                     : "\n" + report.diagnosis + boundSources(report.diagnosis)) +
                           "\nCMC results up to t = " + std::to_string(report.time) + " s are in " + result.statesFile + " (and beside it); the log is " +
                           result.logFile + ". Widen the control bounds (" + (hasConstraints ? constraintsPath : std::string("min/max_control")) +
                           "), or set <on_failure>hold</on_failure> in " + location().file + " to go on with the previous window's controls");
        }
        say(line.str() + " (previous controls kept, on_failure hold)");
      }
      // The controls changed at the same time: the state's cached forces are stale.
      s.invalidateAllCacheAtOrAbove(SimTK::Stage::Velocity);
      outputs.record(s, appliedControls(s));
      const double tNext = (k == windows - 1) ? tf : t0 + (k + 1) * T;
      outputs.window(tNext, controller->controls());
      if (!traceCoordinates().empty()) controller->traceWindowPath(s);
      const auto integrationStart = std::chrono::steady_clock::now();
      integrator->initialize(s);
      integrator->stepTo(tNext);
      s = integrator->getState();
      result.integrationSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - integrationStart).count();
      integrationCounts.add(*integrator);
      result.reachedTime = tNext;
    }
    s.invalidateAllCacheAtOrAbove(SimTK::Stage::Velocity);
    outputs.record(s, appliedControls(s));
  } catch (const simulation::IntegrationFailure& failure) {
    outputs.close(result.windows, result.failedWindows);
    log.write(std::string("FAILED: ") + failure.what() + "\n");
    throw InputError(std::string(failure.what()) + "\nCMC results up to t = " + std::to_string(result.reachedTime) + " s are in " +
                     result.statesFile + " (and beside it); the log is " + result.logFile);
  }
  outputs.close(result.windows, result.failedWindows);
  result.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  std::ostringstream tail;
  tail << "windows: " << result.windows << ", failed: " << result.failedWindows << "\nwall time: " << result.wallSeconds << " s (optimisation "
       << result.optimiseSeconds << " s, excitations " << result.excitationSeconds << " s, integration " << result.integrationSeconds << " s)\n"
       << integrationCounts.str(integrator->name()) << "\n";
  log.write(tail.str());
  log.close();
  say("done: " + std::to_string(result.windows) + " CMC windows, results in " + result.statesFile + ", report " + result.reportFile);
  return result;
}

const Choices<CMCOnFailure>& cmcOnFailureChoices() {
  static const Choices<CMCOnFailure> c{{{CMCOnFailure::Stop, "stop", {}}, {CMCOnFailure::Hold, "hold", {}}}};
  return c;
}

void registerCMCTypes(Registry& registry) {
  registry.add<CMCTool>("Computed muscle control setup (OpenSim CMCTool)");
  registry.add<CMC_TaskSet>("Computed muscle control tasks");
  registry.add<CMC_Joint>("A coordinate tracked by computed muscle control, with its gains");
  registerControlSetTypes(registry);
}

}  // namespace kneesim
