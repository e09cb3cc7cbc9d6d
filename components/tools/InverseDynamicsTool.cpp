#include "tools/InverseDynamicsTool.h"

#include "framework/Registry.h"
#include "framework/XmlComponentReader.h"
#include "io/StorageReader.h"
#include "io/StorageStreamWriter.h"
#include "tools/InverseDynamicsReport.h"
#include "tools/InverseDynamicsSolver.h"
#include "tools/ModelLoading.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <sstream>

namespace kneesim {

namespace fs = std::filesystem;

namespace {

// A frame time within this of time_range's ends counts as inside (times are written with ~8 digits).
constexpr double kTimeSlack = 1e-9;

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// OpenSim's "Muscles" group: the forces of its Muscle class (ours: the actuators that say so).
bool isMuscle(const Force& f) {
  const auto* actuator = dynamic_cast<const Actuator*>(&f);
  return actuator && actuator->isMuscle();
}

std::string numberText(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

void InverseDynamicsTool::validate(DiagnosticList& out) const {
  const double fc = lowpassCutoff();
  if (!std::isfinite(fc) || (fc < 0 && fc != -1.0) || fc == 0)
    out.error(locationOf(lowpassCutoff),
              describe() + ": lowpass_cutoff_frequency_for_coordinates " + lowpassCutoff.text() +
                  (fc == 0 ? " Hz would remove the whole motion" : " Hz is not a cutoff"),
              "give -1 for no filtering, or a cutoff in Hz above 0 (6 Hz is common for walking)");
  const std::vector<double>& range = timeRange();
  if (range.size() != 2 || std::isnan(range[0]) || std::isnan(range[1]))
    out.error(locationOf(timeRange), describe() + ": time_range needs two times in seconds",
              "e.g. <time_range>0.4 1.6</time_range>");
  else if (range[0] > range[1])
    out.error(timeRange.location(), describe() + ": time_range " + timeRange.text() + " ends before it starts",
              "give the first time, then the last");
  if (outputGenForceFile().empty())
    out.error(locationOf(outputGenForceFile),
              describe() + ": output_gen_force_file is empty", "name the .sto file, e.g. inverse_dynamics.sto");
  if (!jointsToReportBodyForces().empty())
    out.warning(jointsToReportBodyForces.location(),
                "joints_to_report_body_forces is not computed yet: no " + outputBodyForcesFile() + " is written");
  if (!inputDirectory().empty())
    out.warning(inputDirectory.location(), "input_directory '" + inputDirectory() + "' is not used: files are found relative to the setup file");
}

void InverseDynamicsTool::addToModel(Model& model, const Registry& registry, const ToolOptions& options) const {
  // Which forces to leave out: OpenSim's DynamicsTool::disableModelForces. Keywords are case-insensitive,
  // names are not; "All" also leaves out the external loads (OpenSim 4's documentation of the property).
  bool all = false;
  std::vector<std::string> unmatched;
  const std::vector<Force*> forces = model.forces();
  for (const std::string& entry : forcesToExclude()) {
    const std::string key = upper(entry);
    if (key == "ALL") {
      all = true;
      for (Force* f : forces) f->appliesForce.set(false);
      continue;
    }
    if (key == "ACTUATORS" || key == "MUSCLES") {
      for (Force* f : forces)
        if (key == "ACTUATORS" ? dynamic_cast<Actuator*>(f) != nullptr : isMuscle(*f)) f->appliesForce.set(false);
      continue;
    }
    const auto it = std::find_if(forces.begin(), forces.end(), [&](const Force* f) { return f->name() == entry; });
    if (it == forces.end()) unmatched.push_back(entry);
    else (*it)->appliesForce.set(false);
  }
  if (!unmatched.empty()) {
    std::vector<std::string> names;
    for (const Force* f : forces) names.push_back(f->name());
    std::string message = forcesToExclude.location().str() + ": forces_to_exclude names no force of model '" + model.name() + "': ";
    for (std::size_t i = 0; i < unmatched.size(); ++i) {
      message += (i ? ", '" : "'") + unmatched[i] + "'";
      if (const std::string near = nearestName(unmatched[i], names); !near.empty()) message += " (did you mean '" + near + "'?)";
    }
    message += "; give force names of the model's ForceSet or the keywords All, Actuators, Muscles"
               " (ForceSet groups are not read: list a group's forces by name; OpenSim only warns and keeps the force)";
    throw InputError(message);
  }
  if (!externalLoadsFile().empty() && externalLoadsFile() != "Unassigned") {
    if (all) options.say("note: forces_to_exclude All: the external loads of " + externalLoadsFile() + " are left out too");
    else addExternalLoads(model, resolve(externalLoadsFile()), registry);
  }
}

CoordinateTrajectory InverseDynamicsTool::trajectory(const Model& model, const ToolOptions& options) const {
  const io::StorageTable table = io::readStorage(resolve(coordinatesFile()));
  for (const auto& w : table.warnings) options.say("warning: " + w);
  return CoordinateTrajectory(table, model, lowpassCutoff(), [&](const std::string& m) { options.say(m); });
}

void InverseDynamicsTool::run(Registry& registry, PluginLoader& plugins, const ToolOptions& options) {
  (void)solve(registry, plugins, options);
}

InverseDynamicsResult InverseDynamicsTool::solve(Registry& registry, PluginLoader& plugins, const ToolOptions& options) {
  const auto wallStart = std::chrono::steady_clock::now();
  InverseDynamicsResult result;

  // 1. The model with the external loads, the excluded forces off; the coordinates filtered and splined.
  const std::unique_ptr<Model> built = loadAndBuildModel(registry, plugins, options);
  const Model& model = *built;
  result.bodyMass = model.totalMass();
  const CoordinateTrajectory q = trajectory(model, options);
  if (q.cutoffUsed() > 0) options.say("coordinates low-pass filtered at " + numberText(q.cutoffUsed()) + " Hz");

  // 2. The frames: the file's sample times within time_range.
  const std::vector<double>& samples = q.sampleTimes();
  const double t0 = timeRange()[0], t1 = timeRange()[1];
  std::vector<double> frames;
  for (double t : samples)
    if (t >= t0 - kTimeSlack && t <= t1 + kTimeSlack) frames.push_back(t);
  const std::string coordinatesPath = resolve(coordinatesFile());
  if (frames.empty())
    throw InputError(timeRange.location().str() + ": time_range " + timeRange.text() + " s holds no frame of " + coordinatesPath +
                     " (its times are " + numberText(samples.front()) + " to " + numberText(samples.back()) +
                     " s); give a time_range inside the file's");
  if (t0 < samples.front() - kTimeSlack || t1 > samples.back() + kTimeSlack)
    options.say("note: time_range " + timeRange.text() + " s reaches beyond " + coordinatesPath + " (" + numberText(samples.front()) + " to " +
                numberText(samples.back()) + " s); solving " + numberText(frames.front()) + " to " + numberText(frames.back()) + " s");

  // 3. Columns in the model's tree (mobility) order, as OpenSim writes them.
  const std::vector<Coordinate*> coords = model.coordinates();
  const SimTK::State s0 = model.initialState();
  std::vector<std::size_t> order(coords.size());
  std::iota(order.begin(), order.end(), 0);
  auto uOf = [&](std::size_t i) {
    const CoordinateAddress a = model.buildContext().address(*coords[i]);
    return static_cast<int>(model.matter().getMobilizedBody(a.mobod).getFirstUIndex(s0)) + static_cast<int>(a.u);
  };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return uOf(a) < uOf(b); });
  result.labels = {"time"};
  for (std::size_t i : order)
    result.labels.push_back(coords[i]->name() + (coords[i]->motionType() == Coordinate::MotionType::Rotational ? "_moment" : "_force"));

