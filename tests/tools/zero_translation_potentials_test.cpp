// The 6-dof knee's actuator potentials (thesis Eq. 8-11): the acceleration sensitivity S_x against its
// analytic value, and the zero-translation potentials against those of the same leg with a pin knee.
#include "KneeGenerator.h"
#include "TestSupport.h"
#include "model/ModelBuildContext.h"
#include "io/StorageReader.h"
#include "io/StorageTable.h"
#include "tools/Tool.h"
#include "tools/CoordinateTrajectory.h"
#include "tools/KneeCMCController.h"
#include "tools/ZeroTranslationPotentials.h"

#include <Simbody.h>
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>

using namespace kneesim;

namespace {

// A two-segment leg hanging from a hip pin: thigh (8 kg) and shank (4 kg), knee 0.4 m below the hip. The
// knee is either a pin (flex) or a CustomJoint with flex about Z and free translations tx (X) and ty (Y),
// each held by a linear spring of `stiffness` N/m about zero.
// `actuators`: more ForceSet entries.
std::string legXml(bool sixDofKnee, double stiffness, double gravity, const std::string& actuators = "", double viscosity = 0) {
  const std::string frames = R"(<frames><PhysicalOffsetFrame name="knee_on_thigh"><socket_parent>/bodyset/thigh</socket_parent>
<translation>0 -0.4 0</translation></PhysicalOffsetFrame></frames>)";
  std::string knee;
  if (sixDofKnee) {
    auto axis = [](const std::string& tag, const std::string& coord, const std::string& dir) {
      return "<TransformAxis name=\"" + tag + "\"><coordinates>" + coord + "</coordinates><axis>" + dir + "</axis>" +
             (coord.empty() ? "<Constant><value>0</value></Constant>" : "<LinearFunction><coefficients>1 0</coefficients></LinearFunction>") +
             "</TransformAxis>";
    };
    knee = R"(<CustomJoint name="knee"><socket_parent_frame>knee_on_thigh</socket_parent_frame><socket_child_frame>/bodyset/shank</socket_child_frame>
<coordinates><Coordinate name="flex"><default_value>0.4</default_value></Coordinate><Coordinate name="tx"/><Coordinate name="ty"/></coordinates><SpatialTransform>)" +
           axis("rotation1", "flex", "0 0 1") + axis("rotation2", "", "1 0 0") + axis("rotation3", "", "0 1 0") +
           axis("translation1", "tx", "1 0 0") + axis("translation2", "ty", "0 1 0") + axis("translation3", "", "0 0 1") +
           "</SpatialTransform>" + frames + "</CustomJoint>";
  } else {
    knee = R"(<PinJoint name="knee"><socket_parent_frame>knee_on_thigh</socket_parent_frame><socket_child_frame>/bodyset/shank</socket_child_frame>
<coordinates><Coordinate name="flex"><default_value>0.4</default_value></Coordinate></coordinates>)" + frames + "</PinJoint>";
  }
  std::string springs;
  if (sixDofKnee)
    for (const char* c : {"tx", "ty"})
      springs += std::string("<SpringGeneralizedForce name=\"spring_") + c + "\"><coordinate>" + c + "</coordinate><stiffness>" +
                 std::to_string(stiffness) + "</stiffness><viscosity>" + std::to_string(viscosity) + "</viscosity></SpringGeneralizedForce>";
  return R"(<OpenSimDocument Version="40000"><Model name="leg"><gravity>0 )" + std::to_string(-gravity) + R"( 0</gravity><Ground name="ground"/>
