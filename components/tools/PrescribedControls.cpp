#include "tools/PrescribedControls.h"

#include "io/StorageReader.h"

#include <algorithm>

namespace kneesim {

namespace {

// The reader's notes, for an error they may explain (e.g. the first column is not time).
std::string noted(const std::vector<std::string>& warnings) {
  std::string text;
  for (const auto& w : warnings) text += "\n  note: " + w;
  return text;
}

}  // namespace

PrescribedControls::PrescribedControls(const std::string& controlsFile, const std::vector<Actuator*>& actuators) {
  io::StorageTable table;
  try {
    table = io::readStorage(controlsFile);
  } catch (const std::exception& e) {
    throw InputError(std::string("controls file: ") + e.what());
  }
  if (table.hasNonFinite()) throw InputError(controlsFile + ": controls contain NaN or infinite values; fix the file");
  warnings_ = table.warnings;
  time_ = table.time();
  // Interpolation needs strictly increasing times; the data rows start after the header.
  for (std::size_t i = 1; i < time_.size(); ++i)
    if (!(time_[i] > time_[i - 1]))
      throw InputError(controlsFile + ": data row " + std::to_string(i + 1) + " has time " + std::to_string(time_[i]) +
                       " s, not after the previous row's " + std::to_string(time_[i - 1]) +
                       " s; controls must be in increasing time order (sort the rows, drop repeated times)");
  std::vector<bool> used(table.columnCount(), false);
  if (!used.empty()) used[0] = true;  // time
  for (Actuator* a : actuators) {
    int col = table.columnIndex(a->name());
    if (col < 0) col = table.columnIndex(a->name() + ".excitation");
    if (col < 0) {
      missing_.push_back(a->name());
      columns_.emplace_back();
    } else {
      used[static_cast<std::size_t>(col)] = true;
      columns_.push_back(table.column(table.labels[col]));
    }
  }
  for (std::size_t c = 0; c < used.size(); ++c)
    if (!used[c]) unused_.push_back(table.labels[c]);
  if (!actuators.empty() && unused_.size() + 1 == table.columnCount() && table.columnCount() > 1)
    throw InputError(controlsFile + ": no column names an actuator of the model (columns: " + table.labels[1] +
                     (table.columnCount() > 2 ? ", ..." : "") + "; actuators: " + actuators.front()->name() +
                     (actuators.size() > 1 ? ", ..." : "") + "); name the columns after the actuators" + noted(warnings_));
}

double PrescribedControls::control(int index, const SimTK::State& state) const {
  const auto& y = columns_.at(index);
  if (y.empty() || time_.empty()) return 0.0;
  const double t = state.getTime();
  if (t <= time_.front()) return y.front();
  if (t >= time_.back()) return y.back();
  const auto hi = std::upper_bound(time_.begin(), time_.end(), t) - time_.begin();
  const auto lo = hi - 1;
  const double w = (t - time_[lo]) / (time_[hi] - time_[lo]);
  return (1 - w) * y[lo] + w * y[hi];
}

}  // namespace kneesim
