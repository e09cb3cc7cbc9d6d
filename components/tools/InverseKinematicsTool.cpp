#include "tools/InverseKinematicsTool.h"

#include "framework/Registry.h"
#include "io/StorageReader.h"
#include "io/StorageStreamWriter.h"
#include "io/TrcReader.h"
#include "tools/InverseKinematicsSolver.h"
#include "tools/MarkerSetFile.h"

#include <chrono>
#include <ctime>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

namespace kneesim {

namespace fs = std::filesystem;

namespace {

// OpenSim writes "Unassigned" for a file it was not given.
bool isUnassigned(const std::string& file) { return file.empty() || file == "Unassigned"; }

// Metres per unit of a .trc header's Units.
double metresPerUnit(const io::TrcTable& trc) {
  static const std::map<std::string, double> units{{"m", 1.0}, {"cm", 0.01}, {"mm", 0.001}};
  const auto it = units.find(trc.units);
  if (it == units.end())
    throw InputError(trc.sourceFile + ":3: Units '" + trc.units + "' is not a length unit KneeSim knows; write mm, cm or m in the header");
  return it->second;
}

// The target of a coordinate task from coordinate_file: linear in time between rows, held beyond the ends.
struct CoordinateColumn {
  const io::StorageTable* table = nullptr;
  int column = -1;
  double scale = 1;  // to radians or metres
  double at(double t) const {
    const auto& rows = table->rows;
    if (t <= rows.front()[0]) return scale * rows.front()[column];
    for (std::size_t i = 1; i < rows.size(); ++i)
      if (rows[i][0] >= t) {
        const double t0 = rows[i - 1][0], t1 = rows[i][0], a = t1 > t0 ? (t - t0) / (t1 - t0) : 1.0;
        return scale * ((1 - a) * rows[i - 1][column] + a * rows[i][column]);
      }
    return scale * rows.back()[column];
  }
};

// A marker not seen in a frame: blank cells (NaN), or all three exactly 0, which Vicon Nexus and Cortex exports
// write for gaps (DM_ngait_og1_new.trc: 18 markers, e.g. L_Thigh_Superior in 269 of 381 frames). A real marker
// exactly at the lab origin is one of the lab's axes markers, which tell nothing about the pose.
bool notSeen(const io::Vec3& p) { return !(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])) || (p[0] == 0 && p[1] == 0 && p[2] == 0); }

// Frames within [t0, t1], allowing for times rounded in the file (0.41666667).
constexpr double kTimeSlack = 1e-6;  // s

// The frames' times: t0 + (frame number - first frame number) / DataRate when the file's times are those as
// written to a few decimals (within a quarter frame; gait2354's subject01_walk1.trc has 0.417 for 0.41666667),
// else the file's own. OpenSim does the same: its subject01_walk1_ik.mot has 0.41666667 where the .trc has 0.417.
std::vector<double> frameTimes(const io::TrcTable& trc) {
  if (!(trc.dataRate > 0) || trc.frameCount() == 0) return trc.times;
  std::vector<double> regular(trc.frameCount());
  for (std::size_t f = 0; f < trc.frameCount(); ++f) {
    regular[f] = trc.times[0] + (trc.frameNumbers[f] - trc.frameNumbers[0]) / trc.dataRate;
    if (std::abs(regular[f] - trc.times[f]) > 0.25 / trc.dataRate) return trc.times;
  }
  return regular;
}

}  // namespace

double InverseKinematicsTool::constraintWeightValue() const {
  const std::string t = property_text::trim(constraintWeight());
  for (const char* inf : {"Infinity", "Inf", "+Infinity", "+Inf"})
    if (property_text::equalsIgnoringCase(t, inf)) return SimTK::Infinity;
  double w = 0;
  if (!property_text::parse(t, w).empty() || !(w > 0)) return SimTK::NaN;
  return w;
}

void InverseKinematicsTool::validate(DiagnosticList& out) const {
  if (std::isnan(constraintWeightValue()))
    out.error(locationOf(constraintWeight), describe() + ": constraint_weight '" + constraintWeight() + "' is neither a number > 0 nor Infinity",
              "give e.g. 20 (constraints weighted against the markers) or Infinity (constraints exact)");
  if (!(accuracy() > 0) || accuracy() >= 1) out.error(locationOf(accuracy), describe() + ": accuracy must be in (0, 1)", "1e-5 is OpenSim's default");
  if (!timeRange().empty() && (timeRange().size() != 2 || !(timeRange()[0] <= timeRange()[1])))
    out.error(locationOf(timeRange), describe() + ": time_range must be two times, first <= last", "e.g. <time_range>0.4 1.6</time_range>");
  if (ikTaskSet) {
    std::map<std::string, int> seen;
    for (const auto& task : ikTaskSet.get()->objects) {
      const auto [it, fresh] = seen.emplace(task->typeName() + task->name(), task->location().line);
      if (!fresh)
        out.error(task->location(), task->describe() + " is given twice (first at line " + std::to_string(it->second) + ")", "keep one of them");
    }
  }
  if (inputDirectory.isSet()) out.warning(inputDirectory.location(), "<input_directory> is not used: KneeSim reads files relative to the setup file");
}