<BodySet name="bodyset"><objects>
<Body name="thigh"><mass>8</mass><mass_center>0 -0.2 0</mass_center><inertia>0.1 0.02 0.1 0 0 0</inertia></Body>
<Body name="shank"><mass>4</mass><mass_center>0.01 -0.2 0</mass_center><inertia>0.05 0.01 0.05 0 0 0</inertia></Body>
</objects></BodySet>
<JointSet name="jointset"><objects>
<PinJoint name="hip"><socket_parent_frame>/ground</socket_parent_frame><socket_child_frame>/bodyset/thigh</socket_child_frame>
<coordinates><Coordinate name="hip_flex"><default_value>-0.3</default_value></Coordinate></coordinates></PinJoint>
)" + knee + R"(
</objects></JointSet>
<ForceSet name="forceset"><objects>)" + springs + actuators + R"(</objects></ForceSet>
</Model></OpenSimDocument>)";
}

struct Leg {
  std::unique_ptr<Model> model;
  SimTK::State state;
};

Leg buildLeg(bool sixDofKnee, double stiffness, double gravity, const std::string& actuators = "", double viscosity = 0) {
  Leg leg{test::modelFromXml(legXml(sixDofKnee, stiffness, gravity, actuators, viscosity), "leg.osim"), {}};
  leg.model->build();
  leg.state = leg.model->initialState();
  leg.model->system().realize(leg.state, SimTK::Stage::Acceleration);
  return leg;
}

SimTK::UIndex uOf(const Model& model, const SimTK::State& s, const std::string& coordinate) {
  const CoordinateAddress a = model.buildContext().address(*model.findCoordinate(coordinate));
  return SimTK::UIndex(model.matter().getMobilizedBody(a.mobod).getFirstUIndex(s) + a.u);
}

// The generalized forces of "actuators" that a leg model can have: a unit hip torque, a unit knee-flexion
// torque, and a unit force on the shank 0.1 m below the knee along (1, 0.3, 0) in ground, as a muscle
// crossing the knee would pull.
std::vector<SimTK::Vector> unitActuatorForces(const Model& model, const SimTK::State& s) {
  std::vector<SimTK::Vector> out;
  for (const char* c : {"hip_flex", "flex"}) {
    SimTK::Vector tau(s.getNU(), 0.0);
    tau[uOf(model, s, c)] = 1;
    out.push_back(tau);
  }
  const SimTK::MobilizedBody& shank = model.buildContext().mobilizedBody(*model.bodies()[1]);
  SimTK::Vector_<SimTK::SpatialVec> bodyForces(model.matter().getNumBodies(), SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
  const SimTK::Vec3 direction_G = SimTK::UnitVec3(1, 0.3, 0);
  model.matter().addInStationForce(s, shank.getMobilizedBodyIndex(), SimTK::Vec3(0, -0.1, 0), direction_G, bodyForces);
  SimTK::Vector tau;
  model.matter().multiplyBySystemJacobianTranspose(s, bodyForces, tau);
  out.push_back(tau);
  return out;
}

SimTK::Vector accelerationsOf(const Model& model, const SimTK::State& s, const SimTK::Vector& tau) {
  SimTK::Vector udot;
  model.matter().multiplyByMInv(s, tau, udot);
  return udot;
}

}  // namespace

TEST_CASE("TheAccelerationSensitivityOfSpringHeldTranslationsIsMinusMInverseTimesTheStiffness") {
  // No gravity, at rest, springs at zero: the only force that changes with tx, ty is -K q_x, so
  // d(u')/d(q_x) = -M^-1 K e_x exactly (the mass matrix's change multiplies a zero force).
  const double k = 2.0e4;  // N/m
  Leg leg = buildLeg(true, k, 0.0);
  const auto x = cmc::secondaryCoordinates(*leg.model, leg.state, {"tx", "ty"});
  const SimTK::Matrix S = cmc::accelerationSensitivity(*leg.model, leg.state, x);
  for (std::size_t j = 0; j < x.size(); ++j) {
    SimTK::Vector tau(leg.state.getNU(), 0.0);
    tau[x.u[j]] = -k;
    const SimTK::Vector expected = accelerationsOf(*leg.model, leg.state, tau);
    for (int r = 0; r < S.nrow(); ++r) {
      INFO("column " << x.names[j] << ", row " << r);
      // Linear springs: central differences are exact up to rounding (~1e-16 k / h = 1e-6 relative).
      CHECK(S(r, static_cast<int>(j)) == Approx(expected[r]).epsilon(1e-6).margin(1e-6));
    }
  }
}

