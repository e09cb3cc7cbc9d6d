#include "batch/Metric.h"

#include "framework/Registry.h"
#include "io/StorageReader.h"
#include "tools/KneeGaitReport.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace kneesim::batch {

namespace fs = std::filesystem;

const Choices<Statistic>& statisticChoices() {
  static const Choices<Statistic> c{{{Statistic::Max, "max", {"peak"}},
                                     {Statistic::Min, "min", {}},
                                     {Statistic::Mean, "mean", {}},
                                     {Statistic::Final, "final", {"last"}},
                                     {Statistic::Range, "range", {}},
                                     {Statistic::AtTime, "at_time", {}},
                                     {Statistic::AtPeakOf, "at_peak_of", {}},
                                     {Statistic::Row, "row", {}}}};
  return c;
}

const Choices<StancePeak>& stancePeakChoices() {
  static const Choices<StancePeak> c{{{StancePeak::None, "none", {}}, {StancePeak::First, "first", {"1"}}, {StancePeak::Second, "second", {"2"}}}};
  return c;
}

void Metric::validate(DiagnosticList& out) const {
  if (!window().empty() && (window().size() != 2 || !(window()[1] >= window()[0])))
    out.error(locationOf(window), describe() + ": <window> " + window.text() + " is not 'from to' with to >= from", "give two numbers, e.g. 0.1 0.4");
  if (stancePeak() != StancePeak::None) {
    if (stance().size() != 2 || !(stance()[1] > stance()[0]))
      out.error(locationOf(stance), describe() + ": stance_peak " + stancePeak.text() + " needs <stance>heel_strike toe_off</stance> with toe_off after heel_strike" +
                                        (stance().empty() ? std::string() : ", got " + stance.text()),
                "give the stance's times, e.g. <stance>2.4067 3.1050</stance> (kneesim gait-cycle prints them)");
    if (statistic() != Statistic::Max && statistic() != Statistic::AtPeakOf)
      out.error(locationOf(stancePeak), describe() + ": stance_peak picks a peak; it applies to statistic max or at_peak_of, not " + statistic.text());
    if (!window().empty())
      out.error(locationOf(window), describe() + ": give <window> or <stance_peak>, not both (the stance peak's half of stance is its window)");
  }
  if (statistic() == Statistic::AtPeakOf && eventColumn().empty())
    out.error(location(), describe() + ": statistic at_peak_of needs <event_column>", "name the column whose peak picks the row, e.g. the contact force");
  if (statistic() == Statistic::Row && row().empty())
    out.error(location(), describe() + ": statistic row needs <row>", "give the beginning of the row's first cell");
  if (column().empty()) out.error(location(), describe() + ": <column> is empty", "name the column (or several, for their norm)");
  if (statistic() == Statistic::Row && column().size() > 1)
    out.error(location(), describe() + ": statistic row reads one cell; give one <column>");
  if (statistic() == Statistic::AtTime && !time.isSet())
    out.error(location(), describe() + ": statistic at_time needs <time>");
}

namespace {

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') out.back() += '"', ++i;
      else if (c == '"') quoted = false;
      else out.back() += c;
    } else if (c == '"') quoted = true;
    else if (c == ',') out.emplace_back();
    else if (c != '\r') out.back() += c;
  }
  return out;
}

std::string listLabels(const std::vector<std::string>& labels) {
  std::string s;
  for (std::size_t i = 0; i < labels.size() && i < 12; ++i) s += (i ? ", " : "") + labels[i];
  if (labels.size() > 12) s += ", ... (" + std::to_string(labels.size()) + " columns)";
  return s;
}

std::size_t columnOf(const MetricTable& t, const std::string& label, const std::string& path) {
  // (the file's name in messages: its folder is a case's partial folder while it runs)
  for (std::size_t i = 0; i < t.labels.size(); ++i)
    if (t.labels[i] == label) return i;
  const std::string guess = nearestName(label, t.labels);
  throw std::runtime_error(path + " has no column '" + label + "'" + (guess.empty() ? "" : " (did you mean '" + guess + "'?)") +
                           "; its columns: " + listLabels(t.labels));
}

}  // namespace

