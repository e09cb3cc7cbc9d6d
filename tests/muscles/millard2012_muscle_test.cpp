// Millard2012EquilibriumMuscle as a model component: read from XML (an .osim <defaults> block included, down to its
// curve objects), its states and switches (ignore_tendon_compliance, ignore_activation_dynamics), equilibrium at t0
// for every muscle of the DM and Lenhart 2015 models.
#include "Millard2012EquilibriumMuscle.h"
#include "MuscleTestSupport.h"
#include "TestSupport.h"
#include "tools/ModelLoading.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <sstream>

using namespace kneesim;
using kneesim::muscles::Millard2012EquilibriumMuscle;
using kneesim::muscles::Millard2012Law;
using kneesim::test::ConstantControls;
using kneesim::test::muscleRegistry;

namespace {

// A block on a slider along ground's X, pulled back to the origin by one muscle "m" from ground's origin to the
// block's: the path length is the slider coordinate x (default 0.31 m). `defaults` goes into <defaults>,
// `muscle` into the muscle's element (after its path); `locked` holds the block (isometric).
std::string sliderModel(const std::string& muscle, const std::string& defaults = "", bool locked = false) {
  const double x0 = 0.31;
  std::ostringstream m;
  m.precision(17);
  m << R"(<OpenSimDocument Version="40000"><Model name="slider">
<defaults>)" << defaults << R"(</defaults>
<gravity>0 0 0</gravity>
<Ground name="ground"/>
<BodySet name="bodyset"><objects><Body name="block"><mass>1</mass><inertia>1 1 1 0 0 0</inertia></Body></objects></BodySet>
<JointSet name="jointset"><objects><SliderJoint name="slide">
<socket_parent_frame>/ground</socket_parent_frame><socket_child_frame>/bodyset/block</socket_child_frame>
<coordinates><Coordinate name="x"><default_value>)" << x0 << R"(</default_value><range>0 1</range>
<locked>)" << (locked ? "true" : "false") << R"(</locked></Coordinate></coordinates>
</SliderJoint></objects></JointSet>
<ForceSet name="forceset"><objects><Millard2012EquilibriumMuscle name="m">
<GeometryPath name="geometrypath"><PathPointSet><objects>
<PathPoint name="origin"><socket_parent_frame>/ground</socket_parent_frame><location>0 0 0</location></PathPoint>
<PathPoint name="insertion"><socket_parent_frame>/bodyset/block</socket_parent_frame><location>0 0 0</location></PathPoint>
</objects></PathPointSet></GeometryPath>
)" << muscle << R"(
</Millard2012EquilibriumMuscle></objects></ForceSet>
</Model></OpenSimDocument>)";
  return m.str();
}

// F_max 1000 N, l_M0 0.1 m, l_Ts 0.2 m, 0.2 rad pennation: a generic muscle that the slider's 0.31 m stretches
// a little past slack plus optimal.
const std::string kMuscle =
    "<max_isometric_force>1000</max_isometric_force><optimal_fiber_length>0.1</optimal_fiber_length>"
    "<tendon_slack_length>0.2</tendon_slack_length><pennation_angle_at_optimal>0.2</pennation_angle_at_optimal>";

std::unique_ptr<Model> readModel(const std::string& xml) {
  muscleRegistry();
  return test::modelFromXml(xml, "slider.osim");
}

Millard2012EquilibriumMuscle& theMuscle(const Model& model) {
  auto muscles = model.descendantsOfType<Millard2012EquilibriumMuscle>();
  REQUIRE(muscles.size() == 1);
  return *muscles[0];
}

// Static equilibrium residual [N] at the muscle's state (realized to Velocity), in the muscle's own equations with
// the fibre at rest: F_max (a f_L + f_PE) cos(alpha) - F_T. With the fibre still (v~ = 0) the damped solve and this
// agree; a muscle not in equilibrium has a non-zero one.
double staticResidual(const Millard2012EquilibriumMuscle& m, const SimTK::State& s) {
  const auto law = m.makeLaw();
  const auto& millard = static_cast<const Millard2012Law&>(*law).equations();
  const auto& d = m.dynamics(s);
  const double a = millard.clampActivation(d.activation);
  const double lN = d.normalizedFiberLength;
  const double fibre = a * millard.activeForceLengthCurve().value(lN) + millard.fiberForceLengthCurve().value(lN);
  return m.maxIsometricForce() * fibre * d.cosPennation - d.tendonForce;
}

}  // namespace

