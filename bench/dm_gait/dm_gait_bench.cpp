// DM forward dynamics: the base cost of the knee's co-simulation (issue 17, Measure). DM.osim whole (2 implant
// contacts, 149 ligament bundles, 44 Millard muscles, zero excitation), integrated over a fixed time with each
// integrator asked for; per run: internal steps, right-hand sides, wall and CPU time, and the time split into
// contact, ligaments, muscles and the rest ("integration": kinematics, the mass matrix, the integrator's own
// algebra), and the tibiofemoral contact force against a tight-tolerance reference run (the accuracy check).
//
// The split: the cost of one right-hand side of DM whole and of DM without each of the three (skip types), at the
// initial state, once with new positions (every path, wrap and contact evaluated again) and once with only the
// speeds changed (the position caches kept, as CVODE's Jacobian columns of u and z get them); times the counts of
// each kind in the run (CVODE counts them; every RK-Merson evaluation has new positions).
//
// The start: --grf applies og1's measured ground reactions (DM_ngait_og1_external_loads.xml) from t0 = 2.45 s,
// early stance (right heel strike + 43 ms); with --ik FILE (an IK .mot of og1, e.g. from examples/dm_ik) the pose and
// speeds at t0 come from it, else DM's default pose at rest. Without --grf the model falls under gravity.
// Usage: dm_gait_bench [--time T] [--report DT] [--integrators CVODE,RungeKuttaMerson] [--accuracy A]
//                      [--reference-accuracy A] [--grf] [--ik FILE] [--t0 T] [--hold-pelvis] [--settle T] [--no-split]
//                      [--jacobian-reuse N] [--paths FILE] [--hold COORD,COORD,..] [--max-order N] [--stab-lim-det]
// Defaults: 0.01 s, reports every 1 ms, accuracy 1e-5, reference 1e-6 (0: none), CVODE's Jacobian reused 300 steps.
// --hold: those coordinates locked at their start values (the IK pose's, or DM's defaults where IK holds them, as
// CMC's prescribed_coordinates hold them): which of the patella's coordinates set the step (issue 17, Measure).
// --max-order, --stab-lim-det: CVODE's largest BDF order and its stability-limit detection (IntegratorSettings);
// they apply to the timed runs, not to the reference.
#include "BenchSupport.h"
#include "../support/BenchModelRegistry.h"
#include "io/StorageReader.h"
#include "simulation/CvodeStepIntegrator.h"
#include "tools/CoordinateTrajectory.h"
#include "tools/ModelLoading.h"
#include "model/Coordinate.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <cstdio>
#include <ctime>
#include <stdexcept>
#include <string>
#include <vector>

using namespace kneesim;

