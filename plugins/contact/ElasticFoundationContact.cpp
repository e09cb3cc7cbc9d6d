#include "ElasticFoundationContact.h"

#include "geometry/VtpWriter.h"
#include "geometry/cuda/ContactBackend.h"
#include "io/WholeFile.h"
#include "model/Model.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <thread>

namespace kneesim::contact {

Eigen::Isometry3d toEigen(const SimTK::Transform& X) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out.linear()(r, c) = X.R()[r][c];
    out.translation()[r] = X.p()[r];
  }
  return out;
}

const Choices<geometry::PressureLaw>& pressureLawChoices() {
  static const Choices<geometry::PressureLaw> choices{
      {{geometry::PressureLaw::Linear, "linear", {}}, {geometry::PressureLaw::Logarithmic, "nonlinear", {}}}};
  return choices;
}

const Choices<geometry::ContactBackend>& contactBackendChoices() {
  using geometry::ContactBackend;
  static const Choices<ContactBackend> choices{{{ContactBackend::Cpu, geometry::toString(ContactBackend::Cpu), {}},
                                                {ContactBackend::Gpu, geometry::toString(ContactBackend::Gpu), {}},
                                                {ContactBackend::Auto, geometry::toString(ContactBackend::Auto), {}}}};
  return choices;
}

void ElasticFoundationContact::validate(DiagnosticList& out) const {
  if (maxProximity() <= minProximity())
    out.error(locationOf(maxProximity), describe() + ": max_proximity must exceed min_proximity", "e.g. 0 and 0.01 m");
  if (maxProximity() > 0.1)
    out.error(locationOf(maxProximity), describe() + ": max_proximity " + maxProximity.text() + " m is over 10 cm: is it in millimetres?", "give metres");
  if (threads() < 0) out.error(locationOf(threads), describe() + ": threads must be >= 0", "0 uses every core");
  if (!std::isfinite(coherenceSlack()))
    out.error(locationOf(coherenceSlack), describe() + ": coherence_slack must be a finite length [m]",
              "e.g. 1e-04 (0.1 mm); 0 collects the lists at every evaluation; -1 chooses it from the target mesh");
  if (regionNames().size() != 2) out.error(locationOf(regionNames), describe() + ": region_names needs 2 names", "e.g. medial lateral");
}

geometry::ContactOptions ElasticFoundationContact::contactOptions() const {
  geometry::ContactOptions o;
  o.minProximity = minProximity();
  o.maxProximity = maxProximity();
  o.law = formulation();
  o.formulation = useLumpedModel() ? geometry::ContactFormulation::Lumped : geometry::ContactFormulation::VariableThickness;
  o.rimFade = rimFade();
  o.coherent = temporalCoherence();
  o.coherenceSlack = coherenceSlack();
  o.threadCount = threads() > 0 ? threads() : std::max(1u, std::thread::hardware_concurrency());
  // The plane normal is given in the casting body's frame (OpenSim axes: z lateral for a right
  // knee), whatever the orientation of the mesh file within that body.
  const SimTK::Vec3 n_M = ~castingMesh.get().X_BM().R() * toVec3(regionPlaneNormal());
  const geometry::Vec3 normal = geometry::Vec3(n_M[0], n_M[1], n_M[2]).normalized();
  const geometry::TriangleMesh& mesh = castingMesh.get().surface().mesh();
  double offset = regionPlaneOffset();
  if (regionPlaneThroughCentroid()) {
    geometry::Vec3 c = geometry::Vec3::Zero();
    double area = 0;
    for (std::size_t i = 0; i < mesh.areas.size(); ++i) c += mesh.areas[i] * mesh.centroids_B[i], area += mesh.areas[i];
    offset = normal.dot(c / area);
  }
  o.regionLabels = geometry::regionLabelsFromPlanes(mesh, {geometry::RegionPlane{normal, offset}});
  o.regionCount = 2;
  return o;
}

namespace {

// The potential energy of an evaluation: the sum over casting triangles of A * integral of p over
// the depth. The foundation is a set of independent springs along the casting normals, so this is
// the energy the springs store. Reads the evaluator's per-triangle depths and hits.
double storedEnergy(const geometry::ContactEvaluatorInterface& evaluator, const geometry::ContactSurface& cast,
                    const geometry::ContactSurface& target) {
  const auto& d = evaluator.depth();
  const auto& hit = evaluator.targetTriangle();
  const geometry::ContactOptions& o = evaluator.options();
  const double K1 = cast.confinedModulus(), K2 = target.confinedModulus();
  double energy = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (d[i] <= 0 || hit[i] < 0) continue;
    const double A = cast.mesh().areas[i];
    const double h1 = cast.thickness()[i], h2 = target.thickness()[static_cast<std::size_t>(hit[i])];
    energy += A * geometry::contactEnergy(o.law, o.formulation, K1, h1, K2, h2, d[i]);
  }
  return energy;
}