TEST_CASE("TheDefaultsBlockReachesAMillardMuscleAndItsCurveObjects") {
  // <defaults> sets fiber_damping on the muscle type and a tendon strain on the curve type. A muscle with its own
  // TendonForceLengthCurve object keeps the object's value; an empty object takes the curve default.
  const std::string defaults =
      "<Millard2012EquilibriumMuscle name=\"default\"><fiber_damping>0.25</fiber_damping>"
      "<deactivation_time_constant>0.03</deactivation_time_constant></Millard2012EquilibriumMuscle>"
      "<TendonForceLengthCurve name=\"default\"><strain_at_one_norm_force>0.06</strain_at_one_norm_force>"
      "</TendonForceLengthCurve>";
  SECTION("values given only in the defaults are used") {
    auto model = readModel(sliderModel(kMuscle + "<TendonForceLengthCurve name=\"m_TendonForceLengthCurve\"/>", defaults));
    const auto& m = theMuscle(*model);
    CHECK(m.fiberDamping() == 0.25);
    CHECK(m.deactivationTimeConstant() == 0.03);
    CHECK(m.activationTimeConstant() == 0.010);  // not in the defaults: OpenSim's own
    CHECK(m.tendonForceLengthParameters().strain_at_one_norm_force == 0.06);
    CHECK(m.maxIsometricForce() == 1000.0);
  }
  SECTION("values the muscle and its curve give themselves win") {
    auto model = readModel(sliderModel(kMuscle +
                                           "<fiber_damping>0.05</fiber_damping><TendonForceLengthCurve name=\"t\">"
                                           "<strain_at_one_norm_force>0.04</strain_at_one_norm_force></TendonForceLengthCurve>",
                                       defaults));
    const auto& m = theMuscle(*model);
    CHECK(m.fiberDamping() == 0.05);
    CHECK(m.deactivationTimeConstant() == 0.03);
    CHECK(m.tendonForceLengthParameters().strain_at_one_norm_force == 0.04);
  }
  SECTION("a curve nested in the default muscle goes to muscles that give none") {
    const std::string nested =
        "<Millard2012EquilibriumMuscle name=\"default\"><ActiveForceLengthCurve name=\"default_curve\">"
        "<minimum_value>0</minimum_value></ActiveForceLengthCurve></Millard2012EquilibriumMuscle>";
    auto model = readModel(sliderModel(kMuscle, nested));
    CHECK(theMuscle(*model).activeForceLengthParameters().minimum_value == 0.0);  // OpenSim's own is 0.1
    auto own = readModel(sliderModel(kMuscle + "<ActiveForceLengthCurve name=\"c\"/>", nested));
    CHECK(theMuscle(*own).activeForceLengthParameters().minimum_value == 0.1);  // its own object, at its defaults
  }
}

TEST_CASE("WithIgnoreActivationDynamicsActivationEqualsExcitation") {
  auto model = readModel(sliderModel(kMuscle + "<ignore_activation_dynamics>true</ignore_activation_dynamics>"));
  model->build();
  model->setControlSource(std::make_shared<ConstantControls>(0.37));
  const auto& m = theMuscle(*model);
  CHECK(model->auxiliaryStates().size() == 1);  // fibre length only
  SimTK::State s = model->initialState();
  model->equilibrateAuxiliaryStates(s);
  model->system().realize(s, SimTK::Stage::Velocity);
  CHECK(m.dynamics(s).activation == 0.37);  // exact: no dynamics, and 0.37 is inside [minimum_activation, 1]
  CHECK(m.dynamics(s).activationRate == 0.0);
}