namespace {

const std::string kData = KNEESIM_SHARED_DATA;
const std::string kModel = kData + "/tka-grand-challenge-DM/DM.osim";
const std::string kLoads = kData + "/tka-grand-challenge-DM/experimental_data/motion_analysis/DM_ngait_og1_external_loads.xml";
const char* const kContactTypes[] = {"Smith2018ArticularContactForce", "ElasticFoundationContact"};
const char* const kLigamentTypes[] = {"Blankevoort1991Ligament", "LigamentBundle"};
const char* const kMuscleTypes[] = {"Millard2012EquilibriumMuscle"};

double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

struct Setup {
  bool grf = false;
  std::string ik;
  // og1's right heel strike is 2.4067 s (GaitEvents); 2.45 s is early stance, past the plate's threshold where the
  // centre of pressure jumps (a discontinuity the integrators would have to stop at).
  double t0 = 2.45;
  bool holdPelvis = false;  // lock the pelvis (CMC prescribes it), at the IK pose if given
  double settle = 0;        // [s] integrated before the timed runs (CVODE, untimed)
  std::vector<std::string> hold;  // coordinates locked at their start values
};

struct Case {
  std::unique_ptr<Model> model;
  SimTK::State s0;
  const Force* tibiofemoral = nullptr;  // knee_contact, if contact is in the model
  double bodyWeight = 0;                // [N]
};

Case makeCase(const bench::ModelRegistry& loaded, const Setup& setup, const std::vector<std::string>& skip) {
  ModelLoadOptions options;
  options.skipTypes.insert(skip.begin(), skip.end());
  LoadedModel read = loadModel(kModel, loaded.registry, options);
  Case c;
  c.model = std::move(read.model);
  Model& model = *c.model;
  if (setup.grf) addExternalLoads(model, kLoads, loaded.registry);
  const double t0 = setup.grf || !setup.ik.empty() ? setup.t0 : 0.0;
  const auto coords = model.coordinates();
  if (!setup.ik.empty()) {  // the pose and speeds at t0 become the defaults (a locked coordinate holds its default)
    const CoordinateTrajectory q(io::readStorage(setup.ik), model, 6.0 /* Hz, as the DM setups filter IK */, [](const std::string&) {});
    for (std::size_t i = 0; i < coords.size(); ++i) {
      coords[i]->defaultValue.set(q.value(i, t0));
      coords[i]->defaultSpeedValue.set(setup.holdPelvis && coords[i]->name().rfind("pelvis_", 0) == 0 ? 0.0 : q.speed(i, t0));
    }
  }
  if (setup.holdPelvis)
    for (Coordinate* q : coords)
      if (q->name().rfind("pelvis_", 0) == 0) q->locked.set(true);
  for (const std::string& name : setup.hold) {
    Coordinate* q = model.findCoordinate(name);
    if (!q) throw std::runtime_error("--hold: DM.osim has no coordinate " + name);
    q->locked.set(true);
    q->defaultSpeedValue.set(0.0);
  }
  model.build();
  c.s0 = model.initialState();
  c.s0.setTime(t0);
  model.system().realize(c.s0, SimTK::Stage::Velocity);
  if (!model.auxiliaryStates().empty()) model.equilibrateAuxiliaryStates(c.s0);
  for (const Force* f : model.forces())
    if (f->name() == "knee_contact") c.tibiofemoral = f;
  c.bodyWeight = model.totalMass() * 9.80665;
  if (setup.settle > 0) {  // untimed: the knee finds its contact from DM's default secondary coordinates
    simulation::IntegratorSettings settings;
    settings.accuracy = 1e-5;
    auto integrator = simulation::makeIntegrator(simulation::IntegratorKind::CVODE, model.system(), settings);
    integrator->initialize(c.s0);
    integrator->stepTo(t0 + setup.settle);
    c.s0 = integrator->getState();
    model.system().realize(c.s0, SimTK::Stage::Acceleration);
  }
  return c;
}

// |force| on the tibial insert [N] at a state realized to Dynamics.
double contactForce(const Case& c, const SimTK::State& s) {
  if (!c.tibiofemoral) return 0;
  std::vector<double> v(c.tibiofemoral->outputNames().size());
  c.tibiofemoral->computeOutputs(s, v.data());
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

struct Run {
  std::string integrator;
  double accuracy = 0;
  double wall = 0, cpu = 0;
  long steps = 0, rhs = 0, rhsNewQ = 0;
  simulation::CvodeStatistics cvode;
  bool isCvode = false;
  std::vector<double> force;  // tibiofemoral |F| at each report
  std::string failure;
};

long gJacobianReuse = simulation::IntegratorSettings{}.jacobianReuseSteps;  // --jacobian-reuse N (0: CVODE's own 51)
int gMaxOrder = simulation::IntegratorSettings{}.maxOrder;                          // --max-order N
bool gStabLimDet = simulation::IntegratorSettings{}.stabilityLimitDetection;        // --stab-lim-det

Run simulate(const Case& c, const std::string& kind, double accuracy, double duration, double report, double minStep = 1e-8,
             bool timed = true) {
  simulation::IntegratorSettings settings;
  settings.accuracy = accuracy;
  settings.minStep = minStep;
  settings.jacobianReuseSteps = gJacobianReuse;
  if (timed) {
    settings.maxOrder = gMaxOrder;
    settings.stabilityLimitDetection = gStabLimDet;
  }
  Run run;
  run.integrator = kind;
  run.accuracy = accuracy;
  auto integrator = simulation::makeIntegrator(simulation::parseIntegratorKind(kind), c.model->system(), settings);
  const double t0 = c.s0.getTime();
  const int reports = std::max(1, static_cast<int>(std::lround(duration / report)));
  const auto wall0 = bench::Clock::now();
  const double cpu0 = cpuSeconds();
  try {
    integrator->initialize(c.s0);
    run.force.push_back(contactForce(c, integrator->getState()));
    for (int k = 1; k <= reports; ++k) {
      integrator->stepTo(t0 + k * report);
      run.force.push_back(contactForce(c, integrator->getState()));
    }
  } catch (const std::exception& e) {
    run.failure = e.what();
  }
  run.wall = bench::msSince(wall0) / 1000;
  run.cpu = cpuSeconds() - cpu0;
  run.steps = integrator->stepsTaken();
  run.rhs = run.rhsNewQ = integrator->rhsEvaluations();
  if (const auto* cv = dynamic_cast<const simulation::CvodeStepIntegrator*>(integrator.get())) {
    run.isCvode = true;
    run.cvode = cv->statistics();
    run.rhsNewQ = run.cvode.rhsWithNewPositions;
  }
  return run;
}

// Seconds per right-hand side at the case's initial state: with new positions (one q moved a little each time),
// and with only a speed moved (the position caches kept).
struct RhsCost {
  double newQ = 0, sameQ = 0;
};

RhsCost rhsCost(const Case& c) {
  const SimTK::MultibodySystem& system = c.model->system();
  SimTK::State s = c.s0;
  constexpr int kEvaluations = 40;
  const int nq = s.getNQ(), nu = s.getNU();
  RhsCost cost;
  for (int pass = 0; pass < 2; ++pass) {
    double best = 1e300;
    for (int repeat = 0; repeat < 3; ++repeat) {
      const double t0 = cpuSeconds();  // CPU time: the build machine is shared, its wall clock runs 3-8x the CPU's
      for (int k = 0; k < kEvaluations; ++k) {
        const double delta = (k % 2 ? -1 : 1) * 1e-7;  // CVODE's Jacobian perturbations are about this size
        if (pass == 0) s.updQ()[k % nq] += delta;
        else s.updU()[k % nu] += delta;
        system.realize(s, SimTK::Stage::Acceleration);
      }
      best = std::min(best, (cpuSeconds() - t0) / kEvaluations);
    }
    (pass == 0 ? cost.newQ : cost.sameQ) = best;
  }
  return cost;
}

// --paths FILE: every ligament's length [m] at 24 poses (knee flexion 0..92 degrees from the case's state, the
// secondary coordinates as they are), written one pose a line, and the time of all those path evaluations: to
// check a change of the wrapping code against the previous one (diff the files) and time it alone.
void pathLengths(const Case& c, const std::string& file) {
  const Model& model = *c.model;
  const Coordinate* flexion = model.findCoordinate("knee_flex_r");
  std::vector<const Force*> ligaments;
  for (const Force* f : model.forces())
    if (f->typeName() == "Blankevoort1991Ligament" || f->typeName() == "LigamentBundle") ligaments.push_back(f);
  FILE* out = std::fopen(file.c_str(), "w");
  if (!out) throw std::runtime_error("cannot write " + file);
  SimTK::State s = c.s0;
  const double q0 = model.coordinateValue(s, *flexion);
  double seconds = 0;
  std::vector<double> v(8);
  for (int k = 0; k < 24; ++k) {
    model.setCoordinateValue(s, *flexion, q0 + k * 0.07);
    model.system().realize(s, SimTK::Stage::Velocity);
    const auto t0 = bench::Clock::now();
    for (const Force* f : ligaments) f->computeOutputs(s, v.data());
    seconds += bench::msSince(t0) / 1000;
    for (const Force* f : ligaments) {
      f->computeOutputs(s, v.data());
      std::fprintf(out, "%.17g ", v[0]);
    }
    std::fprintf(out, "\n");
  }
  std::fclose(out);
  std::printf("paths: %zu ligaments x 24 poses in %.1f ms (%.1f us per ligament path), lengths in %s\n", ligaments.size(), 1e3 * seconds,
              1e6 * seconds / (24.0 * ligaments.size()), file.c_str());
}

// The name of variable i of y = [q; u; z] (a coordinate's value or speed, or an auxiliary state's label).
std::string variableName(const Case& c, int i) {
  const Model& model = *c.model;
  SimTK::State s = c.s0;
  const int nq = s.getNQ(), nu = s.getNU();
  if (i < nq + nu) {
    const bool isQ = i < nq;
    for (const Coordinate* q : model.coordinates()) {
      const CoordinateAddress a = model.buildContext().address(*q);
      const SimTK::MobilizedBody& b = model.matter().getMobilizedBody(a.mobod);
      if ((isQ && int(b.getFirstQIndex(s)) + int(a.q) == i) || (!isQ && int(b.getFirstUIndex(s)) + int(a.u) == i - nq))
        return (isQ ? "q " : "u ") + q->name();
    }
    return isQ ? "q ?" : "u ?";
  }
  for (const AuxiliaryState& a : model.auxiliaryStates()) {
    const double before = a.value(s);
    s.updZ()[i - nq - nu] += 1;
    const bool moved = a.value(s) != before;
    s.updZ()[i - nq - nu] -= 1;
    if (moved) return "z " + a.label;
  }
  return "z ?";
}

// What a pressure-map frame costs (ForwardTool's visualization_interval, JointMechanicsTool's write_vtp): every
// contact's writeFrame (VTP of both meshes, PVD entry) at the initial state, 10 frames into a temporary folder.
double vtpFrameSeconds(const Case& c) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "kneesim_dm_gait_bench_vtp";
  std::filesystem::create_directories(dir);
  const double t0 = cpuSeconds();
  for (int k = 0; k < 10; ++k)
    for (const Force* f : c.model->forces()) f->writeFrame(c.s0, (dir / "run").string());
  const double seconds = (cpuSeconds() - t0) / 10;
  std::filesystem::remove_all(dir);
  return seconds;
}

std::vector<std::string> listOf(const char* const* names, std::size_t n) { return {names, names + n}; }

}  // namespace

