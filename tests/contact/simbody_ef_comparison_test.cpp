// Our elastic-foundation evaluator against Simbody's own elastic foundation, for the same linear law
// (issue 3), and what Simbody does with an open mesh.
//
// Simbody 3.7 has two elastic-foundation implementations; both are exercised here:
//   - SimTK::ElasticFoundationForce (a Force on a GeneralForceSubsystem, contacts from a GeneralContactSubsystem):
//     setBodyParameters(surface, k, dissipation, static/dynamic/viscous friction) takes k in pressure per
//     displacement [N/m^3], so k = K / h;
//   - the ElasticFoundation force generator of a CompliantContactSubsystem (contacts from a
//     ContactTrackerSubsystem): ContactMaterial's stiffness is pressure per unit strain (K [Pa]) and the generator
//     divides it by the ContactSurface's thickness h (required > 0 on a mesh; a non-mesh surface of thickness 0
//     is given the mesh's), then combines the two surfaces in series, k = k1 k2 / (k1 + k2). A half-space of
//     stiffness 1e20 K is rigid to the last bit (k2 / (k1 + k2) rounds to 1), so k = K / h.
// Both (ElasticFoundationForce.cpp processContact, CompliantContactSubsystem.cpp processOneMesh) put one spring at
// the centroid c of every mesh face that the contact detection lists, ask the other shape for the point q nearest
// to c (skipping c when it is not inside), and apply
//     f = k A |c - q| (1 + c_d v)   along (q - c) / |q - c|,       A = the face's own area,
// so the depth is measured along the other surface's normal (for a half-space: straight down to the plane), not
// along the face normal, and the area is the face's true area, not its projection. With dissipation and friction
// 0 this is p = k d, the linear law of ElasticFoundation.h for the sphere's layer (thickness h) on a rigid plane.
//
// Ours (ContactEvaluator.h) casts from each sphere face centroid along the face normal n1 and finds the depth
// along n1: d = e / cos(theta), e the vertical depth of the centroid below the plane, theta the angle between n1
// and the plane normal. The force p A n1 has the vertical component (K/h)(e / cos) A cos = (K/h) e A, exactly
// Simbody's spring, so the vertical totals agree to rounding, while our sum of p A (normalForce) is larger by the
// mean 1/cos(theta) over the patch, about 1 + delta / (3R).
//
// Both differ from the continuous foundation integral F = (K/h) int d(r) 2 pi r dr by the faceting: the face
// centroids lie inside the true sphere (smaller depths), the springs act on true rather than projected areas, and
// whole faces switch on at the patch edge (see the numbers in the first test).
//
// Simbody requires a closed triangle mesh: ContactGeometry::TriangleMesh's constructor throws
// "Each edge must be shared by exactly two faces." for an open surface, like every cartilage or implant contact
// mesh (the DM tibial insert), which our evaluator takes as it is.
#include "geometry/ContactEvaluator.h"
#include "geometry/ContactSurface.h"
#include "geometry/MeshGenerators.h"
#include "geometry/MeshLoader.h"
#include "RealData.h"

#include <Simbody.h>
#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

using namespace kneesim;
using geometry::Vec3;

