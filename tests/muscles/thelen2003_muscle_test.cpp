// Thelen2003Muscle on a block hanging from it (inline 4.0 model, MuscleModels.h): its states are
// Simbody states with OpenSim's names, it starts in equilibrium, its motion matches an independent
// RK4 integration, it stores exactly the energy its tendon force integrates to, and an isometric hold
// creates no energy. Tolerances are stated at each check.
#include "MuscleModels.h"
#include "MuscleTestSupport.h"
#include "MuscleTestUtils.h"
#include "Thelen2003Muscle.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace kneesim;
using kneesim::muscles::PathMuscle;
using kneesim::muscles::Thelen2003Muscle;

namespace {

struct Block {
  std::unique_ptr<Model> model;
  const Thelen2003Muscle* muscle = nullptr;
  const Coordinate* q = nullptr;
};

Block block(const std::string& muscleExtra = "", bool locked = false, double excitation = 0.025) {
  Block b;
  b.model = test::muscleModelFromXml(test::blockModelXml(muscleExtra, locked), "block.osim");
  b.model->setControlSource(std::make_shared<test::ConstantControls>(excitation));
  b.model->build();
  b.muscle = dynamic_cast<const Thelen2003Muscle*>(b.model->forces().at(0));
  REQUIRE(b.muscle);
  b.q = b.model->findCoordinate("block_ty");
  return b;
}

// Tendon force minus the fibre force along the tendon at rest (f_V = 1), from the curves alone [N].
double restingImbalance(const Thelen2003Muscle& m, const muscles::MuscleDynamics& d) {
  const muscles::Thelen2003Curves curves(m.curveParameters());
  const double a = std::max(d.activation, m.minimumActivation());
  const double lN = d.normalizedFiberLength;
  return d.tendonForce - (a * curves.activeForceLength(lN) + curves.passiveForceLength(lN)) * m.maxIsometricForce() * d.cosPennation;
}

}  // namespace

TEST_CASE("MuscleStatesAreSimbodyStatesWithOpenSimNamesAndDefaults") {
  Block b = block();
  const auto states = b.model->auxiliaryStates();
  REQUIRE(states.size() == 2);
  CHECK(states[0].label == "/forceset/muscle/activation");
  CHECK(states[1].label == "/forceset/muscle/fiber_length");
  SimTK::State s = b.model->initialState();
  CHECK(s.getNZ() == 2);  // the force subsystem's Z variables
  CHECK(states[0].value(s) == 0.025);
  CHECK(states[1].value(s) == 0.253);
  // Two States of one model never share a value.
  SimTK::State other = b.model->initialState();
  states[1].setValue(other, 0.26);
  CHECK(states[1].value(s) == 0.253);
  b.model->system().realize(s, SimTK::Stage::Dynamics);
  b.model->system().realize(other, SimTK::Stage::Dynamics);
  CHECK(b.muscle->dynamics(other).fiberLength == 0.26);
  CHECK(b.muscle->dynamics(s).fiberLength == 0.253);
}

TEST_CASE("MuscleWithoutCompliantTendonOrActivationDynamicsHasNoStates") {
  Block b = block("<ignore_tendon_compliance>true</ignore_tendon_compliance><ignore_activation_dynamics>true</ignore_activation_dynamics>");
  CHECK(b.model->auxiliaryStates().empty());
  SimTK::State s = b.model->initialState();
  CHECK(s.getNZ() == 0);
  b.model->system().realize(s, SimTK::Stage::Acceleration);
  const auto& d = b.muscle->dynamics(s);
  // Rigid tendon: l_M = l_MT - l_Ts, activation = excitation; the block's weight is not the point here.
  CHECK(d.fiberLength == Approx(-(test::kBlockDefaultQ + 0.1) - 0.1).epsilon(1e-14));
  CHECK(d.activation == 0.025);
  CHECK(d.tendonLength == 0.1);
}

TEST_CASE("EquilibriumAtT0BalancesTendonForceAndFibreForceAlongTheTendon") {
  Block b = block();
  SimTK::State s = b.model->initialState();
  b.model->equilibrateAuxiliaryStates(s);
  b.model->system().realize(s, SimTK::Stage::Acceleration);
  const auto& d = b.muscle->dynamics(s);
  INFO("tendon force " << d.tendonForce << " N, fibre length " << d.fiberLength << " m");
  CHECK(d.tendonForce > 0);
  // 1e-6 F_max (issue 15); the solver stops at 1e-10 F_max.
  CHECK(std::abs(restingImbalance(*b.muscle, d)) < 1e-6 * b.muscle->maxIsometricForce());
  // At rest the fibre does not move: |v~| below 1e-6 (velocity in units of v_max l_M0).
  CHECK(std::abs(d.normalizedFiberVelocity) < 1e-6);
  CHECK(std::abs(s.getZDot()[1]) < 1e-6 * 2.0);
}

