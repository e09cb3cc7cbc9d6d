#include "CoordinateForces.h"

#include "framework/Registry.h"
#include "model/ActuatorForceElement.h"
#include "model/Model.h"
#include "model/ModelBuildContext.h"

namespace kneesim::osim {

void checkCoordinateName(const Component& c, const Property<std::string>& p, DiagnosticList& out) {
  const Model* model = dynamic_cast<const Model*>(&c.root());
  if (!model || p().empty() || model->findCoordinate(p())) return;
  std::vector<std::string> names;
  for (Coordinate* k : model->coordinates()) names.push_back(k->name());
  const std::string guess = nearestName(p(), names);
  out.error(c.locationOf(p),
            c.describe() + ": <" + p.name() + "> '" + p() + "' is not a coordinate of the model",
            guess.empty() ? "give the name of one of the model's coordinates" : "did you mean '" + guess + "'?");
}

void SpringGeneralizedForce::validate(DiagnosticList& out) const {
  checkCoordinateName(*this, coordinate, out);
  if (viscosity() < 0) out.error(viscosity.location(), describe() + ": viscosity must be >= 0", "negative damping adds energy");
}

void SpringGeneralizedForce::addToSystem(ModelBuildContext& ctx) const {
  const CoordinateAddress a = ctx.address(*ctx.model.findCoordinate(coordinate()));
  const SimTK::MobilizedBody& mobod = ctx.matter.getMobilizedBody(a.mobod);
  // Simbody's own elements: the spring also supplies its potential energy.
  if (stiffness() != 0) SimTK::Force::MobilityLinearSpring(ctx.forces, mobod, a.u, stiffness(), restLength());
  if (viscosity() != 0) SimTK::Force::MobilityLinearDamper(ctx.forces, mobod, a.u, viscosity());
}

void SpringGeneralizedForce::computeOutputs(const SimTK::State& s, double* values) const {
  // Recomputed from the state (Simbody's own elements hold the spring); outputs are per report.
  const Model& model = dynamic_cast<const Model&>(root());
  const Coordinate& q = *model.findCoordinate(coordinate());
  values[0] = -stiffness() * (model.coordinateValue(s, q) - restLength()) - viscosity() * model.coordinateSpeed(s, q);
}

namespace {

// The generalized force f on the coordinate's mobility.
class CoordinateActuatorForce : public IdealActuatorElement {
 public:
  CoordinateActuatorForce(const CoordinateActuator& actuator, ActuatorControl control, const SimTK::SimbodyMatterSubsystem& matter,
                          const SimTK::MobilizedBody& mobod, SimTK::MobilizerUIndex u)
      : IdealActuatorElement(control, actuator.optimalForce(), matter), mobod_(mobod), u_(u) {}
  void applyForce(const SimTK::State& s, double f, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector& mobilityForces) const override {
    mobod_.applyOneMobilityForce(s, u_, f, mobilityForces);
  }

 private:
  const SimTK::MobilizedBody& mobod_;
  SimTK::MobilizerUIndex u_;
};

}  // namespace

void CoordinateActuator::validate(DiagnosticList& out) const { checkCoordinateName(*this, coordinate, out); }

void CoordinateActuator::addToSystem(ModelBuildContext& ctx) const {
  const CoordinateAddress a = ctx.address(*ctx.model.findCoordinate(coordinate()));
  auto* element = new CoordinateActuatorForce(*this, controlReader(ctx), ctx.matter, ctx.matter.getMobilizedBody(a.mobod), a.u);
  ctx.addElement(*this, *element);
  SimTK::Force::Custom(ctx.forces, element);
}

void CoordinateActuator::computeOutputs(const SimTK::State& s, double* values) const {
  values[0] = optimalForce() * control(s);
}

}  // namespace kneesim::osim