TEST_CASE("OnTheGeneratedKneeTheAccelerationSensitivityAgreesWithAFiveTimesSmallerDifferenceStep") {
  // The generated knee at its reference pose (tibiofemoral and patellofemoral cartilage touching, ligaments at their
  // Table 3 reference strains): S_x's q_x block (the knee's translations and the patella's two coordinates) by
  // central differences of 1 um / 1e-5 rad against the same with steps 5 times smaller. Within one contact
  // configuration (a ray's depth is linear in the pose within its triangle) the two agree to the curvature terms
  // (h^2) and the rounding (1e-16 of ~1e6 m/s^2 per m terms over h); measured worst 2.7e-4 of the block's largest entry.
  for (const char* p : {"libkneesim_contact.so", "libkneesim_ligaments.so"}) test::pluginLoader().load(std::string(KNEESIM_PLUGIN_DIR) + "/" + p);
  const std::string dir = test::tempDirectory("sx_generated_knee");
  knee::KneeGeneratorOptions options;
  options.elementSize = 0.004;  // coarse: seconds to build; the derivative's agreement does not depend on it
  const auto written = knee::generateKnee(dir, options);
  auto model = test::modelFromXml(test::readFileText(written.modelFile), written.modelFile);
  model->build();
  SimTK::State s = model->initialState();
  model->system().realize(s, SimTK::Stage::Acceleration);
  auto x = cmc::secondaryCoordinates(*model, s, {"knee_tx_r", "knee_ty_r", "knee_tz_r", "pf_flex_r", "pf_lift_r"});
  const SimTK::Matrix S = cmc::accelerationSensitivity(*model, s, x);
  for (double& h : x.steps) h /= 5;
  const SimTK::Matrix reference = cmc::accelerationSensitivity(*model, s, x);
  double largest = 0, worst = 0;
  for (int r = 0; r < static_cast<int>(x.size()); ++r)
    for (int c = 0; c < static_cast<int>(x.size()); ++c) largest = std::max(largest, std::abs(reference(x.u[r], c)));
  for (int r = 0; r < S.nrow(); ++r)
    for (int c = 0; c < S.ncol(); ++c) worst = std::max(worst, std::abs(S(r, c) - reference(r, c)));
  INFO("largest q_x-block entry " << largest << ", worst difference " << worst);
  CHECK(largest > 1e5);  // contact and ligaments hold the translations: ~1e6-1e7 (m/s^2)/m
  CHECK(worst < 1e-3 * largest);
}

TEST_CASE("ZeroTranslationPotentialsEqualThePinKneePotentialsWhenOnlySpringsHoldTheTranslations") {
  // Without gravity the springs are the only q_x-dependent force: the shift dq_x then applies a generalized force
  // on tx, ty alone, which is what a pin joint's constraint force is. The potentials must be equal for any stiffness.
  for (const double k : {1.0e3, 1.0e6}) {
    Leg free = buildLeg(true, k, 0.0), pin = buildLeg(false, 0.0, 0.0);
    const auto x = cmc::secondaryCoordinates(*free.model, free.state, {"tx", "ty"});
    const cmc::ZeroTranslationProjection projection(cmc::accelerationSensitivity(*free.model, free.state, x), x, 0.0);
    const auto freeForces = unitActuatorForces(*free.model, free.state), pinForces = unitActuatorForces(*pin.model, pin.state);
    for (std::size_t i = 0; i < freeForces.size(); ++i) {
      const SimTK::Vector projected = projection.project(accelerationsOf(*free.model, free.state, freeForces[i]));
      const SimTK::Vector constrained = accelerationsOf(*pin.model, pin.state, pinForces[i]);
      INFO("stiffness " << k << ", actuator " << i);
      for (const char* c : {"hip_flex", "flex"})
        CHECK(projected[uOf(*free.model, free.state, c)] == Approx(constrained[uOf(*pin.model, pin.state, c)]).epsilon(1e-6));
      for (const SimTK::UIndex u : x.u) CHECK(std::abs(projected[u]) < 1e-9);
    }
  }
}

