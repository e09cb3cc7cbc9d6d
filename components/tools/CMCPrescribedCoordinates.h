#pragma once
// The prescribed coordinates of computed muscle control (CMCTool <prescribed_coordinates>; thesis ch. 5: "pelvis
// generalized coordinates were prescribed to track measured values"): each follows the desired kinematics exactly,
// the same quintic spline the controller tracks (CoordinateTrajectory), through the model's own prescribed motion:
// the coordinate is marked <prescribed> with a function of time that evaluates the spline, and Model::build makes it
// a Simbody Constraint::PrescribedMotion (as OpenSim prescribes a coordinate). So its value, speed and acceleration
// at every time are the spline's (given, not optimised: the acceleration-level constraint q'' = f''(t)), and its
// generalized force is the constraint's multiplier, whatever it takes. The controller's potentials are the
// constrained accelerations (tools/KneeCMCController.h). Before the run starts the model's default state is
// projected at t = 0, usually outside the file's time range: there the function holds the file's end value (the
// spline is not evaluated outside its data); only the default pose of the prescribed coordinates is affected (the
// knee's ligament slack lengths are fixed by the knee's own coordinates).
#include "model/Model.h"
#include "tools/CoordinateTrajectory.h"

#include <memory>
#include <vector>

namespace kneesim {

// Marks model.coordinates()[i] for each i in `indices` prescribed by `desired` (before the model is built).
void prescribeDesiredKinematics(Model& model, const std::shared_ptr<const CoordinateTrajectory>& desired, const std::vector<std::size_t>& indices);

}  // namespace kneesim