TEST_CASE("BlockDrivenByConstantExcitationMatchesAnIndependentRk4Integration") {
  // From equilibrium at a = 0.025, the excitation steps to 0.3: the block is pulled up and settles.
  const double u = 0.3, tf = 0.3;
  Block b = block("", false, u);
  SimTK::State s = b.model->initialState();
  b.model->equilibrateAuxiliaryStates(s);
  const auto states = b.model->auxiliaryStates();
  std::array<double, 4> y0{b.model->coordinateValue(s, *b.q), 0.0, states[0].value(s), states[1].value(s)};

  SimTK::RungeKuttaMersonIntegrator integrator(b.model->system());
  integrator.setAccuracy(1e-10);  // far below the comparison's 1e-7 m
  SimTK::TimeStepper stepper(b.model->system(), integrator);
  stepper.initialize(s);
  stepper.stepTo(tf);
  const SimTK::State& sf = integrator.getState();

  test::BlockOde ode;
  ode.excitation = [u](double) { return u; };
  const auto yf = ode.integrate(y0, 0.0, tf, 1e-5);  // RK4 at 10 us: error ~ (h / 1 ms)^4, far below 1e-9 m
  const double q = b.model->coordinateValue(sf, *b.q);
  INFO("kneesim q(tf) = " << q << " m, RK4 " << yf[0] << " m; moved " << q - y0[0] << " m");
  CHECK(std::abs(q - y0[0]) > 1e-3);  // it did move: the check below is not about a block at rest
  CHECK(std::abs(q - yf[0]) < 1e-7);
  CHECK(std::abs(b.model->coordinateSpeed(sf, *b.q) - yf[1]) < 1e-5);
  CHECK(std::abs(states[0].value(sf) - yf[2]) < 1e-7);
  CHECK(std::abs(states[1].value(sf) - yf[3]) < 1e-7);
}

TEST_CASE("TendonStoredEnergyIsTheIntegralOfItsForce") {
  Block b = block();
  SimTK::State s = b.model->initialState();
  const auto states = b.model->auxiliaryStates();
  b.model->system().realize(s, SimTK::Stage::Velocity);
  const double lMT = b.muscle->length(s), lTs = 0.1;
  // The tendon force at tendon length lT, as the muscle computes it (fibre length lMT - lT, no pennation).
  const auto forceAt = [&](double lT) {
    states[1].setValue(s, lMT - lT);
    b.model->system().realize(s, SimTK::Stage::Velocity);
    return b.muscle->dynamics(s).tendonForce;
  };
  // In the toe region (strain 0.01 < e_toe = 0.0201) and on the linear part (0.03).
  for (double strain : {0.01, 0.03}) {
    INFO("strain " << strain);
    const double lT = lTs * (1 + strain);
    // Composite Simpson, 2000 intervals on each side of the toe corner (the force is C1 there).
    const double corner = lTs * (1 + muscles::Thelen2003Curves(b.muscle->curveParameters()).toeStrain());
    double work = 0;
    if (lT <= corner) work = muscles::test::simpson(forceAt, lTs, lT, 4000);
    else work = muscles::test::simpson(forceAt, lTs, corner, 2000) + muscles::test::simpson(forceAt, corner, lT, 2000);
    states[1].setValue(s, lMT - lT);
    b.model->system().realize(s, SimTK::Stage::Dynamics);
    const double stored = b.muscle->dynamics(s).tendonPotentialEnergy;
    CHECK(stored > 0);
    CHECK(stored == Approx(work).epsilon(1e-9));
  }
}

