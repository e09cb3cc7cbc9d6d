#include "ElasticFoundationContact.h"

#include "model/Model.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <filesystem>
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

void ElasticFoundationContact::validate(DiagnosticList& out) const {
  auto at = [&](const PropertyBase& p) { return p.location().known() ? p.location() : location(); };
  if (formulation() != "linear" && formulation() != "nonlinear")
    out.error(at(formulation), describe() + ": elastic_foundation_formulation '" + formulation() + "' is not known", "use linear or nonlinear");
  if (maxProximity() <= minProximity())
    out.error(at(maxProximity), describe() + ": max_proximity must exceed min_proximity", "e.g. 0 and 0.01 m");
  if (maxProximity() > 0.1)
    out.error(at(maxProximity), describe() + ": max_proximity " + maxProximity.text() + " m is over 10 cm: is it in millimetres?", "give metres");
  if (broadphase() != "cpu" && broadphase() != "gpu" && broadphase() != "auto")
    out.error(at(broadphase), describe() + ": broadphase '" + broadphase() + "' is not known", "use cpu, gpu or auto");
  if (threads() < 0) out.error(at(threads), describe() + ": threads must be >= 0", "0 uses every core");
  if (!std::isfinite(coherenceSlack()))
    out.error(at(coherenceSlack), describe() + ": coherence_slack must be a finite length [m]",
              "e.g. 1e-04 (0.1 mm); 0 collects the lists at every evaluation; -1 chooses it from the target mesh");
  if (regionNames().size() != 2) out.error(at(regionNames), describe() + ": region_names needs 2 names", "e.g. medial lateral");
}