TEST_CASE("WithIgnoreTendonComplianceTheTendonStaysAtSlackAndTheFibreFollowsThePath") {
  auto model = readModel(sliderModel(kMuscle + "<ignore_tendon_compliance>true</ignore_tendon_compliance>"));
  model->build();
  model->setControlSource(std::make_shared<ConstantControls>(0.5));
  const auto& m = theMuscle(*model);
  CHECK(model->auxiliaryStates().size() == 1);  // activation only
  for (double q : {0.26, 0.29, 0.31, 0.34}) {
    SimTK::State s = model->initialState();
    s.updQ()[0] = q;  // the slider's x, the model's one coordinate
    model->system().realize(s, SimTK::Stage::Velocity);
    const auto& d = m.dynamics(s);
    CHECK(m.length(s) == Approx(q).epsilon(1e-12));
    CHECK(d.tendonLength == 0.2);
    // l_M cos(alpha) = l_MT - l_Ts to 1e-12 relative (round-off of the pennation's square root).
    CHECK(d.fiberLength * d.cosPennation == Approx(q - 0.2).epsilon(1e-12));
  }
}

TEST_CASE("AMillardMuscleStartsInEquilibrium") {
  // Tolerance 1e-6 F_max (issue 15).
  auto model = readModel(sliderModel(kMuscle));
  model->build();
  model->setControlSource(std::make_shared<ConstantControls>(0.2));
  const auto& m = theMuscle(*model);
  SimTK::State s = model->initialState();
  model->system().realize(s, SimTK::Stage::Velocity);
  CHECK(std::abs(staticResidual(m, s)) > 1e-3 * m.maxIsometricForce());  // default_fiber_length is not in it
  model->equilibrateAuxiliaryStates(s);
  model->system().realize(s, SimTK::Stage::Velocity);
  CHECK(std::abs(staticResidual(m, s)) <= 1e-6 * m.maxIsometricForce());
  CHECK(m.dynamics(s).tendonForce > 0.0);
}

TEST_CASE("InAnIsometricHoldTheStoredEnergyGainIsTheContractileWorkLessWhatDampingDissipates") {
  // Locked block, excitation 1 from equilibrium at a = 0.05: the fibre shortens and stretches the tendon. With the
  // path fixed, d(E_T + E_PE)/dt = -(F_A + F_D) v_M: the stored energy gained equals the contractile element's work
  // plus the damping's, and the damping's power -F_D v_M is never positive. Trapezoid rule at 10 us over 50 ms
  // (these dynamics take ~10 ms): tolerance 1e-4 relative.
  auto model = readModel(sliderModel(kMuscle, "", true));
  model->build();
  model->setControlSource(std::make_shared<ConstantControls>(1.0));
  const auto& m = theMuscle(*model);
  const auto law = m.makeLaw();
  const auto& millard = static_cast<const Millard2012Law&>(*law);
  SimTK::State s = model->initialState();
  model->equilibrateAuxiliaryStates(s);
  SimTK::RungeKuttaMersonIntegrator integrator(model->system());
  integrator.setAccuracy(1e-10);
  SimTK::TimeStepper stepper(model->system(), integrator);
  stepper.initialize(s);
  struct Powers {
    double stored, active, damping;
  };
  const auto at = [&](const SimTK::State& x) {
    model->system().realize(x, SimTK::Stage::Dynamics);
    const auto& d = m.dynamics(x);
    muscles::MuscleInputs in;
    in.excitation = 1.0;
    in.activation = d.activation;
    in.fiberLength = d.fiberLength;
    in.muscleTendonLength = m.length(x);
    in.muscleTendonSpeed = m.lengtheningSpeed(x);
    const auto e = millard.evaluation(in);
    return Powers{d.fiberPotentialEnergy + d.tendonPotentialEnergy, -e.activeFiberForce * e.fiberVelocity,
                  -e.dampingForce * e.fiberVelocity};
  };
  const Powers p0 = at(integrator.getState());
  double activeWork = 0, dampingWork = 0;
  Powers previous = p0;
  const double h = 1e-5;
  for (int k = 1; k <= 5000; ++k) {
    stepper.stepTo(h * k);
    const Powers p = at(integrator.getState());
    CHECK(p.damping <= 0.0);
    activeWork += 0.5 * h * (previous.active + p.active);
    dampingWork += 0.5 * h * (previous.damping + p.damping);
    previous = p;
  }
  const double gained = previous.stored - p0.stored;
  INFO("stored energy gained " << gained << " J, contractile work " << activeWork << " J, damping " << dampingWork);
  CHECK(gained > 1e-3);
  CHECK(dampingWork < 0.0);  // the fibre moved: damping took some
  CHECK(gained == Approx(activeWork + dampingWork).epsilon(1e-4));
}

