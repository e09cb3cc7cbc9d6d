#include "LigamentBundle.h"

#include "model/Model.h"

#include <cmath>
#include <memory>
#include <stdexcept>

namespace kneesim::ligaments {

double BlankevoortLaw::springForce(double e) const {
  if (e <= 0) return 0;
  if (e <= transitionStrain) return stiffness * e * e / (2 * transitionStrain);
  return stiffness * (e - 0.5 * transitionStrain);
}

double BlankevoortLaw::springForceSlope(double e) const {
  if (e <= 0) return 0;
  if (e <= transitionStrain) return stiffness * e / transitionStrain;
  return stiffness;
}

double BlankevoortLaw::dampingForce(double e, double eRate) const {
  return (e > 0 && eRate > 0) ? damping * eRate : 0.0;
}

double BlankevoortLaw::energyPerSlackLength(double e) const {
  const double et = transitionStrain;
  if (e <= 0) return 0;
  if (e <= et) return stiffness * e * e * e / (6 * et);
  return stiffness * (et * et / 6 + 0.5 * (e * e - et * et) - 0.5 * et * (e - et));
}

namespace {


// The Simbody force element: the bundle as built, with its path and its slack length l0.
class LigamentForceElement : public SimTK::Force::Custom::Implementation, public ModelElement {
 public:
  LigamentForceElement(const LigamentBundle& ligament, std::unique_ptr<paths::BuiltPath> path)
      : ligament_(ligament), path_(std::move(path)), law_(ligament.law()),
        restingLength_(ligament.referenceStrain.isSet() ? -1 : ligament.slackLength()) {}

  const paths::BuiltPath& path() const { return *path_; }
  paths::BuiltPath& updPath() { return *path_; }

  // Thesis Eq. 4 at the model's default pose, once, after build.
  bool needsDefaultState() const override { return restingLength_ < 0; }
  void atDefaultState(const SimTK::State& s) override { restingLength_ = path_->length(s) / (1 + ligament_.referenceStrain()); }

  double restingLength() const {
    if (restingLength_ < 0) throw std::logic_error(ligament_.describe() + ": reference_strain needs the built model to find the slack length");
    return restingLength_;
  }
  double strain(const SimTK::State& s) const { return (path_->length(s) - restingLength()) / restingLength(); }
  double strainRate(const SimTK::State& s) const { return path_->lengtheningSpeed(s) / restingLength(); }
  double tension(const SimTK::State& s) const {
    const double e = strain(s);
    if (e <= 0) return 0;  // slack: no tension, and no damping (strain rate not needed)
    return law_.springForce(e) + law_.dampingForce(e, strainRate(s));
  }
  double potentialEnergy(const SimTK::State& s) const { return restingLength() * law_.energyPerSlackLength(strain(s)); }

  void realizeTopology(SimTK::State& state) const override { path_->allocateCache(state); }

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector& mobilityForces) const override {
    const double t = tension(s);  // 0 while slack (no damping either)
    if (t > 0) path_->applyTension(s, t, bodyForces, mobilityForces);
  }

  SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override { return potentialEnergy(s); }

  bool dependsOnlyOnPositions() const override { return law_.damping == 0; }

 private:
  const LigamentBundle& ligament_;  // its declared parameters
  const std::unique_ptr<paths::BuiltPath> path_;
  // The declared parameters as built (the model is immutable after build): Simbody asks dependsOnlyOnPositions
  // at every realization, and a property read per evaluation showed in DM's profiles.
  const BlankevoortLaw law_;
  double restingLength_;  // l0 [m]; < 0 until atDefaultState() for reference_strain
};

const LigamentForceElement& elementOfBundle(const LigamentBundle& l) { return elementOf<LigamentForceElement>(l); }

}  // namespace