TEST_CASE("ZeroTranslationPotentialsApproachThePinKneePotentialsAsTheKneeStiffensUnderGravity") {
  // With gravity, the shank's weight also responds to tx, ty (the lever of its centre of mass), an error of order
  // m g / k relative to the springs: it must shrink in proportion as the knee stiffens (1e4 -> 1e6 N/m).
  auto worstDifference = [](double k) {
    Leg free = buildLeg(true, k, 9.80665), pin = buildLeg(false, 0.0, 9.80665);
    const auto x = cmc::secondaryCoordinates(*free.model, free.state, {"tx", "ty"});
    const cmc::ZeroTranslationProjection projection(cmc::accelerationSensitivity(*free.model, free.state, x), x, 0.0);
    const auto freeForces = unitActuatorForces(*free.model, free.state), pinForces = unitActuatorForces(*pin.model, pin.state);
    double worst = 0;
    for (std::size_t i = 0; i < freeForces.size(); ++i) {
      const SimTK::Vector projected = projection.project(accelerationsOf(*free.model, free.state, freeForces[i]));
      const SimTK::Vector constrained = accelerationsOf(*pin.model, pin.state, pinForces[i]);
      for (const char* c : {"hip_flex", "flex"}) {
        const double a = projected[uOf(*free.model, free.state, c)], b = constrained[uOf(*pin.model, pin.state, c)];
        worst = std::max(worst, std::abs(a - b) / std::max(1.0, std::abs(b)));
      }
    }
    return worst;
  };
  const double soft = worstDifference(1e4), stiff = worstDifference(1e6);
  INFO("relative difference at 1e4 N/m " << soft << ", at 1e6 N/m " << stiff);
  CHECK(stiff < 1e-3);
  CHECK(stiff < soft / 30);  // ~1/k: a factor 100 expected, 30 allows the rounding floor
}

TEST_CASE("SecondaryCoordinatesThatNoForceHoldsAreAnErrorNamingThemAndTheTime") {
  Leg leg = buildLeg(true, 0.0, 0.0);  // no spring: u'_x does not change with q_x
  const auto x = cmc::secondaryCoordinates(*leg.model, leg.state, {"tx", "ty"});
  CHECK_THROWS_WITH(cmc::ZeroTranslationProjection(cmc::accelerationSensitivity(*leg.model, leg.state, x), x, 0.25),
                    Catch::Contains("t = 0.25 s") && Catch::Contains("tx, ty") && Catch::Contains("no stiffness"));
  CHECK_THROWS_WITH(cmc::secondaryCoordinates(*leg.model, leg.state, {"tz"}), Catch::Contains("no coordinate 'tz'"));
}

namespace {

// The leg's actuators for CMC: hip and knee torques, and a force on the shank 0.1 m below the knee along (1, 0.3, 0)
// in ground (a muscle crossing the knee pulls its translations too); controls within +-1000, 1 N or N m per unit.
const std::string kLegActuators = R"(<CoordinateActuator name="hip_torque"><coordinate>hip_flex</coordinate><min_control>-1000</min_control><max_control>1000</max_control></CoordinateActuator>
<CoordinateActuator name="knee_torque"><coordinate>flex</coordinate><min_control>-1000</min_control><max_control>1000</max_control></CoordinateActuator>
<PointActuator name="shank_pull"><body>shank</body><point>0 -0.1 0</point><direction>0.957826 0.287348 0</direction><force_is_global>true</force_is_global>
<min_control>-1000</min_control><max_control>1000</max_control></PointActuator>)";

