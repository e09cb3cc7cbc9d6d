// Lenhart 2015 and the Grand Challenge DM model: their Blankevoort1991Ligament bundles load as
// LigamentBundles with their wrapping, the models build, and every bundle has a finite positive
// length at the default pose. DM's ligaments are then posed with its fluoroscopic gait kinematics.
#include "LigamentBundle.h"
#include "LigamentTestSupport.h"
#include "io/StorageReader.h"
#include "tools/ModelLoading.h"

#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <regex>

using namespace kneesim;
using kneesim::paths::GeometryPath;
using kneesim::ligaments::LigamentBundle;

namespace {

const std::set<std::string> kStillSkipped = {"Millard2012EquilibriumMuscle", "Smith2018ArticularContactForce",
                                             "Smith2018ContactMesh"};

struct Knee {
  LoadedModel loaded;
  std::vector<LigamentBundle*> ligaments;
  std::size_t pathWraps = 0;
};

// Each model is read and built once for all the tests of this file.
Knee* knee(const std::string& relative) {
  static std::map<std::string, std::unique_ptr<Knee>> cache;
  auto it = cache.find(relative);
  if (it != cache.end()) return it->second.get();
  const std::string path = test::realData(relative);
  if (path.empty()) return nullptr;
  auto k = std::make_unique<Knee>();
  ModelLoadOptions options;
  options.skipTypes = kStillSkipped;
  k->loaded = loadModel(path, test::ligamentRegistry(), options);
  for (Force* f : k->loaded.model->forces())
    if (auto* l = dynamic_cast<LigamentBundle*>(f)) {
      k->ligaments.push_back(l);
      if (l->path.get()->pathWraps) k->pathWraps += l->path.get()->pathWraps.get()->objects.size();
    }
  k->loaded.model->build();
  return cache.emplace(relative, std::move(k)).first->second.get();
}

void checkDefaultPose(const Knee& k) {
  const SimTK::State s = k.loaded.model->initialState();
  k.loaded.model->system().realize(s, SimTK::Stage::Dynamics);
  int wrapping = 0, approximate = 0;
  for (const LigamentBundle* l : k.ligaments) {
    INFO(l->name());
    const double length = l->length(s);
    CHECK(std::isfinite(length));
    CHECK(length > 0);
    CHECK(std::isfinite(l->tension(s)));
    CHECK(l->tension(s) >= 0);
    const auto& path = l->path.get()->pathAt(s);
    for (const auto& p : path.points) wrapping += p.arcToNext >= 0 ? 1 : 0;
    approximate += path.wrapsApproximate;
  }
  CHECK(approximate == 0);  // every ellipsoid wrap found its geodesic
  WARN(k.loaded.model->name() << ": " << wrapping << " of " << k.pathWraps << " path wraps touch their surface at the default pose");
}

}  // namespace

TEST_CASE("Lenhart2015s76LigamentsLoadAsLigamentBundlesWithTheirWrapsAndHaveAPositiveLength") {
  const Knee* k = knee("lenhart2015/lenhart2015.osim");
  if (!k) return;
  CHECK(k->ligaments.size() == 76);
  CHECK(k->pathWraps == 30);
  for (const auto& s : k->loaded.skipped) CHECK(kStillSkipped.count(s.tag) == 1);
  checkDefaultPose(*k);
}

TEST_CASE("GrandChallengeDMs149LigamentsLoadAsLigamentBundlesWithTheirWrapsAndHaveAPositiveLength") {
  const Knee* k = knee("tka-grand-challenge-DM/DM.osim");
  if (!k) return;
  CHECK(k->ligaments.size() == 149);
  CHECK(k->pathWraps == 83);
  checkDefaultPose(*k);
  // Most bundles are near their slack length in the default (reference) pose: |strain| < 10 %.
  const SimTK::State s = k->loaded.model->initialState();
  int nearSlack = 0;
  for (const LigamentBundle* l : k->ligaments) nearSlack += std::abs(l->strain(s)) < 0.10 ? 1 : 0;
  CHECK(nearSlack >= 140);
}

