#pragma once
// One number collected from every case of a batch (<Metric> in a <BatchTool>'s <metrics>): a statistic
// of a column of one of the case's output files, in the file's units.
//
//   <Metric name="peak_contact_force">
//     <file>loaded_flexion_outputs.sto</file>   relative to the case's results folder (.sto, .mot or .csv)
//     <column>tf_contact.force_x tf_contact.force_y tf_contact.force_z</column>   one label, or several: their norm
//     <statistic>max</statistic>                 max, min, mean, final, range, at_time, at_peak_of, row
//   </Metric>
//
// at_time: the column at <time> (in the file's first column: time, or flexion for a passive-flexion
// table), linearly interpolated. at_peak_of: the column in the row where <event_column> is largest (the
// contact area at the peak force; several labels: the row of the largest norm, e.g. of the force's components). row (.csv tables of labelled rows, e.g. NAME_validation.csv): the
// first row whose first cell begins with <row>; the number the cell begins with ("4.2 mm" gives 4.2), or 1
// for "yes" and 0 for "no" (a verdict, so that the mean over the cases is the fraction within a range).
// The column "time" (or whatever the first column is) is a column too: at_peak_of of time is the peak's time.
//
// Which rows (curve statistics):
//   <window>from to</window>        only the rows whose first column lies in [from, to] (a phase of the cycle);
//   <stance>heel_strike toe_off</stance> <stance_peak>first</stance_peak>   max: the first (or second) peak of a
//                                   stance curve, at_peak_of: the column at the row of that peak of event_column,
//                                   the peaks as the DM knee report picks them (tools/KneeGaitReport.h, stancePeaks:
//                                   the largest value of the first half of stance, heel strike to mid-stance, or of
//                                   the second, mid-stance to toe-off).
// <divide_by>total_N</divide_by>: the column divided row by row by this one (several labels: their norm), e.g. the
// medial share medial_N / total_N; the event column is not divided.
// .csv files of numbers only (time,medial_N,lateral_N,total_N) are tables of numbers as .sto files are.
#include "framework/Component.h"
#include "framework/EnumProperty.h"

#include <string>
#include <vector>

namespace kneesim::batch {

enum class Statistic { Max, Min, Mean, Final, Range, AtTime, AtPeakOf, Row };
const Choices<Statistic>& statisticChoices();
enum class StancePeak { None, First, Second };
const Choices<StancePeak>& stancePeakChoices();

class Metric : public Component {
  KNEESIM_COMPONENT(Metric)
 public:
  Property<std::string> file{this, "file", Required{}, "", "Output file of the case, relative to its results folder"};
  Property<std::vector<std::string>> column{this, "column", Required{}, "",
                                            "Column label; several labels: the Euclidean norm of those columns per row (force_x force_y force_z)"};
  EnumProperty<Statistic> statistic{this, "statistic", Statistic::Max, statisticChoices(),
                                    "max, min, mean, final, range (max - min), at_time, at_peak_of, row"};
  Property<double> time{this, "time", 0.0, "", "at_time: where in the first column"};
  Property<std::vector<std::string>> eventColumn{this, "event_column", std::vector<std::string>{}, "",
                                                 "at_peak_of: the column whose largest value picks the row (several: their norm)"};
  Property<std::string> row{this, "row", "", "", "row: the beginning of the row's first cell"};
  Property<std::vector<double>> window{this, "window", std::vector<double>{}, "",
                                       "from to: only the rows whose first column lies in [from, to] (empty: every row)"};
  Property<std::vector<double>> stance{this, "stance", std::vector<double>{}, "",
                                       "heel_strike toe_off (in the first column's units), for stance_peak"};
  EnumProperty<StancePeak> stancePeak{this, "stance_peak", StancePeak::None, stancePeakChoices(),
                                      "none, first or second: max and at_peak_of take that stance peak (the DM knee report's)"};
  Property<std::vector<std::string>> divideBy{this, "divide_by", std::vector<std::string>{}, "",
                                              "Column the metric's column is divided by, row by row (several: their norm); empty: none"};

  void validate(DiagnosticList& out) const override;
  std::string columnLabel() const;  // "a" or "|a, b, c|"
  // Whether the metric is a statistic of a curve (its column can be plotted over the file's first column).
  bool ofCurve() const { return statistic() != Statistic::Row; }
};

// A table read for metrics: labels and rows of numbers (.sto/.mot), or of text cells (.csv).
struct MetricTable {
  std::vector<std::string> labels;
  std::vector<std::vector<double>> rows;         // numeric tables
  std::vector<std::vector<std::string>> cells;   // .csv tables (text as written)
};
// Reads FILE (.sto, .mot, .csv). Throws std::runtime_error naming the file and the problem.
MetricTable readMetricTable(const std::string& path);
// The metric of one case from its results folder. Throws std::runtime_error naming the file, the column and
// the labels there are, when the file or column is missing.
double evaluateMetric(const Metric& metric, const std::string& resultsFolder);
// The metric's column over the file's first column (for the overlaid curves); empty if not a curve.
struct Curve {
  std::string xLabel;
  std::vector<double> x, y;
};
Curve metricCurve(const Metric& metric, const std::string& resultsFolder);

}  // namespace kneesim::batch
