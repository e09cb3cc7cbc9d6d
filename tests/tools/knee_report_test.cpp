// The knee co-simulation's outputs and report (tools/KneeGaitReport.h, TibiofemoralForces.h,
// PressureMapPicture.h) on a synthetic results folder with known curves (SyntheticKneeResults.h).
#include "RealData.h"
#include "SyntheticKneeResults.h"
#include "TempDir.h"

#include "framework/Diagnostics.h"
#include "geometry/MeshReader.h"
#include "geometry/VtpWriter.h"
#include "io/CsvReader.h"
#include "io/StorageReader.h"
#include "tools/KneeGaitReport.h"
#include "tools/PressureMapPicture.h"
#include "tools/TibiofemoralForces.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace kneesim;
namespace fs = std::filesystem;

namespace {

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

KneeGaitReportOptions optionsFor(const test::SyntheticKneeFiles& f, const test::SyntheticKneeRun& run) {
  KneeGaitReportOptions o;
  o.results = f.folder;
  o.measuredFile = f.measured;
  o.fluoroscopyFile = f.fluoroscopy;
  o.bodyWeight = run.bodyWeight;
  o.cycleStart = run.start, o.cycleEnd = run.end, o.toeOff = run.toeOff;
  return o;
}

}  // namespace

TEST_CASE("TibiofemoralForcesAreTheCompressionAlongTheTibiasAxisInTheAgreedCsv") {
  test::TempDir dir("knee forces csv");
  const test::SyntheticKneeRun run;
  const auto files = test::writeSyntheticKneeResults(dir.file("results"), run);
  const io::StorageTable table = io::readStorage(files.forces);
  const std::string contact = tibiofemoralContactName(table);
  CHECK(contact == "knee_contact");
  const gait::KneeForces f = tibiofemoralForces(table, contact);
  REQUIRE(f.time.size() == 145);
  for (std::size_t i = 0; i < f.time.size(); ++i) {
    CHECK(f.total[i] > 0);  // the femur pushes the tibia along -y: compression is positive
    CHECK(f.medial[i] + f.lateral[i] == Approx(f.total[i]));
    CHECK(f.medial[i] == Approx(0.6 * f.total[i]));
  }
  const std::string csv = dir.file("tibiofemoral_forces.csv");
  writeTibiofemoralForcesCsv(csv, f);
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  CHECK(header == "time,medial_N,lateral_N,total_N");
  const io::StorageTable back = io::readCsv(csv);
  REQUIRE(back.rowCount() == 145);
  CHECK(back.column("total_N")[18] == Approx(f.total[18]).epsilon(1e-9));
  CHECK(back.column("time")[144] == Approx(run.end));
}

TEST_CASE("TheTibiofemoralContactIsTheKneesNotThePatellasAndAmbiguityNamesTheFix") {
  io::StorageTable t;
  t.sourceFile = "run_forces.sto";
  t.labels = {"time"};
  for (const char* c : {"knee_contact", "pf_contact"})
    for (const char* q : {".medial_casting_force_y", ".lateral_casting_force_y", ".casting_force_y"}) t.labels.push_back(std::string(c) + q);
  CHECK(tibiofemoralContactName(t) == "knee_contact");
  CHECK(tibiofemoralContactName(t, "pf_contact") == "pf_contact");
  t.labels = {"time", "a.medial_casting_force_y", "a.lateral_casting_force_y", "b.medial_casting_force_y", "b.lateral_casting_force_y"};
  CHECK_THROWS_WITH(tibiofemoralContactName(t), Catch::Contains("--contact NAME") && Catch::Contains("a, b"));
  t.labels = {"time", "knee_contact.medial_force"};
  CHECK_THROWS_WITH(tibiofemoralContactName(t), Catch::Contains("run_forces.sto") && Catch::Contains("region_names are medial lateral"));
}

