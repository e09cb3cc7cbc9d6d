#pragma once
// A small co-simulation results folder with known curves, as CMCTool writes one (NAME_forces.sto with an
// ElasticFoundationContact's and ligaments' outputs, NAME_Kinematics_q.sto, NAME_pErr.sto,
// NAME_controls.sto, NAME_knee_contact.pvd with two VTP frames), plus a measured-forces CSV in the Grand
// Challenge's columns and a fluoroscopy .sto with its shifted angle labels: inputs for the knee report's tests.
//   total(x) = W (0.3 + 2.2 exp(-((x-0.15)/0.06)^2) + 1.7 exp(-((x-0.45)/0.06)^2)), x = fraction of the cycle;
//   medial = 0.6 total, lateral = 0.4 total; measured total = predicted / 1.1 (the prediction 10 % high),
//   measured recomputed medial 0.6 of it, published medial 0.5 of it.
// Pressure frames: a 20 x 20 mm plate in ground's x-z plane (normal +y) of 8 x 8 squares, two triangles each;
// triangle k has pressure k * 1e4 Pa in frame 0 (k = 0: out of contact), half of it in frame 1.
#include <string>

namespace kneesim::test {

struct SyntheticKneeRun {
  double start = 1.0, end = 2.2;  // the cycle [s]
  double toeOff = 1.72;           // 60 % of it
  double bodyWeight = 700;        // [N]
  int rows = 145;                 // results samples over the cycle: at the measured 120 Hz samples (interpolation exact)
  bool pressureMaps = true;
};

struct SyntheticKneeFiles {
  std::string folder, forces, kinematics, pErr, controls, pvd, measured, fluoroscopy;
};

// Writes the run into `folder` (created), as run "cmc" (cmc_forces.sto ...); the measured and fluoroscopy
// files beside it in `folder`/inputs.
SyntheticKneeFiles writeSyntheticKneeResults(const std::string& folder, const SyntheticKneeRun& run = {});

// The known curve: total force at fraction x of the cycle, for body weight w [N].
double syntheticTotalForce(double x, double w);

}  // namespace kneesim::test
