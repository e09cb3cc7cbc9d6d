#include "SyntheticKneeResults.h"

#include "geometry/VtpWriter.h"
#include "io/StorageWriter.h"
#include "io/WholeFile.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace kneesim::test {

namespace fs = std::filesystem;

double syntheticTotalForce(double x, double w) {
  return w * (0.3 + 2.2 * std::exp(-std::pow((x - 0.15) / 0.06, 2)) + 1.7 * std::exp(-std::pow((x - 0.45) / 0.06, 2)));
}

namespace {

geometry::TriangleMesh plate() {
  geometry::TriangleMesh m;
  const int n = 8;
  const double size = 0.02;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) m.vertices_B.emplace_back(size * (j / double(n) - 0.5), 0.0, size * (i / double(n) - 0.5));
  auto at = [&](int i, int j) { return static_cast<std::int32_t>(i * (n + 1) + j); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      // Counter-clockwise seen from +y (x right, z down the page from above): normal +y.
      m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return m;
}

}  // namespace

SyntheticKneeFiles writeSyntheticKneeResults(const std::string& folder, const SyntheticKneeRun& run) {
  SyntheticKneeFiles f;
  f.folder = folder;
  fs::create_directories(fs::path(folder) / "inputs");
  const std::string base = (fs::path(folder) / "cmc").string();
  f.forces = base + "_forces.sto", f.kinematics = base + "_Kinematics_q.sto", f.pErr = base + "_pErr.sto", f.controls = base + "_controls.sto";
  f.pvd = base + "_knee_contact.pvd";
  f.measured = (fs::path(folder) / "inputs" / "measured_forces.csv").string();
  f.fluoroscopy = (fs::path(folder) / "inputs" / "fluoroscopy.sto").string();
  const double T = run.end - run.start, W = run.bodyWeight;

  io::StorageTable forces, kin, pErr, controls;
  forces.name = "Force outputs";
  forces.labels = {"time"};
  for (const char* q : {"casting_force_x", "casting_force_y", "casting_force_z", "medial_casting_force_x", "medial_casting_force_y",
                        "medial_casting_force_z", "lateral_casting_force_x", "lateral_casting_force_y", "lateral_casting_force_z", "medial_cop_x",
                        "medial_cop_y", "medial_cop_z", "lateral_cop_x", "lateral_cop_y", "lateral_cop_z"})
    forces.labels.push_back(std::string("knee_contact.") + q);
  for (const char* lig : {"MCLs1", "MCLs2", "PCLpm1"})
    for (const char* q : {"length", "strain", "strain_rate", "force"}) forces.labels.push_back(std::string(lig) + "." + q);
  forces.labels.push_back("vasmed_r.activation");
  kin.name = "Coordinates";
  kin.inDegrees = kin.inDegreesStated = true;
  kin.labels = {"time", "knee_flex_r", "knee_add_r", "knee_rot_r", "knee_tx_r", "knee_ty_r", "knee_tz_r"};
  pErr.name = "Position Error";
  pErr.labels = {"time", "hip_flexion_r", "knee_flex_r", "pelvis_tx"};
  controls.name = "Controls";
  controls.labels = {"time", "vasmed_r", "FX", "knee_flex_r_reserve"};
  for (int k = 0; k < run.rows; ++k) {
    const double x = k / double(run.rows - 1), t = run.start + x * T;
    const double total = syntheticTotalForce(x, W);
    // Ligaments: MCLs bundles 100 and 50 N, PCLpm 20 N x (1 + x).
    forces.rows.push_back({t, 0, -total, 0, 0, -0.6 * total, 0, 0, -0.4 * total, 0, 0, 0, -0.01, 0, 0, 0.01,  //
                           0.03, 0.02, 0, 100, 0.03, 0.02, 0, 50, 0.04, 0.01, 0, 20 * (1 + x), 0.5});
    // Kinematics: flexion 5..60 deg, add +-2 deg, rotation +-8 deg, translations in m.
    kin.rows.push_back({t, 5 + 55 * x * x, 2 * std::sin(2 * M_PI * x), 8 * std::cos(2 * M_PI * x), -0.004, 0.008, -0.0096});
    // Errors: 0.01 rad (0.573 deg) hip, 0.005 rad knee, 1 mm pelvis.
    pErr.rows.push_back({t, 0.01, 0.005, 0.001});
    controls.rows.push_back({t, 0.1 + 0.4 * x, 0.2, 0.0});
  }
  io::writeStorage(f.forces, forces);
  io::writeStorage(f.kinematics, kin);
  io::writeStorage(f.pErr, pErr);
  io::writeStorage(f.controls, controls);

  // Measured: 120 Hz over the cycle.
  std::string csv = "# synthetic: the prediction / 1.1\nframe,t_jam_s,F_ML,F_SI,M_VV,KneeMedial_N,KneeLateral_N\n";
  const int samples = static_cast<int>(std::lround(T * 120));
  for (int k = 0; k <= samples; ++k) {
    const double x = k / double(samples), t = run.start + x * T, total = syntheticTotalForce(x, W) / 1.1;
    char line[200];
    // recomputed medial = 0.494 F_SI (F_ML = M_VV = 0) = 0.6 total; published medial 0.5 total.
    std::snprintf(line, sizeof line, "%d,%.10g,0,%.10g,0,%.10g,%.10g\n", k, t, 0.6 * total / 0.494, 0.5 * total, 0.5 * total);
    csv += line;
  }
  io::writeWholeFile(f.measured, csv);

  // Fluoroscopy as the Grand Challenge file holds it: time in % cycle, the angles under shifted labels (rad).
  io::StorageTable fl;
  fl.name = "fluoroscopy";
  fl.labels = {"time", "knee_ant_r", "knee_sup_r", "knee_lat_r", "knee_flex_r", "knee_add_r", "knee_rot_r"};
  for (int p = 0; p <= 100; ++p) {
    const double x = p / 100.0;
    // add +-1.5 deg under "knee_flex_r", rotation +-6 deg under "knee_add_r", minus the flexion (5..55 deg) under "knee_rot_r".
    fl.rows.push_back({double(p), -0.005 + 0.004 * x, 0.042, -0.001, 1.5 * M_PI / 180 * std::sin(2 * M_PI * x),
                       6 * M_PI / 180 * std::cos(2 * M_PI * x), -(5 + 50 * x * x) * M_PI / 180});
  }
  io::writeStorage(f.fluoroscopy, fl);

  if (run.pressureMaps) {
    const geometry::TriangleMesh mesh = plate();
    fs::create_directories(base + "_knee_contact_vtp");
    geometry::PvdSeries pvd(f.pvd);
    for (int frame = 0; frame < 2; ++frame) {
      std::vector<double> pressure(mesh.triangles.size()), depth(mesh.triangles.size(), 0.0);
      for (std::size_t k = 0; k < pressure.size(); ++k) pressure[k] = double(k) * 1e4 / (frame + 1);
      const std::string name = "cmc_knee_contact_vtp/knee_contact_" + std::to_string(frame) + "_casting.vtp";
      geometry::writeVtp((fs::path(folder) / name).string(), mesh, Eigen::Isometry3d::Identity(), {{"pressure_Pa", &pressure}, {"depth_m", &depth}});
      // Frames at the known curve's peaks (15 % and 45 % of the cycle).
      pvd.add(run.start + (frame == 0 ? 0.15 : 0.45) * T, name);
    }
  }
  return f;
}

}  // namespace kneesim::test
