#include "JointMechanicsTool.h"

#include "ElasticFoundationContact.h"
#include "framework/PluginLoader.h"
#include "geometry/VtpWriter.h"
#include "io/StorageReader.h"
#include "io/StorageStreamWriter.h"
#include "tools/ForceOutputs.h"
#include "tools/ModelLoading.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

namespace kneesim::contact {

namespace fs = std::filesystem;

namespace {

struct Mapping {
  int column = -1;
  const Coordinate* coordinate = nullptr;
  double scale = 1, offset = 0;
  bool offsetFromFirst = false;
};

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string part; std::getline(in, part, sep);) out.push_back(part);
  return out;
}

}  // namespace

void JointMechanicsTool::validate(DiagnosticList& out) const {
  if (frameStep() < 1) out.error(frameStep.location(), describe() + ": frame_step must be >= 1", "1 uses every frame");
  if (inDegrees() != "auto" && inDegrees() != "yes" && inDegrees() != "no")
    out.error(inDegrees.location(), describe() + ": coordinates_in_degrees must be auto, yes or no");
  for (const auto& entry : coordinateMap()) {
    const auto parts = split(entry, ':');
    if (parts.size() < 2 || parts.size() > 4)
      out.error(coordinateMap.location(), describe() + ": coordinate_map entry '" + entry + "' is not COLUMN:COORDINATE[:SCALE[:OFFSET]]");
  }
}

void JointMechanicsTool::run(Registry& registry, PluginLoader& pluginLoader, const ToolOptions& options) {
  const auto wallStart = std::chrono::steady_clock::now();
  for (const auto& p : plugins()) pluginLoader.load(resolve(p));
  ModelLoadOptions loadOptions;
  loadOptions.skipTypes.insert(skipTypes().begin(), skipTypes().end());
  loadOptions.skipTypes.insert(options.extraSkipTypes.begin(), options.extraSkipTypes.end());
  LoadedModel loaded = loadModel(resolve(modelFile()), registry, loadOptions);
  Model& model = *loaded.model;
  if (!loaded.skipped.empty()) options.say(describeSkipped(loaded.skipped));
  model.build(options.build);

  const std::string path = resolve(coordinatesFile());
  io::StorageTable table;
  try {
    table = io::readStorage(path);
  } catch (const std::exception& e) {
    throw InputError(std::string("coordinates_file: ") + e.what());
  }
  if (table.hasNonFinite()) throw InputError(path + ": the coordinates contain NaN; fill the gaps first");
  const bool degrees = inDegrees() == "auto" ? table.inDegrees : inDegrees() == "yes";

  // Column -> coordinate mappings: explicit ones, then columns named like coordinates.
  std::vector<Mapping> maps;
  std::vector<bool> mapped(table.columnCount(), false);
  for (const auto& entry : coordinateMap()) {
    const auto parts = split(entry, ':');
    Mapping m;
    m.column = table.columnIndex(parts[0]);
    m.coordinate = model.findCoordinate(parts[1]);
    if (m.column < 0) throw InputError(coordinateMap.location().str() + ": coordinate_map: column '" + parts[0] + "' is not in " + path);
    if (!m.coordinate) throw InputError(coordinateMap.location().str() + ": coordinate_map: '" + parts[1] + "' is not a coordinate of the model");
    if (parts.size() > 2) m.scale = std::stod(parts[2]);
    if (parts.size() > 3) {
      if (parts[3] == "first") m.offsetFromFirst = true;
      else m.offset = std::stod(parts[3]);
    }
    mapped[static_cast<std::size_t>(m.column)] = true;
    maps.push_back(m);
  }
  for (std::size_t c = 1; c < table.columnCount(); ++c) {
    if (mapped[c]) continue;
    std::string label = table.labels[c];
    if (label.size() > 6 && label.compare(label.size() - 6, 6, "/value") == 0) label = label.substr(0, label.size() - 6);
    label = label.substr(label.find_last_of('/') + 1);
    if (const Coordinate* coord = model.findCoordinate(label)) maps.push_back({static_cast<int>(c), coord, 1, 0, false});
  }
  if (maps.empty()) throw InputError(path + ": no column matches a coordinate of the model; add coordinate_map entries");
  for (Mapping& m : maps) {
    const bool angular = m.coordinate->motionType() != Coordinate::MotionType::Translational;
    if (degrees && angular) m.scale *= M_PI / 180;
    if (m.offsetFromFirst) m.offset = m.coordinate->defaultValue() - m.scale * table.rows.front()[static_cast<std::size_t>(m.column)];
  }

  // Outputs: every enabled force's outputs per frame, and a VTP series per contact.
  const std::string outDir = options.resultsDirectoryOverride.empty() ? resolve(resultsDirectory()) : options.resultsDirectoryOverride;
  fs::create_directories(outDir);
  const std::string base = (fs::path(outDir) / (name().empty() ? "joint_mechanics" : name())).string();
  const ForceOutputs forceOutputs(model);
  std::vector<std::string> labels{"time"};
  labels.insert(labels.end(), forceOutputs.labels().begin(), forceOutputs.labels().end());
  io::StreamWriterOptions writerOptions;
  writerOptions.name = "joint_mechanics";
  io::StorageStreamWriter outputs(base + "_outputs.sto", labels, writerOptions);
  std::vector<const ElasticFoundationContact*> contacts;
  for (const Force* f : forceOutputs.forces())
    if (auto* c = dynamic_cast<const ElasticFoundationContact*>(f)) contacts.push_back(c);

  SimTK::State s = model.initialState();
  std::vector<double> row;
  int frames = 0;
  auto lastProgress = std::chrono::steady_clock::now();
  for (std::size_t r = 0; r < table.rowCount(); r += static_cast<std::size_t>(frameStep())) {
    const double t = table.rows[r][0];
    if (t < startTime() || t > stopTime()) continue;
    for (const Mapping& m : maps) model.setCoordinateValue(s, *m.coordinate, m.scale * table.rows[r][static_cast<std::size_t>(m.column)] + m.offset);
    s.setTime(t);
    model.system().realize(s, SimTK::Stage::Velocity);
    forceOutputs.compute(s, row);
    outputs.appendRow(t, row);
    if (writeVtp())
      for (const ElasticFoundationContact* c : contacts) c->writeFrame(s, base);
    ++frames;
    const auto now = std::chrono::steady_clock::now();
    if (now - lastProgress > std::chrono::seconds(1)) {
      lastProgress = now;
      std::ostringstream line;  // "t = 62", not std::to_string's "62.000000"
      line << "  frame " << frames << " (t = " << t << ") of about " << table.rowCount() / static_cast<std::size_t>(frameStep());
      options.say(line.str());
      outputs.flush();
    }
  }
  outputs.close();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  std::ostringstream summary;
  summary << "joint mechanics: " << frames << " frames, " << maps.size() << " coordinates mapped, " << contacts.size()
          << " contact(s), " << std::setprecision(3) << wall << " s; outputs in " << base << "_outputs.sto";
  if (writeVtp() && !contacts.empty()) summary << ", ParaView series " << base << "_" << contacts.front()->name() << ".pvd";
  options.say(summary.str());
}

}  // namespace kneesim::contact
