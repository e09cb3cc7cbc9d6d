#pragma once
// NAME_controls.xml: the controls CMC computed, as OpenSim's CMCTool writes them, a ControlSet of one
// ControlLinear per actuator, named ACTUATOR.excitation, with use_steps true and one x_node per window:
// the controls u_k computed at t_k and held over (t_k, t_k + T] are the node (t_k + T, u_k), so that the
// step rule of tools/CMCControlBounds.h (between nodes, the value of the node that ends the step) gives
// back the controls applied; a first node (initial_time, u_0) keeps the first window off the
// extrapolation before the first node. default_min/default_max are the actuator's bounds; min/max nodes are empty.
// The file reads back with readControlSet (ControlLinear::valueAt).
#include <string>
#include <vector>

namespace kneesim {

struct ControlsTimeline {
  std::vector<std::string> actuators;
  std::vector<double> minControl, maxControl;  // per actuator
  double start = 0;                            // initial_time
  std::vector<double> windowEnds;              // t_k + T per window
  std::vector<std::vector<double>> controls;   // per window, per actuator
  std::vector<bool> steps;                     // per actuator: held over each window (muscles) or linear between the
                                               // nodes (KneeCMCController::control); empty: all held
  std::vector<double> startControls;           // per actuator, at start; empty: the first window's
};

// Writes the file whole (io::writeWholeFile); throws FileAccessError naming the path.
void writeControlsXml(const std::string& path, const ControlsTimeline& timeline, int precision);

}  // namespace kneesim
