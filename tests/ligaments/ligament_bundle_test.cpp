// LigamentBundle in small inline models: the force it applies, its outputs, damping, slack length
// from a reference strain, load-time errors, and energy: its generalized forces are minus the
// gradient of its potential energy (straight, wrapped and moving paths), and a pendulum held by an
// undamped bundle over a wrap surface conserves its total energy.
#include "LigamentBundle.h"
#include "LigamentTestSupport.h"
#include "framework/XmlComponentReader.h"
#include "io/StorageReader.h"
#include "simulation/StepIntegrator.h"
#include "tools/ForwardTool.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>

using namespace kneesim;
using kneesim::ligaments::LigamentBundle;
using SimTK::Vec3;

namespace {

std::string num(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}

std::string freeJoint(const std::string& name, const std::string& parent, const std::string& child, const double q[6]) {
  static const char* axes[6] = {"rx", "ry", "rz", "tx", "ty", "tz"};
  std::string x = "<FreeJoint name=\"" + name + "\"><socket_parent_frame>" + parent + "</socket_parent_frame><socket_child_frame>" +
                  child + "</socket_child_frame><coordinates>";
  for (int k = 0; k < 6; ++k)
    x += "<Coordinate name=\"" + name + "_" + axes[k] + "\"><default_value>" + num(q[k]) + "</default_value></Coordinate>";
  return x + "</coordinates></FreeJoint>";
}

std::string body(const std::string& name, const std::string& wraps = "") {
  return "<Body name=\"" + name + "\"><mass>1</mass><inertia>0.01 0.02 0.015 0 0 0</inertia>" +
         (wraps.empty() ? "" : "<WrapObjectSet name=\"wrapobjectset\"><objects>" + wraps + "</objects></WrapObjectSet>") + "</Body>";
}

std::string point(const std::string& name, const std::string& frame, const Vec3& p) {
  return "<PathPoint name=\"" + name + "\"><socket_parent_frame>" + frame + "</socket_parent_frame><location>" + num(p[0]) + " " +
         num(p[1]) + " " + num(p[2]) + "</location></PathPoint>";
}

std::string ligament(const std::string& points, const std::string& wraps, const std::string& parameters) {
  return "<Blankevoort1991Ligament name=\"lig\"><GeometryPath name=\"geometrypath\"><PathPointSet><objects>" + points +
         "</objects></PathPointSet><PathWrapSet><objects>" + wraps + "</objects></PathWrapSet>"
         "<Appearance><color>1 0 0</color></Appearance></GeometryPath>" + parameters + "</Blankevoort1991Ligament>";
}

std::string model(const std::string& bodies, const std::string& joints, const std::string& forces,
                  const std::string& groundWraps = "", const std::string& gravity = "0 0 0") {
  return "<OpenSimDocument Version=\"40000\"><Model name=\"m\"><gravity>" + gravity + "</gravity><Ground name=\"ground\">" +
         (groundWraps.empty() ? "" : "<WrapObjectSet name=\"wrapobjectset\"><objects>" + groundWraps + "</objects></WrapObjectSet>") +
         "</Ground><BodySet name=\"bodyset\"><objects>" + bodies + "</objects></BodySet><JointSet name=\"jointset\"><objects>" +
         joints + "</objects></JointSet><ForceSet name=\"forceset\"><objects>" + forces + "</objects></ForceSet></Model></OpenSimDocument>";
}

// Two free bodies a (at the origin, turned) and b (below it); a bundle from a to b.
const double kQa[6] = {0.1, -0.2, 0.3, 0, 0, 0};
const double kQb[6] = {-0.3, 0.1, 0.2, 0.01, -0.1, 0.02};
const Vec3 kOnA(0.01, -0.01, 0), kOnB(-0.005, 0.02, 0.003);

std::string twoBodies(const std::string& parameters) {
  return model(body("a") + body("b"), freeJoint("ja", "/ground", "/bodyset/a", kQa) + freeJoint("jb", "/ground", "/bodyset/b", kQb),
               ligament(point("p1", "/bodyset/a", kOnA) + point("p2", "/bodyset/b", kOnB), "", parameters));
}

LigamentBundle& theLigament(const Model& m) { return *dynamic_cast<LigamentBundle*>(m.forces().front()); }

const SimTK::MobilizedBody& mobod(const Model& m, const std::string& name) {
  for (Body* b : m.bodies())
    if (b->name() == name) return m.matter().getMobilizedBody(m.buildContext().bodyIndex.at(b));
  throw std::logic_error("no body " + name);
}

// Straight-line length of the a-b bundle at s, by hand.
double handLength(const Model& m, const SimTK::State& s) {
  return (mobod(m, "b").findStationLocationInGround(s, kOnB) - mobod(m, "a").findStationLocationInGround(s, kOnA)).norm();
}

// Generalized forces of the model's forces at s (gravity off): Q = J^T F_bodies + F_mobilities.
SimTK::Vector generalizedForces(const Model& m, const SimTK::State& s) {
  m.system().realize(s, SimTK::Stage::Dynamics);
  SimTK::Vector Q;
  m.matter().multiplyBySystemJacobianTranspose(s, m.system().getRigidBodyForces(s, SimTK::Stage::Dynamics), Q);
  Q += m.system().getMobilityForces(s, SimTK::Stage::Dynamics);
  return Q;
}

// -dV/du_k: the potential energy's rate along each generalized speed direction (q moved by
// N(q) e_k, which works for any mobilizer), by central differences.
SimTK::Vector energyGradientForces(const Model& m, const SimTK::State& s0, double h) {
  const int nu = s0.getNU();
  SimTK::Vector out(nu);
  for (int k = 0; k < nu; ++k) {
    SimTK::Vector e(nu, 0.0), qdot;
    e[k] = 1;
    m.matter().multiplyByN(s0, false, e, qdot);
    double V[2];
    for (int side = 0; side < 2; ++side) {
      SimTK::State s = s0;
      s.updQ() += (side ? -h : h) * qdot;
      m.system().realize(s, SimTK::Stage::Dynamics);
      V[side] = m.system().calcPotentialEnergy(s);
    }
    out[k] = -(V[0] - V[1]) / (2 * h);
  }
  return out;
}

// A 1 kg bob on a 0.4 m rod, pinned to ground at 0.6 rad; a bundle (stiffness 50 N, slack length
// 0.26 m, damping c) from ground to the bob over `surface` (named W, fixed on ground); gravity on.
std::string pendulum(const std::string& surface, const std::string& damping) {
  const std::string bob = "<Body name=\"bob\"><mass>1</mass><inertia>0.001 0.001 0.001 0 0 0</inertia></Body>";
  const std::string pin =
      "<PinJoint name=\"pivot\"><socket_parent_frame>/ground</socket_parent_frame><socket_child_frame>bob_offset</socket_child_frame>"
      "<coordinates><Coordinate name=\"theta\"><default_value>0.6</default_value></Coordinate></coordinates>"
      "<frames><PhysicalOffsetFrame name=\"bob_offset\"><socket_parent>/bodyset/bob</socket_parent><translation>0 0.4 0</translation>"
      "</PhysicalOffsetFrame></frames></PinJoint>";
  const std::string lig = ligament(point("g", "/ground", Vec3(0.25, -0.32, 0.01)) + point("b", "/bodyset/bob", Vec3(0, 0, 0)),
                                   "<PathWrap><wrap_object>W</wrap_object></PathWrap>",
                                   "<linear_stiffness>50</linear_stiffness><damping_coefficient>" + damping + "</damping_coefficient>"
                                   "<slack_length>0.26</slack_length>");
  return model(bob, pin, lig, surface, "0 -9.80665 0");
}

const char* kPendulumCylinder = "<WrapCylinder name=\"W\"><translation>0.12 -0.33 0</translation><radius>0.03</radius></WrapCylinder>";

const char* kLinear = "<linear_stiffness>2000</linear_stiffness><damping_coefficient>0</damping_coefficient>";

}  // namespace

