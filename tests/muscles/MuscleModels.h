#pragma once
// Inline OpenSim 4 models for the muscle tests, and an independent integration of the block's ODE.
//
// The block (block_hanging_from_muscle.osim of opensim-core's tests, written in the 4.0 format): a
// 1 kg block on a slider along ground's Y axis (q = block_ty, the block's origin at (0, q, 0)),
// hanging from a Thelen2003Muscle from ground's origin to (0, 0.1, 0) on the block, so the path
// length is l_MT = -(q + 0.1) and the tendon force F_T pulls the block up: m q'' = F_T - m g.
// Parameters are those of the OpenSim file (F_max 100 N, l_M0 0.2 m, l_Ts 0.1 m, no pennation,
// v_max 10, ta 0.01 s, td 0.04 s, e0 0.033, e0M 0.6, KshapeActive 0.5, KshapePassive 4, Af 0.3,
// Flen 1.8, default_activation 0.025, default_fiber_length 0.253 m, q0 = -0.453943080260763 m).
#include "muscles/FirstOrderActivation.h"
#include "muscles/Thelen2003Curves.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <sstream>
#include <string>

namespace kneesim::test {

constexpr double kBlockMass = 1.0;                      // kg (the OpenSim file)
constexpr double kBlockDefaultQ = -0.453943080260763;   // m (the OpenSim file)
constexpr double kGravity = 9.80665;                    // m/s^2 (the OpenSim file)

// `muscleExtra`: more properties of the muscle; `locked`: the slider locked at q0 (isometric).
inline std::string blockModelXml(const std::string& muscleExtra = "", bool locked = false) {
  std::ostringstream x;
  x << R"(<?xml version="1.0" encoding="UTF-8"?>
<OpenSimDocument Version="40000">
  <Model name="block_hanging_from_muscle">
    <gravity>0 -9.80665 0</gravity>
    <Ground name="ground"/>
    <BodySet name="bodyset"><objects>
      <Body name="block"><mass>1</mass><mass_center>0 0 0</mass_center><inertia>0.01666667 0.01666667 0.01666667 0 0 0</inertia></Body>
    </objects></BodySet>
    <JointSet name="jointset"><objects>
      <SliderJoint name="ground_block">
        <socket_parent_frame>ground_offset</socket_parent_frame>
        <socket_child_frame>block_offset</socket_child_frame>
        <coordinates><Coordinate name="block_ty"><default_value>-0.453943080260763</default_value>
          <locked>)" << (locked ? "true" : "false") << R"(</locked></Coordinate></coordinates>
        <frames>
          <PhysicalOffsetFrame name="ground_offset"><socket_parent>/ground</socket_parent><orientation>0 0 1.5707963267948966</orientation></PhysicalOffsetFrame>
          <PhysicalOffsetFrame name="block_offset"><socket_parent>/bodyset/block</socket_parent><orientation>0 0 1.5707963267948966</orientation></PhysicalOffsetFrame>
        </frames>
      </SliderJoint>
    </objects></JointSet>
    <ForceSet name="forceset"><objects>
      <Thelen2003Muscle name="muscle">
        <min_control>0</min_control>
        <max_control>1</max_control>
        <GeometryPath name="geometrypath">
          <PathPointSet><objects>
            <PathPoint name="muscle-P1"><socket_parent_frame>/ground</socket_parent_frame><location>0 0 0</location></PathPoint>
            <PathPoint name="muscle-P2"><socket_parent_frame>/bodyset/block</socket_parent_frame><location>0 0.1 0</location></PathPoint>
          </objects></PathPointSet>
        </GeometryPath>
        <max_isometric_force>100</max_isometric_force>
        <optimal_fiber_length>0.2</optimal_fiber_length>
        <tendon_slack_length>0.1</tendon_slack_length>
        <pennation_angle_at_optimal>0</pennation_angle_at_optimal>
        <max_contraction_velocity>10</max_contraction_velocity>
        <default_activation>0.025</default_activation>
        <default_fiber_length>0.253</default_fiber_length>
        <activation_time_constant>0.01</activation_time_constant>
        <deactivation_time_constant>0.04</deactivation_time_constant>
        <FmaxTendonStrain>0.033</FmaxTendonStrain>
        <FmaxMuscleStrain>0.6</FmaxMuscleStrain>
        <KshapeActive>0.5</KshapeActive>
        <KshapePassive>4</KshapePassive>
        <Af>0.3</Af>
        <Flen>1.8</Flen>
        )" << muscleExtra << R"(
      </Thelen2003Muscle>
    </objects></ForceSet>
  </Model>
</OpenSimDocument>
)";
  return x.str();
}

// The block's ODE written out by hand from Thelen 2003 (curves of components/muscles), for RK4:
// y = (q, q', a, l_M); pennation 0, so l_T = l_MT - l_M.
struct BlockOde {
  muscles::Thelen2003Curves curves{{0.033, 0.6, 0.5, 4.0, 0.3, 1.8, 0.95}};
  muscles::FirstOrderActivationParameters activation{0.01, 0.04, 0.01};
  double Fmax = 100, lM0 = 0.2, lTs = 0.1, vMax = 10 * 0.2;
  std::function<double(double)> excitation;

  double tendonForce(const std::array<double, 4>& y) const {
    const double lMT = -(y[0] + 0.1);
    return Fmax * curves.tendonForceLength((lMT - y[3]) / lTs);
  }
  std::array<double, 4> rates(double t, const std::array<double, 4>& y) const {
    const double a = std::clamp(y[2], activation.minimum_activation, 1.0);
    const double lM = std::max(y[3], 0.01 * lM0);
    const double FT = tendonForce(y);
    const double lN = lM / lM0;
    const double fV = (FT / Fmax - curves.passiveForceLength(lN)) / (a * curves.activeForceLength(lN));
    const double vM = curves.fiberVelocity(a, fV) * vMax;
    return {y[1], FT / kBlockMass - kGravity, muscles::activationRate(activation, excitation(t), y[2]), vM};
  }
  // Classic RK4 from t0 to t1 in steps of h.
  std::array<double, 4> integrate(std::array<double, 4> y, double t0, double t1, double h) const {
    const int n = static_cast<int>(std::ceil((t1 - t0) / h - 1e-9));
    const double dt = (t1 - t0) / n;
    double t = t0;
    for (int i = 0; i < n; ++i, t = t0 + i * dt) {
      const auto k1 = rates(t, y);
      std::array<double, 4> y2, y3, y4;
      for (int j = 0; j < 4; ++j) y2[j] = y[j] + 0.5 * dt * k1[j];
      const auto k2 = rates(t + 0.5 * dt, y2);
      for (int j = 0; j < 4; ++j) y3[j] = y[j] + 0.5 * dt * k2[j];
      const auto k3 = rates(t + 0.5 * dt, y3);
      for (int j = 0; j < 4; ++j) y4[j] = y[j] + dt * k3[j];
      const auto k4 = rates(t + dt, y4);
      for (int j = 0; j < 4; ++j) y[j] += dt / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    }
    return y;
  }
};

}  // namespace kneesim::test