// Desired kinematics from rest at t = 0: hip_flex = -0.3 + 0.5 t^2, flex = 0.4 + 1.0 t^2 (1 and 2 rad/s^2), the
// translations (when the knee has them) at 0.
io::StorageTable legKinematics(bool sixDofKnee) {
  io::StorageTable table;
  table.labels = {"time", "hip_flex", "flex"};
  if (sixDofKnee) table.labels.insert(table.labels.end(), {"tx", "ty"});
  for (int i = 0; i <= 20; ++i) {
    const double t = 0.01 * i;
    std::vector<double> row{t, -0.3 + 0.5 * t * t, 0.4 + 1.0 * t * t};
    if (sixDofKnee) row.insert(row.end(), {0.0, 0.0});
    table.rows.push_back(row);
  }
  return table;
}

// The controls of CMC's first window at t = 0 (the leg at rest on its desired kinematics), tracking hip_flex and flex.
std::vector<double> firstWindowControls(const Leg& leg, bool sixDofKnee, std::vector<std::string> zeroAcceleration,
                                        std::vector<std::string> free = {}, double ty0 = 0, bool settleFreeInPlan = false) {
  const Model& model = *leg.model;
  const CoordinateTrajectory desired(legKinematics(sixDofKnee), model, -1, [](const std::string&) {});
  std::vector<KneeCMCController::Task> tasks;
  const auto coords = model.coordinates();
  for (std::size_t i = 0; i < coords.size(); ++i)
    if (coords[i]->name() == "hip_flex" || coords[i]->name() == "flex") tasks.push_back({i, 100, 20, 1, coords[i]->name(), 1});
  KneeCMCController::Settings settings;
  settings.window = 0.01;
  settings.zeroAcceleration = std::move(zeroAcceleration);
  settings.free = std::move(free);
  settings.settleFreeInPlan = settleFreeInPlan;
  KneeCMCController controller(model, desired, tasks, settings);
  SimTK::State s = leg.state;
  for (std::size_t i = 0; i < coords.size(); ++i) {
    model.setCoordinateValue(s, *coords[i], desired.value(i, 0) + (coords[i]->name() == "ty" ? ty0 : 0.0));
    model.setCoordinateSpeed(s, *coords[i], desired.speed(i, 0));
  }
  model.system().realize(s, SimTK::Stage::Acceleration);
  const KneeCMCController::WindowReport report = controller.computeControls(s);
  INFO(report.status);
  REQUIRE(report.converged);
  CHECK(report.sensitivityRealizations == 4 * static_cast<int>(settings.zeroAcceleration.size()));
  return controller.controls();
}

}  // namespace

TEST_CASE("SixDofCMCOnAStiffKneeGivesTheControlsOfThePinKneeAndPlainCMCDoesNot") {
  // The controller-level version of the equality above: the leg's first CMC window with its free knee held by 1e6 N/m
  // springs, in the 6-dof mode (q_x = tx, ty), against the same leg with a pin knee in plain CMC. No gravity (the
  // springs are then the only q_x-dependent force, so the potentials are equal). The two windows' problems still
  // differ by the present accelerations at t+T, where the plan's speeds (0.01, 0.02 rad/s) make velocity terms that
  // the pin's reaction carries and the free knee's unstretched springs do not: ~m w^2 r / (I a) ~ 1e-4 of the torques.
  const double k = 1.0e6;  // N/m
  Leg free = buildLeg(true, k, 0.0, kLegActuators), pin = buildLeg(false, 0.0, 0.0, kLegActuators);
  const std::vector<double> sixDof = firstWindowControls(free, true, {"tx", "ty"});
  const std::vector<double> constrained = firstWindowControls(pin, false, {});
  const std::vector<double> plain = firstWindowControls(free, true, {});
  REQUIRE(sixDof.size() == 3);
  double largest = 0, worst = 0, plainWorst = 0;
  for (std::size_t i = 0; i < 3; ++i) largest = std::max(largest, std::abs(constrained[i]));
  for (std::size_t i = 0; i < 3; ++i) {
    worst = std::max(worst, std::abs(sixDof[i] - constrained[i]) / largest);
    plainWorst = std::max(plainWorst, std::abs(plain[i] - constrained[i]) / largest);
  }
  INFO("controls: 6-dof " << sixDof[0] << " " << sixDof[1] << " " << sixDof[2] << ", pin " << constrained[0] << " " << constrained[1] << " "
                          << constrained[2] << ", plain " << plain[0] << " " << plain[1] << " " << plain[2]);
  INFO("largest difference over the largest control: 6-dof " << worst << ", plain " << plainWorst);
  CHECK(largest > 0.01);  // the window asks for real torques
  CHECK(worst < 1e-3);
  // Plain CMC of the free knee: a unit force accelerates the translations instead of the tracked rotations.
  CHECK(plainWorst > 0.05);
}