// DM's knee_r is a CustomJoint from femur_r_offset to tibia_r_offset with rotation1 about z
// (coefficient -1 on knee_flex_r), rotation2 about x (knee_add_r), rotation3 about y (knee_rot_r),
// then translations along x, y, z (knee_tx_r anterior, knee_ty_r superior, knee_tz_r lateral).
// The fluoroscopy file's columns are read as rotations about the femoral x, y, z axes, labelled in
// that order knee_flex_r, knee_add_r, knee_rot_r: its "knee_rot_r" is the only column with a gait
// flexion pattern (-5 deg at heel strike, -12 in loading response, -52 in swing: the rotation about
// +z, i.e. minus flexion); "knee_flex_r" spans 3 deg (varus-valgus) and "knee_add_r" 16 deg (axial
// rotation). Mapping used:
//   knee_flex_r = -[knee_rot_r column]
//   knee_add_r  = default + ([knee_flex_r column] - its value at the first frame)
//   knee_rot_r  = default + ([knee_add_r column]  - its value at the first frame)
//   knee_tx/ty/tz_r = default + ([knee_ant/sup/lat_r column] - its value at the first frame)
// Secondary motions are taken relative to the first frame (heel strike, 5 deg flexion, closest to the
// model's default pose) because the fluoroscopy frames are the implant components', whose origins
// differ from DM's joint frames (knee_sup_r is 42 mm there, knee_ty_r 8 mm in the model).
// The patella is left at its default pose on the femur (no patellofemoral contact here), so the
// patellar tendon (PT) and patellofemoral (mPFL, lPFL) bundles are not meaningful once the knee flexes.
TEST_CASE("GrandChallengeDMLigamentLengthsAndForcesAtFluoroscopicGaitPoses") {
  Knee* k = knee("tka-grand-challenge-DM/DM.osim");
  const std::string file = test::realData("tka-grand-challenge-DM/experimental_data/fluoroscopy/Fluoroscopic Gait Data.sto");
  if (!k || file.empty()) return;
  const io::StorageTable table = io::readStorage(file);
  REQUIRE_FALSE(table.inDegrees);
  const Model& model = *k->loaded.model;
  auto coordinate = [&](const char* name) { return model.findCoordinate(name); };
  const Coordinate* flex = coordinate("knee_flex_r");
  const Coordinate* add = coordinate("knee_add_r");
  const Coordinate* rot = coordinate("knee_rot_r");
  const Coordinate* tx = coordinate("knee_tx_r");
  const Coordinate* ty = coordinate("knee_ty_r");
  const Coordinate* tz = coordinate("knee_tz_r");
  REQUIRE((flex && add && rot && tx && ty && tz));
  const auto col = [&](const char* label) { return table.column(label); };
  const auto cFlex = col("knee_flex_r"), cAdd = col("knee_add_r"), cRot = col("knee_rot_r");
  const auto cAnt = col("knee_ant_r"), cSup = col("knee_sup_r"), cLat = col("knee_lat_r");
  const auto time = table.time();

  // Bundles grouped by name without the trailing number (MCLs1..MCLs20 -> MCLs).
  std::map<std::string, std::vector<const LigamentBundle*>> groups;
  std::vector<std::string> order;
  for (const LigamentBundle* l : k->ligaments) {
    const std::string g = std::regex_replace(l->name(), std::regex("[0-9]+$"), "");
    if (!groups.count(g)) order.push_back(g);
    groups[g].push_back(l);
  }

  const std::vector<double> percents = {-1, 0, 15, 45, 70, 80};  // -1: the model's default pose
  std::string report = "DM ligaments at fluoroscopic gait poses (per group: mean length mm / mean strain % / total force N)\n";
  char line[256];
  std::snprintf(line, sizeof line, "%-7s %3s", "group", "n");
  report += line;
  for (double pc : percents) {
    if (pc < 0) std::snprintf(line, sizeof line, " | default pose          ");
    else std::snprintf(line, sizeof line, " | %5.0f%% gait           ", pc);
    report += line;
  }
  report += "\n";
  std::vector<std::string> rows(order.size());
  for (std::size_t g = 0; g < order.size(); ++g) {
    std::snprintf(line, sizeof line, "%-7s %3zu", order[g].c_str(), groups[order[g]].size());
    rows[g] = line;
  }
  std::string poses = "poses (deg, mm): ";
  std::string detail = "bundle";
  for (double pc : percents) {
    if (pc < 0) std::snprintf(line, sizeof line, "\tL_default_mm\tF_default_N");
    else std::snprintf(line, sizeof line, "\tL%.0f_mm\tF%.0f_N", pc, pc);
    detail += line;
  }
  detail += "\n";
  std::vector<std::string> detailRows(k->ligaments.size());
  for (std::size_t i = 0; i < k->ligaments.size(); ++i) detailRows[i] = k->ligaments[i]->name();

  for (double pc : percents) {
    std::size_t row = 0;
    while (row + 1 < time.size() && time[row] < pc) ++row;
    SimTK::State s = model.initialState();
    if (pc >= 0) {
      model.setCoordinateValue(s, *flex, -cRot[row]);
      model.setCoordinateValue(s, *add, add->defaultValue() + cFlex[row] - cFlex[0]);
      model.setCoordinateValue(s, *rot, rot->defaultValue() + cAdd[row] - cAdd[0]);
      model.setCoordinateValue(s, *tx, tx->defaultValue() + cAnt[row] - cAnt[0]);
      model.setCoordinateValue(s, *ty, ty->defaultValue() + cSup[row] - cSup[0]);
      model.setCoordinateValue(s, *tz, tz->defaultValue() + cLat[row] - cLat[0]);
    }
    model.system().realize(s, SimTK::Stage::Velocity);
    const std::string label = pc < 0 ? std::string("default") : std::to_string(static_cast<int>(pc)) + "%";
    std::snprintf(line, sizeof line, "[%s: flex %.1f add %.1f rot %.1f tx %.1f ty %.1f tz %.1f] ", label.c_str(),
                  model.coordinateValue(s, *flex) * 180 / SimTK::Pi, model.coordinateValue(s, *add) * 180 / SimTK::Pi,
                  model.coordinateValue(s, *rot) * 180 / SimTK::Pi, model.coordinateValue(s, *tx) * 1000,
                  model.coordinateValue(s, *ty) * 1000, model.coordinateValue(s, *tz) * 1000);
    poses += line;
    for (std::size_t g = 0; g < order.size(); ++g) {
      double length = 0, strain = 0, force = 0;
      for (const LigamentBundle* l : groups[order[g]]) {
        length += l->length(s);
        strain += l->strain(s);
        force += l->tension(s);
        CHECK(std::isfinite(l->length(s)));
        CHECK(l->length(s) > 0);
        CHECK(l->tension(s) >= 0);
      }
      const double n = static_cast<double>(groups[order[g]].size());
      std::snprintf(line, sizeof line, " | %6.1f %6.1f %8.1f", 1000 * length / n, 100 * strain / n, force);
      rows[g] += line;
    }
    for (std::size_t i = 0; i < k->ligaments.size(); ++i) {
      std::snprintf(line, sizeof line, "\t%.2f\t%.1f", 1000 * k->ligaments[i]->length(s), k->ligaments[i]->tension(s));
      detailRows[i] += line;
    }
  }
  for (const auto& r : rows) report += r + "\n";
  report += poses + "\n";
  // Cost of one evaluation of all 149 bundles (paths, wrapping, forces) at the swing pose.
  {
    SimTK::State s = model.initialState();
    model.setCoordinateValue(s, *flex, -cRot[70]);
    const int n = 20;
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < n; ++i) {
      model.setCoordinateValue(s, *flex, -cRot[70] + 1e-6 * i);  // a new pose each time: no cached path
      model.system().realize(s, SimTK::Stage::Dynamics);
    }
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / n;
    std::snprintf(line, sizeof line, "one realize(Dynamics) of DM with its 149 bundles at 70%% gait: %.2f ms\n", ms);
    report += line;
  }

  for (const auto& r : detailRows) detail += r + "\n";
  const std::string out = test::tempDirectory("dm-ligaments") + "/dm_ligaments_at_fluoroscopic_poses.tsv";
  test::writeFile(out, detail);
  std::printf("%s(every bundle: %s)\n", report.c_str(), out.c_str());
}
