#pragma once
// The low-pass filter OpenSim applies to coordinates before inverse dynamics
// (InverseDynamicsTool's lowpass_cutoff_frequency_for_coordinates), written here from its documented
// description (opensim-core OpenSim/Common/Signal.cpp LowpassIIR and Pad, Storage.cpp pad and lowpassIIR,
// OpenSim/Tools/InverseDynamicsTool.cpp run):
//   1. pad: N/2 samples before and after the N samples, the signal reflected about its end sample and
//      negated (y(t0 - k h) = 2 y(t0) - y(t0 + k h)), which keeps the value and the slope at the ends;
//   2. a 3rd-order Butterworth low-pass, made digital by the bilinear transform with the cutoff pre-warped
//      (wa = tan(pi fc h)), run forward and then backward over the reversed result: zero phase lag, the
//      magnitudes multiply (6th order overall, |H(fc)| = 1/2, i.e. -6 dB at fc, not -3 dB);
//   3. each pass starts its recursion with its first three outputs equal to its inputs (they lie in the pad).
// Samples must be evenly spaced (OpenSim resamples unevenly spaced data first; CoordinateTrajectory does).
// A cutoff at or above half the sampling rate is lowered to 0.49 of the sampling rate, as OpenSim does.
// Standard library only.
#include <cstddef>
#include <vector>

namespace kneesim::functions {

// The signal with `pad` samples added at each end by odd reflection (step 1). Requires pad < y.size();
// pad == 0 returns y. Throws std::invalid_argument otherwise.
std::vector<double> padByOddReflection(const std::vector<double>& y, std::size_t pad);
// The same for the sample times: evenly continued before and after (t0 - k h ... and tN + k h ...).
std::vector<double> padTimes(const std::vector<double>& t, std::size_t pad);

// The cutoff the filter uses [Hz]: cutoffHz, or 0.49 / sampleInterval where cutoffHz >= 0.5 / sampleInterval.
double usableCutoff(double sampleInterval, double cutoffHz);

// Steps 2-3 on evenly spaced samples (sampleInterval [s] > 0, cutoffHz [Hz] > 0, y.size() >= 4; else
// std::invalid_argument).
std::vector<double> butterworth3ZeroPhase(const std::vector<double>& y, double sampleInterval, double cutoffHz);

// The magnitude of the zero-phase filter's response at frequency f [Hz] (the square of the single pass's).
double butterworth3ZeroPhaseGain(double sampleInterval, double cutoffHz, double f);

}  // namespace kneesim::functions