namespace {

// Every Millard muscle of a real model equilibrated at the default pose: static residual within 1e-6 F_max. The
// contact types are skipped (the muscles' part does not need them; lenhart2015's femur cartilage mesh is not in the
// data, and the contact tests own that report): each is listed in `skipped`, nothing else is left out.
void checkRealModelStartsInEquilibrium(const std::string& relative, std::size_t expectedMuscles) {
  const std::string path = test::realData(relative);
  if (path.empty()) return;
  ModelLoadOptions options;
  options.skipTypes = {"Smith2018ContactMesh", "Smith2018ArticularContactForce"};
  LoadedModel loaded = loadModel(path, muscleRegistry(), options);
  for (const auto& skipped : loaded.skipped) CHECK(options.skipTypes.count(skipped.tag) == 1);
  Model& model = *loaded.model;
  const auto muscles = model.descendantsOfType<Millard2012EquilibriumMuscle>();
  REQUIRE(muscles.size() == expectedMuscles);
  // The <defaults> block's values (both files: deactivation 0.03 s, default_activation 0.01) reached them.
  for (const auto* m : muscles) CHECK(m->deactivationTimeConstant() == Approx(0.03).epsilon(1e-15));
  model.build();
  SimTK::State s = model.initialState();
  model.equilibrateAuxiliaryStates(s);
  model.system().realize(s, SimTK::Stage::Velocity);
  int clamped = 0;
  std::string clampedNames;
  for (const auto* m : muscles) {
    INFO(m->name());
    const auto& d = m->dynamics(s);
    const double residual = staticResidual(*m, s);
    const auto law = m->makeLaw();
    const double lMin = static_cast<const Millard2012Law&>(*law).equations().minimumFiberLength();
    if (d.fiberLength > lMin) {
      CHECK(std::abs(residual) <= 1e-6 * m->maxIsometricForce());
    } else {
      ++clamped;  // the shortest fibre still pulls more than the tendon: held there, as OpenSim holds it
      clampedNames += " " + m->name();
      CHECK(residual >= -1e-6 * m->maxIsometricForce());
    }
    CHECK(std::isfinite(d.tendonForce));
  }
  WARN(relative << ": " << muscles.size() << " muscles, " << clamped << " at their shortest fibre:" << clampedNames);
}

}  // namespace

TEST_CASE("EveryMuscleOfTheDmModelStartsInEquilibrium") {
  checkRealModelStartsInEquilibrium("tka-grand-challenge-DM/DM.osim", 44);
}

TEST_CASE("EveryMuscleOfTheLenhart2015ModelStartsInEquilibrium") {
  checkRealModelStartsInEquilibrium("lenhart2015/lenhart2015.osim", 44);
}

TEST_CASE("TheMillardLawsActivationRateAloneIsTheRateItsWholeEvaluationGives") {
  // As Thelen's (thelen2003_muscle_test.cpp): MuscleLaw::activationRate against evaluate()'s, to the bit.
  for (const bool dynamics : {true, false}) {
    auto model = readModel(sliderModel(kMuscle + (dynamics ? "" : "<ignore_activation_dynamics>true</ignore_activation_dynamics>")));
    const auto law = theMuscle(*model).makeLaw();
    for (const double u : {0.0, 0.3, 1.0})
      for (const double a : {0.01, 0.2, 0.9}) {
        muscles::MuscleInputs in;
        in.excitation = u, in.activation = a, in.fiberLength = 0.1, in.muscleTendonLength = 0.31, in.muscleTendonSpeed = 0.2;
        muscles::MuscleDynamics d;
        law->evaluate(in, d);
        INFO("activation dynamics " << dynamics << ", u " << u << ", a " << a);
        CHECK(law->activationRate(u, a) == d.activationRate);
      }
  }
}
