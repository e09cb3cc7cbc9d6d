#include "model/Model.h"

#include "framework/WorkerPool.h"

#include "model/SimTKFunctionAdapter.h"

#include <filesystem>
#include <map>
#include <queue>
#include <set>

namespace kneesim {

namespace fs = std::filesystem;

struct Model::Built {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  std::unique_ptr<ModelBuildContext> context;
  std::unique_ptr<WorkerPool> workers;  // ModelBuildOptions::threads > 1
};

namespace {

// ModelBuildOptions::threads > 1: a force element that applies no force and, as the force subsystem realizes Velocity
// (every matter stage up to Velocity done, the forces' own Position stage too), computes the enabled forces' ahead work
// on the model's workers. Each piece fills its own lazy cache entries, which the forces' calcForce then find realized:
// the same values, computed by the same code, only earlier and side by side. Added after every other force, so no
// force's index or summation order changes.
class AheadWorkElement : public SimTK::Force::Custom::Implementation {
 public:
  AheadWorkElement(const SimTK::GeneralForceSubsystem& forces, std::vector<ModelBuildContext::AheadWork> work, WorkerPool& workers)
      : forces_(forces), work_(std::move(work)), workers_(workers) {}
  void calcForce(const SimTK::State&, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {}
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
  void realizeVelocity(const SimTK::State& s) const override {
    // A disabled force's piece is skipped where it is claimed (no list of the enabled ones built at every realization).
    workers_.run(static_cast<int>(work_.size()), [&](int k) {
      const ModelBuildContext::AheadWork& w = work_[static_cast<std::size_t>(k)];
      if (!forces_.isForceDisabled(s, w.owner)) w.element->computeAhead(s);
    });
  }

 private:
  const SimTK::GeneralForceSubsystem& forces_;
  const std::vector<ModelBuildContext::AheadWork> work_;
  WorkerPool& workers_;
};

}  // namespace

Model::Model() = default;
Model::~Model() = default;

const SimTK::MobilizedBody& ModelBuildContext::mobilizedBody(const PhysicalFrame& frame) const {
  const PhysicalFrame& base = frame.baseFrame();
  auto it = bodyIndex.find(&base);
  if (it == bodyIndex.end()) throw InputError(frame.location().str() + ": " + frame.describe() + " is not on a body of the model");
  return matter.getMobilizedBody(it->second);
}

CoordinateAddress ModelBuildContext::address(const Coordinate& coordinate) const {
  auto it = coordinateIndex.find(&coordinate);
  if (it == coordinateIndex.end()) throw InputError(coordinate.location().str() + ": " + coordinate.describe() + " is not part of the model");
  return it->second;
}

void ModelBuildContext::addElement(const Component& component, ModelElement& element) {
  if (!elements.emplace(&component, &element).second)
    throw std::logic_error(component.describe() + " registered a second Simbody element; one per component");
}

int ModelBuildContext::actuatorIndex(const Actuator& actuator) const {
  auto it = actuatorIndices.find(&actuator);
  if (it == actuatorIndices.end()) throw InputError(actuator.location().str() + ": " + actuator.describe() + " is not an actuator of the model");
  return it->second;
}

const ModelElement* Model::elementOf(const Component& component) const {
  if (!built_) return nullptr;
  const auto& elements = built_->context->elements;
  auto it = elements.find(&component);
  return it == elements.end() ? nullptr : it->second;
}

std::vector<Body*> Model::bodies() const {
  std::vector<Body*> out;
  if (bodySet)
    for (auto& b : bodySet.get()->objects) out.push_back(b.get());
  return out;
}

std::vector<Joint*> Model::joints() const {
  std::vector<Joint*> out;
  if (jointSet)
    for (auto& j : jointSet.get()->objects) out.push_back(j.get());
  return out;
}

std::vector<Coordinate*> Model::coordinates() const {
  std::vector<Coordinate*> out;
  for (Joint* j : joints())
    for (auto& c : j->coordinates) out.push_back(c.get());
  return out;
}

std::vector<Force*> Model::forces() const {
  std::vector<Force*> out;
  if (forceSet)
    for (auto& f : forceSet.get()->objects) out.push_back(f.get());
  return out;
}

std::vector<Actuator*> Model::actuators() const {
  std::vector<Actuator*> out;
  for (Force* f : forces())
    if (auto* a = dynamic_cast<Actuator*>(f)) out.push_back(a);
  return out;
}

Coordinate* Model::findCoordinate(const std::string& name) const {
  for (Coordinate* c : coordinates())
    if (c->name() == name) return c;
  return nullptr;
}

double Model::totalMass() const {
  double m = 0;
  for (Body* b : bodies()) m += b->mass();
  return m;
}

std::string Model::directory() const {
  if (!location().known()) return ".";
  const fs::path dir = fs::path(location().file).parent_path();
  return dir.empty() ? "." : dir.string();
}

std::string Model::findModelFile(const std::string& file) const {
  const fs::path f = file;
  if (f.is_absolute()) return fs::exists(f) ? f.string() : "";
  const fs::path dir = directory();
  for (const fs::path& candidate : {dir / f, dir / "Geometry" / f})
    if (fs::exists(candidate)) return candidate.string();
  return "";
}

void Model::validate(DiagnosticList& out) const {
  const std::string& units = lengthUnits();
  if (!units.empty() && units != "meters" && units != "meter" && units != "m")
    out.error(lengthUnits.location(), "length_units '" + units + "': KneeSim models are in metres",
              "convert the model to metres (OpenSim's scale tool) and set length_units to meters");
  if (!ground)
    out.error(location(), describe() + " has no <Ground>", "add <Ground name=\"ground\"/> (OpenSim 4 models have one)");

  // Display meshes are optional: report the missing ones once, not one warning per mesh.
  std::vector<std::string> missing;
  forEach([&](const Component& c) {
    if (auto* m = dynamic_cast<const Mesh*>(&c))
      if (findModelFile(m->meshFile()).empty()) missing.push_back(m->meshFile());
  });
  if (!missing.empty()) {
    std::string list;
    for (std::size_t i = 0; i < missing.size() && i < 5; ++i) list += (i ? ", " : "") + missing[i];
    if (missing.size() > 5) list += ", ...";
    out.warning(location(), std::to_string(missing.size()) + " display mesh file(s) not found (" + list +
                                "); the model loads without them", "put them beside the model or in its Geometry folder to see them");
  }
}

void Model::build(const ModelBuildOptions& options) {
  if (built_) return;
  auto built = std::make_unique<Built>();
  built->context = std::make_unique<ModelBuildContext>(*this, built->system, built->matter, built->forces, options);
  ModelBuildContext& ctx = *built->context;
  SimTK::SimbodyMatterSubsystem& matter = built->matter;

  DiagnosticList problems;
  if (!ground) throw InputError(location().str() + ": " + describe() + " has no <Ground>");
  ctx.bodyIndex[ground.get()] = SimTK::GroundIndex;

  // Order the joints outward from ground so every parent exists before its child.
  const auto allJoints = joints();
  std::vector<bool> placed(allJoints.size(), false);
  std::map<const PhysicalFrame*, const Joint*> jointOfChild;
  bool progress = true;
  while (progress) {
    progress = false;
    for (std::size_t i = 0; i < allJoints.size(); ++i) {
      if (placed[i]) continue;
      const Joint& joint = *allJoints[i];
      const PhysicalFrame& parentFrame = joint.parentFrame.get();
      const PhysicalFrame& childFrame = joint.childFrame.get();
      const PhysicalFrame* parentBase = &parentFrame.baseFrame();
      const PhysicalFrame* childBase = &childFrame.baseFrame();
      const bool parentIn = ctx.bodyIndex.count(parentBase) > 0;
      const bool childIn = ctx.bodyIndex.count(childBase) > 0;
      if (!parentIn && !childIn) continue;
      placed[i] = true;
      progress = true;
      if (parentIn && childIn) {
        problems.error(joint.location(), joint.describe() + " closes a kinematic loop (both bodies are already connected)",
                       "KneeSim needs a tree of joints: replace this joint by a constraint, or remove it");
        continue;
      }
      // Reverse when the tree reaches the joint's child first (OpenSim allows either way).
      const bool reverse = !parentIn;
      const PhysicalFrame& inboardFrame = reverse ? childFrame : parentFrame;
      const PhysicalFrame& outboardFrame = reverse ? parentFrame : childFrame;
      const PhysicalFrame* outboardBase = reverse ? parentBase : childBase;
      auto* outboardBody = dynamic_cast<const Body*>(outboardBase);
      if (!outboardBody) {
        problems.error(joint.location(), joint.describe() + " would move Ground", "connect Ground as the parent frame");
        continue;
      }
      SimTK::MobilizedBody& inboard = matter.updMobilizedBody(ctx.bodyIndex.at(&inboardFrame.baseFrame()));
      joint.assignMotionTypes();
      MobilizerRequest request{inboard, inboardFrame.X_BF(), SimTK::Body::Rigid(outboardBody->massProperties()),
                               outboardFrame.X_BF(),
                               reverse ? SimTK::MobilizedBody::Reverse : SimTK::MobilizedBody::Forward};
      try {
        SimTK::MobilizedBody mobod = joint.createMobilizedBody(request);
        ctx.bodyIndex[outboardBase] = mobod.getMobilizedBodyIndex();
        for (std::size_t k = 0; k < joint.coordinates.size(); ++k)
          ctx.coordinateIndex[joint.coordinates.begin()[k].get()] = {
              mobod.getMobilizedBodyIndex(), SimTK::MobilizerQIndex(static_cast<int>(k)),
              SimTK::MobilizerUIndex(static_cast<int>(k))};
      } catch (const InputError& e) {
        problems.error(joint.location(), joint.describe() + ": " + e.what());
      } catch (const std::exception& e) {
        problems.error(joint.location(), joint.describe() + " could not be built: " + e.what());
      }
      jointOfChild[outboardBase] = &joint;
    }
  }
  for (std::size_t i = 0; i < allJoints.size(); ++i)
    if (!placed[i])
      problems.error(allJoints[i]->location(), allJoints[i]->describe() + " is not connected to ground through other joints",
                     "connect its parent frame to ground or to a body that is");
  for (Body* b : bodies())
    if (!ctx.bodyIndex.count(b))
      problems.error(b->location(), b->describe() + " has no joint", "add a joint that connects it (a FreeJoint for a free body)");
  if (problems.hasErrors()) throw InputError("model '" + name() + "' cannot be built:", problems);

  // Coordinates that are locked or prescribed become constraints.
  for (Coordinate* c : coordinates()) {
    const CoordinateAddress a = ctx.address(*c);
    const SimTK::MobilizedBody& mobod = matter.getMobilizedBody(a.mobod);
    if (c->locked()) SimTK::Constraint::ConstantCoordinate(matter.updMobilizedBody(a.mobod), a.q, c->defaultValue());
    if (c->prescribed() && c->prescribedFunction) {
      auto* f = new SimTKFunctionAdapter(c->prescribedFunction.get()->createFunction(), 1);
      SimTK::Constraint::PrescribedMotion(matter, f, mobod.getMobilizedBodyIndex(), a.q);
    }
  }

  const Vec3d& g = gravity();
  SimTK::Force::Gravity(built->forces, matter, SimTK::Vec3(g[0], g[1], g[2]));

  try {
    if (constraintSet)
      for (auto& c : constraintSet.get()->objects)
        if (c->enabled()) c->addToSystem(ctx);
    if (componentSet)
      for (auto& c : componentSet.get()->objects) c->addToSystem(ctx);
    int actuatorIndex = 0;
    for (Actuator* a : actuators()) ctx.actuatorIndices[a] = actuatorIndex++;
    for (Force* f : forces())
      if (f->enabled()) f->addToSystem(ctx);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError("model '" + name() + "' cannot be built: " + e.what());
  }

  if (options.threads > 1) {
    built->workers = std::make_unique<WorkerPool>(options.threads);
    if (!ctx.aheadWork.empty()) SimTK::Force::Custom(built->forces, new AheadWorkElement(built->forces, ctx.aheadWork, *built->workers));
  }

  built->system.realizeTopology();
  built_ = std::move(built);

  // Values fixed at the default pose (e.g. slack lengths from reference strains), once.
  bool needed = false;
  for (const auto& entry : ctx.elements) needed = needed || entry.second->needsDefaultState();
  if (needed) {
    const SimTK::State s = initialState();
    for (const auto& entry : ctx.elements)
      if (entry.second->needsDefaultState()) entry.second->atDefaultState(s);
  }
}

const SimTK::MultibodySystem& Model::system() const {
  if (!built_) throw std::logic_error("Model::system() before build()");
  return built_->system;
}
SimTK::MultibodySystem& Model::updSystem() {
  if (!built_) throw std::logic_error("Model::updSystem() before build()");
  return built_->system;
}
const SimTK::SimbodyMatterSubsystem& Model::matter() const {
  if (!built_) throw std::logic_error("Model::matter() before build()");
  return built_->matter;
}
WorkerPool* Model::workers() const { return built_ ? built_->workers.get() : nullptr; }

const ModelBuildContext& Model::buildContext() const {
  if (!built_) throw std::logic_error("Model::buildContext() before build()");
  return *built_->context;
}

SimTK::State Model::initialState() const {
  SimTK::State s = system().getDefaultState();
  // OpenSim's ball and free joints use three angles, not quaternions.
  built_->matter.setUseEulerAngles(s, true);
  system().realizeModel(s);
  for (Coordinate* c : coordinates()) {
    setCoordinateValue(s, *c, c->defaultValue());
    setCoordinateSpeed(s, *c, c->defaultSpeedValue());
  }
  system().realize(s, SimTK::Stage::Time);
  if (built_->matter.getNumConstraints() > 0) system().project(s, 1e-10);
  system().realize(s, SimTK::Stage::Velocity);
  return s;
}

double Model::coordinateValue(const SimTK::State& s, const Coordinate& c) const {
  const CoordinateAddress a = buildContext().address(c);
  return matter().getMobilizedBody(a.mobod).getOneQ(s, a.q);
}
double Model::coordinateSpeed(const SimTK::State& s, const Coordinate& c) const {
  const CoordinateAddress a = buildContext().address(c);
  return matter().getMobilizedBody(a.mobod).getOneU(s, a.u);
}
void Model::setCoordinateValue(SimTK::State& s, const Coordinate& c, double value) const {
  const CoordinateAddress a = buildContext().address(c);
  matter().getMobilizedBody(a.mobod).setOneQ(s, a.q, value);
}
void Model::setCoordinateSpeed(SimTK::State& s, const Coordinate& c, double value) const {
  const CoordinateAddress a = buildContext().address(c);
  matter().getMobilizedBody(a.mobod).setOneU(s, a.u, value);
}

}  // namespace kneesim