TEST_CASE("StancePeaksOfTheKnownCurveAreAtFifteenAndFortyFivePercent") {
  const test::SyntheticKneeRun run;
  std::vector<double> t, f;
  for (int k = 0; k <= 200; ++k) t.push_back(run.start + k / 200.0 * (run.end - run.start)), f.push_back(test::syntheticTotalForce(k / 200.0, 700));
  gait::GaitCycle cycle;
  cycle.start = run.start, cycle.end = run.end;
  KneeStancePeak first, second;
  stancePeaks(t, f, cycle, run.toeOff, first, second);
  CHECK(100 * (first.time - run.start) / (run.end - run.start) == Approx(15).margin(0.5));
  CHECK(100 * (second.time - run.start) / (run.end - run.start) == Approx(45).margin(0.5));
  CHECK(first.force / 700 == Approx(2.5).epsilon(1e-3));
  CHECK(second.force / 700 == Approx(2.0).epsilon(1e-3));
}

TEST_CASE("TheAgreementTableOfAPredictionTenPercentHighShowsItInEveryRow") {
  test::TempDir dir("knee report table");
  const test::SyntheticKneeRun run;
  const auto files = test::writeSyntheticKneeResults(dir.file("results"), run);
  const KneeGaitReportResult r = writeKneeGaitReport(optionsFor(files, run));
  REQUIRE(r.agreement.size() == 5);
  CHECK(r.agreement[0].name == "total");
  for (int k = 0; k < 3; ++k) {  // total, medial and lateral against the recomputed split: all 10 % high
    const gait::ForceAgreement& a = r.agreement[static_cast<std::size_t>(k)].agreement;
    CHECK(a.first.relativeError() == Approx(0.1).margin(2e-3));
    CHECK(a.second.relativeError() == Approx(0.1).margin(2e-3));
    CHECK(a.r2 == Approx(1.0).margin(1e-6));
    CHECK(a.first.measuredPercent == Approx(15).margin(1.0));
    CHECK(a.second.predictedPercent == Approx(45).margin(1.0));
  }
  CHECK(r.agreement[0].agreement.first.predicted == Approx(2.5).margin(0.01));
  // Medial against the published split (0.5 of the measured total): 0.6 * 1.1 / 0.5 - 1 = 32 % high.
  CHECK(r.agreement[3].name == "medial (published split)");
  CHECK(r.agreement[3].agreement.first.relativeError() == Approx(0.32).margin(3e-3));
  CHECK(r.firstPeak.force / run.bodyWeight == Approx(2.5).margin(0.01));
  CHECK(fs::exists(r.forcesCsv));
}

TEST_CASE("PressureMapColoursAreTheBarsAtKnownTriangles") {
  CHECK(pressureColour(0, 1e6) == kNoContactColour);
  CHECK(pressureColour(-5, 1e6) == kNoContactColour);
  CHECK(pressureColour(1e6, 1e6) == "#fde725");  // viridis' top: yellow
  CHECK(pressureColour(2e6, 1e6) == "#fde725");  // above the bar: its top
  CHECK(pressureColour(1, 1e6) == "#440154");    // just in contact: viridis' bottom
  CHECK(pressureColour(0.5e6, 1e6) == "#21918c"); // the middle anchor

  test::TempDir dir("knee pressure picture");
  const auto files = test::writeSyntheticKneeResults(dir.file("results"));
  const geometry::MeshFileData frame = geometry::readMeshFile(dir.file("results/cmc_knee_contact_vtp/knee_contact_0_casting.vtp"));
  const std::vector<double>& p = frame.cellData.at("pressure_Pa");
  REQUIRE(p.size() == 128);
  const PressureMapView view = topView(frame.mesh);
  CHECK(view.towardViewer_G.y() == Approx(1));  // the plate faces +y: seen from above
  CHECK(view.right_G.z() == Approx(1));
  const PressureMapPicture pic = pressureMapPicture(frame.mesh, p, view, 0);
  CHECK(pic.pMax == Approx(127e4));
  int grey = 0, top = 0;
  for (const auto& t : pic.triangles) {
    if (t.pressure == 0) grey += t.colour == kNoContactColour;
    if (t.pressure == Approx(127e4)) {
      top += t.colour == "#fde725";
      // Triangle 127 is the last square's upper triangle: x and z near +10 mm, so u = z and v = x are both near +10 mm.
      for (const auto& uv : t.uv) CHECK((uv[0] > 7 && uv[1] > 7));
    }
  }
  CHECK(grey == 1);
  CHECK(top == 1);
  const std::string svg = pressureMapSvg(pic);
  CHECK_THAT(svg, Catch::Contains("fill=\"#fde725\"") && Catch::Contains("fill=\"#d9d9d9\"") && Catch::Contains("pressure [MPa]"));
}