TEST_CASE("AFreeCoordinateOutsideQxIsPlannedWhereItIsNotWhereItsAccelerationAtTheWindowStartWouldCarryIt") {
  // DM og1's dislocation in miniature (examples/dm_gait_cmc/README.md): ty free but not held (q_x = tx alone), on a
  // 1e6 N/m spring and released 0.5 mm off its rest, so it accelerates at k ty0 / m ~ 125 m/s^2; extrapolated over the
  // 0.01 s window the plan puts it 6 mm past its rest, and the window's present accelerations at t+T carry a 6000 N
  // spring instead of the 500 N at t (the true shank swings within +-0.5 mm at ~80 Hz). Planned unaccelerated
  // (Settings::free), the window is posed where the shank is. Measured against the pin knee's controls (no ty):
  // the torques' departure from them is the displaced spring's, 46 N m against 686 N m for the extrapolated plan.
  const double k = 1.0e6, ty0 = 5e-4;  // N/m, m
  Leg sixDof = buildLeg(true, k, 9.80665, kLegActuators), pin = buildLeg(false, 0.0, 9.80665, kLegActuators);
  const std::vector<double> planned = firstWindowControls(sixDof, true, {"tx"}, {"ty"}, ty0);
  const std::vector<double> extrapolated = firstWindowControls(sixDof, true, {"tx"}, {}, ty0);
  const std::vector<double> constrained = firstWindowControls(pin, false, {});
  double plannedOff = 0, extrapolatedOff = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    plannedOff = std::max(plannedOff, std::abs(planned[i] - constrained[i]));
    extrapolatedOff = std::max(extrapolatedOff, std::abs(extrapolated[i] - constrained[i]));
  }
  INFO("controls: planned unaccelerated " << planned[0] << " " << planned[1] << " " << planned[2] << ", extrapolated " << extrapolated[0] << " "
                                          << extrapolated[1] << " " << extrapolated[2] << ", pin knee " << constrained[0] << " " << constrained[1] << " "
                                          << constrained[2]);
  INFO("largest departure from the pin knee's: planned " << plannedOff << ", extrapolated " << extrapolatedOff);
  CHECK(extrapolatedOff > 5 * plannedOff);
  // Planned to its quasi-static equilibrium at t+T (Settings::settleFreeInPlan), the window is posed where the shank's
  // swing is centred, the spring carrying the shank's weight as the pin's reaction does: 0.18 N m off the pin knee's torques.
  const std::vector<double> settled = firstWindowControls(sixDof, true, {"tx"}, {"ty"}, ty0, true);
  double settledOff = 0;
  for (std::size_t i = 0; i < 3; ++i) settledOff = std::max(settledOff, std::abs(settled[i] - constrained[i]));
  INFO("settled in the plan: " << settled[0] << " " << settled[1] << " " << settled[2] << ", largest departure " << settledOff);
  CHECK(settledOff < 0.02 * plannedOff);  // measured 0.18 N m
}

