#include "BodyActuators.h"

#include "framework/Registry.h"
#include "model/ActuatorForceElement.h"
#include "model/Model.h"
#include "model/ModelBuildContext.h"

namespace kneesim::osim {

const PhysicalFrame* findBodyFrame(const Component& inModel, const std::string& name) {
  const Model* model = dynamic_cast<const Model*>(&inModel.root());
  if (!model) return nullptr;
  if (model->ground && (name == "ground" || name == model->ground.get()->name())) return model->ground.get();
  for (Body* b : model->bodies())
    if (b->name() == name) return b;
  return nullptr;
}

void checkBodyName(const Component& c, const Property<std::string>& p, DiagnosticList& out) {
  if (!dynamic_cast<const Model*>(&c.root()) || findBodyFrame(c, p())) return;
  std::vector<std::string> names{"ground"};
  for (Body* b : dynamic_cast<const Model&>(c.root()).bodies()) names.push_back(b->name());
  const std::string guess = nearestName(p(), names);
  out.error(c.locationOf(p),
            c.describe() + ": <" + p.name() + "> '" + p() + "' is not a body of the model",
            guess.empty() ? "give the name of a body or ground" : "did you mean '" + guess + "'?");
}

namespace {

// F_G = f d (d the unit direction, in ground or the body) at the point p_B of the body.
class PointActuatorForce : public IdealActuatorElement {
 public:
  PointActuatorForce(const PointActuator& a, ActuatorControl control, const SimTK::SimbodyMatterSubsystem& matter,
                     const SimTK::MobilizedBody& body)
      : IdealActuatorElement(control, a.optimalForce(), matter), a_(a), body_(body) {}
  void applyForce(const SimTK::State& s, double f, SimTK::Vector_<SimTK::SpatialVec>& bodyForces, SimTK::Vector&) const override {
    const SimTK::Transform& X_GB = body_.getBodyTransform(s);
    const SimTK::Vec3 d = toVec3(a_.direction()).normalize();
    const SimTK::Vec3 F_G = f * (a_.forceIsGlobal() ? d : X_GB.R() * d);
    const SimTK::Vec3 p = toVec3(a_.point());
    const SimTK::Vec3 p_B = a_.pointIsGlobal() ? ~X_GB * p : p;
    body_.applyForceToBodyPoint(s, p_B, F_G, bodyForces);
  }

 private:
  const PointActuator& a_;
  const SimTK::MobilizedBody& body_;
};

// T_G = f axis (the unit axis, in ground or bodyA) on bodyA, -T_G on bodyB.
class TorqueActuatorForce : public IdealActuatorElement {
 public:
  TorqueActuatorForce(const TorqueActuator& a, ActuatorControl control, const SimTK::SimbodyMatterSubsystem& matter,
                      const SimTK::MobilizedBody& A, const SimTK::MobilizedBody& B)
      : IdealActuatorElement(control, a.optimalForce(), matter), a_(a), A_(A), B_(B) {}
  void applyForce(const SimTK::State& s, double f, SimTK::Vector_<SimTK::SpatialVec>& bodyForces, SimTK::Vector&) const override {
    const SimTK::Vec3 axis = toVec3(a_.axis()).normalize();
    const SimTK::Vec3 T_G = f * (a_.torqueIsGlobal() ? axis : A_.getBodyRotation(s) * axis);
    A_.applyBodyTorque(s, T_G, bodyForces);
    B_.applyBodyTorque(s, -T_G, bodyForces);
  }

 private:
  const TorqueActuator& a_;
  const SimTK::MobilizedBody& A_;
  const SimTK::MobilizedBody& B_;
};

}  // namespace

void PointActuator::validate(DiagnosticList& out) const { checkBodyName(*this, body, out); }
void PointActuator::addToSystem(ModelBuildContext& ctx) const {
  auto* element = new PointActuatorForce(*this, controlReader(ctx), ctx.matter, ctx.mobilizedBody(*findBodyFrame(*this, body())));
  ctx.addElement(*this, *element);
  SimTK::Force::Custom(ctx.forces, element);
}

void TorqueActuator::validate(DiagnosticList& out) const {
  checkBodyName(*this, bodyA, out);
  checkBodyName(*this, bodyB, out);
}
void TorqueActuator::addToSystem(ModelBuildContext& ctx) const {
  auto* element = new TorqueActuatorForce(*this, controlReader(ctx), ctx.matter, ctx.mobilizedBody(*findBodyFrame(*this, bodyA())),
                                          ctx.mobilizedBody(*findBodyFrame(*this, bodyB())));
  ctx.addElement(*this, *element);
  SimTK::Force::Custom(ctx.forces, element);
}

}  // namespace kneesim::osim
