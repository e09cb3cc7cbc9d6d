#pragma once
// The model: bodies, joints, constraints, forces and markers, as in an OpenSim .osim file.
// Immutable after build(): the Simbody system is built once; states carry all per-step data.
#include "model/AuxiliaryStates.h"
#include "model/Constraint.h"
#include "model/Force.h"
#include "model/Joint.h"
#include "model/Marker.h"
#include "model/ModelBuildContext.h"

#include <Simbody.h>

#include <memory>
#include <stdexcept>

namespace kneesim {

class WorkerPool;

KNEESIM_DEFINE_SET(BodySet, Body)
KNEESIM_DEFINE_SET(JointSet, Joint)
KNEESIM_DEFINE_SET(ConstraintSet, Constraint)
// A force set file of its own (OpenSim's CMC actuator files) starts with <defaults>, read as the model's are.
class ForceSet : public ComponentSet<Force> {
  KNEESIM_COMPONENT(ForceSet)
 public:
  IgnoredProperty defaults{this, "defaults", "OpenSim default objects, one per type, applied while reading"};
};
KNEESIM_DEFINE_SET(MarkerSet, Marker)
KNEESIM_DEFINE_SET(ContactGeometrySet, ModelComponent)
KNEESIM_DEFINE_SET(ControllerSet, ModelComponent)
KNEESIM_DEFINE_SET(ProbeSet, ModelComponent)
KNEESIM_DEFINE_SET(ModelComponentSet, ModelComponent)

class Model : public ModelComponent {
  KNEESIM_COMPONENT(Model)
 public:
  Model();
  ~Model() override;

  ObjectProperty<Ground> ground{this, "ground", "The inertial frame"};
  ObjectProperty<BodySet> bodySet{this, "bodyset", "Bodies"};
  ObjectProperty<JointSet> jointSet{this, "jointset", "Joints"};
  ObjectProperty<ConstraintSet> constraintSet{this, "constraintset", "Constraints"};
  ObjectProperty<ForceSet> forceSet{this, "forceset", "Forces and actuators"};
  ObjectProperty<MarkerSet> markerSet{this, "markerset", "Markers"};
  ObjectProperty<ContactGeometrySet> contactGeometrySet{this, "contactgeometryset", "Contact geometry"};
  ObjectProperty<ControllerSet> controllerSet{this, "controllerset", "Controllers"};
  ObjectProperty<ProbeSet> probeSet{this, "probeset", "Probes"};
  ObjectProperty<ModelComponentSet> componentSet{this, "miscmodelcomponentset", "Other components"};
  Property<Vec3d> gravity{this, "gravity", {0, -9.80665, 0}, "m/s^2", "Gravitational acceleration in ground"};
  Property<std::string> lengthUnits{this, "length_units", "meters", "", "Length unit of the model's numbers; must be meters"};
  Property<std::string> forceUnits{this, "force_units", "N", "", "Force unit of the model's numbers; must be N"};
  Property<std::string> credits{this, "credits", "", "", "Authors of the model"};
  Property<std::string> publications{this, "publications", "", "", "Publications to cite"};
  // Read by the XML reader before the rest of the model: each default object's values go to every object of its
  // type that does not give them itself (XmlComponentReader::registerDefaults).
  IgnoredProperty defaults{this, "defaults", "OpenSim default objects, one per type, applied while reading"};

  void validate(DiagnosticList& out) const override;

  // Lists (valid before build).
  std::vector<Body*> bodies() const;
  std::vector<Joint*> joints() const;
  std::vector<Coordinate*> coordinates() const;  // in joint order
  std::vector<Force*> forces() const;
  std::vector<Actuator*> actuators() const;
  Coordinate* findCoordinate(const std::string& name) const;
  double totalMass() const;

  // Builds the Simbody system. Throws InputError naming the element for models that cannot
  // be built (disconnected bodies, closed loops, bad functions).
  // ModelBuildOptions::threads > 1: the parts of a state's evaluation that are independent of one another run on that
  // many threads: at every realization to Velocity the enabled forces' ahead work (ModelBuildContext::addAheadWork: the
  // contacts' ray queries and the ligaments' and muscles' paths, whose ellipsoid geodesics were a third of a DM gait
  // cycle's CPU time, bench/README.md "Session 27, H1"), and what a tool hands to workers() (the muscles' state
  // derivatives of computed muscle control).
  void build(const ModelBuildOptions& options = {});
  // The build's threads (ModelBuildOptions::threads; nullptr for one): for work whose pieces are independent.
  WorkerPool* workers() const;
  bool isBuilt() const { return built_ != nullptr; }
  const SimTK::MultibodySystem& system() const;
  SimTK::MultibodySystem& updSystem();
  const SimTK::SimbodyMatterSubsystem& matter() const;
  const ModelBuildContext& buildContext() const;

  // A state at the default coordinate values and speeds, with constraints satisfied.
  SimTK::State initialState() const;
  double coordinateValue(const SimTK::State& s, const Coordinate& c) const;
  double coordinateSpeed(const SimTK::State& s, const Coordinate& c) const;
  void setCoordinateValue(SimTK::State& s, const Coordinate& c, double value) const;
  void setCoordinateSpeed(SimTK::State& s, const Coordinate& c, double value) const;

  // Controls for all actuators (index = position in actuators()). May be set or changed after
  // build: actuators read it at each state.
  void setControlSource(std::shared_ptr<const ControlSource> source) { controls_ = std::move(source); }
  const ControlSource* controlSource() const { return controls_.get(); }

  // Auxiliary (muscle) states of the built model, in force order (AuxiliaryStates.h); empty before build.
  std::vector<AuxiliaryState> auxiliaryStates() const;
  // Equilibrates every element with auxiliary states at `state` (OpenSim's equilibrateMuscles):
  // realizes it to Velocity, then each element's equilibrate(). Throws InputError naming the force
  // whose states have no equilibrium.
  void equilibrateAuxiliaryStates(SimTK::State& state) const;

  // The element `component` made when this model was built (ModelElement.h); nullptr before
  // build or if it made none (e.g. a force that is not applied).
  const ModelElement* elementOf(const Component& component) const;

  // Directory of the model file, for resolving relative file names in its properties.
  std::string directory() const;
  // Where a file named in the model lives: as given if absolute, else beside the model or in its
  // Geometry folder (OpenSim's search order). "" if it is in none of them.
  std::string findModelFile(const std::string& file) const;

 private:
  struct Built;
  std::unique_ptr<Built> built_;
  std::shared_ptr<const ControlSource> controls_;
};

// The element of type T that `component` made when its model was built, or nullptr (model not
// built, component not applied, or not part of a Model).
template <class T>
const T* findElementOf(const Component& component) {
  const auto* model = dynamic_cast<const Model*>(&component.root());
  return model && model->isBuilt() ? dynamic_cast<const T*>(model->elementOf(component)) : nullptr;
}

// As findElementOf, but throws std::logic_error naming the component when there is none.
template <class T>
const T& elementOf(const Component& component) {
  if (const T* e = findElementOf<T>(component)) return *e;
  throw std::logic_error(component.describe() + ": asked for a value at a state before its model was built "
                         "(or the component is not applied); build the model first");
}

}  // namespace kneesim
