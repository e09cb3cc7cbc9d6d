#pragma once
// The four curve objects a Millard2012EquilibriumMuscle holds in an .osim file (OpenSim 4's ActiveForceLengthCurve,
// ForceVelocityCurve, FiberForceLengthCurve, TendonForceLengthCurve), read with OpenSim's property names. Each is
// a declaration only: its parameters() feed the curve mathematics of components/muscles (the shapes, equations
// and sources are documented there), and its defaults are that code's documented defaults. An .osim <defaults>
// block may give any of these (the reader applies it). validate() builds the curve once, so a value outside
// OpenSim's conditions is reported at load, naming the property.
#include "framework/Component.h"
#include "muscles/ActiveForceLengthCurve.h"
#include "muscles/FiberForceLengthCurve.h"
#include "muscles/ForceVelocityCurve.h"
#include "muscles/TendonForceLengthCurve.h"

namespace kneesim::muscles::osim {

class ActiveForceLengthCurve : public Component {
  KNEESIM_COMPONENT(ActiveForceLengthCurve)
  static constexpr muscles::ActiveForceLengthCurveParameters kDefault{};

 public:
  Property<double> minNormActiveFiberLength{this, "min_norm_active_fiber_length", kDefault.min_norm_active_fiber_length,
                                            "", "l~ where the steep ascending limb starts (also Millard's shortest fibre)"};
  Property<double> transitionNormFiberLength{this, "transition_norm_fiber_length", kDefault.transition_norm_fiber_length,
                                             "", "l~ where the steep ascending limb meets the shallow one"};
  Property<double> maxNormActiveFiberLength{this, "max_norm_active_fiber_length", kDefault.max_norm_active_fiber_length,
                                            "", "l~ where the descending limb ends"};
  Property<double> shallowAscendingSlope{this, "shallow_ascending_slope", kDefault.shallow_ascending_slope, "",
                                         "Slope of the shallow ascending limb"};
  Property<double> minimumValue{this, "minimum_value", kDefault.minimum_value, "",
                                "Floor of the curve (> 0 for a muscle without fibre damping)"};

  muscles::ActiveForceLengthCurveParameters parameters() const;
  void validate(DiagnosticList& out) const override;
};

class ForceVelocityCurve : public Component {
  KNEESIM_COMPONENT(ForceVelocityCurve)
  static constexpr muscles::ForceVelocityCurveParameters kDefault{};

 public:
  Property<double> concentricSlopeAtVmax{this, "concentric_slope_at_vmax", kDefault.concentric_slope_at_vmax, "",
                                         "df_V/dv~ at v~ = -1"};
  Property<double> concentricSlopeNearVmax{this, "concentric_slope_near_vmax", kDefault.concentric_slope_near_vmax, "",
                                           "df_V/dv~ at v~ = -0.9"};
  Property<double> isometricSlope{this, "isometric_slope", kDefault.isometric_slope, "", "df_V/dv~ at v~ = 0"};
  Property<double> eccentricSlopeAtVmax{this, "eccentric_slope_at_vmax", kDefault.eccentric_slope_at_vmax, "",
                                        "df_V/dv~ at v~ = 1"};
  Property<double> eccentricSlopeNearVmax{this, "eccentric_slope_near_vmax", kDefault.eccentric_slope_near_vmax, "",
                                          "df_V/dv~ at v~ = 0.9"};
  Property<double> maxEccentricVelocityForceMultiplier{this, "max_eccentric_velocity_force_multiplier",
                                                       kDefault.max_eccentric_velocity_force_multiplier, "",
                                                       "f_V at v~ = 1 (lengthening at v_max)"};
  Property<double> concentricCurviness{this, "concentric_curviness", kDefault.concentric_curviness, "",
                                       "Bend of the concentric elbows, in [0, 1]"};
  Property<double> eccentricCurviness{this, "eccentric_curviness", kDefault.eccentric_curviness, "",
                                      "Bend of the eccentric elbows, in [0, 1]"};

  muscles::ForceVelocityCurveParameters parameters() const;
  void validate(DiagnosticList& out) const override;
};

// stiffness_at_low_force, stiffness_at_one_norm_force and curviness are optional, as in OpenSim: all three given,
// or none (then OpenSim's values: 0.2, 2 / (e1 - e0), 0.75; the declared defaults below are those for e0 = 0,
// e1 = 0.7).
class FiberForceLengthCurve : public Component {
  KNEESIM_COMPONENT(FiberForceLengthCurve)
  static constexpr muscles::FiberForceLengthCurveParameters kDefault{};

 public:
  Property<double> strainAtZeroForce{this, "strain_at_zero_force", kDefault.strain_at_zero_force, "",
                                     "Fibre strain where f_PE starts (e0)"};
  Property<double> strainAtOneNormForce{this, "strain_at_one_norm_force", kDefault.strain_at_one_norm_force, "",
                                        "Fibre strain at f_PE = 1 (e1)"};
  Property<double> stiffnessAtLowForce{this, "stiffness_at_low_force", 0.2, "", "Optional: df_PE/dl~ at the toe"};
  Property<double> stiffnessAtOneNormForce{this, "stiffness_at_one_norm_force", 2.0 / 0.7, "",
                                           "Optional: df_PE/dl~ at f_PE = 1 (default 2 / (e1 - e0))"};
  Property<double> curviness{this, "curviness", 0.75, "", "Optional: bend of the elbows, in [0, 1]"};

  muscles::FiberForceLengthCurveParameters parameters() const;
  void validate(DiagnosticList& out) const override;
};

// stiffness_at_one_norm_force, norm_force_at_toe_end and curviness are optional, as in OpenSim: all three given, or
// none (then OpenSim's values: 1.375 / e0, 2/3, 0.5; the declared defaults are those for e0 = 0.049).
class TendonForceLengthCurve : public Component {
  KNEESIM_COMPONENT(TendonForceLengthCurve)
  static constexpr muscles::TendonForceLengthCurveParameters kDefault{};

 public:
  Property<double> strainAtOneNormForce{this, "strain_at_one_norm_force", kDefault.strain_at_one_norm_force, "",
                                        "Tendon strain at f_T = 1 (e0)"};
  Property<double> stiffnessAtOneNormForce{this, "stiffness_at_one_norm_force", 1.375 / 0.049, "",
                                           "Optional: df_T/dl~_T of the linear stretch (default 1.375 / e0)"};
  Property<double> normForceAtToeEnd{this, "norm_force_at_toe_end", 2.0 / 3.0, "",
                                     "Optional: f_T where the toe ends, in (0, 1)"};
  Property<double> curviness{this, "curviness", 0.5, "", "Optional: bend of the toe's elbows, in [0, 1]"};

  muscles::TendonForceLengthCurveParameters parameters() const;
  void validate(DiagnosticList& out) const override;
};

}  // namespace kneesim::muscles::osim