MetricTable readMetricTable(const std::string& path) {
  if (!fs::exists(path)) throw std::runtime_error("output file " + fs::path(path).filename().string() + " was not written by the case (looked for " + path + ")");
  MetricTable t;
  if (fs::path(path).extension() == ".csv") {
    std::ifstream in(path);
    std::string line;
    if (!std::getline(in, line)) throw std::runtime_error(path + " is empty");
    t.labels = splitCsvLine(line);
    while (std::getline(in, line))
      if (!line.empty()) t.cells.push_back(splitCsvLine(line));
    // A table of numbers only (tibiofemoral_forces.csv) is also read as numbers, for the curve statistics.
    std::vector<std::vector<double>> rows;
    bool numbers = !t.cells.empty();
    for (const auto& r : t.cells) {
      numbers = numbers && r.size() == t.labels.size();
      rows.emplace_back();
      for (const std::string& c : r) {
        char* end = nullptr;
        rows.back().push_back(std::strtod(c.c_str(), &end));
        numbers = numbers && !c.empty() && *end == '\0';
      }
    }
    if (numbers) t.rows = std::move(rows);
    return t;
  }
  io::StorageTable s = io::readStorage(path);
  t.labels = s.labels;
  t.rows = std::move(s.rows);
  return t;
}

namespace {

// The metric's column per row: one column, or the norm of several.
std::vector<double> columnValues(const std::vector<std::string>& labels, const std::string& file, const MetricTable& t) {
  std::vector<std::size_t> cs;
  for (const std::string& label : labels) cs.push_back(columnOf(t, label, "results/" + file));
  std::vector<double> y;
  for (const auto& r : t.rows) {
    double sum = 0;
    for (std::size_t c : cs) sum += r[c] * r[c];
    y.push_back(cs.size() == 1 ? r[cs[0]] : std::sqrt(sum));
  }
  return y;
}

// The metric's own column per row, divided by divide_by where it has one.
std::vector<double> columnValues(const Metric& m, const MetricTable& t) {
  std::vector<double> y = columnValues(m.column(), m.file(), t);
  if (!m.divideBy().empty()) {
    const std::vector<double> d = columnValues(m.divideBy(), m.file(), t);
    for (std::size_t i = 0; i < y.size(); ++i) y[i] = d[i] != 0 ? y[i] / d[i] : std::nan("");
  }
  return y;
}

}  // namespace

std::string Metric::columnLabel() const {
  auto label = [](const std::vector<std::string>& columns) {
    if (columns.size() == 1) return columns[0];
    std::string s = "|";
    for (std::size_t i = 0; i < columns.size(); ++i) s += (i ? ", " : "") + columns[i];
    return s + "|";
  };
  return label(column()) + (divideBy().empty() ? std::string() : " / " + label(divideBy()));
}

