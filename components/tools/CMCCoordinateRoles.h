#pragma once
// The role of each coordinate in computed muscle control on a 6-dof knee (thesis ch. 5), from a CMCTool setup:
//   tracked      the active tasks of task_set_file: their desired accelerations are met (Eq. 7, 12-13);
//   prescribed   <prescribed_coordinates>: follow the desired kinematics exactly (the thesis prescribes the pelvis;
//                its lower-extremity model has no upper body, so a whole-body model prescribes that too);
//   free         <free_coordinates>: neither tracked nor prescribed, driven by the loads (the tibiofemoral
//                adduction, rotation and translations, the patellofemoral coordinates). Coordinates named in no
//                list are free as well (as in CMC without the 6-dof mode); the list declares which ones must be;
//   q_x          <zero_acceleration_coordinates>, among the free ones: held at zero acceleration while the
//                actuators' potentials are computed (Eq. 8-11). Non-empty switches the 6-dof mode on.
// Each list holds names or globs (* any run of characters, ? one character, [..] a set: fnmatch(3)). Checked
// against the model and the tasks before any output exists; each error names the setup's file:line and the fix:
// a name (or glob) that matches no coordinate, a coordinate in two roles, a tracked coordinate listed as free,
// a free or prescribed coordinate the model locks, q_x that are all locked, q_x outside the free coordinates.
#include "framework/SourceLocation.h"
#include "model/Model.h"

#include <string>
#include <vector>

namespace kneesim {

struct CMCCoordinateList {
  std::vector<std::string> patterns;  // as the setup lists them
  SourceLocation location;            // of the setup's element (the setup itself if it is not given)
  std::string property;               // the element's name, for messages
};

struct CMCCoordinateRoles {
  // Indices in model.coordinates(), in model order.
  std::vector<std::size_t> prescribed, free, zeroAcceleration;
  bool sixDof() const { return !zeroAcceleration.empty(); }
};

// `tracked`: the tasks' coordinates (indices in model.coordinates()). Throws InputError (the header lists the cases).
CMCCoordinateRoles resolveCoordinateRoles(const Model& model, const std::vector<std::size_t>& tracked, const CMCCoordinateList& prescribed,
                                          const CMCCoordinateList& free, const CMCCoordinateList& zeroAcceleration);

// The coordinates (indices) whose names match any of `patterns`; each pattern that matches none is an InputError
// naming `list`'s location, with the nearest coordinate name.
std::vector<std::size_t> matchCoordinates(const Model& model, const CMCCoordinateList& list);

}  // namespace kneesim