namespace {

constexpr double kRadius = 0.01;     // sphere radius R [m]
constexpr double kThickness = 0.002;  // sphere's layer h [m]
const geometry::ElasticMaterial kMaterial{5.0e6, 0.45};
constexpr double kRigidRatio = 1e20;  // half-space stiffness / sphere stiffness in the compliant subsystem

SimTK::PolygonalMesh toPolygonalMesh(const geometry::TriangleMesh& m) {
  SimTK::PolygonalMesh pm;
  for (const auto& v : m.vertices_B) pm.addVertex(SimTK::Vec3(v[0], v[1], v[2]));
  for (const auto& t : m.triangles) {
    SimTK::Array_<int> face(3);
    for (int k = 0; k < 3; ++k) face[static_cast<unsigned>(k)] = t[k];
    pm.addFace(face);
  }
  return pm;
}

// The half-space x > 0 of Simbody's HalfSpace frame, turned so that it fills z < 0 of ground (outward normal +z).
SimTK::Transform halfSpaceBelowZ0() { return SimTK::Transform(SimTK::Rotation(SimTK::Pi / 2, SimTK::YAxis), SimTK::Vec3(0)); }

// A sphere mesh on a Translation mobilizer over a half-space z < 0 fixed in ground. forceOnBall(z) realizes the
// system with the sphere centre at height z and returns the total force on the sphere (ground frame).
class SimbodySphereOnHalfSpace {
 public:
  virtual ~SimbodySphereOnHalfSpace() = default;
  SimTK::Vec3 forceOnBall(double centreHeight) {
    SimTK::State s = system_.getDefaultState();
    matter_.getMobilizedBody(ball_).setQToFitTranslation(s, SimTK::Vec3(0, 0, centreHeight));
    system_.realize(s, SimTK::Stage::Dynamics);
    return system_.getRigidBodyForces(s, SimTK::Stage::Dynamics)[ball_][1];
  }

 protected:
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_{system_};
  SimTK::MobilizedBodyIndex ball_;
  static SimTK::Body::Rigid ballBody() {
    return SimTK::Body::Rigid(SimTK::MassProperties(1.0, SimTK::Vec3(0), SimTK::UnitInertia(1.0)));
  }
};

// SimTK::ElasticFoundationForce on a GeneralContactSubsystem.
class ElasticFoundationForceModel : public SimbodySphereOnHalfSpace {
 public:
  ElasticFoundationForceModel(const SimTK::PolygonalMesh& mesh, double k) {
    SimTK::MobilizedBody::Translation ball(matter_.updGround(), SimTK::Transform(), ballBody(), SimTK::Transform());
    ball_ = ball.getMobilizedBodyIndex();
    const SimTK::ContactSetIndex set = contacts_.createContactSet();
    contacts_.addBody(set, ball, SimTK::ContactGeometry::TriangleMesh(mesh), SimTK::Transform());  // surface 0
    contacts_.addBody(set, matter_.updGround(), SimTK::ContactGeometry::HalfSpace(), halfSpaceBelowZ0());
    SimTK::ElasticFoundationForce ef(forces_, contacts_, set);
    ef.setBodyParameters(SimTK::ContactSurfaceIndex(0), k, 0, 0, 0, 0);  // no dissipation, no friction
    system_.realizeTopology();
  }

 private:
  SimTK::GeneralForceSubsystem forces_{system_};
  SimTK::GeneralContactSubsystem contacts_{system_};
};

// The ElasticFoundation generator of a CompliantContactSubsystem (ContactTrackerSubsystem, ContactMaterial).
class CompliantContactModel : public SimbodySphereOnHalfSpace {
 public:
  CompliantContactModel(const SimTK::PolygonalMesh& mesh, double K, double thickness) {
    SimTK::Body::Rigid body = ballBody();
    body.addContactSurface(SimTK::Transform(),
                           SimTK::ContactSurface(SimTK::ContactGeometry::TriangleMesh(mesh),
                                                 SimTK::ContactMaterial(K, 0, 0, 0, 0), thickness));
    SimTK::MobilizedBody::Translation ball(matter_.updGround(), SimTK::Transform(), body, SimTK::Transform());
    ball_ = ball.getMobilizedBodyIndex();
    matter_.updGround().updBody().addContactSurface(
        halfSpaceBelowZ0(), SimTK::ContactSurface(SimTK::ContactGeometry::HalfSpace(),
                                                  SimTK::ContactMaterial(kRigidRatio * K, 0, 0, 0, 0)));
    system_.realizeTopology();
  }
  int contactCount(double centreHeight) {
    SimTK::State s = system_.getDefaultState();
    matter_.getMobilizedBody(ball_).setQToFitTranslation(s, SimTK::Vec3(0, 0, centreHeight));
    system_.realize(s, SimTK::Stage::Velocity);
    return compliant_.getNumContactForces(s);
  }