void LigamentBundle::validate(DiagnosticList& out) const {
  if (linearStiffness() < 0 || !std::isfinite(linearStiffness()))
    out.error(locationOf(linearStiffness), describe() + ": linear_stiffness must be >= 0 N, got " + linearStiffness.text(),
              "give the force per unit strain of the linear region (thesis Table 3: 1000 to 5000 N)");
  if (!(transitionStrain() > 0) || !std::isfinite(transitionStrain()))
    out.error(locationOf(transitionStrain), describe() + ": transition_strain must be > 0, got " + transitionStrain.text(),
              "use 0.06 (2 e_l with e_l = 0.03)");
  if (dampingCoefficient() < 0 || !std::isfinite(dampingCoefficient()))
    out.error(locationOf(dampingCoefficient), describe() + ": damping_coefficient must be >= 0, got " + dampingCoefficient.text(),
              "negative damping adds energy; use 0.003 N s (OpenSim's default) or 0");
  if (slackLength.isSet() && referenceStrain.isSet())
    out.error(locationOf(referenceStrain), describe() + ": both slack_length and reference_strain are given",
              "keep one: slack_length in metres, or reference_strain to compute it at the default pose");
  else if (referenceStrain.isSet()) {
    if (!(referenceStrain() > -1) || !std::isfinite(referenceStrain()))
      out.error(locationOf(referenceStrain), describe() + ": reference_strain must be > -1, got " + referenceStrain.text(),
                "a strain of -1 would make the slack length infinite");
  } else if (!slackLength.isSet()) {
    out.error(location(), describe() + ": no slack_length", "add <slack_length> (m), or <reference_strain> (thesis Eq. 4)");
  } else if (!(slackLength() > 0) || !std::isfinite(slackLength())) {
    out.error(locationOf(slackLength), describe() + ": slack_length must be > 0 m, got " + slackLength.text(),
              "give the length at which the bundle starts to carry tension");
  }
}

void LigamentBundle::addToSystem(ModelBuildContext& ctx) const {
  auto* element = new LigamentForceElement(*this, path.get()->build(ctx));
  ctx.addElement(*this, *element);
  ctx.addElement(*path.get(), element->updPath());
  const SimTK::Force::Custom force(ctx.forces, element);  // Simbody owns the element
  ctx.addAheadWork(element->path(), force.getForceIndex());  // its path, computed ahead on the model's threads
}

double LigamentBundle::restingLength() const { return elementOfBundle(*this).restingLength(); }
double LigamentBundle::length(const SimTK::State& s) const { return elementOfBundle(*this).path().length(s); }
double LigamentBundle::lengtheningSpeed(const SimTK::State& s) const { return elementOfBundle(*this).path().lengtheningSpeed(s); }
double LigamentBundle::strain(const SimTK::State& s) const { return elementOfBundle(*this).strain(s); }
double LigamentBundle::strainRate(const SimTK::State& s) const { return elementOfBundle(*this).strainRate(s); }
double LigamentBundle::springForce(const SimTK::State& s) const { return law().springForce(strain(s)); }
double LigamentBundle::dampingForce(const SimTK::State& s) const {
  const double e = strain(s);
  return e > 0 ? law().dampingForce(e, strainRate(s)) : 0.0;
}
double LigamentBundle::tension(const SimTK::State& s) const { return elementOfBundle(*this).tension(s); }
double LigamentBundle::potentialEnergy(const SimTK::State& s) const { return elementOfBundle(*this).potentialEnergy(s); }

void LigamentBundle::computeOutputs(const SimTK::State& s, double* values) const {
  const LigamentForceElement* element = findElementOf<LigamentForceElement>(*this);
  if (!element) {  // not applied (appliesForce false): not part of the system
    for (int i = 0; i < 4; ++i) values[i] = SimTK::NaN;
    return;
  }
  values[0] = element->path().length(s);
  values[1] = element->strain(s);
  values[2] = element->strainRate(s);
  values[3] = element->tension(s);
}

}  // namespace kneesim::ligaments