// The Simbody side: poses in, body forces out. Made once per build; holds the evaluator, the two
// bodies, the mesh poses X_BM and the indices of the per-State cache entries.
class ContactForceElement : public SimTK::Force::Custom::Implementation, public ModelElement {
 public:
  ContactForceElement(const ElasticFoundationContact& contact, std::unique_ptr<geometry::ContactEvaluatorInterface> evaluator,
                      const SimTK::Subsystem& cacheOwner, const SimTK::MobilizedBody& castingBody,
                      const SimTK::MobilizedBody& targetBody, const SimTK::Transform& X_BM_casting,
                      const SimTK::Transform& X_BM_target)
      : contact_(contact), evaluator_(std::move(evaluator)), cacheOwner_(cacheOwner), castingBody_(castingBody),
        targetBody_(targetBody), X_BM_casting_(X_BM_casting), X_BM_target_(X_BM_target) {}

  void realizeTopology(SimTK::State& state) const override {
    geometry::ContactResult empty;
    empty.regions.resize(static_cast<std::size_t>(evaluator_->options().regionCount));  // sized once: no allocation per step
    resultCache_ = cacheOwner_.allocateLazyCacheEntry(state, SimTK::Stage::Position, new SimTK::Value<geometry::ContactResult>(empty));
    energyCache_ = cacheOwner_.allocateLazyCacheEntry(state, SimTK::Stage::Position, new SimTK::Value<double>(0.0));
  }

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector&) const override {
    const geometry::ContactResult& r = result(s);
    apply(s, castingBody_, X_BM_casting_, r.onCasting, bodyForces);
    apply(s, targetBody_, X_BM_target_, r.onTarget, bodyForces);
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override { return energy(s); }
  bool dependsOnlyOnPositions() const override { return true; }
  void computeAhead(const SimTK::State& s) const override { (void)result(s); }

  SimTK::Transform X_GM_casting(const SimTK::State& s) const { return castingBody_.getBodyTransform(s) * X_BM_casting_; }
  SimTK::Transform X_GM_target(const SimTK::State& s) const { return targetBody_.getBodyTransform(s) * X_BM_target_; }
  const SimTK::Rotation& R_GB_casting(const SimTK::State& s) const { return castingBody_.getBodyRotation(s); }

  // The contact at this state, from the state's cache.
  const geometry::ContactResult& result(const SimTK::State& s) const {
    if (!cacheOwner_.isCacheValueRealized(s, resultCache_)) {
      auto& cached = SimTK::Value<geometry::ContactResult>::updDowncast(cacheOwner_.updCacheEntry(s, resultCache_)).upd();
      cached = evaluateAt(s);  // same sizes: copies without allocating
      cacheOwner_.markCacheValueRealized(s, resultCache_);
    }
    return SimTK::Value<geometry::ContactResult>::downcast(cacheOwner_.getCacheEntry(s, resultCache_)).get();
  }

  double energy(const SimTK::State& s) const {
    if (!cacheOwner_.isCacheValueRealized(s, energyCache_)) {
      (void)evaluateAt(s);  // the per-triangle depths of this state
      SimTK::Value<double>::updDowncast(cacheOwner_.updCacheEntry(s, energyCache_)).upd() =
          storedEnergy(*evaluator_, contact_.castingMesh.get().surface(), contact_.targetMesh.get().surface());
      cacheOwner_.markCacheValueRealized(s, energyCache_);
    }
    return SimTK::Value<double>::downcast(cacheOwner_.getCacheEntry(s, energyCache_)).get();
  }

  // STEM_NAME_vtp/NAME_K_casting.vtp and NAME_K_target.vtp, listed in STEM_NAME.pvd.
  void writeFrame(const SimTK::State& s, const std::string& outputStem) const {
    (void)evaluateAt(s);  // the per-triangle arrays of this state
    const std::string& name = contact_.name();
    const std::filesystem::path vtpDir = outputStem + "_" + name + "_vtp";
    auto it = series_.find(outputStem);
    if (it == series_.end()) {
      io::createFolder(vtpDir.string(), "the VTP pressure maps of contact '" + name + "'");
      it = series_.emplace(outputStem, Series{std::make_unique<geometry::PvdSeries>(outputStem + "_" + name + ".pvd"), 0}).first;
    }
    Series& series = it->second;
    const std::string folder = vtpDir.filename().string();
    const std::string dir = std::filesystem::path(outputStem).parent_path().string();
    const std::string stem = folder + "/" + name + "_" + std::to_string(series.frames++);
    geometry::writeVtp((std::filesystem::path(dir) / (stem + "_casting.vtp")).string(), contact_.castingMesh.get().surface().mesh(),
                       toEigen(X_GM_casting(s)), {{"pressure_Pa", &evaluator_->pressure()}, {"depth_m", &evaluator_->depth()}});
    geometry::writeVtp((std::filesystem::path(dir) / (stem + "_target.vtp")).string(), contact_.targetMesh.get().surface().mesh(),
                       toEigen(X_GM_target(s)));
    series.pvd->add(s.getTime(), stem + "_casting.vtp");
  }

  std::string description() const { return evaluator_->description(); }

 private:
  // The evaluator at this state's poses: evaluated unless it holds them already (its last
  // evaluation, from whichever State; contact depends on the two poses only).
  const geometry::ContactResult& evaluateAt(const SimTK::State& s) const {
    const Eigen::Isometry3d cast = toEigen(X_GM_casting(s)), target = toEigen(X_GM_target(s));
    if (!last_ || cast.matrix() != lastCast_.matrix() || target.matrix() != lastTarget_.matrix()) {
      last_ = &evaluator_->evaluate(cast, target);
      lastCast_ = cast;
      lastTarget_ = target;
    }
    return *last_;
  }

  // The evaluator gives the moment about the mesh origin; Simbody wants it about the body origin.
  static void apply(const SimTK::State& s, const SimTK::MobilizedBody& body, const SimTK::Transform& X_BM,
                    const geometry::ContactLoad& load, SimTK::Vector_<SimTK::SpatialVec>& bodyForces) {
    const SimTK::Vec3 F(load.force_G[0], load.force_G[1], load.force_G[2]);
    const SimTK::Vec3 M(load.moment_G[0], load.moment_G[1], load.moment_G[2]);
    const SimTK::Vec3 r_BoMo_G = (body.getBodyTransform(s) * X_BM).p() - body.getBodyOriginLocation(s);
    bodyForces[body.getMobilizedBodyIndex()] += SimTK::SpatialVec(M + SimTK::cross(r_BoMo_G, F), F);
  }

  struct Series {
    std::unique_ptr<geometry::PvdSeries> pvd;
    int frames = 0;
  };

  const ElasticFoundationContact& contact_;  // its declared properties and meshes
  const std::unique_ptr<geometry::ContactEvaluatorInterface> evaluator_;
  const SimTK::Subsystem& cacheOwner_;
  const SimTK::MobilizedBody& castingBody_;
  const SimTK::MobilizedBody& targetBody_;
  const SimTK::Transform X_BM_casting_, X_BM_target_;
  mutable SimTK::CacheEntryIndex resultCache_, energyCache_;  // mutable: set in Simbody's const realizeTopology
  // mutable: the poses and result of the evaluator's last evaluation (of whichever State), so
  // an unchanged pose is not evaluated again; the evaluator itself is not per-State data.
  mutable Eigen::Isometry3d lastCast_, lastTarget_;
  mutable const geometry::ContactResult* last_ = nullptr;
  // mutable: the VTP/PVD series per output stem, written from the const writeFrame hook.
  mutable std::map<std::string, Series> series_;
};

}  // namespace