TEST_CASE("AFreeKneeWhoseTranslationsMeetNoStiffnessFailsTheWindowNamingTheTimeAndTheCoordinates") {
  // No springs: S_x's q_x block is zero, so no virtual shift holds tx, ty; the window fails (the previous controls kept)
  // and says when and which coordinates, for CMCTool to stop or hold with that message.
  Leg leg = buildLeg(true, 0.0, 0.0, kLegActuators);
  const Model& model = *leg.model;
  const CoordinateTrajectory desired(legKinematics(true), model, -1, [](const std::string&) {});
  const auto coords = model.coordinates();
  std::vector<KneeCMCController::Task> tasks;
  for (std::size_t i = 0; i < coords.size(); ++i)
    if (coords[i]->name() == "flex") tasks.push_back({i, 100, 20, 1, "flex", 1});
  KneeCMCController::Settings settings;
  settings.zeroAcceleration = {"tx", "ty"};
  KneeCMCController controller(model, desired, tasks, settings);
  SimTK::State s = leg.state;
  s.setTime(0.03);
  model.system().realize(s, SimTK::Stage::Acceleration);
  const KneeCMCController::WindowReport report = controller.computeControls(s);
  CHECK_FALSE(report.converged);
  CHECK_THAT(report.diagnosis, Catch::Contains("t = 0.03 s") && Catch::Contains("tx, ty") && Catch::Contains("no stiffness"));
}

namespace {

struct LegRun {
  std::vector<double> hipError, flexError, tx, ty;  // per row of the results [rad, m]
  std::string log;
};

// CMC of the leg over 0.2 s under gravity, hip_flex prescribed, flex tracked (kp 100, kv 20) by the knee torque and
// the shank pull, from desired kinematics hip_flex = -0.3 + 0.4 sin(2 pi t'), flex = 0.4 + 0.5 sin(2 pi t'), t' = t - 1 s
// (a trial's time: the prescribed functions are asked outside the file at the default state's t = 0). The
// 6-dof leg's knee translations are on damped springs (1e5 N/m, 100 N s/m: the 4 kg shank sags 0.4 mm, damping
// ratio 0.08), free and held at zero acceleration in the potentials.
LegRun runLegCMC(bool sixDofKnee) {
  const std::string dir = test::tempDirectory(sixDofKnee ? "cmc_six_dof_leg" : "cmc_pin_leg");
  test::writeFile(dir + "/leg.osim", legXml(sixDofKnee, 1e5, 9.80665, kLegActuators, 100));
  const double t0 = 1.0;  // s
  auto hipOf = [&](double t) { return -0.3 + 0.4 * std::sin(2 * SimTK::Pi * (t - t0)); };
  auto flexOf = [&](double t) { return 0.4 + 0.5 * std::sin(2 * SimTK::Pi * (t - t0)); };
  std::string rows;
  int n = 0;
  for (double t = t0; t <= t0 + 0.3 + 1e-9; t += 0.005, ++n) {
    std::ostringstream row;
    row.precision(12);
    row << t << "\t" << hipOf(t) << "\t" << flexOf(t) << (sixDofKnee ? "\t0\t0\n" : "\n");
    rows += row.str();
  }
  test::writeFile(dir + "/q.sto", "q\nversion=1\nnRows=" + std::to_string(n) + "\nnColumns=" + (sixDofKnee ? "5" : "3") +
                                      "\ninDegrees=no\nendheader\ntime\thip_flex\tflex" + (sixDofKnee ? "\ttx\tty\n" : "\n") + rows);
  test::writeFile(dir + "/tasks.xml", "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"30000\"><CMC_TaskSet name=\"t\"><objects>"
                                      "<CMC_Joint name=\"flex\"><active>true false false</active><kp>100 1 1</kp><kv>20 1 1</kv></CMC_Joint>"
                                      "</objects></CMC_TaskSet></OpenSimDocument>\n");
  test::writeFile(dir + "/setup.xml", std::string("<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"30000\"><CMCTool name=\"run\"><model_file>leg.osim</model_file>"
                                      "<results_directory>out</results_directory><initial_time>1</initial_time><final_time>1.2</final_time>"
                                      "<desired_kinematics_file>q.sto</desired_kinematics_file><task_set_file>tasks.xml</task_set_file>"
                                      "<prescribed_coordinates>hip_*</prescribed_coordinates>") +
                                      (sixDofKnee ? "<free_coordinates>t?</free_coordinates><zero_acceleration_coordinates>tx ty</zero_acceleration_coordinates>" : "") +
                                      "</CMCTool></OpenSimDocument>\n");
  ToolOptions options;
  options.quiet = true;
  options.log = [](const std::string&) {};
  runToolSetup(dir + "/setup.xml", test::registry(), test::pluginLoader(), options);
  const io::StorageTable q = io::readStorage(dir + "/out/run_Kinematics_q.sto");  // rotations in degrees
  LegRun run;
  run.log = test::readFileText(dir + "/out/run_log.txt");
  const std::vector<double> t = q.time(), hip = q.column("hip_flex"), flex = q.column("flex");
  for (std::size_t i = 0; i < t.size(); ++i) {
    run.hipError.push_back(std::abs(hip[i] * SimTK::Pi / 180 - hipOf(t[i])));
    run.flexError.push_back(std::abs(flex[i] * SimTK::Pi / 180 - flexOf(t[i])));
  }
  if (sixDofKnee) run.tx = q.column("tx"), run.ty = q.column("ty");
  return run;
}

double largestOf(const std::vector<double>& v) {
  double out = 0;
  for (double x : v) out = std::max(out, std::abs(x));
  return out;
}

}  // namespace