TEST_CASE("LigamentPullsTwoBodiesTogetherWithEqualAndOppositeForces") {
  // Slack length 10 % below the length at the pose: strain 0.111 > e_t, the linear region.
  auto probe = test::ligamentModelFromXml(twoBodies(std::string(kLinear) + "<slack_length>1</slack_length>"));
  probe->build();
  const double L = handLength(*probe, probe->initialState());
  auto m = test::ligamentModelFromXml(twoBodies(std::string(kLinear) + "<slack_length>" + num(L / 1.1) + "</slack_length>"));
  m->build();
  const SimTK::State s = m->initialState();
  m->system().realize(s, SimTK::Stage::Dynamics);
  const LigamentBundle& lig = theLigament(*m);
  CHECK(lig.strain(s) == Approx(0.1).epsilon(1e-12));  // (L - L/1.1) / (L/1.1)
  const double tension = 2000 * (0.1 - 0.03);  // k (e - e_l) = 140 N
  CHECK(lig.tension(s) == Approx(tension).epsilon(1e-12));

  const Vec3 pa = mobod(*m, "a").findStationLocationInGround(s, kOnA), pb = mobod(*m, "b").findStationLocationInGround(s, kOnB);
  const Vec3 u = (pb - pa).normalize();
  const auto& forces = m->system().getRigidBodyForces(s, SimTK::Stage::Dynamics);
  const SimTK::SpatialVec& Fa = forces[mobod(*m, "a").getMobilizedBodyIndex()];
  const SimTK::SpatialVec& Fb = forces[mobod(*m, "b").getMobilizedBodyIndex()];
  for (int k = 0; k < 3; ++k) {
    CHECK(Fa[1][k] == Approx(tension * u[k]).margin(1e-10));  // a is pulled towards b
    CHECK(Fb[1][k] == Approx(-tension * u[k]).margin(1e-10));
    CHECK(Fa[1][k] + Fb[1][k] == Approx(0).margin(1e-10));
  }
  // The forces act at the attachment points: moments about each body's origin.
  const Vec3 Ma = SimTK::cross(pa - mobod(*m, "a").getBodyOriginLocation(s), tension * u);
  const Vec3 Mb = SimTK::cross(pb - mobod(*m, "b").getBodyOriginLocation(s), -tension * u);
  for (int k = 0; k < 3; ++k) {
    CHECK(Fa[0][k] == Approx(Ma[k]).margin(1e-10));
    CHECK(Fb[0][k] == Approx(Mb[k]).margin(1e-10));
  }
  // Outputs: length, strain, strain_rate, force.
  const auto names = lig.outputNames();
  REQUIRE(names == std::vector<std::string>{"length", "strain", "strain_rate", "force"});
  double values[4];
  lig.computeOutputs(s, values);
  CHECK(values[0] == Approx(L).epsilon(1e-12));
  CHECK(values[1] == Approx(0.1).epsilon(1e-12));
  CHECK(values[2] == Approx(0).margin(1e-14));
  CHECK(values[3] == Approx(tension).epsilon(1e-12));
}

