#pragma once
// The passive-mechanics report: SVG plots and one HTML page with the kinematics, ligament forces
// and strains, contact force/area/pressure, laxity curves, per-frame convergence, and the
// validation against published ranges (sources and numbers in PublishedRanges below and in
// models/generated_knee/README.md).
#include "tools/QuasiStaticSettler.h"

#include <string>
#include <vector>

namespace kneesim::knee {

struct FrameRecord {
  double flexionDeg = 0;
  SettleResult result;
  std::vector<double> freeValues;  // SI (rad, m), in ReportData::freeNames order
  std::vector<double> outputs;     // ReportData::outputLabels order
};

struct LaxityPoint {
  double load = 0;  // N or N m, signed (+ anterior, varus, internal)
  double adductionDeg = 0, internalDeg = 0, anteriorMm = 0;  // change from the unloaded equilibrium
  bool converged = false;
};

struct LaxityCurve {
  std::string test, units;  // "anterior-posterior" (N), "varus-valgus", "internal-external" (N m)
  double flexionDeg = 0;
  std::vector<LaxityPoint> points;  // ascending load
};

struct ReportData {
  std::string title, modelFile;
  std::vector<std::string> freeNames;
  std::vector<bool> freeRotational;
  std::vector<std::string> outputLabels;
  std::vector<FrameRecord> frames;
  std::vector<LaxityCurve> laxity;
  double forceTolerance = 0, momentTolerance = 0, quadricepsForce = 0, tibialCompression = 0, wallSeconds = 0;
};

// One validation check: a model quantity, the published value or range, and the verdict.
struct ValidationCheck {
  std::string quantity, source, published, model;
  bool pass = false;
};
std::vector<ValidationCheck> validate(const ReportData& data);

// Writes STEM_*.svg and STEM_report.html into `directory`; returns the HTML path.
std::string writeReport(const ReportData& data, const std::string& directory, const std::string& stem);

}  // namespace kneesim::knee