void InverseKinematicsTool::run(Registry& registry, PluginLoader& plugins, const ToolOptions& options) {
  (void)solve(registry, plugins, options);
}

void InverseKinematicsTool::addToModel(Model& model, const Registry&, const ToolOptions& options) const {
  if (isUnassigned(markerSetFile())) return;
  const int n = addMarkerSetFile(model, resolve(markerSetFile()));
  options.say("markers: " + std::to_string(n) + " from " + resolve(markerSetFile()));
}

InverseKinematicsResult InverseKinematicsTool::solve(Registry& registry, PluginLoader& plugins, const ToolOptions& options) {
  auto say = [&](const std::string& msg) { options.say(msg); };
  InverseKinematicsResult result;

  // 1. The model (with the marker set file's markers) and the marker data, in metres.
  const std::unique_ptr<Model> built = loadAndBuildModel(registry, plugins, options);
  const Model& model = *built;
  const std::string trcFile = resolve(markerFile());
  const io::TrcTable trc = io::readTrc(trcFile);
  for (const auto& w : trc.warnings) say("warning: " + w);
  const double toMetres = metresPerUnit(trc);
  const std::vector<double> times = frameTimes(trc);

  // 2. The tasks, checked against the model, the .trc and the coordinate file; every problem at once.
  std::map<std::string, const Marker*> modelMarkers;
  if (model.markerSet)
    for (const auto& m : model.markerSet.get()->objects) modelMarkers[m->name()] = m.get();
  std::unique_ptr<io::StorageTable> coordinateTable;
  if (!isUnassigned(coordinateFile())) {
    coordinateTable = std::make_unique<io::StorageTable>(io::readStorage(resolve(coordinateFile())));
    for (const auto& w : coordinateTable->warnings) say("warning: " + w);
    if (coordinateTable->rows.empty()) throw InputError(resolve(coordinateFile()) + ": the coordinate file has no rows; give one with data or drop <coordinate_file>");
  }
  std::set<const Coordinate*> locked;  // by the setup, besides the model's own
  std::size_t lockedInModel = 0;
  for (const Coordinate* c : model.coordinates()) lockedInModel += c->locked() ? 1 : 0;
  DiagnosticList problems;
  for (const std::string& name : lockedCoordinates()) {
    if (const Coordinate* c = model.findCoordinate(name)) {
      if (!c->locked()) locked.insert(c);
    }
    else
      problems.error(lockedCoordinates.location(), describe() + ": locked_coordinates names '" + name + "', which is no coordinate of " + model.name(),
                     "give coordinate names of the model (kneesim inspect lists them)");
  }
  std::vector<IKMarkerGoal> markerGoals;
  std::vector<const Marker*> markers;
  std::vector<int> trcColumns;
  std::vector<IKCoordinateGoal> coordinateGoals;
  std::vector<std::function<double(double)>> targets;
  if (ikTaskSet)
    for (const auto& task : ikTaskSet.get()->objects) {
      if (!task->apply()) continue;
      if (dynamic_cast<const IKMarkerTask*>(task.get())) {
        const auto m = modelMarkers.find(task->name());
        const int column = trc.markerIndex(task->name());
        if (m == modelMarkers.end())
          problems.error(task->location(), "marker task '" + task->name() + "': the model " + model.name() + " has no such marker",
                         "add the marker to the model (or to <marker_set_file>), or set <apply>false</apply>");
        if (column < 0)
          problems.error(task->location(), "marker task '" + task->name() + "': " + trcFile + " has no such marker",
                         "check the name against the .trc's marker row (line 4), or set <apply>false</apply>");
        if (m == modelMarkers.end() || column < 0 || task->weight() == 0) continue;  // weight 0: out of the objective
        markerGoals.push_back({m->second, task->weight()});
        markers.push_back(m->second);
        trcColumns.push_back(column);
        continue;
      }
      const auto& ct = static_cast<const IKCoordinateTask&>(*task);
      const Coordinate* c = model.findCoordinate(ct.name());
      if (!c) {
        problems.error(ct.location(), "coordinate task '" + ct.name() + "': the model " + model.name() + " has no such coordinate",
                       "give a coordinate name of the model (kneesim inspect lists them), or set <apply>false</apply>");
        continue;
      }
      if (c->locked() || locked.count(c)) {
        say("note: coordinate task '" + ct.name() + "' is on a locked coordinate, held at its default value; the task is not used");
        continue;
      }
      if (ct.weight() == 0) continue;
      switch (ct.valueType()) {
        case IKValueType::DefaultValue: targets.push_back([v = c->defaultValue()](double) { return v; }); break;
        case IKValueType::ManualValue: targets.push_back([v = ct.value()](double) { return v; }); break;
        case IKValueType::FromFile: {
          if (!coordinateTable) {
            problems.error(ct.location(), "coordinate task '" + ct.name() + "' takes its values from_file but the setup gives no <coordinate_file>",
                           "give <coordinate_file>, or use value_type default_value or manual_value");
            continue;
          }
          CoordinateColumn col{coordinateTable.get(), coordinateTable->columnIndex(ct.name())};
          if (col.column < 0) col.column = coordinateTable->columnIndex(c->path() + "/value");
          if (col.column < 0) {
            problems.error(ct.location(), "coordinate task '" + ct.name() + "': " + resolve(coordinateFile()) + " has no column " + ct.name(),
                           "add the column, or use value_type default_value or manual_value");
            continue;
          }
          if (coordinateTable->inDegrees && c->motionType() == Coordinate::MotionType::Rotational) col.scale = SimTK::Pi / 180;
          targets.push_back([col](double t) { return col.at(t); });
          break;
        }
      }
      coordinateGoals.push_back({c, ct.weight()});
    }
  if (problems.hasErrors()) throw InputError("inverse kinematics setup " + location().file + " does not fit its model and data:", problems);
  if (markerGoals.empty() && coordinateGoals.empty())
    throw InputError(location().str() + ": " + describe() + " has no task to solve for; add <IKMarkerTask> elements with apply true and weight > 0");

  // 3. The frames in time_range.
  std::vector<std::size_t> frames;
  const double tFirst = timeRange().empty() ? -SimTK::Infinity : timeRange()[0];
  const double tLast = timeRange().empty() ? SimTK::Infinity : timeRange()[1];
  for (std::size_t f = 0; f < trc.frameCount(); ++f)
    if (times[f] >= tFirst - kTimeSlack && times[f] <= tLast + kTimeSlack) frames.push_back(f);
  if (frames.empty()) {
    std::ostringstream m;
    m << timeRange.location().str() << ": time_range " << timeRange.text() << " s holds no frame of " << trcFile << " (its frames are at "
      << (trc.frameCount() ? std::to_string(trc.times.front()) + " to " + std::to_string(trc.times.back()) : std::string("no time")) << " s)";
    throw InputError(m.str() + "; give a time_range within the data");
  }

  // Say which task markers have gaps in the frames solved (none of them is an error).
  for (std::size_t i = 0; i < markers.size(); ++i) {
    std::size_t gaps = 0;
    for (std::size_t f : frames) gaps += notSeen(trc.positions[trcColumns[i]][f]) ? 1 : 0;
    if (gaps == frames.size())
      say("note: marker '" + markers[i]->name() + "' has no data in any frame solved (blank or 0 0 0 in " + trcFile + "): it is not used");
    else if (gaps > 0)
      say("note: marker '" + markers[i]->name() + "' has no data in " + std::to_string(gaps) + " of " + std::to_string(frames.size()) +
          " frames (blank or 0 0 0): those frames are solved without it");
  }

  // 4. Outputs, one row per frame, each handed to the OS as it is solved.
  const std::string dir = createResultsDirectory(options);
  const std::string stem = name().empty() ? "ik" : name();
  const std::string motionName = isUnassigned(outputMotionFile()) ? stem + "_ik.mot" : outputMotionFile();
  // With --results-dir the motion goes there (the setup's folder may be read-only), by its file name.
  result.motionFile = options.resultsDirectoryOverride.empty() || fs::path(motionName).is_absolute()
                          ? (fs::path(dir) / motionName).lexically_normal().string()
                          : (fs::path(dir) / fs::path(motionName).filename()).string();
  const auto coords = model.coordinates();
  std::vector<std::string> labels{"time"};
  for (const Coordinate* c : coords) labels.push_back(c->name());
  io::StreamWriterOptions motionOptions;
  motionOptions.name = "Coordinates";
  motionOptions.inDegrees = true;
  motionOptions.description = {"Units are S.I. units (second, meters, Newtons, ...)", "Angles are in degrees."};
  io::StorageStreamWriter motion(result.motionFile, labels, motionOptions);
  std::unique_ptr<io::StorageStreamWriter> errors, locations;
  if (reportErrors()) {
    result.errorsFile = (fs::path(dir) / (stem + "_ik_marker_errors.sto")).string();
    io::StreamWriterOptions o;
    o.name = "Model Marker Errors from IK";
    errors = std::make_unique<io::StorageStreamWriter>(
        result.errorsFile, std::vector<std::string>{"time", "total_squared_error", "marker_error_RMS", "marker_error_max"}, o);
  }
  if (reportMarkerLocations()) {
    result.markerLocationsFile = (fs::path(dir) / (stem + "_ik_model_marker_locations.sto")).string();
    std::vector<std::string> l{"time"};
    for (const Marker* m : markers)
      for (const char* axis : {"_tx", "_ty", "_tz"}) l.push_back(m->name() + axis);
    io::StreamWriterOptions o;
    o.name = "Model Marker Locations from IK";
    locations = std::make_unique<io::StorageStreamWriter>(result.markerLocationsFile, l, o);
  }

  // 5. The frames, in time order, each from the pose of the one before.
  InverseKinematicsSolver solver(model, markerGoals, coordinateGoals, {locked.begin(), locked.end()}, constraintWeightValue(), accuracy());
  say("inverse kinematics of " + model.name() + ": " + std::to_string(frames.size()) + " frames of " + trcFile + ", " +
      std::to_string(markerGoals.size()) + " markers, " + std::to_string(coordinateGoals.size()) + " coordinate tasks, " +
      std::to_string(model.coordinates().size() - locked.size() - lockedInModel) + " free coordinates");
  SimTK::State s = model.initialState();
  std::vector<SimTK::Vec3> observed(markers.size());
  std::vector<double> targetValues(targets.size()), row(coords.size()), locationRow(3 * markers.size());
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpuStart = std::clock();
  auto lastProgress = start;
  double rmsSum = 0;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const std::size_t f = frames[k];
    const double t = times[f];
    s.setTime(t);
    for (std::size_t i = 0; i < markers.size(); ++i) {
      const io::Vec3& p = trc.positions[trcColumns[i]][f];
      // Blank (NaN) or exactly (0, 0, 0), as capture software writes a gap: the marker sits this frame out.
      observed[i] = notSeen(p) ? SimTK::Vec3(SimTK::NaN) : SimTK::Vec3(p[0], p[1], p[2]) * toMetres;
    }
    for (std::size_t j = 0; j < targets.size(); ++j) targetValues[j] = targets[j](t);
    try {
      solver.solve(s, observed, targetValues);
    } catch (const std::exception& e) {
      motion.close();
      throw InputError(trcFile + ": frame " + std::to_string(trc.frameNumbers[f]) + " (t = " + std::to_string(t) +
                       " s) could not be solved: " + e.what() + "\nthe frames before it are in " + result.motionFile +
                       "; check that frame's markers, or loosen <accuracy>");
    }
    for (std::size_t i = 0; i < coords.size(); ++i) {
      const double q = model.coordinateValue(s, *coords[i]);
      row[i] = coords[i]->motionType() == Coordinate::MotionType::Rotational ? q * 180 / SimTK::Pi : q;
    }
    motion.appendRow(t, row);
    motion.flush();
    const MarkerErrors e = markerErrors(model, s, markers, observed);
    rmsSum += e.rms;
    result.worstMax = std::max(result.worstMax, e.max);
    if (errors) {
      errors->appendRow(t, {e.totalSquared, e.rms, e.max});
      errors->flush();
    }
    if (locations) {
      for (std::size_t i = 0; i < markers.size(); ++i) {
        const SimTK::Vec3 p_G = markerLocationInGround(model, s, *markers[i]);
        for (int a = 0; a < 3; ++a) locationRow[3 * i + a] = p_G[a];
      }
      locations->appendRow(t, locationRow);
      locations->flush();
    }
    if (result.frames++ == 0) result.firstTime = t;
    result.lastTime = t;
    const auto now = std::chrono::steady_clock::now();
    if (now - lastProgress > std::chrono::seconds(1)) {
      lastProgress = now;
      std::ostringstream p;
      p << "  frame " << k + 1 << " of " << frames.size() << " (t = " << t << " s), marker RMS " << 1000 * e.rms << " mm";
      say(p.str());
    }
  }
  motion.close();
  if (errors) errors->close();
  if (locations) locations->close();
  result.solveSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.solveCpuSeconds = static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
  result.meanRms = rmsSum / static_cast<double>(result.frames);
  std::ostringstream done;
  done << "done: " << result.frames << " frames in " << result.solveSeconds << " s (" << result.frames / std::max(result.solveSeconds, 1e-9)
       << " frames/s); marker RMS " << 1000 * result.meanRms << " mm on average, largest marker error " << 1000 * result.worstMax
       << " mm; " << result.motionFile;
  say(done.str());
  return result;
}

void registerInverseKinematicsTypes(Registry& registry) {
  registry.add<InverseKinematicsTool>("Inverse kinematics setup (OpenSim InverseKinematicsTool)");
  registry.add<IKTaskSet>("Inverse kinematics tasks");
  registry.add<IKMarkerTask>("A marker to track, with its weight");
  registry.add<IKCoordinateTask>("A coordinate value to keep, with its weight");
}

}  // namespace kneesim
