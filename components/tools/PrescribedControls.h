#pragma once
// Actuator controls read from a .sto file: one column per actuator, named after it (a
// ".excitation" suffix is accepted), interpolated linearly in time. Actuators with no column
// get zero control, and are listed so the user knows.
#include "model/Model.h"

#include <string>
#include <vector>

namespace kneesim {

class PrescribedControls : public ControlSource {
 public:
  // Throws InputError naming the file if it cannot be read or has NaN.
  PrescribedControls(const std::string& controlsFile, const std::vector<Actuator*>& actuators);
  double control(int actuatorIndex, const SimTK::State& state) const override;
  const std::vector<std::string>& actuatorsWithoutControls() const { return missing_; }
  // Columns of the file that name no actuator (a typo, or controls for another model).
  const std::vector<std::string>& unusedColumns() const { return unused_; }
  // What the storage reader accepted but found suspicious ("FILE:LINE: ...").
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  std::vector<double> time_;
  std::vector<std::vector<double>> columns_;  // per actuator; empty = no data
  std::vector<std::string> missing_, unused_, warnings_;
};

}  // namespace kneesim