TEST_CASE("RigidTendonIsometricHoldDoesNoWorkWhileActivationRises") {
  // The slider locked at q0; the excitation rises to 1. With a rigid tendon nothing moves, so the fibre
  // velocity stays 0 and the muscle's power on the block (tension x path speed) is 0 while its force grows.
  Block b = block("<ignore_tendon_compliance>true</ignore_tendon_compliance>", true, 1.0);
  SimTK::State s = b.model->initialState();
  SimTK::RungeKuttaMersonIntegrator integrator(b.model->system());
  integrator.setAccuracy(1e-8);
  SimTK::TimeStepper stepper(b.model->system(), integrator);
  stepper.initialize(s);
  const double energy0 = [&] {
    b.model->system().realize(integrator.getState(), SimTK::Stage::Dynamics);
    const auto& d = b.muscle->dynamics(integrator.getState());
    return d.fiberPotentialEnergy + d.tendonPotentialEnergy;
  }();
  double forceSeen = 0;
  for (int k = 1; k <= 20; ++k) {
    stepper.stepTo(0.005 * k);
    const SimTK::State& sk = integrator.getState();
    b.model->system().realize(sk, SimTK::Stage::Dynamics);
    const auto& d = b.muscle->dynamics(sk);
    forceSeen = d.tendonForce;
    // l_MT is constant up to the rounding of the locked speed (q' ~ 1e-16 m/s): 1e-12 m/s and W, 1e-12 J.
    CHECK(std::abs(d.fiberVelocity) < 1e-12);
    CHECK(std::abs(d.tendonForce * b.muscle->lengtheningSpeed(sk)) < 1e-12);
    CHECK(d.fiberPotentialEnergy + d.tendonPotentialEnergy == Approx(energy0).margin(1e-12));
  }
  CHECK(forceSeen > 10);  // the hold is active: activation rose towards 1
}

TEST_CASE("CompliantIsometricHoldStoresExactlyTheWorkOfTheContractileElement") {
  // Locked slider, excitation 1 from equilibrium at a = 0.025: the fibre shortens and stretches the tendon.
  // Energy balance of the unit (its path length fixed): d(E_T + E_PE)/dt = -F_A dl_M/dt, so the stored
  // energy's change equals the contractile element's work, integrated by the trapezoid rule at 10 us
  // (relative error ~1e-6 for these ~5 ms dynamics; checked to 1e-4).
  Block b = block("", true, 1.0);
  SimTK::State s = b.model->initialState();
  b.model->equilibrateAuxiliaryStates(s);
  SimTK::RungeKuttaMersonIntegrator integrator(b.model->system());
  integrator.setAccuracy(1e-10);
  SimTK::TimeStepper stepper(b.model->system(), integrator);
  stepper.initialize(s);
  const auto stored = [&](const SimTK::State& x) {
    b.model->system().realize(x, SimTK::Stage::Dynamics);
    const auto& d = b.muscle->dynamics(x);
    return d.fiberPotentialEnergy + d.tendonPotentialEnergy;
  };
  const auto activePower = [&](const SimTK::State& x) {
    b.model->system().realize(x, SimTK::Stage::Dynamics);
    const auto& d = b.muscle->dynamics(x);
    return -d.activeFiberForce * d.fiberVelocity;
  };
  const double e0 = stored(integrator.getState());
  double work = 0, previous = activePower(integrator.getState());
  const double h = 1e-5;
  for (int k = 1; k <= 5000; ++k) {
    stepper.stepTo(h * k);
    const double p = activePower(integrator.getState());
    work += 0.5 * h * (previous + p);
    previous = p;
  }
  const double gained = stored(integrator.getState()) - e0;
  INFO("stored energy gained " << gained << " J, contractile work " << work << " J");
  CHECK(gained > 1e-4);
  CHECK(gained == Approx(work).epsilon(1e-4));
}

TEST_CASE("MomentArmOfTheBlockMuscleIsMinusTheDerivativeOfItsLength") {
  // l_MT = -(q + 0.1): r = -dl_MT/dq = 1 m/m exactly.
  Block b = block();
  SimTK::State s = b.model->initialState();
  b.model->system().realize(s, SimTK::Stage::Position);
  CHECK(b.muscle->momentArm(s, *b.q) == Approx(1.0).epsilon(1e-12));
}

TEST_CASE("MuscleOutputsAreOpenSimsNamesAndAgreeWithTheDynamics") {
  Block b = block();
  SimTK::State s = b.model->initialState();
  b.model->equilibrateAuxiliaryStates(s);
  b.model->system().realize(s, SimTK::Stage::Dynamics);
  const auto names = b.muscle->outputNames();
  std::vector<double> values(names.size());
  b.muscle->computeOutputs(s, values.data());
  const auto& d = b.muscle->dynamics(s);
  const auto value = [&](const std::string& n) { return values.at(std::find(names.begin(), names.end(), n) - names.begin()); };
  CHECK(value("activation") == d.activation);
  CHECK(value("fiber_length") == d.fiberLength);
  CHECK(value("tendon_force") == d.tendonForce);
  CHECK(value("tendon_length") == d.tendonLength);
  CHECK(value("normalized_fiber_length") == Approx(d.fiberLength / 0.2).epsilon(1e-14));
  CHECK(value("active_fiber_force") + value("passive_fiber_force") == Approx(d.tendonForce).epsilon(1e-12));  // no pennation
  CHECK(value("pennation_angle") == 0);
}

