#pragma once
// What a person looks at after inverse dynamics: the moments over time (SVG) and a small HTML page with
// the peak sagittal moments per body mass beside the range published for walking. The range is a sanity
// figure, not a test: Winter, D.A. (2009) Biomechanics and Motor Control of Human Movement, 4th ed., Wiley,
// ch. 5 and appendix A (normal-cadence ensemble of adults), peak moments per body mass read from its curves.
#include <string>
#include <vector>

namespace kneesim {

struct InverseDynamicsResult;

// A sagittal joint moment's peak against the published range.
struct PeakMoment {
  std::string column;           // e.g. "ankle_angle_r_moment"
  double peakPerKg = 0;         // max |M| / body mass over the frames [N m/kg]
  double publishedLow = 0, publishedHigh = 0;  // Winter's range of the peak [N m/kg]
  bool inRange() const { return peakPerKg >= publishedLow && peakPerKg <= publishedHigh; }
};

// The hip, knee and ankle flexion moments of both sides that the result has (gait2354's names:
// hip_flexion_*, knee_angle_*, ankle_angle_*), with Winter's ranges.
std::vector<PeakMoment> sagittalPeaks(const InverseDynamicsResult& result);

// Writes result.plotFile and result.reportFile. Throws std::runtime_error on I/O failure.
void writeInverseDynamicsReport(const InverseDynamicsResult& result, const std::string& title);

}  // namespace kneesim