void ElasticFoundationContact::addToSystem(ModelBuildContext& ctx) const {
  const CartilageMeshLoader& cast = castingMesh.get();
  const CartilageMeshLoader& target = targetMesh.get();
  // The command line (kneesim --broadphase, in the build options) overrides the model's choice.
  std::unique_ptr<geometry::ContactEvaluatorInterface> evaluator;
  const geometry::ContactBackend choice = ctx.options.broadphase.value_or(broadphase());
  try {
    evaluator = geometry::makeContactEvaluator(choice, cast.surface(), target.surface(), contactOptions(),
                                               [this](const std::string& line) { std::clog << name() << ": " << line << std::endl; });
  } catch (const std::exception& e) {
    throw InputError(locationOf(broadphase).str() + ": " + describe() + ": broadphase " +
                     geometry::toString(choice) + ": " + e.what() +
                     (choice == geometry::ContactBackend::Gpu ? " (use cpu, or auto to fall back to the CPU)" : ""));
  }
  const SimTK::MobilizedBody& castingBody = ctx.mobilizedBody(cast.baseBody());
  const SimTK::MobilizedBody& targetBody = ctx.mobilizedBody(target.baseBody());
  if (castingBody.getMobilizedBodyIndex() == targetBody.getMobilizedBodyIndex())
    throw InputError(location().str() + ": " + describe() + ": both meshes are on the same body; contact needs two bodies");
  auto* element = new ContactForceElement(*this, std::move(evaluator), ctx.forces, castingBody, targetBody, cast.X_BM(), target.X_BM());
  ctx.addElement(*this, *element);
  const SimTK::Force::Custom force(ctx.forces, element);  // Simbody owns the element
  // Its contact at each state, evaluated ahead beside the other contacts and the paths on the model's threads (kneesim
  // --threads): the element's evaluator and its last pose are touched by one thread at a time.
  ctx.addAheadWork(*element, force.getForceIndex(), true);
}

