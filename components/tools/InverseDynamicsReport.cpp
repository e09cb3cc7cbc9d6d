#include "tools/InverseDynamicsReport.h"

#include "io/SvgPlot.h"
#include "io/WholeFile.h"
#include "tools/InverseDynamicsTool.h"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

namespace kneesim {

namespace fs = std::filesystem;

namespace {

// Peak sagittal moments of normal-cadence walking per body mass, of either sign, approximately mean +- 1 SD
// of Winter (2009) ch. 5: ankle plantarflexor at push-off ~1.5 N m/kg; knee extensor (early stance) and flexor
// (late swing) ~0.4-1.0; hip extensor (early stance) and flexor (late stance) ~0.6-1.2.
struct Published {
  const char* coordinate;
  double low, high;
};
constexpr Published kWinter[] = {{"hip_flexion", 0.5, 1.4}, {"knee_angle", 0.3, 1.1}, {"ankle_angle", 1.1, 1.9}};

int columnOf(const InverseDynamicsResult& r, const std::string& label) {
  for (std::size_t c = 1; c < r.labels.size(); ++c)
    if (r.labels[c] == label) return static_cast<int>(c) - 1;
  return -1;
}

}  // namespace

std::vector<PeakMoment> sagittalPeaks(const InverseDynamicsResult& result) {
  std::vector<PeakMoment> out;
  if (!(result.bodyMass > 0)) return out;
  for (const Published& p : kWinter)
    for (const char* side : {"_r", "_l"}) {
      const std::string label = std::string(p.coordinate) + side + "_moment";
      const int col = columnOf(result, label);
      if (col < 0) continue;
      double peak = 0;
      for (const auto& row : result.forces) peak = std::max(peak, std::abs(row[static_cast<std::size_t>(col)]));
      out.push_back({label, peak / result.bodyMass, p.low, p.high});
    }
  return out;
}

void writeInverseDynamicsReport(const InverseDynamicsResult& result, const std::string& title) {
  // 1. The plot: every rotational coordinate's moment over time (N m).
  io::Plot plot{title + ": generalized moments", "time [s]", "moment [N m]", {}, {}};
  for (std::size_t c = 1; c < result.labels.size(); ++c) {
    const std::string& label = result.labels[c];
    if (label.size() < 7 || label.compare(label.size() - 7, 7, "_moment") != 0) continue;
    io::PlotSeries s{label, result.times, {}, label.find("_l_") != std::string::npos};
    for (const auto& row : result.forces) s.y.push_back(row[c - 1]);
    plot.series.push_back(std::move(s));
  }
  io::writeSvg(plot, result.plotFile, 900, 520);

  // 2. The page: the plot, the peaks against the published range, the files.
  std::ostringstream html;
  html << std::fixed << std::setprecision(2);
  html << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" << title
       << " inverse dynamics</title>\n<style>body{font-family:sans-serif;max-width:960px;margin:auto}"
          "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:3px 8px}.out{color:#b00}</style></head><body>\n";
  html << "<h1>" << title << ": inverse dynamics</h1>\n<p>" << result.times.size() << " frames, t = " << (result.times.empty() ? 0 : result.times.front())
       << " to " << (result.times.empty() ? 0 : result.times.back()) << " s; body mass " << result.bodyMass << " kg. Generalized forces: <code>"
       << fs::path(result.forcesFile).filename().string() << "</code>.</p>\n";
  html << "<img src=\"" << fs::path(result.plotFile).filename().string() << "\" alt=\"moments over time\">\n";
  const std::vector<PeakMoment> peaks = sagittalPeaks(result);
  if (!peaks.empty()) {
    html << "<h2>Peak sagittal moments per body mass</h2>\n<table><tr><th>moment</th><th>peak |M| [N m/kg]</th>"
            "<th>walking, Winter (2009) [N m/kg]</th></tr>\n";
    for (const PeakMoment& p : peaks)
      html << "<tr" << (p.inRange() ? "" : " class=\"out\"") << "><td>" << p.column << "</td><td>" << p.peakPerKg << "</td><td>"
           << p.publishedLow << " - " << p.publishedHigh << "</td></tr>\n";
    html << "</table>\n<p>The published range is a sanity figure (approximate mean &plusmn; 1 SD of normal-cadence adults, Winter, "
            "<i>Biomechanics and Motor Control of Human Movement</i>, 4th ed., 2009, ch. 5), not a reference for this subject.</p>\n";
  }
  html << "</body></html>\n";
  io::writeWholeFile(result.reportFile, html.str());
}

}  // namespace kneesim
