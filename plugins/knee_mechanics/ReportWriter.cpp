#include "ReportWriter.h"

#include "io/SvgPlot.h"
#include "io/WholeFile.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

namespace kneesim::knee {

namespace fs = std::filesystem;
using io::Plot;
using io::PlotSeries;
using io::writeSvg;

namespace {

constexpr double kDeg = M_PI / 180.0;

int column(const ReportData& d, const std::string& label) {
  for (std::size_t i = 0; i < d.outputLabels.size(); ++i)
    if (d.outputLabels[i] == label) return static_cast<int>(i);
  return -1;
}

// Names of forces that publish `channel` (e.g. "strain" for ligaments, "contact_area" for contacts).
std::vector<std::string> forcesWith(const ReportData& d, const std::string& channel) {
  std::vector<std::string> out;
  const std::string suffix = "." + channel;
  for (const auto& l : d.outputLabels)
    if (l.size() > suffix.size() && l.compare(l.size() - suffix.size(), suffix.size(), suffix) == 0) out.push_back(l.substr(0, l.size() - suffix.size()));
  return out;
}

std::vector<double> series(const ReportData& d, const std::string& label, double scale = 1) {
  std::vector<double> y;
  const int c = column(d, label);
  for (const auto& f : d.frames) y.push_back(c < 0 ? NAN : f.outputs[static_cast<std::size_t>(c)] * scale);
  return y;
}

std::vector<double> flexionAxis(const ReportData& d) {
  std::vector<double> x;
  for (const auto& f : d.frames) x.push_back(f.flexionDeg);
  return x;
}

int freeIndex(const ReportData& d, const std::string& name) {
  for (std::size_t i = 0; i < d.freeNames.size(); ++i)
    if (d.freeNames[i] == name) return static_cast<int>(i);
  return -1;
}

// Value of a free coordinate (deg or mm) at the frame nearest `flexion`, NaN if absent.
double freeAt(const ReportData& d, const std::string& name, double flexion) {
  const int i = freeIndex(d, name);
  if (i < 0 || d.frames.empty()) return NAN;
  const FrameRecord* best = &d.frames.front();
  for (const auto& f : d.frames)
    if (std::abs(f.flexionDeg - flexion) < std::abs(best->flexionDeg - flexion)) best = &f;
  if (std::abs(best->flexionDeg - flexion) > 2.6) return NAN;
  const double v = best->freeValues[static_cast<std::size_t>(i)];
  return d.freeRotational[static_cast<std::size_t>(i)] ? v / kDeg : v * 1000;
}

double outputAt(const ReportData& d, const std::string& label, double flexion) {
  const int c = column(d, label);
  if (c < 0 || d.frames.empty()) return NAN;
  const FrameRecord* best = &d.frames.front();
  for (const auto& f : d.frames)
    if (std::abs(f.flexionDeg - flexion) < std::abs(best->flexionDeg - flexion)) best = &f;
  return best->outputs[static_cast<std::size_t>(c)];
}

// Drawer tests: "anterior-posterior" (secondary coordinates free) and "anterior-posterior-held" (some held, as in an
// apparatus that holds the foot); both measure anterior translation.
bool isDrawer(const LaxityCurve& c) { return c.test.compare(0, 18, "anterior-posterior") == 0; }
// The displacement a laxity point reports in its test's measure: mm for the drawer, deg otherwise.
double measureOf(const LaxityCurve& c, const LaxityPoint& p) {
  return isDrawer(c) ? p.anteriorMm : c.test == "varus-valgus" ? p.adductionDeg : p.internalDeg;
}
// Total laxity (max load minus min load displacement) of a curve, in the test's measure.
double totalLaxity(const LaxityCurve& c) {
  if (c.points.empty()) return NAN;
  return measureOf(c, c.points.back()) - measureOf(c, c.points.front());
}
const LaxityCurve* findCurve(const ReportData& d, const std::string& test, double flexion) {
  for (const auto& c : d.laxity)
    if (c.test == test && std::abs(c.flexionDeg - flexion) < 1e-6) return &c;
  return nullptr;
}

std::string html(const std::string& text) {
  std::string out;
  for (char ch : text) out += ch == '<' ? "&lt;" : ch == '>' ? "&gt;" : ch == '&' ? "&amp;" : std::string(1, ch);
  return out;
}

std::string f1(double v, int digits = 1) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

}  // namespace

// The published numbers the checks compare with. Each check states its source, what the source reports
// (mean +- SD where it gives one) and the accepted range; none is widened to make a model pass.
namespace published {
// Anterior tibial translation under a 90 N anterior force, 12 cadaver knees, mean and SD [mm], at 0, 30, 90 deg:
// Knee Surg Sports Traumatol Arthrosc 2020; 28(4):1159-1168 (doi:10.1007/s00167-019-05839-y), Table 1.
struct MeanSd { double angle, mean, sd; };
const std::vector<MeanSd> kAnteriorIntact90N = {{0, 4.0, 1.4}, {30, 6.0, 2.5}, {90, 3.7, 2.3}};
const std::vector<MeanSd> kAnteriorAclCut90N = {{0, 10.0, 2.9}, {30, 12.9, 2.5}, {90, 7.7, 2.5}};
// Total AP laxity (mean) [mm] at +-200 N: Markolf, Kochan & Amstutz 1984 (JBJS 66-A:242), 35 patients without an
// ACL, each against his own uninjured knee: paired increase +3.1 mm (+39 %) at full extension, +5.5 mm (+57 %) at
// 20 deg, +2.5 mm (+34 %) at 90 deg. The uninjured knees' totals are increase / fraction (7.9, 9.6, 7.4 mm), the
// ACL-absent ones increase * (1 + 1/fraction) (11.0, 15.1, 9.9 mm): the same apparatus, protocol and load for both.
// (Markolf et al. 1978's 3.7 / 5.5 / 4.8 mm for 49 normal subjects are no longer the intact reference: its abstract
// does not state the load; models/generated_knee/README.md, revision 5, keeps that comparison.)
const std::vector<MeanSd> kTotalApIntact200N = {{0, 3.1 / 0.39, 0}, {20, 5.5 / 0.57, 0}, {90, 2.5 / 0.34, 0}};
const std::vector<MeanSd> kTotalApAclAbsent200N = {{0, 3.1 * (1 + 1 / 0.39), 0}, {20, 5.5 * (1 + 1 / 0.57), 0}, {90, 2.5 * (1 + 1 / 0.34), 0}};
}  // namespace published

namespace {

// Displacement of a laxity curve at load `load` (signed), linearly interpolated; NaN outside the tested range.
double displacementAt(const LaxityCurve& c, double load) {
  for (std::size_t i = 1; i < c.points.size(); ++i) {
    const LaxityPoint &a = c.points[i - 1], &b = c.points[i];
    if (load >= a.load - 1e-9 && load <= b.load + 1e-9 && b.load > a.load)
      return measureOf(c, a) + (measureOf(c, b) - measureOf(c, a)) * (load - a.load) / (b.load - a.load);
  }
  return NAN;
}
bool hasLigament(const ReportData& d, const std::string& prefix) {
  for (const auto& l : forcesWith(d, "strain"))
    if (l.compare(0, prefix.size(), prefix) == 0) return true;
  return false;
}

}  // namespace

std::vector<ValidationCheck> validate(const ReportData& d) {
  std::vector<ValidationCheck> out;
  const bool acl = hasLigament(d, "ACL");
  const std::string knee = acl ? "intact knee (model has an ACL)" : "ACL-deficient knee (no ACL, as thesis ch. 5)";

  // Passive flexion converged everywhere (the tool's tolerances).
  int failed = 0;
  for (const auto& f : d.frames) failed += f.result.converged ? 0 : 1;
  out.push_back({"Quasi-static equilibrium at every passive-flexion frame", "PassiveMechanicsTool tolerances",
                 "residual force < " + f1(d.forceTolerance, 3) + " N and moment < " + f1(d.momentTolerance, 4) + " N m at every frame",
                 std::to_string(failed) + " of " + std::to_string(d.frames.size()) + " frames not converged", failed == 0 && !d.frames.empty()});

  // Secondary kinematics.
  const double rot0 = freeAt(d, "knee_rot_r", 0), rot20 = freeAt(d, "knee_rot_r", 20), rot40 = freeAt(d, "knee_rot_r", 40),
               rot90 = freeAt(d, "knee_rot_r", 90);
  if (std::isfinite(rot0) && std::isfinite(rot20)) {
    const double change = rot20 - rot0;
    out.push_back({"Screw-home: internal tibial rotation from 0 to 20 deg flexion (= external rotation over the last 20 deg of extension)",
                   "Freeman & Pinskerova 2003, CORR 410:35 (MRI): from full extension to 10-30 deg, tibial internal rotation is coupled with "
                   "flexion; Wilson et al. 2000, J Biomech 33:465: every one of 15 cadaver knees rotated internally with flexion",
                   "internal (> 0.5 deg), at most 12 deg", f1(change) + " deg", change > 0.5 && change <= 12});
  }
  if (std::isfinite(rot0) && std::isfinite(rot40)) {
    const double change = rot40 - rot0, mean = 11.55, sd = 3.20;
    out.push_back({"Tibial internal rotation from 0 to 40 deg flexion",
                   "Chen, Yang, Dong & Wang 2014, J Orthop Surg Res 9:65: kinematic MRI of 30 healthy knees, internal rotation 11.55 +- 3.20 deg "
                   "over 0-40 deg of flexion",
                   "mean +- 2 SD: " + f1(mean - 2 * sd) + " to " + f1(mean + 2 * sd) + " deg", f1(change) + " deg",
                   change >= mean - 2 * sd && change <= mean + 2 * sd});
  }
  if (std::isfinite(rot0) && std::isfinite(rot90)) {
    const double change = rot90 - rot0;
    out.push_back({"Tibial internal rotation with passive flexion, 0 to 90 deg",
                   "Wilson et al. 2000, J Biomech 33:465 (15 cadaver knees, all rotated internally with flexion); Freeman & Pinskerova 2003: "
                   "over 10-120 deg the lateral condyle rolls back, the medial does not, so the tibia rotates internally",
                   "internal, plausibility band 5 to 30 deg (the sources give the direction, not one number)", f1(change) + " deg",
                   change >= 5 && change <= 30});
  }

  // Anterior translation under 90 N: like with like (intact or ACL-sectioned cadaver knees).
  for (const auto& p : acl ? published::kAnteriorIntact90N : published::kAnteriorAclCut90N)
    if (const LaxityCurve* c = findCurve(d, "anterior-posterior", p.angle)) {
      const double v = displacementAt(*c, 90) - displacementAt(*c, 0);
      if (!std::isfinite(v)) continue;
      out.push_back({"Anterior tibial translation under 90 N at " + f1(p.angle, 0) + " deg, " + knee,
                     std::string("KSSTA 2020;28:1159 (doi:10.1007/s00167-019-05839-y) Table 1, 12 cadaver knees, ") +
                         (acl ? "intact: " : "ACL cut: ") + f1(p.mean) + " +- " + f1(p.sd) + " mm",
                     "mean +- 2 SD: " + f1(std::max(0.0, p.mean - 2 * p.sd)) + " to " + f1(p.mean + 2 * p.sd) + " mm", f1(v) + " mm",
                     v >= p.mean - 2 * p.sd && v <= p.mean + 2 * p.sd});
    }
  // Total AP laxity at +-200 N: Markolf 1984, uninjured or ACL-absent knees. Means only; accepted +-50 % (Markolf 1978
  // found individual right-left differences of 26-35 % in laxity).
  // Markolf's apparatus held the foot (his 1984 paper reports AP laxity "in all tested positions of the foot": neutral and
  // rotated), so the drawer with the tibial rotation held ("anterior-posterior-held") is the like-for-like test; without
  // it the free drawer is used and the row says so.
  const double apLoad = 200;
  for (const auto& p : acl ? published::kTotalApIntact200N : published::kTotalApAclAbsent200N) {
    const LaxityCurve* c = findCurve(d, "anterior-posterior-held", p.angle);
    const bool held = c != nullptr;
    if (!c) c = findCurve(d, "anterior-posterior", p.angle);
    if (c) {
      const double v = displacementAt(*c, apLoad) - displacementAt(*c, -apLoad);
      if (!std::isfinite(v)) continue;
      out.push_back({"Total anterior-posterior laxity at " + f1(p.angle, 0) + " deg (+-" + f1(apLoad, 0) + " N), " + knee,
                     std::string("Markolf et al. 1984, JBJS 66-A:242, in vivo at +-200 N: ") +
                         (acl ? "the uninjured knees of 35 patients whose other knee had no ACL, mean "
                              : "35 knees without an ACL, mean ") + f1(p.mean) +
                         " mm (from the reported paired increase and its percentage)",
                     "mean +- 50 %: " + f1(0.5 * p.mean) + " to " + f1(1.5 * p.mean) + " mm",
                     f1(v) + " mm" + (held ? " (tibial rotation held, as the source's foot holder)" : " (tibial rotation free; the source held the foot)"),
                     v >= 0.5 * p.mean && v <= 1.5 * p.mean});
    }
  }
  if (const LaxityCurve* c = findCurve(d, "varus-valgus", 0)) {
    const double v = totalLaxity(*c);
    out.push_back({"Total varus-valgus laxity at full extension (+-10 N m)",
                   std::string("Markolf et al. 1978: mean 6.7 deg at full extension, normal knees") +
                       (acl ? "" : " (intact-knee data: the ACL is a secondary varus-valgus restraint; no ACL-absent number found)"),
                   "6.7 deg mean; accepted 0.5x to 2x", f1(v) + " deg", v >= 3.35 && v <= 13.4});
  }
  if (const LaxityCurve* c = findCurve(d, "internal-external", 30)) {
    const double v = totalLaxity(*c), mean = acl ? 12.1 + 10.1 : 15.7 + 12.9;
    out.push_back({"Total internal-external laxity at 30 deg (+-5 N m), " + knee,
                   std::string("Komzak et al. 2013, The Knee 20:551, cadaver knees at 30 deg (rollimeter, clinical torque): ") +
                       (acl ? "intact IR 12.1 + ER 10.1" : "ACL cut IR 15.7 + ER 12.9") + " = " + f1(mean) + " deg",
                   f1(mean) + " deg; accepted 0.5x to 2x", f1(v) + " deg", v >= 0.5 * mean && v <= 2 * mean});
  }
  // Ligament length changes (qualitative, widely reported): PCL tightens and the posterior capsule and LCL slacken with flexion.
  auto strainChange = [&](const std::string& lig) { return outputAt(d, lig + ".strain", 90) - outputAt(d, lig + ".strain", 0); };
  const double pcl = strainChange("aPCL"), lcl = strainChange("LCL"), cap = strainChange("lCAP");
  if (std::isfinite(pcl) && std::isfinite(lcl) && std::isfinite(cap))
    out.push_back({"Ligament length change 0 to 90 deg: aPCL lengthens; LCL and posterior capsule shorten",
                   "PCL anterolateral bundle tight in flexion (e.g. Amis et al. 2003); LCL slackens with flexion (e.g. LaPrade 2003; Wilson 1998)",
                   "aPCL > 0, LCL < 0, lCAP < 0",
                   "aPCL " + f1(pcl * 100) + "%, LCL " + f1(lcl * 100) + "%, lCAP " + f1(cap * 100) + "% strain",
                   pcl > 0 && lcl < 0 && cap < 0});
  if (acl) {
    const double am = strainChange("ACLam");
    if (std::isfinite(am) && std::isfinite(strainChange("ACLpl"))) {
      const double pl = strainChange("ACLpl");
      out.push_back({"ACL bundles 0 to 90 deg: posterolateral bundle slackens more than the anteromedial",
                     "Amis & Dawkins 1991 (JBJS-Br 73:260); Petersen & Zantop 2007: PL bundle tight in extension, AM bundle near-isometric",
                     "PL change < AM change, PL < 0", "AM " + f1(am * 100) + "%, PL " + f1(pl * 100) + "% strain", pl < am && pl < 0});
    }
  }
  return out;
}

std::string writeReport(const ReportData& d, const std::string& directory, const std::string& stem) {
  const std::vector<double> x = flexionAxis(d);
  std::vector<std::pair<std::string, std::string>> figures;  // file, caption
  auto save = [&](const Plot& p, const std::string& tag, const std::string& caption) {
    const std::string file = stem + "_" + tag + ".svg";
    writeSvg(p, (fs::path(directory) / file).string());
    figures.emplace_back(file, caption);
  };

  // Kinematics.
  Plot rotations{"Secondary rotations", "knee flexion [deg]", "angle [deg]", {}, {}};
  Plot translations{"Secondary translations", "knee flexion [deg]", "translation [mm]", {}, {}};
  for (std::size_t i = 0; i < d.freeNames.size(); ++i) {
    PlotSeries s{d.freeNames[i], x, {}, false};
    for (const auto& f : d.frames) s.y.push_back(d.freeRotational[i] ? f.freeValues[i] / kDeg : f.freeValues[i] * 1000);
    (d.freeRotational[i] ? rotations : translations).series.push_back(s);
  }
  save(rotations, "rotations", "Tibiofemoral adduction (+ varus) and internal rotation (+), and patellar flexion along its track, during passive flexion.");
  save(translations, "translations", "Tibiofemoral translations (femur frame: x anterior, y superior, z lateral) and patellar lift from the groove.");

  // Ligaments.
  const auto ligaments = forcesWith(d, "strain");
  Plot ligForce{"Ligament forces", "knee flexion [deg]", "force [N]", {}, {}}, ligStrain{"Ligament strains", "knee flexion [deg]", "strain [%]", {}, {}};
  for (const auto& l : ligaments) {
    ligForce.series.push_back({l, x, series(d, l + ".force"), false});
    ligStrain.series.push_back({l, x, series(d, l + ".strain", 100), false});
  }
  if (!ligaments.empty()) {
    save(ligForce, "ligament_forces", "Ligament bundle forces (thesis Eq. 3, Table 3 stiffness).");
    save(ligStrain, "ligament_strains", "Ligament bundle strains (L - l0)/l0; the toe region ends at 6%.");
  }

  // Contact.
  const auto contacts = forcesWith(d, "contact_area");
  Plot cForce{"Contact forces", "knee flexion [deg]", "force [N]", {}, {}}, cArea{"Contact area", "knee flexion [deg]", "area [mm^2]", {}, {}},
      cPress{"Contact pressure", "knee flexion [deg]", "pressure [MPa]", {}, {}};
  for (const auto& c : contacts) {
    PlotSeries total{c + " |F|", x, {}, false};
    const auto fx = series(d, c + ".force_x"), fy = series(d, c + ".force_y"), fz = series(d, c + ".force_z");
    for (std::size_t i = 0; i < fx.size(); ++i) total.y.push_back(std::sqrt(fx[i] * fx[i] + fy[i] * fy[i] + fz[i] * fz[i]));
    cForce.series.push_back(total);
    cForce.series.push_back({c + " medial", x, series(d, c + ".medial_force"), true});
    cForce.series.push_back({c + " lateral", x, series(d, c + ".lateral_force"), true});
    cArea.series.push_back({c, x, series(d, c + ".contact_area", 1e6), false});
    cPress.series.push_back({c + " max", x, series(d, c + ".max_pressure", 1e-6), false});
    cPress.series.push_back({c + " mean", x, series(d, c + ".mean_pressure", 1e-6), true});
  }
  if (!contacts.empty()) {
    save(cForce, "contact_forces", "Contact force magnitudes and the medial/lateral split of each contact.");
    save(cArea, "contact_area", "Contact area.");
    save(cPress, "contact_pressure", "Peak and mean contact pressure.");
  }

  // Laxity.
  for (const char* test : {"anterior-posterior", "anterior-posterior-held", "varus-valgus", "internal-external"}) {
    Plot p{std::string("Laxity: ") + test, "", "", {}, {}};
    for (const auto& c : d.laxity) {
      if (c.test != test) continue;
      p.xLabel = "load [" + c.units + "]";
      p.yLabel = isDrawer(c) ? "anterior translation [mm]" : c.test == "varus-valgus" ? "varus rotation [deg]" : "internal rotation [deg]";
      PlotSeries s{f1(c.flexionDeg, 0) + " deg flexion", {}, {}, false};
      for (const auto& pt : c.points) {
        s.x.push_back(pt.load);
        s.y.push_back(measureOf(c, pt));
      }
      p.series.push_back(s);
    }
    if (!p.series.empty()) save(p, std::string("laxity_") + test, std::string("Load-displacement curve of the ") + test + " laxity test.");
  }

  // HTML.
  int failed = 0;
  for (const auto& f : d.frames) failed += f.result.converged ? 0 : 1;
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" << d.title << " report</title>\n"
    << "<style>body{font-family:sans-serif;max-width:1000px;margin:auto;padding:1em}table{border-collapse:collapse;margin:1em 0}"
       "td,th{border:1px solid #ccc;padding:3px 8px;font-size:13px}.fail{color:#b00;font-weight:bold}.ok{color:#080}</style></head><body>\n"
    << "<h1>Passive knee mechanics: " << d.title << "</h1>\n<p>Model: <code>" << d.modelFile << "</code><br>"
    << "Quasi-static: at each prescribed flexion the secondary coordinates (" ;
  for (std::size_t i = 0; i < d.freeNames.size(); ++i) h << (i ? ", " : "") << d.freeNames[i];
  h << ") are settled by Levenberg-Marquardt on the residual generalized forces; converged when every force residual is below "
    << d.forceTolerance << " N and every moment residual below " << d.momentTolerance << " N m. Loads: quadriceps tension " << d.quadricepsForce
    << " N, tibiofemoral compression " << d.tibialCompression << " N. Run time " << f1(d.wallSeconds) << " s.</p>\n";
  h << "<p>Frames: " << d.frames.size() << ", <span class=\"" << (failed ? "fail" : "ok") << "\">" << failed << " not converged</span>.</p>\n";
  if (failed) {
    h << "<table><tr><th>flexion [deg]</th><th>iterations</th><th>max force residual [N]</th><th>max moment residual [N m]</th><th>why</th></tr>\n";
    for (const auto& f : d.frames)
      if (!f.result.converged)
        h << "<tr><td>" << f.flexionDeg << "</td><td>" << f.result.iterations << "</td><td>" << f.result.maxForceResidual << "</td><td>"
          << f.result.maxMomentResidual << "</td><td>" << f.result.message << "</td></tr>\n";
    h << "</table>\n";
  }
  h << "<h2>Validation against published ranges</h2>\n<table><tr><th>quantity</th><th>model</th><th>published</th><th>source</th><th>verdict</th></tr>\n";
  for (const auto& v : validate(d))
    h << "<tr><td>" << html(v.quantity) << "</td><td>" << html(v.model) << "</td><td>" << html(v.published) << "</td><td>" << html(v.source)
      << "</td><td class=\""
      << (v.pass ? "ok\">within" : "fail\">outside") << "</td></tr>\n";
  h << "</table>\n";
  if (!d.laxity.empty()) {
    h << "<h2>Laxity</h2>\n<table><tr><th>test</th><th>flexion [deg]</th><th>total laxity</th><th>at - load</th><th>at + load</th><th>all converged</th></tr>\n";
    for (const auto& c : d.laxity) {
      bool ok = true;
      for (const auto& p : c.points) ok = ok && p.converged;
      auto m = [&](const LaxityPoint& p) { return measureOf(c, p); };
      const std::string unit = isDrawer(c) ? " mm" : " deg";
      h << "<tr><td>" << c.test << "</td><td>" << c.flexionDeg << "</td><td>" << f1(totalLaxity(c)) << unit << "</td><td>" << f1(m(c.points.front())) << unit
        << " (" << c.points.front().load << " " << c.units << ")</td><td>" << f1(m(c.points.back())) << unit << " (" << c.points.back().load << " "
        << c.units << ")</td><td class=\"" << (ok ? "ok\">yes" : "fail\">NO") << "</td></tr>\n";
    }
    h << "</table>\n<p>Signs: + anterior tibial translation, + varus (adduction), + internal tibial rotation, changes from the unloaded equilibrium. "
         "<code>anterior-posterior-held</code> is the drawer with the setup's <code>drawer_fixed_coordinates</code> held at their unloaded "
         "values (Markolf's apparatus held the foot; his totals are judged on it), <code>anterior-posterior</code> the drawer with every "
         "secondary coordinate free. The force acts at the tibia-frame origin along the tibia's x axis; the translation is that point's, in "
         "the tibia frame. <code>*_laxity.csv</code> lists every ligament bundle's force at each load.</p>\n";
  }
  h << "<h2>Plots</h2>\n";
  for (const auto& [file, caption] : figures) h << "<figure><img src=\"" << file << "\" alt=\"" << file << "\"><figcaption>" << caption << "</figcaption></figure>\n";
  h << "<h2>Files</h2>\n<ul><li><code>" << stem << "_kinematics.sto</code>: coordinates per frame (deg, m)</li><li><code>" << stem
    << "_outputs.sto</code>: every force's outputs (ligament length/strain/force; contact force, area, pressures, medial/lateral)</li><li><code>" << stem
    << "_convergence.csv</code></li><li><code>" << stem << "_laxity.csv</code></li></ul>\n</body></html>\n";
  const std::string path = (fs::path(directory) / (stem + "_report.html")).string();
  io::writeWholeFile(path, h.str());
  return fs::absolute(path).string();
}

}  // namespace kneesim::knee