TEST_CASE("SlackLigamentAppliesNoForce") {
  auto m = test::ligamentModelFromXml(twoBodies(std::string(kLinear) + "<slack_length>0.5</slack_length>"));
  m->build();
  SimTK::State s = m->initialState();
  m->setCoordinateSpeed(s, *m->findCoordinate("jb_ty"), -1.0);  // lengthening fast: no damping while slack either
  m->system().realize(s, SimTK::Stage::Dynamics);
  CHECK(theLigament(*m).strain(s) < 0);
  CHECK(theLigament(*m).tension(s) == 0);
  const auto& forces = m->system().getRigidBodyForces(s, SimTK::Stage::Dynamics);
  for (int b = 0; b < forces.size(); ++b) CHECK(forces[b].norm() == 0);
  CHECK(m->system().calcPotentialEnergy(s) == 0);
}

TEST_CASE("DampingActsOnlyWhileTheBundleIsStretchedAndLengthening") {
  auto probe = test::ligamentModelFromXml(twoBodies(std::string(kLinear) + "<slack_length>1</slack_length>"));
  probe->build();
  const double L = handLength(*probe, probe->initialState());
  const double c = 50;  // N s per unit strain
  for (double l0 : {L / 1.02, L * 1.02}) {  // stretched 2 % (toe region), slack 2 %
    auto m = test::ligamentModelFromXml(twoBodies("<linear_stiffness>2000</linear_stiffness><damping_coefficient>" + num(c) +
                                                  "</damping_coefficient><slack_length>" + num(l0) + "</slack_length>"));
    m->build();
    const LigamentBundle& lig = theLigament(*m);
    for (double v : {-0.3, 0.3}) {  // b moves down (away from a: lengthening) or up
      SimTK::State s = m->initialState();
      m->setCoordinateSpeed(s, *m->findCoordinate("jb_ty"), v);
      m->system().realize(s, SimTK::Stage::Velocity);
      const Vec3 pa = mobod(*m, "a").findStationLocationInGround(s, kOnA), pb = mobod(*m, "b").findStationLocationInGround(s, kOnB);
      const double Ldot = SimTK::dot((pb - pa).normalize(), mobod(*m, "b").findStationVelocityInGround(s, kOnB));
      const double strain = (L - l0) / l0, strainRate = Ldot / l0;
      INFO("l0 " << l0 << " v " << v);
      CHECK(lig.strainRate(s) == Approx(strainRate).epsilon(1e-12));
      const double spring = strain > 0 ? 2000 * strain * strain / (2 * 0.06) : 0.0;
      const double damping = (strain > 0 && strainRate > 0) ? c * strainRate : 0.0;
      CHECK(lig.springForce(s) == Approx(spring).margin(1e-12));
      CHECK(lig.dampingForce(s) == Approx(damping).margin(1e-12));
      CHECK(lig.tension(s) == Approx(spring + damping).margin(1e-12));
      if (strain > 0 && v < 0) CHECK(lig.dampingForce(s) > 0);  // the case that damps
    }
  }
}

TEST_CASE("ReferenceStrainSetsTheSlackLengthAtTheDefaultPose") {
  // Thesis Eq. 4: l0 = L_ref / (1 + e_ref), L_ref at the model's default pose.
  auto m = test::ligamentModelFromXml(twoBodies("<linear_stiffness>1500</linear_stiffness><reference_strain>-0.05</reference_strain>"));
  m->build();
  const SimTK::State s = m->initialState();
  const LigamentBundle& lig = theLigament(*m);
  CHECK(lig.restingLength() == Approx(handLength(*m, s) / 0.95).epsilon(1e-12));
  CHECK(lig.strain(s) == Approx(-0.05).epsilon(1e-12));
  CHECK(lig.tension(s) == 0);  // a negative reference strain: slack in the reference pose
  // Defaults: OpenSim's transition strain 0.06 (2 e_l, e_l = 0.03) and damping 0.003 N s.
  CHECK(lig.transitionStrain() == 0.06);
  CHECK(lig.dampingCoefficient() == 0.003);
}

