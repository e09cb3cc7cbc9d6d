#include "tools/KneeGaitReport.h"

#include "framework/Diagnostics.h"
#include "geometry/MeshReader.h"
#include "io/StorageReader.h"
#include "io/SvgPlot.h"
#include "io/WholeFile.h"
#include "tools/CMCReport.h"
#include "tools/PressureMapPicture.h"
#include "tools/TibiofemoralForces.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

namespace kneesim {

namespace fs = std::filesystem;

namespace {

constexpr double kAssumedStanceFraction = 0.62;  // normal walking's stance, Perry & Burnfield 2010 (ch. 1)

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return o;
}

std::string num(double v, int digits = 3) {
  if (!std::isfinite(v)) return "&ndash;";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

// The files of one run: BASE_forces.sto and its siblings.
struct RunFiles {
  std::string base, forces, kinematics, states, pErr, controls;
};

// A run's force outputs: NAME_forces.sto (CMCTool, ForwardTool), else NAME_outputs.sto (JointMechanicsTool).
const char* const kForceTables[] = {"_forces.sto", "_outputs.sto"};

RunFiles findRunFiles(const std::string& results) {
  RunFiles f;
  std::error_code ec;
  std::string suffix;
  if (fs::is_regular_file(results, ec)) {
    for (const char* s : kForceTables)
      if (endsWith(results, s)) suffix = s;
    if (suffix.empty())
      throw InputError(results + ": not a NAME_forces.sto; give the results folder or its NAME_forces.sto (written by CMCTool and ForwardTool)");
    f.forces = results;
  } else if (fs::is_directory(results, ec)) {
    std::vector<std::string> found;
    for (const char* s : kForceTables) {
      for (const auto& e : fs::directory_iterator(results, ec))
        if (e.is_regular_file() && endsWith(e.path().filename().string(), s)) found.push_back(e.path().string());
      suffix = s;
      if (!found.empty()) break;
    }
    std::sort(found.begin(), found.end());
    if (found.empty())
      throw InputError(results + ": no NAME_forces.sto in this folder: the force outputs (contact forces per region, ligament forces) that "
                       "CMCTool and ForwardTool write beside NAME_states.sto (JointMechanicsTool: NAME_outputs.sto); run the "
                       "co-simulation (examples/dm_gait_cmc/run_trial.sh, or kneesim run CMC_SETUP.xml) and give its results folder");
    if (found.size() > 1) {
      std::string list;
      for (const auto& p : found) list += "\n  " + p;
      throw InputError(results + ": several runs' force outputs in this folder; give one of them:" + list);
    }
    f.forces = found.front();
  } else {
    throw InputError(results + ": no such folder or file (give the co-simulation's results folder)");
  }
  f.base = f.forces.substr(0, f.forces.size() - suffix.size());
  auto sibling = [&](const char* s) {
    const std::string p = f.base + s;
    return fs::is_regular_file(p, ec) ? p : std::string();
  };
  f.kinematics = sibling("_Kinematics_q.sto");
  f.states = sibling("_states.sto");
  f.pErr = sibling("_pErr.sto");
  f.controls = sibling("_controls.sto");
  return f;
}

std::string fileName(const std::string& p) { return fs::path(p).filename().string(); }

// The samples of (t, f) inside the cycle, as (% cycle, f * scale).
io::PlotSeries overCycle(const std::string& name, const std::vector<double>& t, const std::vector<double>& f, const gait::GaitCycle& cycle,
                         double scale, bool dashed = false) {
  io::PlotSeries s{name, {}, {}, dashed};
  for (std::size_t i = 0; i < t.size() && i < f.size(); ++i)
    if (t[i] >= cycle.start - 1e-9 && t[i] <= cycle.end + 1e-9) {
      s.x.push_back(100 * (t[i] - cycle.start) / cycle.duration());
      s.y.push_back(f[i] * scale);
    }
  return s;
}

// One pressure map frame of a PVD: its time and VTP path.
struct PvdFrame {
  double time = 0;
  std::string vtp;
};

std::vector<PvdFrame> readPvd(const std::string& path) {
  std::vector<PvdFrame> frames;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot be read (the contact's pressure-map collection)");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t at = 0;
  auto attribute = [&](std::size_t from, std::size_t to, const std::string& key) -> std::string {
    const std::size_t k = text.find(key + "=\"", from);
    if (k == std::string::npos || k > to) return {};
    const std::size_t v = k + key.size() + 2, end = text.find('"', v);
    return end == std::string::npos ? std::string() : text.substr(v, end - v);
  };
  while ((at = text.find("<DataSet", at)) != std::string::npos) {
    const std::size_t end = text.find("/>", at);
    if (end == std::string::npos) break;
    const std::string t = attribute(at, end, "timestep"), file = attribute(at, end, "file");
    at = end;
    if (t.empty() || file.empty()) continue;
    try {
      frames.push_back({std::stod(t), (fs::path(path).parent_path() / file).string()});
    } catch (const std::exception&) {
      throw InputError(path + ": DataSet timestep '" + t + "' is not a number (a ParaView collection as ElasticFoundationContact writes it)");
    }
  }
  return frames;
}

const PvdFrame* nearestFrame(const std::vector<PvdFrame>& frames, double t) {
  const PvdFrame* best = nullptr;
  for (const PvdFrame& f : frames)
    if (!best || std::abs(f.time - t) < std::abs(best->time - t)) best = &f;
  return best;
}

// Ligament name of a bundle: its name without trailing digits (MCLs12 -> MCLs, PT3 -> PT).
std::string ligamentOf(const std::string& bundle) {
  std::size_t n = bundle.size();
  while (n > 1 && std::isdigit(static_cast<unsigned char>(bundle[n - 1]))) --n;
  return bundle.substr(0, n);
}

// A coordinate's column of a kinematics table: "NAME" (NAME_Kinematics_q.sto) or ".../NAME/value" (NAME_states.sto).
int coordinateColumn(const io::StorageTable& t, const std::string& name) {
  for (std::size_t c = 1; c < t.labels.size(); ++c)
    if (t.labels[c] == name || endsWith(t.labels[c], "/" + name + "/value")) return static_cast<int>(c);
  return -1;
}

bool isTranslation(const std::string& coordinate) {
  for (const char* axis : {"_tx", "_ty", "_tz"}) {
    const std::size_t at = coordinate.find(axis);
    if (at != std::string::npos && (at + 3 == coordinate.size() || coordinate[at + 3] == '_')) return true;
  }
  return false;
}

const char* const kKneeCoordinates[] = {"knee_flex_r", "knee_add_r", "knee_rot_r", "knee_tx_r", "knee_ty_r", "knee_tz_r"};

}  // namespace

void stancePeaks(const std::vector<double>& t, const std::vector<double>& f, const gait::GaitCycle& cycle, double toeOff, KneeStancePeak& first,
                 KneeStancePeak& second) {
  const double mid = cycle.start + 0.5 * (toeOff - cycle.start);
  first = second = KneeStancePeak{};
  for (std::size_t i = 0; i < t.size() && i < f.size(); ++i) {
    KneeStancePeak* half = t[i] >= cycle.start && t[i] <= mid ? &first : t[i] > mid && t[i] <= toeOff ? &second : nullptr;
    if (half && (!std::isfinite(half->force) || f[i] > half->force)) *half = {t[i], f[i]};
  }
}

KneeGaitReportResult writeKneeGaitReport(const KneeGaitReportOptions& opt) {
  if (!(opt.bodyWeight > 0))
    throw InputError("knee report: the body weight is needed for forces in BW (--body-weight N, --mass KG or --model MODEL.osim)");
  const RunFiles files = findRunFiles(opt.results);
  KneeGaitReportResult result;
  const std::string out = opt.outputFolder.empty() ? fs::path(files.forces).parent_path().string() : opt.outputFolder;
  io::createFolder(out, "the knee report");
  result.forcesCsv = (fs::path(out) / "tibiofemoral_forces.csv").string();
  result.reportFile = (fs::path(out) / "knee_report.html").string();

  // 1. The predicted forces, and the csv.
  const io::StorageTable forces = io::readStorage(files.forces);
  const std::string contact = tibiofemoralContactName(forces, opt.contact);
  const gait::KneeForces predicted = tibiofemoralForces(forces, contact);
  writeTibiofemoralForcesCsv(result.forcesCsv, predicted);
  const std::vector<double> time = forces.time();
  if (time.size() < 2) throw InputError(files.forces + ": " + std::to_string(time.size()) + " rows; the report needs the run over the gait cycle");

  // 2. The cycle.
  gait::GaitCycle& cycle = result.cycle;
  cycle.start = std::isfinite(opt.cycleStart) ? opt.cycleStart : time.front();
  cycle.end = std::isfinite(opt.cycleEnd) ? opt.cycleEnd : time.back();
  cycle.startFrom = std::isfinite(opt.cycleStart) ? "given" : "the results' first time";
  cycle.endFrom = std::isfinite(opt.cycleEnd) ? "given" : "the results' last time";
  if (!(cycle.end > cycle.start)) throw InputError("knee report: the gait cycle's end " + num(cycle.end) + " s is not after its start " + num(cycle.start) + " s");
  result.toeOffAssumed = !std::isfinite(opt.toeOff);
  result.toeOff = result.toeOffAssumed ? cycle.start + kAssumedStanceFraction * cycle.duration() : opt.toeOff;
  if (!(result.toeOff > cycle.start && result.toeOff < cycle.end))
    throw InputError("knee report: toe-off " + num(result.toeOff) + " s is outside the gait cycle " + num(cycle.start) + ".." + num(cycle.end) + " s");
  if (time.front() > cycle.start + 0.02 * cycle.duration() || time.back() < cycle.end - 0.02 * cycle.duration())
    result.notes.push_back(fileName(files.forces) + " covers " + num(time.front()) + ".." + num(time.back()) + " s, not the whole cycle " +
                           num(cycle.start) + ".." + num(cycle.end) + " s: a shorter (stopped?) run");
  stancePeaks(predicted.time, predicted.total, cycle, result.toeOff, result.firstPeak, result.secondPeak);
  const double bw = opt.bodyWeight;

  // 3. Measured forces and agreement.
  gait::MeasuredKneeForces measured;
  const bool haveMeasured = !opt.measuredFile.empty();
  if (haveMeasured) {
    measured = gait::readMeasuredKneeForces(opt.measuredFile);
    struct Pair {
      const char* name;
      const std::vector<double>& p;
      const std::vector<double>& t;
      const std::vector<double>& m;
    };
    const Pair pairs[] = {{"total", predicted.total, measured.recomputed.time, measured.recomputed.total},
                          {"medial (recomputed split)", predicted.medial, measured.recomputed.time, measured.recomputed.medial},
                          {"lateral (recomputed split)", predicted.lateral, measured.recomputed.time, measured.recomputed.lateral},
                          {"medial (published split)", predicted.medial, measured.published.time, measured.published.medial},
                          {"lateral (published split)", predicted.lateral, measured.published.time, measured.published.lateral}};
    double covered = 0;  // the measured samples' share of the cycle
    for (double t : measured.recomputed.time) covered += (t >= cycle.start && t <= cycle.end) ? 1 : 0;
    if (measured.recomputed.time.size() > 1) {
      const double dt = (measured.recomputed.time.back() - measured.recomputed.time.front()) / double(measured.recomputed.time.size() - 1);
      if (covered * dt < 0.8 * cycle.duration())
        result.notes.push_back(fileName(opt.measuredFile) + " covers " + num(100 * covered * dt / cycle.duration(), 0) + " % of the cycle " +
                               num(cycle.start) + ".." + num(cycle.end) + " s: are the results in the trial's own time (--cycle T0 T1)?");
    }
    try {
      for (const Pair& p : pairs)
        result.agreement.push_back({p.name, gait::compareKneeForces(predicted.time, p.p, p.t, p.m, cycle, result.toeOff, bw)});
    } catch (const InputError& e) {
      result.agreement.clear();
      result.notes.push_back(std::string("no agreement table: ") + e.what() + " (measured " + fileName(opt.measuredFile) + ")");
    }
  }

  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" << esc(opt.title) << " knee report</title>\n"
       << "<style>body{font-family:sans-serif;max-width:1000px;margin:auto}table{border-collapse:collapse;margin:6px 0}"
          "td,th{border:1px solid #ccc;padding:3px 7px;text-align:right}td:first-child,th:first-child{text-align:left}"
          ".note{color:#8a5a00}svg{display:block;margin:8px 0}table.small{font-size:13px}</style></head><body>\n";
  const std::string title = !opt.title.empty() ? opt.title : fs::path(files.forces).parent_path().filename().string();
  html << "<h1>" << esc(title) << ": knee co-simulation</h1>\n<p>Results <code>" << esc(files.forces) << "</code>; contact <code>" << esc(contact)
       << "</code>; gait cycle " << num(cycle.start) << " to " << num(cycle.end) << " s (" << esc(cycle.startFrom) << ", " << esc(cycle.endFrom)
       << "), toe-off " << num(result.toeOff) << " s"
       << (result.toeOffAssumed ? " (<span class=\"note\">assumed at 62 % of the cycle, normal walking's stance; give --toe-off</span>)" : "")
       << "; body weight " << num(bw, 1) << " N. Predicted forces: <code>" << fileName(result.forcesCsv)
       << "</code> (compression on the tibial insert along the tibia's long axis: minus the contact's "
          "REGION_casting_force_y).</p>\n";

  // Section 1: forces over the cycle.
  html << "<h2 id=\"forces\">Tibiofemoral contact forces</h2>\n";
  struct Component {
    const char* name;
    const std::vector<double>& predicted;
    const std::vector<double>* recomputed;
    const std::vector<double>* published;
  };
  const Component components[] = {{"total", predicted.total, haveMeasured ? &measured.recomputed.total : nullptr, nullptr},
                                  {"medial", predicted.medial, haveMeasured ? &measured.recomputed.medial : nullptr,
                                   haveMeasured ? &measured.published.medial : nullptr},
                                  {"lateral", predicted.lateral, haveMeasured ? &measured.recomputed.lateral : nullptr,
                                   haveMeasured ? &measured.published.lateral : nullptr}};
  for (const Component& c : components) {
    io::Plot plot{std::string(c.name) + " tibiofemoral force", "gait cycle [%]", "force [BW]", {}, {}};
    plot.series.push_back(overCycle("predicted", predicted.time, c.predicted, cycle, 1 / bw));
    if (c.recomputed)
      plot.series.push_back(overCycle(c.published ? "measured, recomputed" : "measured", measured.recomputed.time, *c.recomputed, cycle, 1 / bw, true));
    if (c.published) plot.series.push_back(overCycle("measured, published", measured.published.time, *c.published, cycle, 1 / bw, true));
    html << io::svgText(plot, 900, 360);
  }
  {
    io::Plot plot{"predicted tibiofemoral forces [N]", "gait cycle [%]", "force [N]", {}, {}};
    plot.series.push_back(overCycle("total", predicted.time, predicted.total, cycle, 1));
    plot.series.push_back(overCycle("medial", predicted.time, predicted.medial, cycle, 1));
    plot.series.push_back(overCycle("lateral", predicted.time, predicted.lateral, cycle, 1));
    if (haveMeasured) plot.series.push_back(overCycle("measured total", measured.recomputed.time, measured.recomputed.total, cycle, 1, true));
    html << io::svgText(plot, 900, 360);
  }
  html << "<p>Predicted stance peaks of the total: first " << num(result.firstPeak.force, 0) << " N (" << num(result.firstPeak.force / bw, 2)
       << " BW) at " << num(100 * (result.firstPeak.time - cycle.start) / cycle.duration(), 1) << " %, second " << num(result.secondPeak.force, 0)
       << " N (" << num(result.secondPeak.force / bw, 2) << " BW) at " << num(100 * (result.secondPeak.time - cycle.start) / cycle.duration(), 1)
       << " % of the cycle.</p>\n";

  // Section 2: agreement.
  html << "<h2 id=\"agreement\">Agreement with the implant</h2>\n";
  if (!haveMeasured) {
    html << "<p class=\"note\">No measured forces given (--measured FORCES.csv).</p>\n";
  } else if (result.agreement.empty()) {
    html << "<p class=\"note\">" << esc(result.notes.back()) << "</p>\n";
  } else {
    html << "<table class=\"small\"><tr><th>force</th><th>samples</th><th>RMS error [BW]</th><th>R&sup2;</th>"
            "<th>1st peak [BW] predicted / measured</th><th>error</th><th>at [% cycle] predicted / measured</th>"
            "<th>2nd peak [BW] predicted / measured</th><th>error</th><th>at [% cycle] predicted / measured</th></tr>\n";
    auto peak = [](double v) { return v >= 0 ? num(v, 2) : std::string("&ndash;"); };  // < 0: no sample in that half of stance
    for (const KneeForceAgreementRow& r : result.agreement) {
      const gait::ForceAgreement& a = r.agreement;
      html << "<tr><td>" << esc(r.name) << "</td><td>" << a.samples << "</td><td>" << num(a.rmsErrorBW) << "</td><td>" << num(a.r2) << "</td>";
      for (const gait::PeakAgreement* p : {&a.first, &a.second})
        html << "<td>" << peak(p->predicted) << " / " << peak(p->measured) << "</td><td>"
             << (p->measured > 0 && p->predicted >= 0 ? (p->relativeError() >= 0 ? "+" : "") + num(100 * p->relativeError(), 1) + " %" : "&ndash;")
             << "</td><td>" << num(p->predictedPercent, 1) << " / " << num(p->measuredPercent, 1) << "</td>";
      html << "</tr>\n";
    }
    html << "</table>\n<p>Over the measured samples of the cycle, the prediction interpolated linearly; R&sup2; is the squared Pearson "
            "correlation; peaks are the largest forces of the first and second half of stance. Measured: <code>"
         << esc(fileName(opt.measuredFile)) << "</code>";
    for (const std::string& line : measured.provenance) html << " (" << esc(line) << ")";
    html << ".</p>\n<p class=\"note\">Caveat (shared data README): the measured total (medial + lateral) is reliable. The published "
            "medial/lateral split appears to use M_VV in the wrong unit; the recomputed split (medial = &minus;0.876 F_ML + 0.494 F_SI "
            "&minus; 18.9 M_VV, M_VV in N m) is the likely correct one. Judge the total first; medial and lateral are shown against "
            "both splits.</p>\n";
  }

  // Section 3: pressure maps at the predicted peaks.
  html << "<h2 id=\"pressure\">Pressure on the insert at the predicted peaks</h2>\n";
  const std::string pvd = files.base + "_" + contact + ".pvd";
  std::error_code ec;
  if (!fs::is_regular_file(pvd, ec)) {
    result.notes.push_back(fileName(pvd) + " is not in the results folder (the contact's pressure maps, written with the force outputs by "
                           "CMCTool, and by ForwardTool with a visualization interval)");
    html << "<p class=\"note\">" << esc(result.notes.back()) << ".</p>\n";
  } else {
    const std::vector<PvdFrame> frames = readPvd(pvd);
    struct Shot {
      const char* name;
      KneeStancePeak peak;
      const PvdFrame* frame;
      geometry::MeshFileData data;
    };
    std::vector<Shot> shots;
    for (const auto& [name, peak] : {std::pair<const char*, KneeStancePeak>{"first", result.firstPeak}, {"second", result.secondPeak}}) {
      const PvdFrame* frame = std::isfinite(peak.time) ? nearestFrame(frames, peak.time) : nullptr;
      if (!frame) {
        result.notes.push_back(std::string("no pressure map for the ") + name + " peak: " + fileName(pvd) + " lists no frame" +
                               (std::isfinite(peak.time) ? "" : " (no predicted peak in this half of stance)"));
        html << "<p class=\"note\">" << esc(result.notes.back()) << ".</p>\n";
        continue;
      }
      geometry::MeshFileData data;
      try {
        data = geometry::readMeshFile(frame->vtp);
      } catch (const std::exception& e) {
        throw InputError(frame->vtp + " (listed in " + pvd + "): " + e.what());
      }
      if (!data.cellData.count("pressure_Pa"))
        throw InputError(frame->vtp + ": no pressure_Pa cell array (ElasticFoundationContact writes it per casting triangle)");
      shots.push_back({name, peak, frame, std::move(data)});
    }
    double pMax = 0;
    for (const Shot& s : shots)
      for (double p : s.data.cellData.at("pressure_Pa"))
        if (std::isfinite(p)) pMax = std::max(pMax, p);
    html << "<div style=\"display:flex;flex-wrap:wrap\">\n";
    for (const Shot& s : shots) {
      std::vector<PressureMapMarker> markers;
      const auto row = static_cast<std::size_t>(std::lower_bound(time.begin(), time.end(), s.frame->time) - time.begin());
      for (const char* region : {"medial", "lateral"}) {
        const std::string cop = contact + "." + region + "_cop_";
        if (forces.columnIndex(cop + "x") < 0 || row >= time.size()) continue;
        const geometry::Vec3 p(forces.rows[row][forces.columnIndex(cop + "x")], forces.rows[row][forces.columnIndex(cop + "y")],
                               forces.rows[row][forces.columnIndex(cop + "z")]);
        if (p.norm() > 0) markers.push_back({p, std::string(region) + " COP"});
      }
      PressureMapPicture pic = pressureMapPicture(s.data.mesh, s.data.cellData.at("pressure_Pa"), topView(s.data.mesh), pMax, markers);
      std::ostringstream t;
      t << s.name << " peak: " << std::fixed << std::setprecision(2) << s.peak.force / bw << " BW at " << std::setprecision(1)
        << 100 * (s.peak.time - cycle.start) / cycle.duration() << " % (frame t = " << std::setprecision(3) << s.frame->time << " s)";
      pic.title = t.str();
      pic.rightLabel = "+z ground (lateral, right knee)";
      pic.upLabel = "+x ground (anterior)";
      const std::string svg = pressureMapSvg(pic);
      const std::string file = (fs::path(out) / (std::string("knee_report_pressure_") + s.name + "_peak.svg")).string();
      io::writeWholeFile(file, svg);
      result.pressurePictures.push_back(file);
      html << "<div>" << svg << "</div>\n";
    }
    html << "</div>\n<p>Top view along the insert's mean surface normal (the tibia's long axis), casting triangles coloured by pressure; "
            "the same colour bar for both; circles: the regions' centres of pressure (COP). Frames: <code>"
         << esc(fileName(pvd)) << "</code> (" << frames.size() << " frames), the nearest to each peak.</p>\n";
  }

  // Section 4: ligaments.
  html << "<h2 id=\"ligaments\">Ligament forces</h2>\n";
  {
    std::map<std::string, std::vector<std::string>> ligaments;  // ligament -> its bundles' force columns
    std::vector<std::string> order;
    for (std::size_t c = 1; c < forces.labels.size(); ++c) {
      const std::string& l = forces.labels[c];
      if (!endsWith(l, ".strain")) continue;
      const std::string bundle = l.substr(0, l.size() - 7);
      if (forces.columnIndex(bundle + ".force") < 0 || forces.columnIndex(bundle + ".strain_rate") < 0) continue;
      const std::string lig = ligamentOf(bundle);
      if (!ligaments.count(lig)) order.push_back(lig);
      ligaments[lig].push_back(bundle + ".force");
    }
    if (order.empty()) {
      html << "<p class=\"note\">No ligament bundles (Blankevoort1991Ligament: NAME.strain, NAME.force) in " << esc(fileName(files.forces)) << ".</p>\n";
    } else {
      std::ostringstream table;
      table << "<table><tr><th>ligament</th><th>bundles</th><th>peak [N]</th><th>at [% cycle]</th><th>mean [N]</th></tr>\n";
      std::vector<std::pair<double, io::PlotSeries>> series;  // peak, curve
      for (const std::string& lig : order) {
        std::vector<double> sum(time.size(), 0.0);
        for (const std::string& col : ligaments[lig]) {
          const int k = forces.columnIndex(col);
          for (std::size_t i = 0; i < time.size(); ++i) sum[i] += forces.rows[i][static_cast<std::size_t>(k)];
        }
        io::PlotSeries s = overCycle(lig, time, sum, cycle, 1);
        double peak = -1, at = NAN, mean = 0;
        for (std::size_t i = 0; i < s.y.size(); ++i) {
          mean += s.y[i] / static_cast<double>(s.y.size());
          if (s.y[i] > peak) peak = s.y[i], at = s.x[i];
        }
        table << "<tr><td>" << esc(lig) << "</td><td>" << ligaments[lig].size() << "</td><td>" << num(peak, 1) << "</td><td>" << num(at, 1)
              << "</td><td>" << num(mean, 1) << "</td></tr>\n";
        series.emplace_back(peak, std::move(s));
      }
      // Ligaments far stronger than the rest (DM's patellar tendon: ten times the collaterals) get a plot of their own,
      // so the others stay readable: the (at most 3) largest peaks, when the next is under a quarter of the last of them.
      std::vector<double> peaks;
      for (const auto& [peak, s] : series) peaks.push_back(peak);
      std::sort(peaks.rbegin(), peaks.rend());
      double split = 1e300;
      for (std::size_t k = 0; k < 3 && k + 1 < peaks.size(); ++k)
        if (peaks[k] > 4 * peaks[k + 1]) {
          split = peaks[k + 1];
          break;
        }
      io::Plot strong{"ligament forces (bundles summed): the strongest", "gait cycle [%]", "force [N]", {}, {}};
      io::Plot plot{"ligament forces (bundles summed)", "gait cycle [%]", "force [N]", {}, {}};
      for (auto& [peak, s] : series) (peak > split ? strong : plot).series.push_back(std::move(s));
      for (const io::Plot* p : {&strong, &plot})
        if (!p->series.empty()) html << io::svgText(*p, 900, std::max(420, 60 + 14 * static_cast<int>(p->series.size())));
      html << table.str() << "</table>\n";
    }
  }

  // Section 5: secondary kinematics.
  html << "<h2 id=\"kinematics\">Secondary knee kinematics</h2>\n";
  {
    const std::string kinFile = !files.kinematics.empty() ? files.kinematics : files.states;
    FluoroscopicKinematics fluoro;
    if (!opt.fluoroscopyFile.empty()) fluoro = readFluoroscopicKinematics(opt.fluoroscopyFile, cycle);
    if (kinFile.empty()) {
      result.notes.push_back(fileName(files.base) + "_Kinematics_q.sto (or _states.sto) is not in the results folder (CMCTool writes both; "
                             "ForwardTool the states)");
      html << "<p class=\"note\">" << esc(result.notes.back()) << ".</p>\n";
    } else {
      const io::StorageTable kin = io::readStorage(kinFile);
      html << "<p>Predicted: <code>" << esc(fileName(kinFile)) << "</code>";
      if (!opt.fluoroscopyFile.empty()) {
        html << "; fluoroscopy: <code>" << esc(fileName(opt.fluoroscopyFile)) << "</code>, columns mapped ";
        for (std::size_t k = 0; k < fluoro.mapping.size(); ++k) html << (k ? ", " : "") << esc(fluoro.mapping[k]);
        html << ". The fluoroscopic frames are the implant components' and the model's are its joint frames: offsets differ, so compare "
                "shapes and ranges (the shaded band is the fluoroscopic range), for plausibility";
      }
      html << ".</p>\n<table><tr><th>coordinate</th><th>unit</th><th>predicted min</th><th>max</th><th>range</th><th>fluoroscopy min</th><th>max</th>"
              "<th>range</th></tr>\n";
      std::ostringstream plots;
      for (const char* c : kKneeCoordinates) {
        const int col = coordinateColumn(kin, c);
        if (col < 0) continue;
        const bool translation = isTranslation(c);
        const double scale = translation ? 1e3 : (kin.inDegrees ? 1.0 : 180 / M_PI);
        std::vector<double> v;
        for (const auto& row : kin.rows) v.push_back(row[static_cast<std::size_t>(col)]);
        io::Plot plot{c, "gait cycle [%]", translation ? "translation [mm]" : "angle [deg]", {}, {}};
        plot.series.push_back(overCycle("predicted", kin.time(), v, cycle, scale));
        const auto& p = plot.series.back().y;
        const double pMin = p.empty() ? NAN : *std::min_element(p.begin(), p.end()), pMax = p.empty() ? NAN : *std::max_element(p.begin(), p.end());
        double fMin = NAN, fMax = NAN;
        const auto it = std::find(fluoro.coordinates.begin(), fluoro.coordinates.end(), c);
        if (it != fluoro.coordinates.end()) {
          const auto& f = fluoro.values[static_cast<std::size_t>(it - fluoro.coordinates.begin())];
          fMin = *std::min_element(f.begin(), f.end()), fMax = *std::max_element(f.begin(), f.end());
          plot.series.push_back({"fluoroscopy", fluoro.percent, f, true});
          plot.bands.push_back({0, 100, fMin, fMax, "fluoroscopic range"});
        }
        html << "<tr><td>" << c << "</td><td>" << (translation ? "mm" : "deg") << "</td><td>" << num(pMin, 2) << "</td><td>" << num(pMax, 2)
             << "</td><td>" << num(pMax - pMin, 2) << "</td><td>" << num(fMin, 2) << "</td><td>" << num(fMax, 2) << "</td><td>" << num(fMax - fMin, 2)
             << "</td></tr>\n";
        plots << io::svgText(plot, 480, 300);
      }
      html << "</table>\n<div style=\"display:flex;flex-wrap:wrap\">" << plots.str() << "</div>\n";
    }
  }

  // Section 6: tracking errors.
  html << "<h2 id=\"tracking\">Tracking errors</h2>\n";
  if (files.pErr.empty()) {
    result.notes.push_back(fileName(files.base) + "_pErr.sto is not in the results folder (CMCTool writes it: desired minus simulated, per tracked coordinate)");
    html << "<p class=\"note\">" << esc(result.notes.back()) << ".</p>\n";
  } else {
    const io::StorageTable pErr = io::readStorage(files.pErr);
    io::Plot plot{"tracking errors (desired - simulated)", "gait cycle [%]", "error [deg or mm]", {}, {}};
    html << "<table><tr><th>coordinate</th><th>RMS</th><th>peak |error|</th><th>unit</th></tr>\n";
    for (std::size_t c = 1; c < pErr.labels.size(); ++c) {
      const std::string& task = pErr.labels[c];
      const bool translation = isTranslation(task);
      const double scale = translation ? 1e3 : 180 / M_PI;
      io::PlotSeries s = overCycle(task, pErr.time(), pErr.column(task), cycle, scale);
      double rms = 0, peak = 0;
      for (double e : s.y) rms += e * e / static_cast<double>(s.y.size()), peak = std::max(peak, std::abs(e));
      html << "<tr><td>" << esc(task) << "</td><td>" << num(std::sqrt(rms)) << "</td><td>" << num(peak) << "</td><td>" << (translation ? "mm" : "deg")
           << "</td></tr>\n";
      plot.series.push_back(std::move(s));
    }
    html << "</table>\n" << io::svgText(plot, 900, std::max(420, 60 + 14 * static_cast<int>(plot.series.size())));
  }

  // Section 7: excitations.
  html << "<h2 id=\"excitations\">Muscle excitations</h2>\n";
  if (files.controls.empty()) {
    result.notes.push_back(fileName(files.base) + "_controls.sto is not in the results folder (CMCTool writes it: the excitations and controls)");
    html << "<p class=\"note\">" << esc(result.notes.back()) << ".</p>\n";
  } else {
    const io::StorageTable controls = io::readStorage(files.controls);
    io::Plot right{"muscle excitations, right", "gait cycle [%]", "excitation", {}, {}}, left{"muscle excitations, left", "gait cycle [%]", "excitation", {}, {}},
        other{"muscle excitations", "gait cycle [%]", "excitation", {}, {}};
    bool anyMuscleOutput = false;
    for (std::size_t c = 1; c < controls.labels.size(); ++c) anyMuscleOutput |= forces.columnIndex(controls.labels[c] + ".activation") >= 0;
    for (std::size_t c = 1; c < controls.labels.size(); ++c) {
      const std::string& name = controls.labels[c];
      // Muscles: those with activation outputs; without any (no muscle outputs recorded), the non-residual, non-reserve actuators.
      const bool muscle = anyMuscleOutput ? forces.columnIndex(name + ".activation") >= 0 : actuatorRole(name, false, {}) == ActuatorRole::Other;
      if (!muscle) continue;
      io::Plot& plot = endsWith(name, "_r") ? right : endsWith(name, "_l") ? left : other;
      plot.series.push_back(overCycle(name, controls.time(), controls.column(name), cycle, 1));
    }
    for (const io::Plot* p : {&right, &left, &other})
      if (!p->series.empty()) html << io::svgText(*p, 900, std::max(420, 60 + 14 * static_cast<int>(p->series.size())));
    if (right.series.empty() && left.series.empty() && other.series.empty()) html << "<p class=\"note\">No muscle in " << esc(fileName(files.controls)) << ".</p>\n";
  }

  // Notes and files.
  html << "<h2 id=\"notes\">Notes</h2>\n<ul>\n";
  for (const std::string& n : result.notes) html << "<li class=\"note\">" << esc(n) << "</li>\n";
  if (result.notes.empty()) html << "<li>none</li>\n";
  html << "</ul>\n</body></html>\n";
  io::writeWholeFile(result.reportFile, html.str());
  return result;
}

}  // namespace kneesim
