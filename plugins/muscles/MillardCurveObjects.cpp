#include "MillardCurveObjects.h"

#include <stdexcept>

namespace kneesim::muscles::osim {
namespace {

// Builds the curve from the parameters once; OpenSim's conditions are checked by the curve's constructor, whose
// message names the property.
template <class Curve, class Parameters>
void checkCurve(const Component& c, const Parameters& p, DiagnosticList& out) {
  try {
    Curve curve(p);
    (void)curve;
  } catch (const std::invalid_argument& e) {
    out.error(c.location(), c.describe() + ": " + e.what(), "give values that meet OpenSim's conditions for this curve");
  }
}

// The optional trio: all given (through the object or the model's <defaults>) or none.
bool allOrNoneGiven(const Component& c, std::initializer_list<const PropertyBase*> optional, DiagnosticList& out) {
  int given = 0;
  for (const PropertyBase* p : optional) given += p->isSet();
  if (given == 0 || given == static_cast<int>(optional.size())) return true;
  std::string names;
  for (const PropertyBase* p : optional) names += (names.empty() ? "<" : ", <") + p->name() + ">";
  out.error(c.location(), c.describe() + " gives some of " + names + " but not all",
            "give all three, or none for OpenSim's defaults");
  return false;
}

}  // namespace

muscles::ActiveForceLengthCurveParameters ActiveForceLengthCurve::parameters() const {
  return {minNormActiveFiberLength(), transitionNormFiberLength(), maxNormActiveFiberLength(), shallowAscendingSlope(),
          minimumValue()};
}

void ActiveForceLengthCurve::validate(DiagnosticList& out) const {
  checkCurve<muscles::ActiveForceLengthCurve>(*this, parameters(), out);
}

muscles::ForceVelocityCurveParameters ForceVelocityCurve::parameters() const {
  return {concentricSlopeAtVmax(),  concentricSlopeNearVmax(), isometricSlope(),
          eccentricSlopeAtVmax(),   eccentricSlopeNearVmax(),  maxEccentricVelocityForceMultiplier(),
          concentricCurviness(),    eccentricCurviness()};
}

void ForceVelocityCurve::validate(DiagnosticList& out) const {
  checkCurve<muscles::ForceVelocityCurve>(*this, parameters(), out);
}

muscles::FiberForceLengthCurveParameters FiberForceLengthCurve::parameters() const {
  muscles::FiberForceLengthCurveParameters p;
  p.strain_at_zero_force = strainAtZeroForce();
  p.strain_at_one_norm_force = strainAtOneNormForce();
  if (stiffnessAtLowForce.isSet() && stiffnessAtOneNormForce.isSet() && curviness.isSet()) {
    p.stiffness_at_low_force = stiffnessAtLowForce();
    p.stiffness_at_one_norm_force = stiffnessAtOneNormForce();
    p.curviness = curviness();
  }
  return p;
}

void FiberForceLengthCurve::validate(DiagnosticList& out) const {
  if (allOrNoneGiven(*this, {&stiffnessAtLowForce, &stiffnessAtOneNormForce, &curviness}, out))
    checkCurve<muscles::FiberForceLengthCurve>(*this, parameters(), out);
}

muscles::TendonForceLengthCurveParameters TendonForceLengthCurve::parameters() const {
  muscles::TendonForceLengthCurveParameters p;
  p.strain_at_one_norm_force = strainAtOneNormForce();
  if (stiffnessAtOneNormForce.isSet() && normForceAtToeEnd.isSet() && curviness.isSet()) {
    p.stiffness_at_one_norm_force = stiffnessAtOneNormForce();
    p.norm_force_at_toe_end = normForceAtToeEnd();
    p.curviness = curviness();
  }
  return p;
}

void TendonForceLengthCurve::validate(DiagnosticList& out) const {
  if (allOrNoneGiven(*this, {&stiffnessAtOneNormForce, &normForceAtToeEnd, &curviness}, out))
    checkCurve<muscles::TendonForceLengthCurve>(*this, parameters(), out);
}

}  // namespace kneesim::muscles::osim
