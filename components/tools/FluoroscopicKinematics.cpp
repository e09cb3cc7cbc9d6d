#include "tools/FluoroscopicKinematics.h"

#include "framework/Diagnostics.h"
#include "io/StorageReader.h"

#include <algorithm>
#include <cmath>

namespace kneesim {

FluoroscopicKinematics readFluoroscopicKinematics(const std::string& path, const gait::GaitCycle& cycle) {
  const io::StorageTable table = io::readStorage(path);
  const char* const needed[] = {"knee_ant_r", "knee_sup_r", "knee_lat_r", "knee_flex_r", "knee_add_r", "knee_rot_r"};
  for (const char* c : needed)
    if (table.columnIndex(c) < 0)
      throw InputError(path + ": no column '" + c +
                       "'; fluoroscopic kinematics need knee_ant_r, knee_sup_r, knee_lat_r [m] and knee_flex_r, knee_add_r, knee_rot_r "
                       "[rad] over the gait cycle (the Grand Challenge's Fluoroscopic Gait Data.sto)");
  FluoroscopicKinematics out;
  const std::vector<double> t = table.time();
  const bool percent = !t.empty() && std::abs(t.front()) < 1e-9 && std::abs(t.back() - 100) < 1e-6;
  for (double x : t) out.percent.push_back(percent ? x : 100 * (x - cycle.start) / cycle.duration());
  const double angle = table.inDegrees ? 1.0 : 180 / M_PI;
  auto excursion = [&](const char* c) {
    const auto v = table.column(c);
    return *std::max_element(v.begin(), v.end()) - *std::min_element(v.begin(), v.end());
  };
  // Which column is the flexion: the one of largest excursion (gait: 50-60 deg against a few for the others).
  const bool shifted = excursion("knee_rot_r") > excursion("knee_flex_r") && excursion("knee_rot_r") > excursion("knee_add_r");
  struct Map {
    const char* coordinate;
    const char* column;
    double scale;
  };
  const std::vector<Map> maps =
      shifted ? std::vector<Map>{{"knee_flex_r", "knee_rot_r", -angle}, {"knee_add_r", "knee_flex_r", angle}, {"knee_rot_r", "knee_add_r", angle}}
              : std::vector<Map>{{"knee_flex_r", "knee_flex_r", angle}, {"knee_add_r", "knee_add_r", angle}, {"knee_rot_r", "knee_rot_r", angle}};
  std::vector<Map> all = maps;
  for (Map m : {Map{"knee_tx_r", "knee_ant_r", 1e3}, Map{"knee_ty_r", "knee_sup_r", 1e3}, Map{"knee_tz_r", "knee_lat_r", 1e3}}) all.push_back(m);
  for (const Map& m : all) {
    out.coordinates.push_back(m.coordinate);
    std::vector<double> v = table.column(m.column);
    for (double& x : v) x *= m.scale;
    out.values.push_back(std::move(v));
    out.mapping.push_back(std::string(m.coordinate) + " = " + (m.scale < 0 ? "-" : "") + "[" + m.column + "]");
  }
  return out;
}

}  // namespace kneesim
