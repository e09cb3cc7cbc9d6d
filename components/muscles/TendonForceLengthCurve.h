#pragma once
// Millard 2012 tendon force-length curve (Millard et al. 2013; OpenSim TendonForceLengthCurve): the normalized
// tendon force f_T(l~_T), l~_T = l_T / tendon_slack_length, force normalized by max_isometric_force.
//
// Two quintic Bézier elbows (QuinticBezierCurve.h) make the toe region, from (1, 0) slope 0 to the toe end
// (x_toe, norm_force_at_toe_end) with slope k_iso = stiffness_at_one_norm_force; beyond x_toe the curve is the
// straight line of slope k_iso through (1 + strain_at_one_norm_force, 1), so f_T(1 + e0) = 1 exactly. Zero below
// slack (l~_T <= 1). The toe's inner corner: x_foot = 1 + (x_toe - 1)/10, the mid-toe point at half the toe force
// on the linear stretch's line, its slope from x_foot, and the control point half-way from x_foot. C2 everywhere.
// integral() is the normalized strain energy (multiply by F_max l_Ts for joules).
#include <optional>

#include "muscles/MillardCurve.h"

namespace kneesim::muscles {

// Property names and defaults as OpenSim's TendonForceLengthCurve documents them ("Default Parameter Values",
// fitted to Maganaris & Paul 2002 and Magnusson et al. 2001). The optional ones are all given or all left out.
struct TendonForceLengthCurveParameters {
  double strain_at_one_norm_force = 0.049;             // [1] e0, tendon strain at f_T = 1 (OpenSim docs)
  std::optional<double> stiffness_at_one_norm_force;   // [1] default 1.375 / e0 (OpenSim docs)
  std::optional<double> norm_force_at_toe_end;         // [1] in (0, 1), default 2/3 (OpenSim docs)
  std::optional<double> curviness;                     // [1] in [0, 1], default 0.5 (OpenSim docs)
};

class TendonForceLengthCurve : public MillardCurve {
 public:
  // Throws std::invalid_argument naming the property when e0 > 0, k_iso > 1/e0, 0 < f_toe < 1,
  // 0 <= curviness <= 1 or "all optional or none" fails.
  explicit TendonForceLengthCurve(const TendonForceLengthCurveParameters& parameters = {});

  // value(l~_T), derivatives; integral(l~_T) = int f_T, the normalized strain energy of the tendon;
  // inverse(f) = the l~_T at which f_T = f, the tendon length from its force: see MillardCurve.

  double strainAtOneNormForce() const { return e0_; }
  double stiffnessAtOneNormForceInUse() const { return kIso_; }
  double normForceAtToeEndInUse() const { return fToe_; }
  double curvinessInUse() const { return curviness_; }

 private:
  TendonForceLengthCurve(double e0, double kIso, double fToe, double curviness, int given);
  double e0_, kIso_, fToe_, curviness_;
};

}  // namespace kneesim::muscles