const geometry::ContactResult& ElasticFoundationContact::evaluate(const SimTK::State& s) const {
  return elementOf<ContactForceElement>(*this).result(s);
}
Eigen::Isometry3d ElasticFoundationContact::X_GM_casting(const SimTK::State& s) const {
  return toEigen(elementOf<ContactForceElement>(*this).X_GM_casting(s));
}
Eigen::Isometry3d ElasticFoundationContact::X_GM_target(const SimTK::State& s) const {
  return toEigen(elementOf<ContactForceElement>(*this).X_GM_target(s));
}
double ElasticFoundationContact::potentialEnergy(const SimTK::State& s) const {
  return elementOf<ContactForceElement>(*this).energy(s);
}
std::string ElasticFoundationContact::backendDescription() const {
  const ContactForceElement* element = findElementOf<ContactForceElement>(*this);
  return element ? element->description() : "";
}

void ElasticFoundationContact::writeFrame(const SimTK::State& s, const std::string& outputStem) const {
  if (const ContactForceElement* element = findElementOf<ContactForceElement>(*this)) element->writeFrame(s, outputStem);
}

std::vector<std::string> ElasticFoundationContact::outputNames() const {
  std::vector<std::string> names{"force_x", "force_y", "force_z", "moment_x", "moment_y", "moment_z",
                                 "target_moment_x", "target_moment_y", "target_moment_z",
                                 "contact_area", "cop_x", "cop_y", "cop_z", "mean_pressure", "max_pressure",
                                 "top5_mean_pressure", "triangles_in_contact", "potential_energy"};
  for (const auto& region : regionNames())
    for (const char* q : {"_force", "_area", "_cop_x", "_cop_y", "_cop_z"}) names.push_back(region + q);
  // The force on the casting body expressed in its own frame B: along B's y for a tibial insert on the tibia
  // (OpenSim's long axis), so the compressive load on the insert is -casting_force_y (tools/TibiofemoralForces.h).
  for (const char* q : {"casting_force_x", "casting_force_y", "casting_force_z"}) names.push_back(q);
  for (const auto& region : regionNames())
    for (const char* q : {"_casting_force_x", "_casting_force_y", "_casting_force_z"}) names.push_back(region + q);
  return names;
}

void ElasticFoundationContact::computeOutputs(const SimTK::State& s, double* v) const {
  const ContactForceElement& element = elementOf<ContactForceElement>(*this);
  const geometry::ContactResult& r = element.result(s);
  for (int i = 0; i < 3; ++i) {
    v[i] = r.onCasting.force_G[i];
    v[3 + i] = r.onCasting.moment_G[i];
    v[6 + i] = r.onTarget.moment_G[i];
    v[10 + i] = r.centreOfPressure_G[i];
  }
  v[9] = r.contactArea;
  v[13] = r.meanPressure;
  v[14] = r.maxPressure;
  v[15] = r.topFractionMeanPressure;
  v[16] = r.contactTriangles;
  v[17] = element.energy(s);
  double* out = v + 18;
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& g = k < r.regions.size() ? r.regions[k] : geometry::ContactRegionResult{};
    *out++ = g.normalForce;
    *out++ = g.area;
    for (int i = 0; i < 3; ++i) *out++ = g.centreOfPressure_G[i];
  }
  const SimTK::Rotation& R_GB = element.R_GB_casting(s);
  auto inB = [&](const geometry::Vec3& F_G) {
    const SimTK::Vec3 F_B = ~R_GB * SimTK::Vec3(F_G[0], F_G[1], F_G[2]);
    for (int i = 0; i < 3; ++i) *out++ = F_B[i];
  };
  inB(r.onCasting.force_G);
  for (std::size_t k = 0; k < 2; ++k) inB(k < r.regions.size() ? r.regions[k].force_G : geometry::Vec3::Zero());
}

}  // namespace kneesim::contact
