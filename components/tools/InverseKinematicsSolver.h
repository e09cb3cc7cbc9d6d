#pragma once
// Inverse kinematics of one frame of marker data, as OpenSim's InverseKinematicsSolver: the pose q
// that minimises
//   sum_m w_m |p_m(q) - o_m|^2 / sum_m w_m      Simbody's Markers goal, over the markers seen in the frame
//                                               (an observation o_m of NaN drops marker m for that frame)
// + sum_c w_c (q_c - v_c)^2                     one QValue goal per coordinate task
// + W |constraint errors|^2                     the model's constraints; W = Infinity makes them hard
// over the free coordinates: locked ones are held where the state has them (their default), clamped
// ones kept within their range. SimTK::Assembler solves it to `accuracy`; the first frame starts from
// the state given, each later one from the frame before it (Assembler::track).
// p_m(q) is marker m's position in ground (m); w are the task weights of the setup.
#include "model/Model.h"

#include <Simbody.h>

#include <memory>
#include <vector>

namespace kneesim {

struct IKMarkerGoal {
  const Marker* marker;
  double weight;
};
struct IKCoordinateGoal {
  const Coordinate* coordinate;
  double weight;
};

class InverseKinematicsSolver {
 public:
  // `extraLocked`: coordinates to hold at their value in the first state solved, besides the model's
  // locked ones. The model must be built. Throws InputError for a goal on a coordinate that is held.
  InverseKinematicsSolver(const Model& model, const std::vector<IKMarkerGoal>& markers, const std::vector<IKCoordinateGoal>& coordinates,
                          const std::vector<const Coordinate*>& extraLocked, double constraintWeight, double accuracy);
  ~InverseKinematicsSolver();
  InverseKinematicsSolver(const InverseKinematicsSolver&) = delete;
  InverseKinematicsSolver& operator=(const InverseKinematicsSolver&) = delete;

  // Solves the frame: observed_G[i] is marker goal i's observed position in ground (m), NaN when not
  // seen; targets[j] is coordinate goal j's target value (rad or m). `s` gives the starting pose of the
  // first frame and receives the solution. Throws std::runtime_error when the Assembler fails.
  void solve(SimTK::State& s, const std::vector<SimTK::Vec3>& observed_G, const std::vector<double>& targets);

 private:
  const Model& model_;
  std::unique_ptr<SimTK::Assembler> assembler_;
  SimTK::Markers* markers_ = nullptr;    // owned by assembler_
  std::vector<SimTK::QValue*> qGoals_;   // owned by assembler_
  SimTK::Array_<SimTK::Vec3> observations_;
  bool started_ = false;
};

// Marker m's position in ground at pose s (realized to Position).
SimTK::Vec3 markerLocationInGround(const Model& model, const SimTK::State& s, const Marker& marker);

// The distances |p_m(q) - o_m| at pose s over the markers with an observation (NaN ones are skipped).
struct MarkerErrors {
  double totalSquared = 0;  // m^2, sum over the markers seen
  double rms = 0;           // m, sqrt(totalSquared / seen)
  double max = 0;           // m
  int seen = 0;             // markers with an observation in this frame
  int worst = -1;           // index of the marker with the largest error, -1 if none seen
};
MarkerErrors markerErrors(const Model& model, const SimTK::State& s, const std::vector<const Marker*>& markers,
                          const std::vector<SimTK::Vec3>& observed_G);

}  // namespace kneesim
