#pragma once
#include "tools/GaitEvents.h"

#include <string>
#include <vector>

namespace kneesim {

// Fluoroscopic knee kinematics mapped to the model's coordinates, over % gait cycle. The Grand Challenge
// DM file ("Fluoroscopic Gait Data.sto": time 0..100 % cycle; knee_ant_r, knee_sup_r, knee_lat_r in m;
// three angles in rad) holds its angles under shifted labels: the column labelled knee_rot_r reaches
// -53 deg in swing (it is minus the flexion), the one labelled knee_flex_r stays within +-2 deg (the
// adduction) and the one labelled knee_add_r spans +-10 deg (the rotation). The mapping is recognised by
// the column of largest excursion; a file whose knee_flex_r has it is read by its labels. Angles in deg,
// translations in mm; `mapping` says which columns became which coordinate. The same reading as the
// coordinate_map of examples/dm_fluoroscopy_contact/joint_mechanics_setup.xml (DM's knee_r axes).
struct FluoroscopicKinematics {
  std::vector<double> percent;
  std::vector<std::string> coordinates;       // knee_flex_r, knee_add_r, knee_rot_r, knee_tx_r, knee_ty_r, knee_tz_r
  std::vector<std::vector<double>> values;    // per coordinate
  std::vector<std::string> mapping;           // "knee_flex_r = -[knee_rot_r]" ...
};
// `cycle`: for a file whose time is the trial's [s] instead of 0..100 %. Throws InputError naming the file
// and the columns it lacks.
FluoroscopicKinematics readFluoroscopicKinematics(const std::string& path, const gait::GaitCycle& cycle);

}  // namespace kneesim