TEST_CASE("TheReportHasEverySectionWithItsPlotsAndBothPressurePictures") {
  test::TempDir dir("knee report sections");
  const test::SyntheticKneeRun run;
  const auto files = test::writeSyntheticKneeResults(dir.file("results"), run);
  const KneeGaitReportResult r = writeKneeGaitReport(optionsFor(files, run));
  const std::string html = readText(r.reportFile);
  for (const char* id : {"forces", "agreement", "pressure", "ligaments", "kinematics", "tracking", "excitations"})
    CHECK_THAT(html, Catch::Contains(std::string("id=\"") + id + "\""));
  std::size_t svgs = 0;
  for (std::size_t at = html.find("<svg"); at != std::string::npos; at = html.find("<svg", at + 1)) ++svgs;
  CHECK(svgs >= 4 + 2 + 1 + 6 + 1 + 1);  // forces, pressure maps, ligaments, kinematics, errors, excitations
  CHECK(html.find("<img") == std::string::npos);  // self-contained
  CHECK_THAT(html, Catch::Contains("MCLs") && Catch::Contains("PCLpm"));
  CHECK_THAT(html, Catch::Contains("knee_flex_r = -[knee_rot_r]"));
  CHECK_THAT(html, Catch::Contains("published split") && Catch::Contains("recomputed split") && Catch::Contains("Caveat"));
  CHECK_THAT(html, Catch::Contains("vasmed_r"));
  CHECK(html.find("knee_flex_r_reserve</text>") == std::string::npos);  // reserves are not muscles
  REQUIRE(r.pressurePictures.size() == 2);
  for (const auto& p : r.pressurePictures) CHECK(fs::exists(p));
  CHECK(r.notes.empty());
}

TEST_CASE("TheFluoroscopysShiftedAngleLabelsAreMappedByTheirExcursion") {
  test::TempDir dir("knee fluoroscopy");
  const auto files = test::writeSyntheticKneeResults(dir.file("results"));
  gait::GaitCycle cycle;
  cycle.start = 1, cycle.end = 2.2;
  const FluoroscopicKinematics k = readFluoroscopicKinematics(files.fluoroscopy, cycle);
  REQUIRE(k.coordinates.size() == 6);
  CHECK(k.coordinates[0] == "knee_flex_r");
  CHECK(k.values[0].front() == Approx(5));   // flexion, positive
  CHECK(k.values[0].back() == Approx(55));
  CHECK(k.values[1][25] == Approx(1.5));     // adduction from the column labelled knee_flex_r
  CHECK(k.values[2].front() == Approx(6));   // rotation from the one labelled knee_add_r
  CHECK(k.values[4].front() == Approx(42));  // knee_ty_r from knee_sup_r, in mm
  CHECK(k.percent.back() == Approx(100));
}

