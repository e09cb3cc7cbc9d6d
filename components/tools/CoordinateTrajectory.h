#pragma once
// A model's coordinates over time from a motion file (.mot or .sto), smooth enough to differentiate twice:
// what OpenSim's InverseDynamicsTool makes of its coordinates_file (opensim-core InverseDynamicsTool.cpp run):
//   1. columns matched to the model's coordinates by name (or by the OpenSim 4 state path .../COORD/value);
//   2. if a cutoff is given, each column low-pass filtered as OpenSim does (functions/ButterworthLowpass.h:
//      resampled at the smallest time step if unevenly sampled, padded by N/2 samples at each end,
//      3rd-order Butterworth forward and backward); the padded samples are kept for step 3, so the spline's
//      end conditions fall outside the file's time range, as in OpenSim;
//   3. degrees to radians for rotational coordinates when the file says inDegrees=yes;
//   4. one interpolating quintic spline per column, through every (filtered) sample: Woltring's GCVSPL with
//      smoothing parameter 0 (Simbody's SplineFitter), the algorithm and degree of OpenSim's
//      GCVSplineSet(5, ...), whose error variance 0 also means interpolation. Natural end conditions
//      (third and fourth derivatives zero at the ends); q, q' and q'' are the spline and its derivatives.
// Differences from OpenSim, on purpose: a coordinate that the file lacks is an error unless the coordinate
// is locked or prescribed (OpenSim assumes its default value with an info line); unevenly sampled data is
// resampled before padding (OpenSim pads first, then resamples).
#include "io/StorageTable.h"
#include "model/Model.h"

#include <Simbody.h>

#include <functional>
#include <string>
#include <vector>

namespace kneesim {

class CoordinateTrajectory {
 public:
  // `cutoffHz` < 0: no filtering. Throws InputError naming the file (and line) for a file that cannot be
  // used: fewer than 6 rows, a free coordinate without a column, non-finite values. `say` gets notes.
  CoordinateTrajectory(const io::StorageTable& table, const Model& model, double cutoffHz,
                       const std::function<void(const std::string&)>& say);

  // Of model.coordinates()[i] at time t [s]: value (rad or m), speed, acceleration.
  double value(std::size_t i, double t) const { return eval(i, 0, t); }
  double speed(std::size_t i, double t) const { return eval(i, 1, t); }
  double acceleration(std::size_t i, double t) const { return eval(i, 2, t); }
  std::size_t size() const { return splines_.size(); }

  // The file's own sample times (not the padding).
  const std::vector<double>& sampleTimes() const { return sampleTimes_; }
  // The cutoff actually used [Hz] (lowered below half the sampling rate if needed); < 0 if not filtered.
  double cutoffUsed() const { return cutoffUsed_; }

 private:
  double eval(std::size_t i, int order, double t) const;
  std::vector<SimTK::Spline> splines_;  // empty spline: constant_[i]
  std::vector<bool> hasSpline_;
  std::vector<double> constant_;
  std::vector<double> sampleTimes_;
  double cutoffUsed_ = -1;
};

// The line of a storage file that holds its column labels (the first non-blank line after "endheader"),
// for messages about columns; 0 if it cannot be found.
int storageLabelsLine(const std::string& path);

}  // namespace kneesim