TEST_CASE("InvalidLigamentParametersAreReportedAtTheirFileAndLine") {
  XmlComponentReader reader(test::ligamentRegistry());
  const std::string lines = "\n<linear_stiffness>-5</linear_stiffness>\n<transition_strain>0</transition_strain>\n"
                            "<slack_length>0</slack_length>\n<damping_coefficient>-1</damping_coefficient>\n";
  const std::string xml = model(body("a"), freeJoint("ja", "/ground", "/bodyset/a", kQa),
                                ligament(point("p1", "/ground", Vec3(0)) + point("p2", "/bodyset/a", Vec3(0.1, 0, 0)),
                                         "<PathWrap><wrap_object>Cylindr</wrap_object></PathWrap>", lines),
                                "<WrapCylinder name=\"Cylinder\"><radius>0.01</radius></WrapCylinder>"
                                "<WrapTorus name=\"Torus\"><inner_radius>0.01</inner_radius><outer_radius>0.05</outer_radius></WrapTorus>");
  const ReadResult r = reader.readString(xml, "bad.osim", "Model");
  const std::string text = r.diagnostics.format(Severity::Error);
  INFO(text);
  CHECK(r.diagnostics.count(Severity::Error) == 5);
  using Catch::Contains;
  CHECK_THAT(text, Contains("bad.osim:2") && Contains("linear_stiffness must be >= 0"));
  CHECK_THAT(text, Contains("bad.osim:3") && Contains("transition_strain must be > 0"));
  CHECK_THAT(text, Contains("bad.osim:4") && Contains("slack_length must be > 0"));
  CHECK_THAT(text, Contains("bad.osim:5") && Contains("damping_coefficient must be >= 0"));
  CHECK_THAT(text, Contains("no WrapObject named 'Cylindr'") && Contains("did you mean 'Cylinder'"));

  // A torus is not a surface paths can wrap over yet; a path needs two points; l0 must be given.
  const std::string xml2 = model(body("a"), freeJoint("ja", "/ground", "/bodyset/a", kQa),
                                 ligament(point("p1", "/ground", Vec3(0)), "<PathWrap><wrap_object>Torus</wrap_object></PathWrap>",
                                          "<linear_stiffness>100</linear_stiffness>"),
                                 "<WrapTorus name=\"Torus\"><inner_radius>0.01</inner_radius><outer_radius>0.05</outer_radius></WrapTorus>");
  const ReadResult r2 = reader.readString(xml2, "bad2.osim", "Model");
  const std::string text2 = r2.diagnostics.format(Severity::Error);
  INFO(text2);
  CHECK(r2.diagnostics.count(Severity::Error) == 3);
  CHECK_THAT(text2, Contains("cannot wrap over a WrapTorus"));
  CHECK_THAT(text2, Contains("has 1 path point(s)"));
  CHECK_THAT(text2, Contains("no slack_length"));

  // A moving path point's coordinate must have its rate as its speed (not a ball or free joint angle).
  const std::string xml3 = model(body("a"), freeJoint("ja", "/ground", "/bodyset/a", kQa),
                                 ligament(point("p1", "/ground", Vec3(0)) +
                                              "<MovingPathPoint name=\"mp\"><socket_parent_frame>/bodyset/a</socket_parent_frame>"
                                              "<socket_x_coordinate>/jointset/ja/ja_rz</socket_x_coordinate>"
                                              "<x_location><LinearFunction><coefficients>0.02 0.001</coefficients></LinearFunction></x_location>"
                                              "</MovingPathPoint>",
                                          "", "<linear_stiffness>100</linear_stiffness><slack_length>0.1</slack_length>"));
  const ReadResult r3 = reader.readString(xml3, "bad3.osim", "Model");
  CHECK(r3.diagnostics.count(Severity::Error) == 1);
  CHECK_THAT(r3.diagnostics.format(Severity::Error), Contains("bad3.osim:1") && Contains("is an angle of a FreeJoint"));
}

