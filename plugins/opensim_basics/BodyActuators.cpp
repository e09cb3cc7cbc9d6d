#include "BodyActuators.h"

#include "framework/Registry.h"
#include "model/ActuatorForceElement.h"
#include "model/Model.h"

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
  out.error(p.location().known() ? p.location() : c.location(),
            c.describe() + ": <" + p.name() + "> '" + p() + "' is not a body of the model",
            guess.empty() ? "give the name of a body or ground" : "did you mean '" + guess + "'?");
}

namespace {

class PointActuatorForce : public ActuatorForceElement {
 public:
  PointActuatorForce(const PointActuator& a, ActuatorControl control, const SimTK::MobilizedBody& body)
      : ActuatorForceElement(control), a_(a), body_(body) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector&) const override {
    const SimTK::Transform& X_GB = body_.getBodyTransform(s);
    const SimTK::Vec3 d = toVec3(a_.direction()).normalize();
    const SimTK::Vec3 F_G = a_.optimalForce() * control_(s) * (a_.forceIsGlobal() ? d : X_GB.R() * d);
    const SimTK::Vec3 p = toVec3(a_.point());
    const SimTK::Vec3 p_B = a_.pointIsGlobal() ? ~X_GB * p : p;
    body_.applyForceToBodyPoint(s, p_B, F_G, bodyForces);
  }

 private:
  const PointActuator& a_;
  const SimTK::MobilizedBody& body_;
};

class TorqueActuatorForce : public ActuatorForceElement {
 public:
  TorqueActuatorForce(const TorqueActuator& a, ActuatorControl control, const SimTK::MobilizedBody& A,
                      const SimTK::MobilizedBody& B)
      : ActuatorForceElement(control), a_(a), A_(A), B_(B) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector&) const override {
    const SimTK::Vec3 axis = toVec3(a_.axis()).normalize();
    const SimTK::Vec3 T_G = a_.optimalForce() * control_(s) * (a_.torqueIsGlobal() ? axis : A_.getBodyRotation(s) * axis);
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
  SimTK::Force::Custom(ctx.forces, new PointActuatorForce(*this, controlReader(ctx), ctx.mobilizedBody(*findBodyFrame(*this, body()))));
}

void TorqueActuator::validate(DiagnosticList& out) const {
  checkBodyName(*this, bodyA, out);
  checkBodyName(*this, bodyB, out);
}
void TorqueActuator::addToSystem(ModelBuildContext& ctx) const {
  SimTK::Force::Custom(ctx.forces, new TorqueActuatorForce(*this, controlReader(ctx), ctx.mobilizedBody(*findBodyFrame(*this, bodyA())),
                                                           ctx.mobilizedBody(*findBodyFrame(*this, bodyB()))));
}

}  // namespace kneesim::osim
