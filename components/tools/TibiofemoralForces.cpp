#include "tools/TibiofemoralForces.h"

#include "framework/Diagnostics.h"
#include "tools/TibiofemoralForceReplay.h"

#include <algorithm>
#include <cstdio>

namespace kneesim {

namespace {

const char* const kMedial = "medial";
const char* const kLateral = "lateral";

std::string column(const std::string& contact, const std::string& region) { return contact + "." + region + "_casting_force_y"; }

std::string source(const io::StorageTable& t) { return t.sourceFile.empty() ? std::string("the force outputs") : t.sourceFile; }

}  // namespace

std::string tibiofemoralContactName(const io::StorageTable& forces, const std::string& preferred) {
  std::vector<std::string> candidates;
  for (const std::string& label : forces.labels) {
    const std::string suffix = std::string(".") + kMedial + "_casting_force_y";
    if (label.size() <= suffix.size() || label.compare(label.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
    const std::string name = label.substr(0, label.size() - suffix.size());
    if (forces.columnIndex(column(name, kLateral)) >= 0) candidates.push_back(name);
  }
  auto list = [&] {
    std::string s;
    for (const std::string& c : candidates) s += (s.empty() ? "" : ", ") + c;
    return s.empty() ? std::string("none") : s;
  };
  if (!preferred.empty()) {
    if (std::find(candidates.begin(), candidates.end(), preferred) != candidates.end()) return preferred;
    throw InputError(source(forces) + ": no contact '" + preferred + "' with columns " + column(preferred, kMedial) + " and " +
                     column(preferred, kLateral) + " (contacts with them: " + list() +
                     "); the columns are ElasticFoundationContact's outputs with region_names medial lateral");
  }
  if (candidates.size() == 1) return candidates.front();
  std::vector<std::string> knee;
  for (const std::string& c : candidates)
    if (c.find("knee") != std::string::npos || c.find("tf") != std::string::npos || c.find("tibi") != std::string::npos) knee.push_back(c);
  if (knee.size() == 1) return knee.front();
  if (candidates.empty())
    throw InputError(source(forces) + ": no contact with medial and lateral casting-force columns (CONTACT.medial_casting_force_y, "
                     "CONTACT.lateral_casting_force_y): the table was not written by a KneeSim run of a model with an "
                     "ElasticFoundationContact (Smith2018ArticularContactForce) whose region_names are medial lateral");
  throw InputError(source(forces) + ": several contacts could be the tibiofemoral one (" + list() + "); name it (--contact NAME)");
}

gait::KneeForces tibiofemoralForces(const io::StorageTable& forces, const std::string& contact) {
  std::vector<std::vector<double>> f[2];  // per region, the x, y, z columns of its casting force
  const char* regions[2] = {kMedial, kLateral};
  for (int r = 0; r < 2; ++r)
    for (const char* axis : {"x", "y", "z"}) {
      const std::string c = contact + "." + regions[r] + "_casting_force_" + axis;
      if (forces.columnIndex(c) < 0)
        throw InputError(source(forces) + ": no column '" + c + "' (ElasticFoundationContact's output, in the NAME_forces.sto that CMCTool and ForwardTool write)");
      f[r].push_back(forces.column(c));
    }
  // The casting body's y axis is the tibia's long axis (the header's assumption).
  const SimTK::UnitVec3 a_B(0, 1, 0);
  gait::KneeForces out;
  out.time = forces.time();
  for (std::size_t i = 0; i < out.time.size(); ++i) {
    out.medial.push_back(insertCompression(SimTK::Vec3(f[0][0][i], f[0][1][i], f[0][2][i]), a_B));
    out.lateral.push_back(insertCompression(SimTK::Vec3(f[1][0][i], f[1][1][i], f[1][2][i]), a_B));
    out.total.push_back(out.medial.back() + out.lateral.back());  // as the replay: the regions cover the contact
  }
  return out;
}

void writeTibiofemoralForcesCsv(const std::string& path, const gait::KneeForces& f) {
  // The same writer as the replay's (one format, one place), row by row.
  TibiofemoralForcesCsv csv(path);
  for (std::size_t i = 0; i < f.time.size(); ++i) csv.write({f.time[i], f.medial[i], f.lateral[i], f.total[i]});
  csv.close();
}

}  // namespace kneesim
