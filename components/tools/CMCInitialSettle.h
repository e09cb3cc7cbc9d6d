#pragma once
// The free coordinates of a CMC run (the knee's secondary coordinates: tibiofemoral adduction, rotation and
// translations, the patellofemoral coordinates) put into quasi-static equilibrium at initial_time, before the first
// window, as COMAK settles its secondary coordinates before its first frame (Smith et al. 2018, JAM).
// Why: the desired kinematics come from IK with those coordinates locked at the model's defaults, where the joint
// need not be in contact (DM og1 at heel strike: 6 N of tibiofemoral contact); CMC started there lets the tibia
// fall into the femur during the first window, and its optimisation cannot track through that.
// Held: every other coordinate at its value in the state (the desired kinematics at t0). Acting: every force of the
// model at the state's time, through tools/QuasiStaticSettler.h: gravity, the external loads (the ground reactions
// at t0 are model components), ligaments, contact, and the muscles with the activations they have, their fibre
// lengths put in equilibrium with their paths at every trial pose (with the fibre length held, a stiff tendon would
// act as a spring of some 1e5 N/m on every millimetre the patella moves).
// Speeds: zero for the settle (the quasi-static residual: no damping, no fibre velocity). After it every speed is
// restored, except the free coordinates', which are zero: the desired speed of a free coordinate is that of the
// locked IK value (zero) or of a path the settled pose is not on, and the quasi-static rate of the settled pose
// (dq_free/dq_flexion ~ 1 mm/rad times 5 rad/s at heel strike) is a 0.05 mm lag over a 0.01 s window, against the
// millimetre the settle corrects; a zero speed also leaves no damping force the settle did not see.
// Non-convergence is no error: the pose with the smallest residual is kept, and the report says so.
#include "tools/QuasiStaticSettler.h"

#include <Simbody.h>

#include <string>
#include <vector>

namespace kneesim {

class Model;
class Coordinate;
struct SourceLocation;

struct InitialSettleReport {
  SettleResult result;
  std::vector<std::string> names;  // the settled coordinates
  std::vector<bool> rotational;
  std::vector<double> before, after;                  // [rad or m]
  std::vector<double> residualBefore, residualAfter;  // generalized forces [N or N m]
  std::vector<std::string> locked;                    // free coordinates the model locks: left alone
  double seconds = 0;
  // The CMC log's lines: the settle's outcome, then per coordinate its move and residuals (deg or mm).
  std::string text() const;
};

// Tolerances of the initial settle: 0.1 N and 0.01 N m (0.5 N at the settler's 20 mm characteristic length) are
// below 0.02 % of a gait's body-weight loads (~700 N) and of the muscles' moments, far below what CMC's first window
// resolves; tighter is out of reach on faceted cartilage meshes (the residual is not smooth below ~0.01 N).
SettlerOptions initialSettleOptions();

// Settles `free` (indices in model.coordinates()) in `state` (q and u of the desired kinematics at its time). The
// state's other coordinates and every speed but the free ones' are as given on return; the auxiliary states (fibre
// lengths) are in equilibrium with the settled pose at zero speed: callers equilibrate them again at their speeds.
InitialSettleReport settleInitialFreeCoordinates(const Model& model, SimTK::State& state, const std::vector<std::size_t>& free,
                                                 const SettlerOptions& options = initialSettleOptions());

// The coordinates named (exactly) in `names`, as indices in model.coordinates(); a name the model lacks is an
// InputError naming `where` (the setup's element).
std::vector<std::size_t> coordinateIndices(const Model& model, const std::vector<std::string>& names, const SourceLocation& where,
                                           const std::string& property);

}  // namespace kneesim