double evaluateMetric(const Metric& m, const std::string& resultsFolder) {
  const std::string path = (fs::path(resultsFolder) / m.file()).string(), shown = "results/" + m.file();
  const MetricTable t = readMetricTable(path);
  if (m.statistic() == Statistic::Row) {
    const std::size_t c = columnOf(t, m.column().at(0), shown);
    for (const auto& r : t.cells)
      if (!r.empty() && r[0].rfind(m.row(), 0) == 0) {
        if (c >= r.size()) break;
        if (r[c] == "yes" || r[c] == "no") return r[c] == "yes" ? 1 : 0;  // a verdict: 1 within, 0 outside
        std::istringstream s(r[c]);
        double v;
        if (!(s >> v)) throw std::runtime_error(shown + ": row '" + r[0] + "', column " + m.column()[0] + ": '" + r[c] + "' does not begin with a number");
        return v;
      }
    throw std::runtime_error(shown + " has no row beginning with '" + m.row() + "'");
  }
  if (t.rows.empty()) throw std::runtime_error(shown + " has no rows of numbers (a .csv metric needs statistic row)");
  const std::vector<double> y = columnValues(m, t);
  std::vector<double> x;
  for (const auto& r : t.rows) x.push_back(r[0]);
  // The rows the statistic looks at: all, the window's, or (stance_peak) the one row of the peak.
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < y.size(); ++i)
    if (m.window().size() != 2 || (x[i] >= m.window()[0] && x[i] <= m.window()[1])) rows.push_back(i);
  if (rows.empty())
    throw std::runtime_error(shown + ": no row has " + t.labels[0] + " within the window " + m.window.text() + " (the file spans " +
                             property_text::format(x.front()) + " to " + property_text::format(x.back()) + ")");
  // The row of the window where f is largest (sign +1) or smallest (-1).
  auto extreme = [&](const std::vector<double>& f, double sign) {
    std::size_t best = rows[0];
    for (std::size_t i : rows)
      if (sign * f[i] > sign * f[best]) best = i;
    return best;
  };
  auto largest = [&](const std::vector<double>& f) { return extreme(f, 1); };
  if (m.stancePeak() != StancePeak::None && (m.statistic() == Statistic::Max || m.statistic() == Statistic::AtPeakOf)) {
    const std::vector<double> event = m.statistic() == Statistic::Max ? y : columnValues(m.eventColumn(), m.file(), t);
    gait::GaitCycle cycle;
    cycle.start = m.stance()[0];
    KneeStancePeak first, second;
    stancePeaks(x, event, cycle, m.stance()[1], first, second);
    const KneeStancePeak& peak = m.stancePeak() == StancePeak::First ? first : second;
    if (!std::isfinite(peak.time))
      throw std::runtime_error(shown + ": no row in the " + m.stancePeak.text() + " half of the stance " + m.stance.text() + " (the file spans " +
                               property_text::format(x.front()) + " to " + property_text::format(x.back()) + ")");
    for (std::size_t i = 0; i < x.size(); ++i)
      if (x[i] == peak.time && event[i] == peak.force) return y[i];
  }
  switch (m.statistic()) {
    case Statistic::Max: return y[largest(y)];
    case Statistic::Min: return y[extreme(y, -1)];
    case Statistic::Mean: {
      double sum = 0;
      for (std::size_t i : rows) sum += y[i];
      return sum / static_cast<double>(rows.size());
    }
    case Statistic::Final: return y[rows.back()];
    case Statistic::Range: {
      double lo = y[rows[0]], hi = y[rows[0]];
      for (std::size_t i : rows) lo = std::min(lo, y[i]), hi = std::max(hi, y[i]);
      return hi - lo;
    }
    case Statistic::AtTime: {
      const double at = m.time();
      for (std::size_t i = 0; i + 1 < t.rows.size(); ++i) {
        const double x0 = x[i], x1 = x[i + 1];
        if (at >= std::min(x0, x1) && at <= std::max(x0, x1))
          return x1 == x0 ? y[i] : y[i] + (y[i + 1] - y[i]) * (at - x0) / (x1 - x0);
      }
      if (t.rows.size() == 1 && x[0] == at) return y[0];
      throw std::runtime_error(shown + ": " + t.labels[0] + " = " + std::to_string(at) + " is outside the file's " + std::to_string(x.front()) +
                               " to " + std::to_string(x.back()));
    }
    case Statistic::AtPeakOf: return y[largest(columnValues(m.eventColumn(), m.file(), t))];
    case Statistic::Row: break;
  }
  return std::nan("");
}

Curve metricCurve(const Metric& m, const std::string& resultsFolder) {
  Curve curve;
  if (!m.ofCurve()) return curve;
  const std::string path = (fs::path(resultsFolder) / m.file()).string();
  const MetricTable t = readMetricTable(path);
  curve.xLabel = t.labels.empty() ? "" : t.labels[0];
  curve.y = columnValues(m, t);
  for (const auto& r : t.rows) curve.x.push_back(r[0]);
  return curve;
}

}  // namespace kneesim::batch