TEST_CASE("LigamentGeneralizedForcesAreMinusTheGradientOfItsEnergy") {
  // Body a carries the wrap surfaces; the bundle runs from ground over a's surface to b. The
  // generalized forces from the applied point forces (at the tangent points on a) must equal
  // -dV/du for every speed: the path is a shortest path and its tension does work -F dL.
  // Central differences, h = 1e-7; tolerance 1e-5 of the largest force (tension ~ 100 N).
  const Vec3 fromGround(0.12, 0.0, 0.01), onB(-0.01, 0.0, 0.0);
  const double qa[6] = {0.05, -0.1, 0.2, 0.0, 0.0, 0.0};
  const double qb[6] = {0.2, 0.1, -0.1, -0.12, 0.005, -0.01};
  const struct {
    const char* name;
    std::string surface;
  } surfaces[] = {
      {"straight", ""},
      {"cylinder", "<WrapCylinder name=\"W\"><xyz_body_rotation>0.1 0.2 0</xyz_body_rotation><translation>0 0.004 0</translation>"
                   "<radius>0.02</radius><length>0.1</length></WrapCylinder>"},
      {"sphere", "<WrapSphere name=\"W\"><translation>0.002 0.004 0.001</translation><radius>0.025</radius></WrapSphere>"},
      {"ellipsoid", "<WrapEllipsoid name=\"W\"><xyz_body_rotation>-0.1 0.03 0.18</xyz_body_rotation><translation>0 0.004 0</translation>"
                    "<dimensions>0.032 0.02 0.019</dimensions></WrapEllipsoid>"},
      {"moving point", ""},
  };
  for (const auto& c : surfaces) {
    INFO(c.name);
    const bool moving = std::string(c.name) == "moving point";
    const std::string points =
        point("p1", "/ground", fromGround) +
        (moving ? "<MovingPathPoint name=\"mp\"><socket_parent_frame>/bodyset/a</socket_parent_frame>"
                  "<socket_x_coordinate>/jointset/ja/ja_ty</socket_x_coordinate><socket_y_coordinate>/jointset/jb/jb_tx</socket_y_coordinate>"
                  "<x_location><LinearFunction><coefficients>0.02 0.001</coefficients></LinearFunction></x_location>"
                  "<y_location><SimmSpline><x>-0.3 -0.1 0.1 0.3</x><y>0.02 0.025 0.028 0.03</y></SimmSpline></y_location>"
                  "</MovingPathPoint>"
                : "") +
        point("p2", "/bodyset/b", onB);
    const std::string wraps = c.surface.empty() ? "" : "<PathWrap><wrap_object>W</wrap_object></PathWrap>";
    auto probe = test::ligamentModelFromXml(model(body("a", c.surface) + body("b"),
                                                  freeJoint("ja", "/ground", "/bodyset/a", qa) + freeJoint("jb", "/ground", "/bodyset/b", qb),
                                                  ligament(points, wraps, std::string(kLinear) + "<slack_length>1</slack_length>")));
    probe->build();
    const double L = theLigament(*probe).length(probe->initialState());
    auto m = test::ligamentModelFromXml(model(body("a", c.surface) + body("b"),
                                              freeJoint("ja", "/ground", "/bodyset/a", qa) + freeJoint("jb", "/ground", "/bodyset/b", qb),
                                              ligament(points, wraps, std::string(kLinear) + "<slack_length>" + num(L / 1.08) + "</slack_length>")));
    m->build();
    const SimTK::State s = m->initialState();
    if (!c.surface.empty()) CHECK(theLigament(*m).path.get()->pathAt(s).points.size() == 4);  // it wraps
    const SimTK::Vector Q = generalizedForces(*m, s), G = energyGradientForces(*m, s, 1e-7);
    const double scale = std::max(1.0, Q.normInf());
    for (int k = 0; k < Q.size(); ++k) CHECK(Q[k] == Approx(G[k]).margin(1e-5 * scale));

    // Action and reaction: the forces on ground, a and b sum to zero, moments included.
    const auto& F = m->system().getRigidBodyForces(s, SimTK::Stage::Dynamics);
    SimTK::SpatialVec total(Vec3(0), Vec3(0));
    for (int b = 0; b < F.size(); ++b) {
      const Vec3 origin = m->matter().getMobilizedBody(SimTK::MobilizedBodyIndex(b)).getBodyOriginLocation(s);
      total[0] += F[b][0] + SimTK::cross(origin, F[b][1]);
      total[1] += F[b][1];
    }
    CHECK(total.norm() < 1e-10 * scale);
    // At the wrap, the surface's body a takes T (u_out - u_in), u_in along P -> T1, u_out along T2 -> S.
    if (!c.surface.empty()) {
      const auto& pts = theLigament(*m).path.get()->pathAt(s).points;
      const Vec3 uIn = (pts[1].p_G - pts[0].p_G).normalize(), uOut = (pts[3].p_G - pts[2].p_G).normalize();
      const Vec3 expected = theLigament(*m).tension(s) * (uOut - uIn);
      const Vec3 onA = F[mobod(*m, "a").getMobilizedBodyIndex()][1];
      for (int k = 0; k < 3; ++k) CHECK(onA[k] == Approx(expected[k]).margin(1e-10 * scale));
    }
  }
}

TEST_CASE("PendulumHeldByAnUndampedBundleOverAWrapSurfaceConservesEnergy") {
  // A 1 kg bob on a 0.4 m rod swings from 0.6 rad; a bundle from ground over a surface fixed on
  // ground to the bob goes slack and taut (and on and off the surface) as it swings. Kinetic +
  // gravity + bundle energy stays constant to 1e-7 relative over 1.5 s (RKM, accuracy 1e-10).
  const std::string surfaces[] = {
      "<WrapCylinder name=\"W\"><translation>0.12 -0.33 0</translation><radius>0.03</radius><length>0.2</length></WrapCylinder>",
      "<WrapEllipsoid name=\"W\"><translation>0.12 -0.33 0.005</translation><xyz_body_rotation>0.2 0.1 0.3</xyz_body_rotation>"
      "<dimensions>0.035 0.025 0.03</dimensions></WrapEllipsoid>"};
  for (const std::string& surface : surfaces) {
    INFO(surface);
    auto m = test::ligamentModelFromXml(pendulum(surface, "0"));
    m->build();
    simulation::IntegratorSettings settings;
    settings.accuracy = 1e-10;
    auto integ = simulation::makeIntegrator(simulation::IntegratorKind::RungeKuttaMerson, m->system(), settings);
    integ->initialize(m->initialState());
    const double e0 = m->system().calcEnergy(integ->getState());
    const LigamentBundle& l = theLigament(*m);
    double maxStrain = -1, minStrain = 1, maxDrift = 0;
    int wrappedSamples = 0;
    for (int i = 1; i <= 150; ++i) {
      integ->stepTo(0.01 * i);
      const SimTK::State& s = integ->getState();
      m->system().realize(s, SimTK::Stage::Dynamics);
      maxStrain = std::max(maxStrain, l.strain(s));
      minStrain = std::min(minStrain, l.strain(s));
      wrappedSamples += l.path.get()->pathAt(s).points.size() == 4 ? 1 : 0;
      maxDrift = std::max(maxDrift, std::abs(m->system().calcEnergy(s) - e0));
    }
    CHECK(maxStrain > 0.06);  // into the linear region
    CHECK(minStrain < 0);     // and slack
    CHECK(wrappedSamples > 10);
    CHECK(wrappedSamples < 150);
    WARN("max strain " << maxStrain << " wrapped " << wrappedSamples << " drift " << maxDrift << " e0 " << e0);
    CHECK(maxDrift < 1e-7 * std::abs(e0) + 1e-9);
  }
}

