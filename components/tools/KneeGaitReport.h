#pragma once
// The knee co-simulation's report (issue 17, thesis ch. 5): from a results folder (NAME_forces.sto and its
// siblings, as CMCTool writes them; ForwardTool's NAME_forces.sto and NAME_states.sto do too) it writes
//   OUT/tibiofemoral_forces.csv   time,medial_N,lateral_N,total_N (tools/TibiofemoralForces.h), trial time;
//   OUT/knee_report.html          one self-contained page (SVG inline) with
//     1. medial, lateral and total contact force over % gait cycle, in body weights, predicted and measured
//        (the implant's: medial/lateral by the recomputed and by the published split), and in N;
//     2. the agreement table (tools/KneeForceAgreement.h): RMS error [BW], R^2, first and second stance
//        peaks (magnitude [BW] and timing [% cycle], relative error), total first, with the data README's
//        caveat on the published split;
//     3. the insert's pressure map at both predicted peaks (tools/PressureMapPicture.h; the nearest frame
//        of NAME_CONTACT.pvd), with the regions' centres of pressure;
//     4. ligament forces (the bundles of each ligament summed: MCLs1..MCLs20 -> MCLs);
//     5. secondary kinematics (knee_add/rot/tx/ty/tz_r, and knee_flex_r) against fluoroscopy, over % cycle
//        with the fluoroscopic range, for plausibility;
//     6. tracking errors (NAME_pErr.sto) and muscle excitations (NAME_controls.sto).
//   OUT/knee_report_pressure_peak1.svg, _peak2.svg: the two pictures also as files.
// Only NAME_forces.sto is required; a section whose file is absent says which file and what writes it.
#include "tools/FluoroscopicKinematics.h"
#include "tools/KneeForceAgreement.h"

#include <cmath>
#include <string>
#include <vector>

namespace kneesim {

struct KneeGaitReportOptions {
  std::string results;          // a results folder holding one NAME_forces.sto, or that file itself
  std::string outputFolder;     // "" : the results folder
  std::string measuredFile;     // the implant's forces (gait::readMeasuredKneeForces); "" : no agreement section
  std::string fluoroscopyFile;  // fluoroscopic knee kinematics over the gait cycle (.sto); "" : predicted only
  std::string contact;          // the tibiofemoral contact's name; "" : found (tibiofemoralContactName)
  std::string title;            // "" : the results folder's name
  double bodyWeight = NAN;      // [N], > 0
  // The gait cycle [s] (kneesim gait-cycle prints them); NaN: the results' first and last time, and toe-off
  // at 62 % of the cycle (normal walking's stance, Perry & Burnfield 2010), said so in the report.
  double cycleStart = NAN, cycleEnd = NAN, toeOff = NAN;
};

struct KneeForceAgreementRow {
  std::string name;  // "total", "medial (recomputed split)", ...
  gait::ForceAgreement agreement;
};

struct KneeStancePeak {
  double time = NAN, force = NAN;  // [s], [N] of the predicted total
};

struct KneeGaitReportResult {
  std::string forcesCsv, reportFile;
  gait::GaitCycle cycle;
  double toeOff = 0;
  bool toeOffAssumed = false;
  std::vector<KneeForceAgreementRow> agreement;  // empty without measured forces
  KneeStancePeak firstPeak, secondPeak;          // of the predicted total force
  std::vector<std::string> pressurePictures;     // the SVG files written
  std::vector<std::string> notes;                // what the report could not show, and why
};

// The two stance peaks of f(t): the largest in [start, mid] and in [mid, toeOff], mid halfway to toe-off
// (as compareKneeForces splits them). NaN where a half holds no sample.
void stancePeaks(const std::vector<double>& t, const std::vector<double>& f, const gait::GaitCycle& cycle, double toeOff,
                 KneeStancePeak& first, KneeStancePeak& second);

// Writes the csv, the report and its pictures. Throws InputError naming a missing or unusable input file
// and what produces it, io::FileAccessError when an output cannot be written.
KneeGaitReportResult writeKneeGaitReport(const KneeGaitReportOptions& options);

}  // namespace kneesim