int main(int argc, char** argv) {
  double duration = 0.01, report = 0.001, accuracy = 1e-5, referenceAccuracy = 1e-6;
  std::vector<std::string> integrators{"CVODE", "RungeKuttaMerson"};
  Setup setup;
  bool split = true;
  std::string pathsFile;
  bench::BenchArgs args(argc, argv);
  while (args.next()) {
    const std::string& o = args.option();
    if (o == "--time") duration = std::stod(args.value());
    else if (o == "--report") report = std::stod(args.value());
    else if (o == "--accuracy") accuracy = std::stod(args.value());
    else if (o == "--reference-accuracy") referenceAccuracy = std::stod(args.value());
    else if (o == "--integrators") integrators = bench::splitList(args.value());
    else if (o == "--grf") setup.grf = true;
    else if (o == "--ik") setup.ik = args.value();
    else if (o == "--t0") setup.t0 = std::stod(args.value());
    else if (o == "--no-split") split = false;
    else if (o == "--hold-pelvis") setup.holdPelvis = true;
    else if (o == "--paths") pathsFile = args.value();
    else if (o == "--jacobian-reuse") gJacobianReuse = std::stol(args.value());
    else if (o == "--settle") setup.settle = std::stod(args.value());
    else if (o == "--hold") setup.hold = bench::splitList(args.value());
    else if (o == "--max-order") gMaxOrder = std::stoi(args.value());
    else if (o == "--stab-lim-det") gStabLimDet = true;
    else {
      std::fprintf(stderr, "dm_gait_bench: unknown option %s (see the top of bench/dm_gait/dm_gait_bench.cpp)\n", o.c_str());
      return 2;
    }
  }
  bench::ModelRegistry loaded({"opensim_basics", "contact", "ligaments", "muscles"});
  const Case whole = makeCase(loaded, setup, {});
  if (!pathsFile.empty()) {
    pathLengths(whole, pathsFile);
    return 0;
  }
  std::printf("DM forward dynamics, %g s from t = %g s (%s, %s%s, settled %g s), reports every %g s; %s\n", duration, whole.s0.getTime(),
              setup.grf ? "og1 ground reactions" : "no ground reactions: falling under gravity",
              setup.ik.empty() ? "default pose at rest" : "IK pose and speeds", setup.holdPelvis ? ", pelvis held" : "", setup.settle, report,
              bench::cpuModel().c_str());
  std::printf("states: %d q, %d u, %d z\n", whole.s0.getNQ(), whole.s0.getNU(), whole.s0.getNZ());
  std::printf("held (locked at the start):");
  for (const std::string& name : setup.hold) std::printf(" %s", name.c_str());
  std::printf("%s; CVODE max order %d (0: 5), stability-limit detection %s\n", setup.hold.empty() ? " none" : "", gMaxOrder,
              gStabLimDet ? "on" : "off");

  // The reference for the accuracy check (--reference-accuracy 0: none).
  Run reference;
  // No smallest step: at 1e-6 with the default 1e-8 s CVODE stopped at a kink of the data (og1's ground reactions).
  if (referenceAccuracy > 0) reference = simulate(whole, "CVODE", referenceAccuracy, duration, report, 0.0, false);
  std::printf("reference: CVODE at accuracy %g: %ld steps, %.1f s wall%s%s\n", referenceAccuracy, reference.steps, reference.wall,
              reference.failure.empty() ? "" : ", FAILED: ", reference.failure.c_str());

  RhsCost full, without[3];
  if (split) {
    full = rhsCost(whole);
    const std::vector<std::string> skips[3] = {listOf(kContactTypes, 2), listOf(kLigamentTypes, 2), listOf(kMuscleTypes, 1)};
    std::vector<std::string> contactSkip = skips[0];
    contactSkip.push_back("Smith2018ContactMesh");
    for (int k = 0; k < 3; ++k) without[k] = rhsCost(makeCase(loaded, setup, k == 0 ? contactSkip : skips[k]));
    std::printf("one right-hand side [ms], new positions / speeds only: whole %.3f / %.3f; contact %.3f / %.3f, ligaments %.3f / %.3f, "
                "muscles %.3f / %.3f\n",
                1e3 * full.newQ, 1e3 * full.sameQ, 1e3 * (full.newQ - without[0].newQ), 1e3 * (full.sameQ - without[0].sameQ),
                1e3 * (full.newQ - without[1].newQ), 1e3 * (full.sameQ - without[1].sameQ), 1e3 * (full.newQ - without[2].newQ),
                1e3 * (full.sameQ - without[2].sameQ));
  }

  std::printf("one pressure-map frame (VTP of every contact, written at a report): %.1f ms CPU\n", 1e3 * vtpFrameSeconds(whole));
  std::printf("\n| integrator | accuracy | steps | rhs (new q) | Jacobians (their rhs) | Newton it. / fails | wall [s] | CPU [s] | "
              "contact | ligaments | muscles | integration | max |F - F_ref| [N] (BW) |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& kind : integrators) {
    const Run r = simulate(whole, kind, accuracy, duration, report);
    double maxDiff = 0;
    for (std::size_t k = 0; k < std::min(r.force.size(), reference.force.size()); ++k)
      maxDiff = std::max(maxDiff, std::abs(r.force[k] - reference.force[k]));
    const long other = r.rhs - r.rhsNewQ;
    auto part = [&](const RhsCost& w) { return r.rhsNewQ * (full.newQ - w.newQ) + other * (full.sameQ - w.sameQ); };
    const double contact = part(without[0]), ligaments = part(without[1]), muscles = part(without[2]);
    const double rest = r.cpu - contact - ligaments - muscles;
    char jac[64] = "-", newton[64] = "-";
    if (r.isCvode) {
      std::snprintf(jac, sizeof jac, "%ld (%ld)", r.cvode.jacobianEvaluations, r.cvode.rhsForJacobians);
      std::snprintf(newton, sizeof newton, "%ld / %ld", r.cvode.newtonIterations, r.cvode.newtonFailures);
    }
    auto pct = [&](double x) { return split ? 100 * x / r.cpu : 0.0; };
    std::printf("| %s | %g | %ld | %ld (%ld) | %s | %s | %.2f | %.2f | %.0f %% | %.0f %% | %.0f %% | %.0f %% | %.3g (%.2g) |%s%s\n", kind.c_str(),
                accuracy, r.steps, r.rhs, r.rhsNewQ, jac, newton, r.wall, r.cpu, pct(contact), pct(ligaments), pct(muscles), pct(rest),
                maxDiff, maxDiff / whole.bodyWeight, r.failure.empty() ? "" : " FAILED: ", r.failure.c_str());
    if (r.isCvode) {  // which variables limit CVODE's step (largest weighted local error at the reports)
      const std::vector<long>& counts = r.cvode.largestErrorCounts;
      std::vector<int> order(counts.size());
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = int(i);
      std::sort(order.begin(), order.end(), [&](int a, int b) { return counts[a] > counts[b]; });
      std::printf("|  | step limited by (reports):");
      for (std::size_t k = 0; k < std::min<std::size_t>(5, order.size()) && counts[order[k]] > 0; ++k)
        std::printf(" %s (%ld)", variableName(whole, order[k]).c_str(), counts[order[k]]);
      std::printf("; error test failures %ld, stability order reductions %ld, last order %d, last step %.2g s |\n", r.cvode.errorTestFailures,
                  r.cvode.stabilityOrderReductions, r.cvode.lastOrder, r.cvode.lastStep);
      // The figures of bench/README.md's table: CPU per 10 ms of simulated time and its extrapolation to a gait cycle
      // (og1's right cycle, 2.4067 -> 3.5817 s: 1.175 s).
      std::printf("|  | CPU per 10 ms simulated: %.2f s; per 1.175 s cycle at this rate: %.0f s (%.1f min) |\n", r.cpu * 0.01 / duration,
                  r.cpu * 1.175 / duration, r.cpu * 1.175 / duration / 60);
    }
  }
  std::printf("\nreference F [N] at the reports:");
  for (double f : reference.force) std::printf(" %.1f", f);
  std::printf("\nF: |force| on the tibial insert (knee_contact) at each report; reference peak %.0f N; body weight %.0f N\n",
              reference.force.empty() ? 0.0 : *std::max_element(reference.force.begin(), reference.force.end()), whole.bodyWeight);
  return 0;
}