TEST_CASE("DampingOfABundleOnlyRemovesEnergy") {
  // The pendulum of the test above, over the cylinder, with damping c = 20 N s: the total energy
  // never increases (beyond the integrator's error) and has dropped after 1.5 s.
  auto m = test::ligamentModelFromXml(pendulum(kPendulumCylinder, "20"));
  m->build();
  simulation::IntegratorSettings settings;
  settings.accuracy = 1e-10;
  auto integ = simulation::makeIntegrator(simulation::IntegratorKind::RungeKuttaMerson, m->system(), settings);
  integ->initialize(m->initialState());
  const double e0 = m->system().calcEnergy(integ->getState());
  double previous = e0;
  for (int i = 1; i <= 150; ++i) {
    integ->stepTo(0.01 * i);
    const double e = m->system().calcEnergy(integ->getState());
    CHECK(e <= previous + 1e-9);
    previous = e;
  }
  CHECK(previous < e0 - 0.01);
}

TEST_CASE("ConditionalPathPointIsInThePathOnlyWithinItsRange") {
  const Vec3 via(0.05, 0.05, 0);
  auto xml = [&](double rz) {
    const double qq[6] = {0, 0, rz, 0, -0.1, 0};
    return model(body("a"), freeJoint("ja", "/ground", "/bodyset/a", qq),
                 ligament(point("p1", "/ground", Vec3(0)) +
                              "<ConditionalPathPoint name=\"c\"><socket_parent_frame>/ground</socket_parent_frame><location>0.05 0.05 0</location>"
                              "<socket_coordinate>/jointset/ja/ja_rz</socket_coordinate><range>0 0.5</range></ConditionalPathPoint>" +
                              point("p2", "/bodyset/a", Vec3(0)),
                          "", std::string(kLinear) + "<slack_length>0.1</slack_length>"));
  };
  for (double rz : {0.2, 0.7}) {
    auto m = test::ligamentModelFromXml(xml(rz));
    m->build();
    const SimTK::State s = m->initialState();
    const Vec3 end(0, -0.1, 0);  // a's origin
    const double expected = rz <= 0.5 ? via.norm() + (end - via).norm() : end.norm();
    CHECK(theLigament(*m).length(s) == Approx(expected).epsilon(1e-12));
  }
}

TEST_CASE("MovingPathPointFollowsItsFunctionsOfCoordinates") {
  // x = 0.02 ty + 0.03 (LinearFunction of a's y translation), y absent (0), z = 0.01 (a Constant).
  const double qa[6] = {0, 0, 0, 0.2, -0.1, 0};
  auto m = test::ligamentModelFromXml(model(
      body("a"), freeJoint("ja", "/ground", "/bodyset/a", qa),
      ligament(point("p1", "/ground", Vec3(0)) +
                   "<MovingPathPoint name=\"mp\"><socket_parent_frame>/ground</socket_parent_frame>"
                   "<socket_x_coordinate>/jointset/ja/ja_ty</socket_x_coordinate><socket_z_coordinate>/jointset/ja/ja_ty</socket_z_coordinate>"
                   "<x_location><LinearFunction><coefficients>0.02 0.03</coefficients></LinearFunction></x_location>"
                   "<z_location><Constant><value>0.01</value></Constant></z_location></MovingPathPoint>" +
                   point("p2", "/bodyset/a", Vec3(0)),
               "", std::string(kLinear) + "<slack_length>0.1</slack_length>")));
  m->build();
  SimTK::State s = m->initialState();
  m->setCoordinateSpeed(s, *m->findCoordinate("ja_ty"), 0.5);
  m->system().realize(s, SimTK::Stage::Velocity);
  const Vec3 mp(0.02 * -0.1 + 0.03, 0, 0.01), end(0.2, -0.1, 0);
  const LigamentBundle& lig = theLigament(*m);
  CHECK(lig.length(s) == Approx(mp.norm() + (end - mp).norm()).epsilon(1e-12));
  // Lengthening speed: the moving point moves at (0.02 * 0.5, 0, 0), a's origin at (0, 0.5, 0).
  const Vec3 vmp(0.01, 0, 0), vend(0, 0.5, 0);
  const double speed = SimTK::dot(mp.normalize(), vmp) + SimTK::dot((end - mp).normalize(), vend - vmp);
  CHECK(lig.lengtheningSpeed(s) == Approx(speed).epsilon(1e-12));
}

