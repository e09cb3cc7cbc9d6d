#include "KneeReportCommand.h"

#include "framework/Diagnostics.h"
#include "model/Model.h"
#include "tools/KneeGaitReport.h"
#include "tools/ModelLoading.h"

#include <cmath>
#include <iomanip>

namespace kneesim::host {

namespace {

const char* const kUsage =
    "usage: kneesim knee-report RESULTS [--measured FORCES.csv] [--fluoroscopy KINEMATICS.sto] [--cycle T0 T1] [--toe-off T] "
    "[--body-weight N | --mass KG | --model MODEL.osim] [--contact NAME] [--out DIR] [--title TEXT]";

double number(const std::string& text, const std::string& flag) {
  std::size_t used = 0;
  double v = NAN;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(v)) throw std::invalid_argument(flag + " needs a number, got '" + text + "'");
  return v;
}

}  // namespace

int runKneeReportCommand(HostSession& session, const CommandLine& cl, std::ostream& out) {
  KneeGaitReportOptions o;
  std::string model;
  double mass = NAN;
  const auto& a = cl.arguments;
  for (std::size_t i = 0; i < a.size(); ++i) {
    auto value = [&](const std::string& flag) -> const std::string& {
      if (i + 1 >= a.size()) throw std::invalid_argument(flag + " needs a value (" + kUsage + ")");
      return a[++i];
    };
    const std::string& arg = a[i];
    if (arg == "--measured") o.measuredFile = value(arg);
    else if (arg == "--fluoroscopy") o.fluoroscopyFile = value(arg);
    else if (arg == "--cycle") {
      o.cycleStart = number(value(arg), arg);
      o.cycleEnd = number(value(arg), arg);
    } else if (arg == "--toe-off") o.toeOff = number(value(arg), arg);
    else if (arg == "--body-weight") o.bodyWeight = number(value(arg), arg);
    else if (arg == "--mass") mass = number(value(arg), arg);
    else if (arg == "--model") model = value(arg);
    else if (arg == "--contact") o.contact = value(arg);
    else if (arg == "--out") o.outputFolder = value(arg);
    else if (arg == "--title") o.title = value(arg);
    else if (arg.rfind("--", 0) == 0) throw std::invalid_argument("knee-report: unknown option " + arg + " (" + kUsage + ")");
    else if (o.results.empty()) o.results = arg;
    else throw std::invalid_argument("knee-report: one RESULTS folder, got also '" + arg + "' (" + kUsage + ")");
  }
  if (o.results.empty()) throw std::invalid_argument(kUsage);
  if (!std::isfinite(o.bodyWeight) && std::isfinite(mass)) o.bodyWeight = 9.80665 * mass;  // standard gravity
  if (!std::isfinite(o.bodyWeight) && !model.empty()) {
    ModelLoadOptions options;
    options.skipTypes.insert(cl.skipTypes.begin(), cl.skipTypes.end());
    options.lenient = true;
    LoadedModel loaded = loadModel(model, session.registry(), options);
    if (!loaded.model) throw InputError("--model " + model + ": cannot be read:\n" + loaded.diagnostics.format(Severity::Error));
    const Vec3d g = loaded.model->gravity();
    o.bodyWeight = loaded.model->totalMass() * std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  }
  if (!std::isfinite(o.bodyWeight))
    throw InputError("knee-report: give the body weight: --body-weight N, --mass KG or --model MODEL.osim (its total mass and gravity)");
  const KneeGaitReportResult r = writeKneeGaitReport(o);
  out << "tibiofemoral forces: " << r.forcesCsv << "\nreport: " << r.reportFile << "\n";
  out << std::fixed << std::setprecision(3);
  for (const KneeForceAgreementRow& row : r.agreement)
    out << row.name << ": RMS " << row.agreement.rmsErrorBW << " BW, R^2 " << row.agreement.r2 << ", peaks " << row.agreement.first.predicted << "/"
        << row.agreement.first.measured << " and " << row.agreement.second.predicted << "/" << row.agreement.second.measured << " BW\n";
  for (const std::string& n : r.notes) out << "note: " << n << "\n";
  return 0;
}

}  // namespace kneesim::host