  // 4. Output file, written a row at a time.
  const std::string dir = createResultsDirectory(options);
  result.forcesFile = (fs::path(dir) / outputGenForceFile()).string();
  const std::string stem = (fs::path(dir) / (name().empty() ? std::string("inverse_dynamics") : name())).string();
  result.plotFile = stem + "_id_moments.svg";
  result.reportFile = stem + "_id_report.html";
  io::StreamWriterOptions writerOptions;
  writerOptions.name = "Inverse Dynamics Generalized Forces";  // OpenSim's name of the table
  io::StorageStreamWriter out(result.forcesFile, result.labels, writerOptions);

  // 5. Per frame: q, q', q'' from the splines, then the generalized forces.
  const InverseDynamicsSolver solver(model);
  SimTK::State s = s0;
  std::vector<double> qv(coords.size()), uv(coords.size()), av(coords.size()), tau, row(coords.size());
  options.say("inverse dynamics of " + model.name() + ": " + std::to_string(frames.size()) + " frames, t = " + numberText(frames.front()) +
              " to " + numberText(frames.back()) + " s");
  auto lastProgress = std::chrono::steady_clock::now();
  double solveSeconds = 0;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const double t = frames[k];
    const auto solveStart = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < coords.size(); ++i) {
      qv[i] = q.value(i, t);
      uv[i] = q.speed(i, t);
      av[i] = q.acceleration(i, t);
    }
    solver.solve(s, t, qv, uv, av, tau);
    solveSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - solveStart).count();
    for (std::size_t j = 0; j < order.size(); ++j) row[j] = tau[order[j]];
    out.appendRow(t, row);
    out.flush();  // each row reaches the file as it is computed
    result.times.push_back(t);
    result.forces.push_back(row);
    const auto now = std::chrono::steady_clock::now();
    if (now - lastProgress > std::chrono::seconds(1)) {
      lastProgress = now;
      options.say("  frame " + std::to_string(k + 1) + " of " + std::to_string(frames.size()) + ", t = " + numberText(t) + " s");
    }
  }
  out.close();
  result.solveSeconds = solveSeconds;

  // 6. The plot and the page.
  writeInverseDynamicsReport(result, name().empty() ? model.name() : name());
  result.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  std::ostringstream done;
  done << "done: " << frames.size() << " frames (" << static_cast<long>(frames.size() / std::max(solveSeconds, 1e-9))
       << " frames/s) in " << result.forcesFile << "; report " << result.reportFile;
  options.say(done.str());
  return result;
}

InverseDynamicsResult runInverseDynamicsTool(const std::string& setupFile, Registry& registry, PluginLoader& plugins,
                                             const ToolOptions& options) {
  ReadResult read = XmlComponentReader(registry).readFile(setupFile, "InverseDynamicsTool");
  if (read.diagnostics.hasErrors()) throw InputError("setup file " + setupFile + " has errors:", read.diagnostics);
  for (const auto& d : read.diagnostics.all())
    if (d.severity == Severity::Warning) options.say(d.format());
  return static_cast<InverseDynamicsTool&>(*read.root).solve(registry, plugins, options);
}

}  // namespace kneesim