TEST_CASE("PathWrapActsOnlyWithinItsRangeAndOnlyOverActiveSurfaces") {
  // Three points; the cylinder on ground lies across the second segment only.
  const std::string cylinder = "<WrapCylinder name=\"W\"><translation>0.1 0.0 0</translation><radius>0.02</radius></WrapCylinder>";
  const std::string inactive = "<WrapCylinder name=\"W\"><active>false</active><translation>0.1 0.0 0</translation><radius>0.02</radius></WrapCylinder>";
  const double qa[6] = {0, 0, 0, 0.2, 0.005, 0};
  const Vec3 p1(0, 0.1, 0), p2(0, 0.005, 0);
  auto lengthWith = [&](const std::string& surface, const std::string& range) {
    auto m = test::ligamentModelFromXml(model(
        body("a"), freeJoint("ja", "/ground", "/bodyset/a", qa),
        ligament(point("p1", "/ground", p1) + point("p2", "/ground", p2) + point("p3", "/bodyset/a", Vec3(0)),
                 "<PathWrap><wrap_object>W</wrap_object>" + range + "</PathWrap>", std::string(kLinear) + "<slack_length>0.1</slack_length>"),
        surface));
    m->build();
    return theLigament(*m).length(m->initialState());
  };
  const double straight = (p2 - p1).norm() + (Vec3(0.2, 0.005, 0) - p2).norm();
  CHECK(lengthWith(cylinder, "") > straight + 1e-4);                                       // wraps on segment 2-3
  CHECK(lengthWith(cylinder, "<range>2 3</range>") == Approx(lengthWith(cylinder, "")).epsilon(1e-14));
  CHECK(lengthWith(cylinder, "<range>1 2</range>") == Approx(straight).epsilon(1e-14));    // not allowed there
  CHECK(lengthWith(inactive, "") == Approx(straight).epsilon(1e-14));                      // active = false
}

TEST_CASE("ForwardToolRecordsTheBundlesLengthStrainStrainRateAndForce") {
  // The undamped pendulum over the cylinder, run by the forward tool (CVODE): forces.sto has the
  // four outputs, and the force column is the law applied to the strain column.
  const std::string dir = test::tempDirectory("ligament-forward");
  test::writeFile(dir + "/pendulum.osim", pendulum(kPendulumCylinder, "0"));
  test::writeFile(dir + "/setup.xml",
                  "<OpenSimDocument Version=\"40000\"><ForwardTool name=\"lig\"><model_file>pendulum.osim</model_file>"
                  "<results_directory>results</results_directory><initial_time>0</initial_time><final_time>1</final_time>"
                  "<integrator>CVODE</integrator><integrator_error_tolerance>1e-8</integrator_error_tolerance>"
                  "<reporting_interval>0.01</reporting_interval></ForwardTool></OpenSimDocument>");
  test::ligamentRegistry();
  ForwardRunOptions options;
  options.quiet = true;
  const ForwardRunResult r = runForwardTool(dir + "/setup.xml", test::registry(), test::pluginLoader(), options);
  const io::StorageTable forces = io::readStorage(r.forcesFile);
  const int length = forces.columnIndex("lig.length"), strain = forces.columnIndex("lig.strain");
  const int rate = forces.columnIndex("lig.strain_rate"), force = forces.columnIndex("lig.force");
  REQUIRE(length > 0);
  REQUIRE(strain > 0);
  REQUIRE(rate > 0);
  REQUIRE(force > 0);
  const kneesim::ligaments::BlankevoortLaw law{50, 0.06, 0};
  double maxForce = 0;
  for (const auto& row : forces.rows) {
    CHECK(row[strain] == Approx(row[length] / 0.26 - 1).margin(1e-12));
    CHECK(row[force] == Approx(law.springForce(row[strain])).margin(1e-9));
    maxForce = std::max(maxForce, row[force]);
  }
  CHECK(maxForce > 5);
}

namespace {

// b moved down by `drop` and moving at `speed` (the bundle stretched at the default pose).
SimTK::State bundleState(const Model& m, double drop, double speed) {
  SimTK::State s = m.initialState();
  const Coordinate& ty = *m.findCoordinate("jb_ty");
  m.setCoordinateValue(s, ty, m.coordinateValue(s, ty) - drop);
  m.setCoordinateSpeed(s, ty, speed);
  return s;
}

// The two-body model with a bundle stretched 3 % at the default pose and damped, read and built.
std::unique_ptr<Model> builtStretchedBundle() {
  auto m = test::ligamentModelFromXml(twoBodies(
      "<linear_stiffness>2000</linear_stiffness><damping_coefficient>20</damping_coefficient><reference_strain>0.03</reference_strain>"));
  m->build();
  return m;
}

}  // namespace