TEST_CASE("MomentArmsAreOutputsForTheCoordinatesAskedFor") {
  Block b = block("<moment_arm_coordinates>block_ty</moment_arm_coordinates>");
  const auto names = b.muscle->outputNames();
  REQUIRE(names.back() == "moment_arm_block_ty");
  SimTK::State s = b.model->initialState();
  b.model->system().realize(s, SimTK::Stage::Velocity);
  std::vector<double> values(names.size());
  b.muscle->computeOutputs(s, values.data());
  CHECK(values.back() == Approx(1.0).epsilon(1e-12));  // l_MT = -(q + 0.1)
}

TEST_CASE("EquilibriumOfAMovingPathSplitsItsSpeedBetweenTendonAndFibreAsSeriesSprings") {
  // The block falling at 0.1 m/s (the path lengthens at 0.1 m/s): OpenSim's initial fibre velocity is the
  // path speed's share of the fibre, k_T / (k_T + k_M), springs in series (no pennation, so along = fibre).
  Block b = block();
  SimTK::State s = b.model->initialState();
  b.model->setCoordinateSpeed(s, *b.q, -0.1);
  b.model->equilibrateAuxiliaryStates(s);
  b.model->system().realize(s, SimTK::Stage::Dynamics);
  const auto& d = b.muscle->dynamics(s);
  REQUIRE(b.muscle->lengtheningSpeed(s) == Approx(0.1).epsilon(1e-12));
  const muscles::Thelen2003Curves curves(b.muscle->curveParameters());
  const double lN = d.normalizedFiberLength, a = d.activation;
  const double kT = 100 / 0.1 * curves.tendonForceLengthDerivative(d.tendonLength / 0.1);
  const double kM = 100 / 0.2 * (a * curves.activeForceLengthDerivative(lN) + curves.passiveForceLengthDerivative(lN));
  INFO("k_T " << kT << " N/m, k_M " << kM << " N/m, fibre velocity " << d.fiberVelocity << " m/s");
  CHECK(d.fiberVelocity > 0);
  // The tendon is far stiffer than the weakly active fibre: nearly all of the speed is the fibre's. Relative
  // 1e-6: the solve leaves 1e-10 F_max = 1e-8 N, and at a = 0.025 the fibre velocity moves ~1.6 m/s per newton.
  CHECK(d.fiberVelocity == Approx(0.1 * kT / (kT + kM)).epsilon(1e-6));
}

TEST_CASE("TheLawsActivationRateAloneIsTheRateItsWholeEvaluationGives") {
  // MuscleLaw::activationRate (CMC's activation bisection asks it without the path) against evaluate()'s, to the bit,
  // rising and falling, at and below the activation floor, and with the activation dynamics off (0).
  for (const bool dynamics : {true, false}) {
    Block b = block(dynamics ? "" : "<ignore_activation_dynamics>true</ignore_activation_dynamics>");
    const auto law = b.muscle->makeLaw();
    for (const double u : {0.0, 0.005, 0.3, 1.0})
      for (const double a : {0.01, 0.2, 0.9}) {
        muscles::MuscleInputs in;
        in.excitation = u, in.activation = a, in.fiberLength = 0.2, in.muscleTendonLength = 0.3, in.muscleTendonSpeed = -0.4;
        muscles::MuscleDynamics d;
        law->evaluate(in, d);
        INFO("activation dynamics " << dynamics << ", u " << u << ", a " << a);
        CHECK(law->activationRate(u, a) == d.activationRate);
        if (dynamics && std::max(u, 0.01) != a) CHECK(d.activationRate != 0);  // u is floored at minimum_activation 0.01
      }
  }
}

TEST_CASE("ThePathsLengtheningSpeedFollowsANewSpeedOfTheSameState") {
  // The speed is cached per state (Velocity): a new u must not read the old one, a new z (the muscle's states) keeps it.
  Block b = block();
  SimTK::State s = b.model->initialState();
  b.model->setCoordinateSpeed(s, *b.q, -0.1);
  b.model->system().realize(s, SimTK::Stage::Velocity);
  CHECK(b.muscle->lengtheningSpeed(s) == Approx(0.1).epsilon(1e-12));
  b.model->setCoordinateSpeed(s, *b.q, 0.3);
  b.model->system().realize(s, SimTK::Stage::Velocity);
  CHECK(b.muscle->lengtheningSpeed(s) == Approx(-0.3).epsilon(1e-12));
  b.muscle->setActivation(s, 0.5);
  CHECK(b.muscle->lengtheningSpeed(s) == Approx(-0.3).epsilon(1e-12));
}