 private:
  SimTK::ContactTrackerSubsystem tracker_{system_};
  SimTK::CompliantContactSubsystem compliant_{system_, tracker_};
};

// (K/h) int_0^a (delta - R + sqrt(R^2 - r^2)) 2 pi r dr, a^2 = 2 R delta - delta^2.
double analyticSphereForce(double k, double R, double delta) {
  const double a2 = 2 * R * delta - delta * delta;
  return k * (M_PI * (delta - R) * a2 + 2 * M_PI / 3 * (R * R * R - std::pow(R - delta, 3)));
}

// The same springs summed directly: k A e over the faces whose centroid is below the plane z = 0.
// The same bed of springs on a sphere of radius R' pressed delta' into the plane, summed over the true surface
// area with the depth along the plane normal: k int (delta' - R'(1 - cos phi)) 2 pi R'^2 sin phi dphi = k pi R' delta'^2
// (the projected-area integral above is k pi (R delta^2 - delta^3/3): 1/cos weighting, + delta/(3R)).
double surfaceSpringForce(double k, double R, double delta) { return k * M_PI * R * delta * delta; }

// How far the face centroids of a mesh about the origin lie inside the sphere of radius R (area-weighted mean).
double centroidSag(const geometry::TriangleMesh& sphere, double R) {
  double sum = 0, area = 0;
  for (std::size_t i = 0; i < sphere.triangleCount(); ++i) {
    sum += sphere.areas[i] * sphere.centroids_B[i].norm();
    area += sphere.areas[i];
  }
  return R - sum / area;
}

double discreteSpringForce(const geometry::TriangleMesh& sphere, double k, double centreHeight) {
  double f = 0;
  for (std::size_t i = 0; i < sphere.triangleCount(); ++i) {
    const double e = -(sphere.centroids_B[i].z() + centreHeight);
    if (e > 0) f += k * sphere.areas[i] * e;
  }
  return f;
}

std::string simbodyErrorFor(const SimTK::PolygonalMesh& mesh) {
  try {
    SimTK::ContactGeometry::TriangleMesh geometry(mesh);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("SimbodyElasticFoundationMatchesOursForASphereOnARigidPlane") {
  const double K = geometry::confinedModulus(kMaterial);
  const double k = K / kThickness;  // Simbody's spring stiffness per area [N/m^3]: p = k d
  REQUIRE(K == Approx(SimTK::ContactMaterial::calcConfinedCompressionStiffness(kMaterial.youngsModulus,
                                                                                 kMaterial.poissonsRatio)));
  const geometry::TriangleMesh sphere = geometry::makeIcosphere(kRadius, 5);  // 20480 faces, edges ~0.35 mm
  const SimTK::PolygonalMesh sphereMesh = toPolygonalMesh(sphere);
  const double sag = centroidSag(sphere, kRadius);
  ElasticFoundationForceModel efForce(sphereMesh, k);
  CompliantContactModel compliant(sphereMesh, K, kThickness);

  geometry::ContactSurface casting(sphere, kThickness, kMaterial);
  geometry::ContactSurface target(geometry::makeGridPatch(20, 20, 0.02, 0.02), 0.0, kMaterial);  // rigid z = 0
  geometry::ContactOptions options;
  options.law = geometry::PressureLaw::Linear;
  options.formulation = geometry::ContactFormulation::Lumped;  // h = h1 + 0
  options.minProximity = 0;
  options.maxProximity = 0.005;
  geometry::ContactEvaluator evaluator(casting, target, options);

  for (const double delta : {0.1e-3, 0.2e-3, 0.3e-3, 0.4e-3}) {
    const double z = kRadius - delta;
    const SimTK::Vec3 fEf = efForce.forceOnBall(z);
    const SimTK::Vec3 fCc = compliant.forceOnBall(z);
    const geometry::ContactResult& ours = evaluator.evaluate(Eigen::Isometry3d(Eigen::Translation3d(0, 0, z)),
                                                             Eigen::Isometry3d::Identity());
    const double oursZ = ours.onCasting.force_G.z();
    const double springs = discreteSpringForce(sphere, k, z);
    const double analytic = analyticSphereForce(k, kRadius, delta);
    const double faceted = surfaceSpringForce(k, kRadius - sag, delta - sag);
    INFO("delta " << delta * 1e3 << " mm: ours (vertical) " << oursZ << " N, ours sum p A " << ours.normalForce
                  << " N, Simbody ElasticFoundationForce " << fEf[2] << " N, Simbody CompliantContact " << fCc[2]
                  << " N, discrete springs " << springs << " N, analytic " << analytic << " N, faceted model " << faceted
                  << " N (centroid sag " << sag * 1e6 << " um); "
                  << ours.contactTriangles << " triangles in contact, " << compliant.contactCount(z)
                  << " Simbody contact(s)");
    // Same springs, same centroids, same areas, same depth (along the plane normal): agreement to rounding.
    CHECK(fEf[2] == Approx(springs).epsilon(1e-9));
    CHECK(fCc[2] == Approx(springs).epsilon(1e-9));
    CHECK(oursZ == Approx(fEf[2]).epsilon(1e-9));
    // Sideways the springs cancel by the sphere's symmetry, to the mesh's asymmetry.
    CHECK(std::hypot(fEf[0], fEf[1]) < 1e-3 * fEf[2]);
    CHECK(std::hypot(fCc[0], fCc[1]) < 1e-3 * fCc[2]);
    // Our pressure uses the depth along the face normal, e / cos(theta): sum p A exceeds the vertical force by the
    // mean 1/cos over the patch, about delta / (3R) (0.3 % to 1.3 % here); it is never smaller.
    CHECK(ours.normalForce >= oursZ);
    CHECK(ours.normalForce / oursZ - 1 == Approx(delta / (3 * kRadius)).epsilon(0.25));
    // Against the continuous foundation integral the discrete bed differs by two effects of the faceting:
    // the face centroids lie s = 2.4 um inside the sphere (depths smaller by s: about -2 s / delta, -4.8 % at
    // 0.1 mm) and the springs act on the true face areas, not the projected ones (+delta / (3R)). Measured:
    // -4.5 %, -1.7 %, -0.6 %, +0.1 % at 0.1 ... 0.4 mm; 5 % bounds the shallowest.
    CHECK(fEf[2] == Approx(analytic).epsilon(0.05));
    CHECK(oursZ == Approx(analytic).epsilon(0.05));
    // The same bed on a sphere of radius R - s pressed delta - s, over the true area (k pi R' delta'^2), leaves only
    // whole faces switching on at the patch edge (~130 to 410 faces): measured within 0.07 %; 0.5 % here.
    CHECK(fEf[2] == Approx(faceted).epsilon(0.005));
  }
}

TEST_CASE("SimbodyRefusesOpenMeshesThatOurEvaluatorHandles") {
  SECTION("an open grid patch") {
    const geometry::TriangleMesh patch = geometry::makeGridPatch(40, 40, 0.02, 0.02);
    const SimTK::PolygonalMesh open = toPolygonalMesh(patch);
    CHECK_THROWS_AS(SimTK::ContactGeometry::TriangleMesh(open), SimTK::Exception::APIArgcheckFailed);
    const std::string error = simbodyErrorFor(open);
    INFO("Simbody: " << error);
    CHECK_THAT(error, Catch::Contains("Each edge must be shared by exactly two faces"));

    // Ours: the open patch as the casting layer under a rigid icosphere pressed 0.2 mm into it.
    const double K = geometry::confinedModulus(kMaterial), delta = 0.2e-3;
    geometry::ContactSurface casting(patch, kThickness, kMaterial);
    geometry::ContactSurface target(geometry::makeIcosphere(kRadius, 5), 0.0, kMaterial);
    geometry::ContactOptions options;
    options.law = geometry::PressureLaw::Linear;
    geometry::ContactEvaluator evaluator(casting, target, options);
    const auto& r = evaluator.evaluate(Eigen::Isometry3d::Identity(),
                                       Eigen::Isometry3d(Eigen::Translation3d(0, 0, kRadius - delta)));
    const double analytic = analyticSphereForce(K / kThickness, kRadius, delta);
    INFO("ours " << r.normalForce << " N on " << r.contactTriangles << " triangles, analytic " << analytic << " N");
    REQUIRE(std::isfinite(r.normalForce));
    CHECK(r.contactTriangles > 0);
    // Measured -1.3 %: the rays from the plate's cells meet the icosphere's flat faces, inside the true sphere.
    CHECK(r.normalForce == Approx(analytic).epsilon(0.03));
  }

  SECTION("the DM tibial insert") {
    const std::string path = kneesim::test::realData("tka-grand-challenge-DM/Geometry/Tibial Insert contact.stl");
    if (path.empty()) return;
    // Simbody's own STL reader, and our loader's mesh handed over face by face: both refused.
    SimTK::PolygonalMesh simbodyRead;
    simbodyRead.loadStlFile(path);
    const std::string errorStl = simbodyErrorFor(simbodyRead);
    const geometry::TriangleMesh insert = geometry::loadMesh(path);
    const std::string errorOurs = simbodyErrorFor(toPolygonalMesh(insert));
    INFO("Simbody (loadStlFile, " << simbodyRead.getNumVertices() << " vertices, " << simbodyRead.getNumFaces()
                                  << " faces): " << errorStl);
    INFO("Simbody (our loader, " << insert.vertices_B.size() << " vertices, " << insert.triangleCount()
                                 << " triangles): " << errorOurs);
    CHECK_THAT(errorStl, Catch::Contains("Each edge must be shared by exactly two faces"));
    CHECK_THAT(errorOurs, Catch::Contains("Each edge must be shared by exactly two faces"));

    // Ours: the insert (DM.osim's material and 5 mm thickness) as the casting surface, a rigid plane facing it
    // and sunk 0.5 mm into its highest point along its mean (area-weighted) normal, the articular side.
    Vec3 up = Vec3::Zero();
    for (std::size_t i = 0; i < insert.triangleCount(); ++i) up += insert.areas[i] * insert.normals_B[i];
    up.normalize();
    double top = -1e30;
    Vec3 lo = insert.vertices_B[0], hi = lo;
    for (const auto& v : insert.vertices_B) {
      top = std::max(top, up.dot(v));
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    const double size = 2 * (hi - lo).norm();
    const Vec3 centre = 0.5 * (lo + hi);
    geometry::ContactSurface casting(insert, 0.005, geometry::ElasticMaterial{46.3e6, 0.46});
    geometry::ContactSurface plane(geometry::makeGridPatch(40, 40, size, size), 0.0, kMaterial);
    Eigen::Isometry3d X_G_plane = Eigen::Isometry3d::Identity();
    X_G_plane.linear() = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), -up).toRotationMatrix();
    X_G_plane.translation() = centre + (top - 0.5e-3 - up.dot(centre)) * up;
    geometry::ContactOptions options;
    options.law = geometry::PressureLaw::Linear;
    options.maxProximity = 0.02;  // DM.osim's max_proximity
    geometry::ContactEvaluator evaluator(casting, plane, options);
    const auto& r = evaluator.evaluate(Eigen::Isometry3d::Identity(), X_G_plane);
    INFO("ours on the insert: " << r.normalForce << " N on " << r.contactTriangles << " triangles, area "
                                << r.contactArea * 1e6 << " mm^2, force along the normal " << r.onCasting.force_G.dot(-up)
                                << " N");
    REQUIRE(std::isfinite(r.normalForce));
    CHECK(r.contactTriangles > 0);
    CHECK(r.normalForce > 0);
    CHECK(r.onCasting.force_G.dot(-up) > 0);  // pushed away from the plane
  }
}