TEST_CASE("TwoStatesOfOneLigamentModelEachSeeTheirOwnPathAndTension") {
  auto alone1 = builtStretchedBundle(), alone2 = builtStretchedBundle();  // each state alone, in a model of its own
  const std::vector<double> ref1 = test::stateSnapshot(*alone1, bundleState(*alone1, 0.0, -0.2));
  const std::vector<double> ref2 = test::stateSnapshot(*alone2, bundleState(*alone2, 0.004, -0.5));
  REQUIRE(ref1[0] != ref2[0]);  // different lengths
  REQUIRE(ref1[3] > 0);         // stretched: it pulls
  auto m = builtStretchedBundle();
  SimTK::State s1 = bundleState(*m, 0.0, -0.2), s2 = bundleState(*m, 0.004, -0.5);
  const auto got = test::interleavedSnapshots(*m, s1, s2);
  CHECK(got[0] == ref1);
  CHECK(got[1] == ref2);
  CHECK(got[2] == ref1);
}

TEST_CASE("ALigamentModelReadAndBuiltTwiceGivesBitwiseTheSameForcesAndSlackLength") {
  auto first = builtStretchedBundle(), second = builtStretchedBundle();
  CHECK(theLigament(*first).restingLength() == theLigament(*second).restingLength());
  const std::vector<double> a = test::stateSnapshot(*first, bundleState(*first, 0.002, -0.3));
  CHECK(test::stateSnapshot(*second, bundleState(*second, 0.002, -0.3)) == a);
}

TEST_CASE("CoincidentPathPointsOnOneFrameAreReportedAtTheSecondPointsLine") {
  XmlComponentReader reader(test::ligamentRegistry());
  const std::string points = point("p1", "/ground", Vec3(0.01, 0, 0)) + "\n" + point("p1_copy", "/ground", Vec3(0.01, 0, 0)) + "\n" +
                             point("p2", "/bodyset/a", Vec3(0.1, 0, 0));
  const std::string xml = model(body("a"), freeJoint("ja", "/ground", "/bodyset/a", kQa),
                                ligament(points, "", std::string(kLinear) + "<slack_length>0.1</slack_length>"));
  const ReadResult r = reader.readString(xml, "twice.osim", "Model");
  CHECK_FALSE(r.diagnostics.hasErrors());  // a warning: the path still works, the segment adds nothing
  const std::string text = r.diagnostics.format(Severity::Warning);
  INFO(text);
  using Catch::Contains;
  CHECK_THAT(text, Contains("twice.osim:2") && Contains("'p1_copy'") && Contains("same place of the same frame as 'p1'") &&
                       Contains("zero length") && Contains("delete one of the two points"));
  // The same place on two frames is not reported: the frames may move apart.
  const std::string apart = point("p1", "/ground", Vec3(0.01, 0, 0)) + point("p1b", "/bodyset/a", Vec3(0.01, 0, 0));
  const ReadResult r2 = reader.readString(model(body("a"), freeJoint("ja", "/ground", "/bodyset/a", kQa),
                                                ligament(apart, "", std::string(kLinear) + "<slack_length>0.1</slack_length>")),
                                          "apart.osim", "Model");
  CHECK(r2.diagnostics.count(Severity::Warning) == 0);
}

TEST_CASE("AZeroLengthPathSegmentAddsNoLengthAndNoForceAndNeverANaN") {
  // p1 on ground and p2 on a meet at the default pose (a's origin is at 0 -0.1 0); p3 is 0.1 m along a's x. Once
  // straight, once with a cylinder on ground just beside the meeting point (a PathWrap over every segment).
  const double q[6] = {0, 0, 0, 0, -0.1, 0};
  const Vec3 meet(0.02, -0.1, 0);
  for (const std::string& wrap : {std::string(), std::string("<PathWrap><wrap_object>W</wrap_object></PathWrap>")}) {
    auto m = test::ligamentModelFromXml(model(
        body("a"), freeJoint("ja", "/ground", "/bodyset/a", q),
        ligament(point("p1", "/ground", meet) + point("p2", "/bodyset/a", meet - Vec3(0, -0.1, 0)) + point("p3", "/bodyset/a", Vec3(0.1, 0, 0)),
                 wrap, std::string(kLinear) + "<slack_length>0.05</slack_length>"),
        "<WrapCylinder name=\"W\"><translation>0.02 -0.094 0</translation><radius>0.004</radius></WrapCylinder>"));
    m->build();
    const SimTK::State s = m->initialState();
    INFO("wrap: " << (wrap.empty() ? "none" : "cylinder"));
    const LigamentBundle& lig = theLigament(*m);
    const double L = lig.length(s);
    REQUIRE(std::isfinite(L));
    if (wrap.empty()) CHECK(L == Approx(0.08).epsilon(1e-12));  // only the p2-p3 segment: 0.1 - 0.02
    CHECK(L >= 0.08 - 1e-12);
    const SimTK::Vector Q = generalizedForces(*m, s);
    for (int k = 0; k < Q.size(); ++k) CHECK(std::isfinite(Q[k]));
    m->system().realize(s, SimTK::Stage::Acceleration);
    for (int k = 0; k < s.getNU(); ++k) CHECK(std::isfinite(s.getUDot()[k]));
  }
}