geometry::ContactOptions ElasticFoundationContact::contactOptions() const {
  geometry::ContactOptions o;
  o.minProximity = minProximity();
  o.maxProximity = maxProximity();
  o.law = formulation() == "nonlinear" ? geometry::PressureLaw::Logarithmic : geometry::PressureLaw::Linear;
  o.formulation = useLumpedModel() ? geometry::ContactFormulation::Lumped : geometry::ContactFormulation::VariableThickness;
  o.coherent = temporalCoherence();
  o.coherenceSlack = coherenceSlack();
  o.threadCount = threads() > 0 ? threads() : std::max(1u, std::thread::hardware_concurrency());
  // The plane normal is given in the casting body's frame (OpenSim axes: z lateral for a right
  // knee), whatever the orientation of the mesh file within that body.
  const SimTK::Vec3 n_M = ~castingMesh.get().X_base_mesh().R() * toVec3(regionPlaneNormal());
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

// The Simbody side: poses in, body forces out.
class ContactForceElement : public SimTK::Force::Custom::Implementation {
 public:
  explicit ContactForceElement(const ElasticFoundationContact& c) : c_(c) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector&) const override {
    const geometry::ContactResult& r = c_.evaluate(s);
    apply(s, *c_.castingBody_, c_.lastCast_, r.onCasting, bodyForces);
    apply(s, *c_.targetBody_, c_.lastTarget_, r.onTarget, bodyForces);
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override {
    (void)c_.evaluate(s);
    return c_.potentialEnergy();
  }
  bool dependsOnlyOnPositions() const override { return true; }

 private:
  // The evaluator gives the moment about the mesh origin; Simbody wants it about the body origin.
  static void apply(const SimTK::State& s, const SimTK::MobilizedBody& body, const Eigen::Isometry3d& X_G_mesh,
                    const geometry::ContactLoad& load, SimTK::Vector_<SimTK::SpatialVec>& bodyForces) {
    const SimTK::Vec3 F(load.force_G[0], load.force_G[1], load.force_G[2]);
    const SimTK::Vec3 M(load.moment_G[0], load.moment_G[1], load.moment_G[2]);
    const auto& t = X_G_mesh.translation();
    const SimTK::Vec3 r_bodyToMesh = SimTK::Vec3(t[0], t[1], t[2]) - body.getBodyOriginLocation(s);
    bodyForces[body.getMobilizedBodyIndex()] += SimTK::SpatialVec(M + SimTK::cross(r_bodyToMesh, F), F);
  }
  const ElasticFoundationContact& c_;
};

void ElasticFoundationContact::addToSystem(ModelBuildContext& ctx) const {
  const CartilageMeshLoader& cast = castingMesh.get();
  const CartilageMeshLoader& target = targetMesh.get();
  // The command line (kneesim --broadphase, via KNEESIM_BROADPHASE) overrides the model's choice.
  const char* override = std::getenv("KNEESIM_BROADPHASE");
  const std::string choice = override && *override ? override : broadphase();
  try {
    evaluator_ = geometry::makeContactEvaluator(geometry::parseContactBackend(choice), cast.surface(), target.surface(), contactOptions(),
                                                [this](const std::string& line) { std::clog << name() << ": " << line << std::endl; });
  } catch (const std::exception& e) {
    throw InputError((broadphase.location().known() ? broadphase.location() : location()).str() + ": " + describe() + ": broadphase " + choice + ": " + e.what() +
                     (choice == "gpu" ? " (use cpu, or auto to fall back to the CPU)" : ""));
  }
  castingBody_ = &ctx.mobilizedBody(cast.baseBody());
  targetBody_ = &ctx.mobilizedBody(target.baseBody());
  if (castingBody_->getMobilizedBodyIndex() == targetBody_->getMobilizedBodyIndex())
    throw InputError(location().str() + ": " + describe() + ": both meshes are on the same body; contact needs two bodies");
  X_Bc_mesh_ = cast.X_base_mesh();
  X_Bt_mesh_ = target.X_base_mesh();
  last_ = nullptr;
  SimTK::Force::Custom(ctx.forces, new ContactForceElement(*this));
}

Eigen::Isometry3d ElasticFoundationContact::X_G_casting(const SimTK::State& s) const {
  return toEigen(castingBody_->getBodyTransform(s) * X_Bc_mesh_);
}
Eigen::Isometry3d ElasticFoundationContact::X_G_target(const SimTK::State& s) const {
  return toEigen(targetBody_->getBodyTransform(s) * X_Bt_mesh_);
}

const geometry::ContactResult& ElasticFoundationContact::evaluate(const SimTK::State& s) const {
  const Eigen::Isometry3d cast = X_G_casting(s), target = X_G_target(s);
  // Contact depends on the two poses only: an unchanged pair is not evaluated again
  // (Simbody asks for forces and potential energy separately).
  if (!last_ || cast.matrix() != lastCast_.matrix() || target.matrix() != lastTarget_.matrix()) {
    last_ = &evaluator_->evaluate(cast, target);
    lastCast_ = cast;
    lastTarget_ = target;
  }
  return *last_;
}

double ElasticFoundationContact::potentialEnergy() const {
  // Sum over casting triangles of A * integral of p over the depth (contactEnergy, PressureLaw.h). The foundation
  // is a set of independent springs along the casting normals, so this is the energy the springs store.
  const auto& cast = castingMesh.get().surface();
  const auto& target = targetMesh.get().surface();
  const auto& d = evaluator_->depth();
  const auto& hit = evaluator_->targetTriangle();
  const geometry::ContactOptions& o = evaluator_->options();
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

void ElasticFoundationContact::writeFrame(const SimTK::State& s, const std::string& outputStem) const {
  (void)evaluate(s);
  const std::filesystem::path vtpDir = outputStem + "_" + name() + "_vtp";
  if (!series_ || seriesStem_ != outputStem) {
    series_ = std::make_unique<geometry::PvdSeries>(outputStem + "_" + name() + ".pvd");
    seriesStem_ = outputStem;
    frames_ = 0;
    std::filesystem::create_directories(vtpDir);
  }
  const std::string folder = vtpDir.filename().string();
  const std::string dir = std::filesystem::path(outputStem).parent_path().string();
  const std::string stem = folder + "/" + name() + "_" + std::to_string(frames_++);
  geometry::writeVtp((std::filesystem::path(dir) / (stem + "_casting.vtp")).string(), castingMesh.get().surface().mesh(),
                     X_G_casting(s), {{"pressure_Pa", &pressure()}, {"depth_m", &depth()}});
  geometry::writeVtp((std::filesystem::path(dir) / (stem + "_target.vtp")).string(), targetMesh.get().surface().mesh(), X_G_target(s));
  series_->add(s.getTime(), stem + "_casting.vtp");
}

std::vector<std::string> ElasticFoundationContact::outputNames() const {
  std::vector<std::string> names{"force_x", "force_y", "force_z", "moment_x", "moment_y", "moment_z",
                                 "target_moment_x", "target_moment_y", "target_moment_z",
                                 "contact_area", "cop_x", "cop_y", "cop_z", "mean_pressure", "max_pressure",
                                 "top5_mean_pressure", "triangles_in_contact", "potential_energy"};
  for (const auto& region : regionNames())
    for (const char* q : {"_force", "_area", "_cop_x", "_cop_y", "_cop_z"}) names.push_back(region + q);
  return names;
}

void ElasticFoundationContact::computeOutputs(const SimTK::State& s, double* v) const {
  const geometry::ContactResult& r = evaluate(s);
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
  v[17] = potentialEnergy();
  double* out = v + 18;
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& g = k < r.regions.size() ? r.regions[k] : geometry::ContactRegionResult{};
    *out++ = g.normalForce;
    *out++ = g.area;
    for (int i = 0; i < 3; ++i) *out++ = g.centreOfPressure_G[i];
  }
}

}  // namespace kneesim::contact
