#pragma once
// A ligament bundle: a nonlinear spring along a GeometryPath (thesis ch. 5, Eq. 3-4; Blankevoort
// and Huiskes 1991). Reads OpenSim's Blankevoort1991Ligament unmodified (registered under both
// names).
//
// With path length L and slack length l0, strain e = (L - l0) / l0 and strain rate e' = L' / l0.
// Spring force, e_t = transition_strain = 2 e_l (thesis: e_l = 0.03), k = linear_stiffness:
//   F_s = 0                        e < 0      (slack)
//   F_s = k e^2 / (2 e_t)          0 <= e <= e_t   (toe; thesis: k e^2 / (4 e_l))
//   F_s = k (e - e_t / 2)          e > e_t    (linear; thesis: k (e - e_l))
// F_s and dF_s/de = k e / e_t are continuous at 0 and at e_t.
// Damping (OpenSim 4's Blankevoort1991Ligament): F_d = c e' while stretched (e > 0) and
// lengthening (e' > 0), else 0; c = damping_coefficient in N s per unit strain.
// Tension F = F_s + F_d >= 0 pulls the path's points together (BuiltPath::applyTension).
// Potential energy (elastic part): V = integral of F_s dL from l0 to L = l0 * integral_0^e F_s de:
//   V = l0 k e^3 / (6 e_t)                                       0 <= e <= e_t
//   V = l0 k (e_t^2 / 6 + (e^2 - e_t^2) / 2 - e_t (e - e_t) / 2)   e > e_t
// Slack length: slack_length directly, or (KneeSim extension) from reference_strain e_ref at
// the model's default pose (thesis Eq. 4): l0 = L_ref / (1 + e_ref), computed once when the
// model is built and kept in the bundle's Simbody element with its path (the component holds
// declarations only).
#include "paths/GeometryPath.h"
#include "model/Force.h"

namespace kneesim::ligaments {

// Thesis Eq. 3 with OpenSim's parameters. Pure functions of strain; no state.
struct BlankevoortLaw {
  double stiffness = 0;         // k [N per unit strain]
  double transitionStrain = 0;  // e_t = 2 e_l
  double damping = 0;           // c [N s per unit strain]

  double springForce(double strain) const;
  double springForceSlope(double strain) const;  // dF_s/de [N]
  double dampingForce(double strain, double strainRate) const;
  // Elastic energy per unit slack length, integral_0^e F_s de [N]; times l0 gives joules.
  double energyPerSlackLength(double strain) const;
};

class LigamentBundle : public Force {
  KNEESIM_COMPONENT(LigamentBundle)
 public:
  ObjectProperty<paths::GeometryPath> path{this, "geometrypath", "The path of the bundle (OpenSim's unnamed GeometryPath)", true};
  Property<double> linearStiffness{this, "linear_stiffness", Required{}, "N",
                                   "k: slope of the linear region, force per unit strain (thesis Table 3)"};
  Property<double> transitionStrain{this, "transition_strain", 0.06, "",
                                    "e_t = 2 e_l: strain where the quadratic toe region ends (Blankevoort 1991; thesis e_l = 0.03)"};
  Property<double> dampingCoefficient{this, "damping_coefficient", 0.003, "N s",
                                      "c: damping force c * strain rate, only while stretched and lengthening (OpenSim 4 default)"};
  Property<double> slackLength{this, "slack_length", 0.0, "m", "l0: length at which the bundle starts to carry tension"};
  Property<double> referenceStrain{this, "reference_strain", 0.0, "",
                                   "KneeSim: strain at the model's default pose; sets l0 = L_ref / (1 + reference_strain) (thesis Eq. 4)"};

  void validate(DiagnosticList& out) const override;
  void addToSystem(ModelBuildContext& context) const override;

  std::vector<std::string> outputNames() const override { return {"length", "strain", "strain_rate", "force"}; }
  void computeOutputs(const SimTK::State& s, double* values) const override;

  BlankevoortLaw law() const { return {linearStiffness(), transitionStrain(), dampingCoefficient()}; }
  // l0 [m]: slack_length, or from reference_strain at the default pose (needs the built model).
  double restingLength() const;

  // Per state (built model; Position for length/strain/springForce/potentialEnergy, Velocity for
  // the rest). Each finds the bundle's element in its model (for outputs and tests; a step does
  // not look anything up).
  double length(const SimTK::State& s) const;
  double lengtheningSpeed(const SimTK::State& s) const;
  double strain(const SimTK::State& s) const;
  double strainRate(const SimTK::State& s) const;
  double springForce(const SimTK::State& s) const;
  double dampingForce(const SimTK::State& s) const;
  double tension(const SimTK::State& s) const;
  double potentialEnergy(const SimTK::State& s) const;  // [J]
};

}  // namespace kneesim::ligaments
