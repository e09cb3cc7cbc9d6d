#pragma once
// Pennation with constant fibre thickness (muscle of constant width; Zajac 1989; OpenSim
// MuscleFixedWidthPennationModel), shared by Thelen2003Muscle and Millard2012EquilibriumMuscle:
//
//   l_M sin(alpha) = h = l_M0 sin(alpha_0)   (the height h stays constant)
//   l_M cos(alpha) = l_MT - l_T              (the fibre's projection on the tendon's line)
//   so  l_M = sqrt(h^2 + (l_MT - l_T)^2),  dl_M/dt = cos(alpha) d(l_MT - l_T)/dt,
//       dalpha/dt = -tan(alpha) (dl_M/dt) / l_M,  and the fibre force along the tendon is F_M cos(alpha).
//
// Guard as alpha -> 90 deg: the fibre length is never below
//   l_min = max(minimum_fiber_length_floor, h / sin(maximum_pennation_angle))
// (OpenSim: maximum_pennation_angle acos(0.1) = 84.26 deg, so cos(alpha) >= 0.1 and 1/cos(alpha) stays finite;
// the floor is 0.01 l_M0 for Thelen2003Muscle and min_norm_active_fiber_length l_M0 for Millard). fiberLength()
// clamps to l_min, also when the projection l_MT - l_T is zero or negative (a tendon longer than the whole
// unit); the muscle component then holds the fibre there while its velocity would shorten it further.
namespace kneesim::muscles {

struct FixedWidthPennationParameters {
  double optimal_fiber_length = 0.1;               // [m] l_M0, > 0 (OpenSim Muscle default 0.1)
  double pennation_angle_at_optimal = 0.0;         // [rad] alpha_0 in [0, maximum_pennation_angle) (OpenSim 0)
  double maximum_pennation_angle = 1.4706289056333368;  // [rad] acos(0.1), in (0, pi/2] (OpenSim)
  double minimum_fiber_length_floor = 0.001;       // [m] >= 0; 0.01 l_M0 for the default l_M0 (OpenSim Thelen)
};

class FixedWidthPennation {
 public:
  // Throws std::invalid_argument naming the property when a value is outside the ranges above.
  explicit FixedWidthPennation(const FixedWidthPennationParameters& parameters);

  double height() const { return height_; }                        // h [m]
  double minimumFiberLength() const { return minimumFiberLength_; }  // l_min [m]

  // l_M [m] from the muscle-tendon length and the tendon length, clamped to l_min.
  double fiberLength(double muscleTendonLength, double tendonLength) const;
  // The rigid-tendon case: l_T = tendon_slack_length.
  double fiberLengthRigidTendon(double muscleTendonLength, double tendonSlackLength) const {
    return fiberLength(muscleTendonLength, tendonSlackLength);
  }
  double pennationAngle(double fiberLength) const;          // alpha [rad]
  double cosPennation(double fiberLength) const;            // cos(alpha)
  double fiberLengthAlongTendon(double fiberLength) const;  // l_M cos(alpha) [m]
  double tendonLength(double muscleTendonLength, double fiberLength) const {  // l_MT - l_M cos(alpha) [m]
    return muscleTendonLength - fiberLengthAlongTendon(fiberLength);
  }
  // dl_M/dt from the rate of the projection d(l_MT - l_T)/dt [m/s].
  double fiberVelocity(double fiberLength, double alongTendonVelocity) const;
  // dalpha/dt [rad/s].
  double pennationAngularVelocity(double fiberLength, double fiberVelocity) const;

 private:
  double height_ = 0.0;
  double minimumFiberLength_ = 0.0;
};

}  // namespace kneesim::muscles