TEST_CASE("SixDofCMCTracksTheKneeAsThePinKneeDoesFollowsThePrescribedHipExactlyAndLeavesTheTranslationsFreeAndBounded") {
  const LegRun free = runLegCMC(true), pin = runLegCMC(false);
  CHECK_THAT(free.log, Catch::Contains("prescribed (follow the desired kinematics exactly): hip_flex"));
  CHECK_THAT(free.log, Catch::Contains("6-dof mode: q_x held at zero acceleration in the potentials (thesis Eq. 8-11): tx ty"));
  CHECK_THAT(free.log, Catch::Contains("windows: 20, failed: 0"));
  REQUIRE(free.flexError.size() == 21);
  INFO("largest errors: hip " << largestOf(free.hipError) << " rad (pin knee " << largestOf(pin.hipError) << "), flex " << largestOf(free.flexError)
                              << " rad (pin knee " << largestOf(pin.flexError) << "); largest |tx| " << largestOf(free.tx) << " m, |ty| "
                              << largestOf(free.ty) << " m");
  // Prescribed: the constraint, projected to the integrator's tolerance (1e-5), and the file's 8 digits (measured 7e-10).
  CHECK(largestOf(free.hipError) < 1e-6);
  // Tracked: as well as CMC tracks the same leg with a pin knee (0.0040 rad at 0.2 s, where the desired acceleration
  // is largest: CMC's lag over 0.01 s windows at kp 100), within 1e-3 rad (measured 0.0046: the free knee's
  // translations oscillate about the plan, which holds them).
  CHECK(largestOf(free.flexError) < largestOf(pin.flexError) + 1e-3);
  CHECK(largestOf(pin.flexError) < 5e-3);
  // Free: the translations moved with the loads (the sag under the shank's weight is 0.4 mm), and stayed bounded.
  CHECK(largestOf(free.ty) > 1e-4);
  CHECK(largestOf(free.tx) < 2e-3);
  CHECK(largestOf(free.ty) < 2e-3);
}