TEST_CASE("TheGrandChallengeFluoroscopyIsFlexionFiveToFiftyThreeDegrees") {
  const std::string file = test::realData("tka-grand-challenge-DM/experimental_data/fluoroscopy/Fluoroscopic Gait Data.sto");
  if (file.empty()) return;
  const FluoroscopicKinematics k = readFluoroscopicKinematics(file, gait::GaitCycle{});
  CHECK(k.mapping[0] == "knee_flex_r = -[knee_rot_r]");
  CHECK(k.values[0].front() == Approx(5.4).margin(0.1));  // heel strike
  CHECK(*std::max_element(k.values[0].begin(), k.values[0].end()) == Approx(53.2).margin(0.3));  // swing
  CHECK(*std::max_element(k.values[1].begin(), k.values[1].end()) < 2);                          // adduction within +-2 deg
}

TEST_CASE("VtpCellDataIsReadBackPerTriangle") {
  test::TempDir dir("vtp cell data");
  geometry::TriangleMesh m;
  m.vertices_B = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  m.triangles = {{0, 1, 2}, {1, 3, 2}};
  const std::vector<double> p{1.5, 2.5};
  geometry::writeVtp(dir.file("a.vtp"), m, Eigen::Isometry3d::Identity(), {{"pressure_Pa", &p}});
  const geometry::MeshFileData d = geometry::readMeshFile(dir.file("a.vtp"));
  REQUIRE(d.cellData.count("pressure_Pa"));
  CHECK(d.cellData.at("pressure_Pa") == p);
}

TEST_CASE("AMissingInputNamesTheFileAndWhatWritesIt") {
  test::TempDir dir("knee report bad input");
  const test::SyntheticKneeRun run;
  SECTION("no force outputs") {
    fs::create_directories(dir.file("empty"));
    KneeGaitReportOptions o;
    o.results = dir.file("empty");
    o.bodyWeight = 700;
    CHECK_THROWS_WITH(writeKneeGaitReport(o), Catch::Contains("NAME_forces.sto") && Catch::Contains("CMCTool") && Catch::Contains("empty"));
  }
  SECTION("no body weight") {
    const auto files = test::writeSyntheticKneeResults(dir.file("results"), run);
    KneeGaitReportOptions o = optionsFor(files, run);
    o.bodyWeight = NAN;
    CHECK_THROWS_WITH(writeKneeGaitReport(o), Catch::Contains("--body-weight"));
  }
  SECTION("a measured file that is not there") {
    const auto files = test::writeSyntheticKneeResults(dir.file("results"), run);
    KneeGaitReportOptions o = optionsFor(files, run);
    o.measuredFile = dir.file("nowhere.csv");
    CHECK_THROWS_WITH(writeKneeGaitReport(o), Catch::Contains("nowhere.csv"));
  }
  SECTION("optional files missing: the report says which and what writes them") {
    test::SyntheticKneeRun bare = run;
    bare.pressureMaps = false;
    const auto files = test::writeSyntheticKneeResults(dir.file("results"), bare);
    fs::remove(files.pErr);
    fs::remove(files.controls);
    const KneeGaitReportResult r = writeKneeGaitReport(optionsFor(files, bare));
    const std::string html = readText(r.reportFile);
    CHECK_THAT(html, Catch::Contains("cmc_knee_contact.pvd is not in the results folder"));
    CHECK_THAT(html, Catch::Contains("cmc_pErr.sto is not in the results folder (CMCTool writes it"));
    CHECK_THAT(html, Catch::Contains("cmc_controls.sto is not in the results folder"));
    CHECK(r.notes.size() == 3);
  }
  SECTION("a cycle the results do not cover is noted") {
    const auto files = test::writeSyntheticKneeResults(dir.file("results"), run);
    KneeGaitReportOptions o = optionsFor(files, run);
    o.cycleEnd = 3.0, o.toeOff = 1.9;
    const KneeGaitReportResult r = writeKneeGaitReport(o);
    REQUIRE_FALSE(r.notes.empty());
    CHECK_THAT(r.notes.front(), Catch::Contains("not the whole cycle"));
  }
}
