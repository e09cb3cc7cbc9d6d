#include "tools/CoordinateTrajectory.h"

#include "functions/ButterworthLowpass.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace kneesim {

namespace {

// Quintic, as OpenSim's GCVSplineSet(5, ...) of the coordinates.
constexpr int kSplineDegree = 5;
// Sample times are written with ~8 significant digits, so evenly sampled data (60 Hz: 0.41666667,
// 0.43333333, ...) shows steps differing by ~1e-8 s; more than this relative spread is uneven sampling.
constexpr double kUnevenRelative = 1e-6;

SimTK::Spline interpolatingSpline(const std::vector<double>& t, const std::vector<double>& y) {
  SimTK::Vector x(static_cast<int>(t.size())), v(static_cast<int>(y.size()));
  for (std::size_t k = 0; k < t.size(); ++k) {
    x[static_cast<int>(k)] = t[k];
    v[static_cast<int>(k)] = y[k];
  }
  // Smoothing parameter 0: the spline passes through every sample.
  return SimTK::SplineFitter<SimTK::Real>::fitForSmoothingParameter(kSplineDegree, x, v, 0.0).getSpline();
}

int columnOf(const io::StorageTable& table, const Coordinate& c) {
  for (const std::string& label : {c.name(), c.path() + "/value"})
    if (int col = table.columnIndex(label); col > 0) return col;
  return -1;
}

}  // namespace

int storageLabelsLine(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  int number = 0;
  bool afterHeader = false;
  while (std::getline(in, line)) {
    ++number;
    const bool blank = line.find_first_not_of(" \t\r") == std::string::npos;
    if (afterHeader && !blank) return number;
    if (line.find("endheader") != std::string::npos) afterHeader = true;
  }
  return 0;
}

CoordinateTrajectory::CoordinateTrajectory(const io::StorageTable& table, const Model& model, double cutoffHz,
                                           const std::function<void(const std::string&)>& say) {
  const std::string& file = table.sourceFile;
  const int labelsLine = storageLabelsLine(file);
  const std::string where = labelsLine > 0 ? file + ":" + std::to_string(labelsLine) : file;
  std::vector<double> t = table.time();
  if (t.size() < static_cast<std::size_t>(kSplineDegree + 1))
    throw InputError(file + ": " + std::to_string(t.size()) + " row(s); inverse dynamics fits quintic splines and needs at least " +
                     std::to_string(kSplineDegree + 1) + " rows of coordinates (give a longer motion)");
  if (table.hasNonFinite()) throw InputError(file + ": the coordinates contain NaN or infinite values; fill the gaps (e.g. re-run IK)");
  for (std::size_t k = 1; k < t.size(); ++k)
    if (!(t[k] > t[k - 1]))
      throw InputError(file + ": data row " + std::to_string(k + 1) + " repeats the time " + std::to_string(t[k]) +
                       " s; coordinates must have increasing times (drop the repeated row)");
  sampleTimes_ = t;

  // 1. Columns for the model's coordinates.
  const std::vector<Coordinate*> coords = model.coordinates();
  std::vector<int> column(coords.size(), -1);
  std::string missingFree, missingHeld;
  for (std::size_t i = 0; i < coords.size(); ++i) {
    column[i] = columnOf(table, *coords[i]);
    if (column[i] >= 0) continue;
    const bool held = coords[i]->locked() || coords[i]->prescribed();
    std::string& list = held ? missingHeld : missingFree;
    list += (list.empty() ? "" : ", ") + coords[i]->name();
  }
  if (!missingFree.empty())
    throw InputError(where + ": the coordinates file has no column for the model coordinate(s) " + missingFree +
                     "; add the column(s) (an IK motion has one per coordinate), or lock the coordinate in the model "
                     "(<locked>true</locked>) to hold it at its default value (OpenSim assumes the default value silently)");
  if (!missingHeld.empty())
    say("note: " + where + ": no column for the locked or prescribed coordinate(s) " + missingHeld + "; held at their default values");

  // 2. Optional filter: resample if uneven, pad by N/2 each end, Butterworth forward and backward.
  std::vector<std::vector<double>> y(coords.size());
  for (std::size_t i = 0; i < coords.size(); ++i)
    if (column[i] >= 0) y[i] = table.column(table.labels[static_cast<std::size_t>(column[i])]);
  if (cutoffHz >= 0) {
    double dtMin = t[1] - t[0];
    for (std::size_t k = 2; k < t.size(); ++k) dtMin = std::min(dtMin, t[k] - t[k - 1]);
    const double dtMean = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
    double h = dtMean;
    if (dtMean - dtMin > kUnevenRelative * dtMean) {
      // OpenSim's Storage::lowpassIIR resamples at the smallest step with quintic splines.
      h = dtMin;
      std::vector<double> even;
      for (double tk = t.front(); tk <= t.back() + 1e-9 * h; tk = t.front() + static_cast<double>(even.size()) * h) even.push_back(tk);
      for (auto& col : y)
        if (!col.empty()) {
          const SimTK::Spline s = interpolatingSpline(t, col);
          std::vector<double> resampled(even.size());
          for (std::size_t k = 0; k < even.size(); ++k) resampled[k] = s.calcValue(even[k]);
          col = std::move(resampled);
        }
      std::ostringstream note;
      note << "note: " << file << ": unevenly sampled (steps " << dtMin << " to " << (t.back() - t.front()) / (t.size() - 1)
           << " s on average); resampled every " << h << " s before filtering, as OpenSim does";
      say(note.str());
      t = std::move(even);
    }
    cutoffUsed_ = functions::usableCutoff(h, cutoffHz);
    if (cutoffUsed_ != cutoffHz) {
      std::ostringstream note;
      note << "warning: lowpass cutoff " << cutoffHz << " Hz is not below half the sampling rate (" << 0.5 / h
           << " Hz); filtering at " << cutoffUsed_ << " Hz, as OpenSim does";
      say(note.str());
    }
    const std::size_t pad = t.size() / 2;  // OpenSim: Storage::pad(size / 2)
    for (auto& col : y)
      if (!col.empty()) col = functions::butterworth3ZeroPhase(functions::padByOddReflection(col, pad), h, cutoffHz);
    t = functions::padTimes(t, pad);
  }

  // 3-4. Radians, then one interpolating quintic spline per coordinate.
  const double toRadians = SimTK::Pi / 180;
  splines_.resize(coords.size());
  hasSpline_.assign(coords.size(), false);
  constant_.assign(coords.size(), 0.0);
  for (std::size_t i = 0; i < coords.size(); ++i) {
    if (y[i].empty()) {
      constant_[i] = coords[i]->defaultValue();
      continue;
    }
    if (table.inDegrees && coords[i]->motionType() == Coordinate::MotionType::Rotational)
      for (double& v : y[i]) v *= toRadians;
    splines_[i] = interpolatingSpline(t, y[i]);
    hasSpline_[i] = true;
  }
}

double CoordinateTrajectory::eval(std::size_t i, int order, double t) const {
  if (!hasSpline_[i]) return order == 0 ? constant_[i] : 0.0;
  return order == 0 ? splines_[i].calcValue(t) : splines_[i].calcDerivative(order, t);
}

}  // namespace kneesim
