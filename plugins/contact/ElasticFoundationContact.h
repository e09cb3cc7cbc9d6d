#pragma once
// Elastic-foundation (discrete element) contact between two cartilage surfaces, as a Simbody
// force (thesis ch. 4, Eq. 1-2; ch. 6 for the top-5% pressure). Reads JAM's
// Smith2018ArticularContactForce unmodified.
//
// At every force evaluation: pose both meshes from the state, cast a ray from each casting
// triangle along its normal into the target (BVH, temporal coherence), take the overlap depth d,
// the pressure p = K d/h (linear) or -K ln(1 - d/h) (nonlinear), K = (1-nu)E/((1+nu)(1-2nu)),
// and apply -p A n on the casting body at the triangle centroid and the opposite on the target
// body. h is h_casting + h_target with the casting material (use_lumped_contact_model), or the
// two layers in series, each with its own E, nu and h.
//
// Outputs (per state, in ground): force and moment on the casting body, contact area, centre of
// pressure, mean/max/top-5% pressure, and force, area and centre of pressure per region (two
// regions split by a plane; by default normal to the casting body's z axis, through the surface's
// area centroid, which for a right knee in OpenSim axes puts medial at z < 0 and lateral at z > 0);
// and the force on the casting body, total and per region, in the casting body's own frame
// (casting_force_x/y/z, REGION_casting_force_x/y/z: for a tibial insert, -y is the compression along the
// tibia's long axis).
//
// State: the component holds declarations only. Its Simbody element (made in addToSystem) holds
// the evaluator, the two bodies and mesh poses X_BM, and per-State lazy cache entries (Position
// stage) for the evaluation's totals and its potential energy, so two States of one model never
// see each other's values and an unchanged state is not evaluated twice. The VTP/PVD series of
// writeFrame are kept by the element per output stem.
#include "CartilageMeshLoader.h"
#include "framework/EnumProperty.h"
#include "geometry/ContactBackendKind.h"
#include "geometry/ContactEvaluator.h"
#include "model/Force.h"

#include <Simbody.h>

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace kneesim::contact {

// The names of <elastic_foundation_formulation> (JAM's: linear, nonlinear) and <broadphase> (cpu, gpu, auto).
const Choices<geometry::PressureLaw>& pressureLawChoices();
const Choices<geometry::ContactBackend>& contactBackendChoices();

class ElasticFoundationContact : public Force {
  KNEESIM_COMPONENT(ElasticFoundationContact)
 public:
  Socket<CartilageMeshLoader> castingMesh{this, "casting_mesh", "Surface whose triangles cast rays (the finer one)"};
  Socket<CartilageMeshLoader> targetMesh{this, "target_mesh", "Surface the rays hit"};
  Property<double> minProximity{this, "min_proximity", 0.0, "m", "Smallest depth searched"};
  Property<double> maxProximity{this, "max_proximity", 0.01, "m", "Largest depth searched"};
  EnumProperty<geometry::PressureLaw> formulation{this, "elastic_foundation_formulation", geometry::PressureLaw::Linear, pressureLawChoices(),
                                                  "linear (p = K d/h) or nonlinear (p = -K ln(1 - d/h))"};
  Property<bool> useLumpedModel{this, "use_lumped_contact_model", true, "", "One layer h = h1 + h2 (true), or two layers in series (false)"};
  EnumProperty<geometry::ContactBackend> broadphase{this, "broadphase", geometry::ContactBackend::Cpu, contactBackendChoices(),
                                                   "cpu, gpu or auto (GPU if one is usable; kneesim --broadphase overrides)"};
  Property<int> threads{this, "threads", 1, "", "CPU threads for the ray queries (0: all cores)"};
  Property<bool> rimFade{this, "rim_fade", false, "",
                         "Fade a casting triangle's load to 0 as its hit nears the target surface's open boundary, over the triangle's own width "
                         "(ContactEvaluator.h: continuous where the hit leaves the surface; CPU only; the potential energy leaves it out)"};
  Property<bool> temporalCoherence{this, "temporal_coherence", true, "", "Reuse the BVH leaves (or target triangles) each casting batch may hit while the pose moves less than coherence_slack (same answers)"};
  Property<double> coherenceSlack{this, "coherence_slack", -1, "m", "How far the casting surface may move relative to the target before the coherence lists are collected again; -1: chosen from the target mesh"};
  Property<Vec3d> regionPlaneNormal{this, "region_plane_normal", {0, 0, 1}, "", "Normal, in the casting body's frame, of the plane splitting the casting surface into two regions"};
  Property<double> regionPlaneOffset{this, "region_plane_offset", 0.0, "m", "Plane: normal . x = offset (casting mesh frame), if not through the centroid"};
  Property<bool> regionPlaneThroughCentroid{this, "region_plane_through_centroid", true, "",
                                            "Put the plane through the casting surface's area centroid (ignores region_plane_offset)"};
  Property<std::vector<std::string>> regionNames{this, "region_names", std::vector<std::string>{"medial", "lateral"}, "",
                                                 "Names of the regions below and above the plane"};

  void validate(DiagnosticList& out) const override;
  void addToSystem(ModelBuildContext& context) const override;
  std::vector<std::string> outputNames() const override;
  void computeOutputs(const SimTK::State& s, double* values) const override;
  // STEM_NAME_vtp/NAME_K_casting.vtp (pressure_Pa, depth_m per triangle) and NAME_K_target.vtp,
  // listed with their times in STEM_NAME.pvd for ParaView.
  void writeFrame(const SimTK::State& s, const std::string& outputStem) const override;

  // Per state, through the contact's element in its built model (throws std::logic_error before
  // build). The contact at this state (realized to Position), cached in the state.
  const geometry::ContactResult& evaluate(const SimTK::State& s) const;
  // Poses in ground of the casting and target mesh frames (M) at this state.
  Eigen::Isometry3d X_GM_casting(const SimTK::State& s) const;
  Eigen::Isometry3d X_GM_target(const SimTK::State& s) const;
  double potentialEnergy(const SimTK::State& s) const;  // [J], cached in the state
  geometry::ContactOptions contactOptions() const;
  // "CPU, 1 threads" or the GPU's name: which backend evaluates this contact ("" before build).
  std::string backendDescription() const;
};

Eigen::Isometry3d toEigen(const SimTK::Transform& X);

}  // namespace kneesim::contact
