#include "tools/TibiofemoralForceReplay.h"

#include "framework/Registry.h"
#include "io/FileErrors.h"
#include "io/StorageReader.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace kneesim {

namespace {

std::size_t outputIndex(const std::vector<std::string>& names, const std::string& name) {
  return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
}

}  // namespace

TibiofemoralForceProbe::TibiofemoralForceProbe(const Model& model, const std::string& contactName, const SimTK::Vec3& longAxis_B) {
  const std::string where = model.location().file.empty() ? model.name() : model.location().file;
  auto hasRegions = [](const Force& f) { return outputIndex(f.outputNames(), "medial_casting_force_x") < f.outputNames().size(); };
  for (const Force* f : model.forces())
    if (f->name() == contactName) contact_ = f;
  if (!contact_) {
    std::string contacts;
    for (const Force* f : model.forces())
      if (hasRegions(*f)) contacts += (contacts.empty() ? "" : ", ") + f->name();
    throw InputError(where + ": the model has no force '" + contactName + "' (the tibiofemoral contact); " +
                     (contacts.empty() ? std::string("it has no contact force with medial and lateral regions")
                                       : "its contact forces with medial and lateral regions: " + contacts) +
                     "; name one in contact_force");
  }
  const std::vector<std::string> names = contact_->outputNames();
  outputCount_ = names.size();
  medial_ = outputIndex(names, "medial_casting_force_x");
  lateral_ = outputIndex(names, "lateral_casting_force_x");
  if (medial_ + 2 >= names.size() || lateral_ + 2 >= names.size())
    throw InputError(contact_->location().str() + ": " + contact_->describe() +
                     " has no outputs medial_casting_force_x/_y/_z and lateral_casting_force_x/_y/_z; an elastic-foundation contact "
                     "(Smith2018ArticularContactForce) has them when its region_names are 'medial lateral' (the default)");
  if (longAxis_B.norm() == 0) throw InputError("tibia_long_axis must not be 0 0 0; OpenSim's tibiae point +y proximally: 0 1 0");
  a_B_ = SimTK::UnitVec3(longAxis_B);
}

TibiofemoralForceRow TibiofemoralForceProbe::at(const SimTK::State& s) const {
  std::vector<double> v(outputCount_);
  contact_->computeOutputs(s, v.data());
  const SimTK::Vec3 fMedial_B(v[medial_], v[medial_ + 1], v[medial_ + 2]);
  const SimTK::Vec3 fLateral_B(v[lateral_], v[lateral_ + 1], v[lateral_ + 2]);
  TibiofemoralForceRow row;
  row.time = s.getTime();
  row.medial = insertCompression(fMedial_B, a_B_);
  row.lateral = insertCompression(fLateral_B, a_B_);
  row.total = row.medial + row.lateral;
  return row;
}

TibiofemoralForcesCsv::TibiofemoralForcesCsv(const std::string& path) : file_(path) { file_.write(std::string(kHeader) + "\n"); }

void TibiofemoralForcesCsv::write(const TibiofemoralForceRow& row) {
  // 10 significant digits: the trial's times (1/120 s) and forces to well below a millinewton.
  char line[160];
  // + 0.0 writes a region out of contact (-(0 . a) = -0) as 0, not -0.
  std::snprintf(line, sizeof line, "%.10g,%.10g,%.10g,%.10g\n", row.time, row.medial + 0.0, row.lateral + 0.0, row.total + 0.0);
  file_.write(line);
}

int setStateFromRow(const Model& model, const io::StorageTable& table, std::size_t row, SimTK::State& s) {
  const std::vector<double>& values = table.rows.at(row);
  int set = 0;
  for (const Coordinate* c : model.coordinates()) {
    for (const std::string& label : {c->path() + "/value", c->name()})
      if (const int col = table.columnIndex(label); col >= 0) {
        double q = values[col];
        // OpenSim 4 states are in radians whatever the header says; a coordinates file may be in degrees.
        if (label == c->name() && table.inDegrees && c->motionType() == Coordinate::MotionType::Rotational) q *= SimTK::Pi / 180;
        model.setCoordinateValue(s, *c, q);
        ++set;
        break;
      }
    if (const int col = table.columnIndex(c->path() + "/speed"); col >= 0) model.setCoordinateSpeed(s, *c, values[col]);
  }
  for (const AuxiliaryState& a : model.auxiliaryStates())
    if (const int col = table.columnIndex(a.label); col >= 0) a.setValue(s, values[col]);
  return set;
}

void TibiofemoralForcesTool::validate(DiagnosticList& out) const {
  const Vec3d& a = tibiaLongAxis();
  if (a[0] == 0 && a[1] == 0 && a[2] == 0)
    out.error(locationOf(tibiaLongAxis), describe() + ": tibia_long_axis is 0 0 0",
              "give the tibia's proximal axis in its body frame, 0 1 0 in OpenSim models");
  if (outputFile().empty()) out.error(location(), describe() + ": output_file is empty", "e.g. tibiofemoral_forces.csv");
}

void TibiofemoralForcesTool::run(Registry& registry, PluginLoader& plugins, const ToolOptions& options) {
  const std::unique_ptr<Model> model = loadAndBuildModel(registry, plugins, options);
  const std::string statesPath = resolve(statesFile());
  const io::StorageTable table = [&] {
    try {
      return io::readStorage(statesPath);
    } catch (const io::FileAccessError& e) {
      throw InputError((statesFile.location().known() ? statesFile.location().str() + ": " : std::string()) + "states_file: " + e.what() +
                       "\n(the states of a run, e.g. CMC's NAME_states.sto)");
    }
  }();
  if (table.columnCount() == 0 || table.labels.front() != "time")
    throw InputError(statesPath + ": the first column must be time (OpenSim's states and coordinates files)");
  const Vec3d& a = tibiaLongAxis();
  const TibiofemoralForceProbe probe(*model, contactForce(), SimTK::Vec3(a[0], a[1], a[2]));
  const std::string path = (std::filesystem::path(createResultsDirectory(options)) / outputFile()).string();
  TibiofemoralForcesCsv csv(path);
  SimTK::State s = model->initialState();
  for (std::size_t r = 0; r < table.rowCount(); ++r) {
    if (setStateFromRow(*model, table, r, s) == 0)
      throw InputError(statesPath + ": no column names a coordinate of " + model->name() + " (e.g. " + model->coordinates().front()->path() +
                       "/value); the file may belong to another model");
    s.setTime(table.rows[r][0]);
    model->system().realize(s, SimTK::Stage::Velocity);
    csv.write(probe.at(s));
  }
  csv.close();
  options.say("tibiofemoral forces of " + contactForce() + " at " + std::to_string(table.rowCount()) + " states: " + path);
}

void registerTibiofemoralForcesTypes(Registry& registry) {
  registry.add<TibiofemoralForcesTool>("Compressive tibiofemoral contact forces along the tibia's axis, medial/lateral/total, from a states file (CSV)");
}

}  // namespace kneesim
