#include "PassiveMechanicsTool.h"

#include "tools/QuasiStaticSettler.h"
#include "ReportWriter.h"
#include "io/StorageStreamWriter.h"
#include "io/TextStreamWriter.h"
#include "io/WholeFile.h"
#include "model/Model.h"
#include "tools/ForceOutputs.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <sstream>

namespace kneesim::knee {

namespace fs = std::filesystem;

namespace {

// When a settle did not converge, substeps from the last settled state keep the settler inside its basin: 4, then
// 16 (apply(state, f) sets the load or coordinate to the fraction f in (0, 1] of the way; each try ends at f = 1).
// The state keeps whichever pose has the smallest residual, relative to the tolerances, with its own result.
void retryInSubsteps(const QuasiStaticSettler& settler, const LoadFunction& loads,
                     const SimTK::State& from, SimTK::State& s, SettleResult& r,
                     const std::function<void(SimTK::State&, double)>& apply) {
  const SettlerOptions& o = settler.options();
  auto worst = [&](const SettleResult& x) {
    return std::max(x.maxForceResidual / o.forceTolerance, x.maxMomentResidual / o.momentTolerance);
  };
  for (int substeps : {4, 16}) {
    if (r.converged) return;
    SimTK::State retry = from;
    SettleResult rr;
    for (int sub = 1; sub <= substeps; ++sub) {
      apply(retry, static_cast<double>(sub) / substeps);
      rr = settler.settle(retry, loads);
    }
    if (rr.converged || worst(rr) < worst(r)) {
      s = retry;
      r = rr;
    }
  }
}

// "90", "0.87": numbers for log lines, without std::to_string's six fixed decimals.
std::string shortNumber(double x) {
  std::ostringstream out;
  out << std::setprecision(4) << x;
  return out.str();
}

constexpr double kDeg = M_PI / 180.0;

const SimTK::MobilizedBody* findBody(const Model& model, const std::string& name) {
  if (name.empty()) return nullptr;
  for (const Body* b : model.bodies())
    if (b->name() == name) return &model.buildContext().mobilizedBody(*b);
  throw InputError("PassiveMechanicsTool: the model has no body '" + name + "'");
}

// Far more frames than a flexion sweep needs (0-180 deg at 0.001 deg); above it the step is a typo, and the
// frame count would overflow.
constexpr int kMaxFlexionFrames = 200000;

bool isRotational(const Coordinate& c) { return c.motionType() != Coordinate::MotionType::Translational; }

}  // namespace

void PassiveMechanicsTool::validate(DiagnosticList& out) const {
  if (!(flexionStep() > 0) || !std::isfinite(flexionStep())) out.error(flexionStep.location(), describe() + ": flexion_step must be > 0", "e.g. 5");
  if (!std::isfinite(flexionStart()) || !std::isfinite(flexionEnd()))
    out.error(locationOf(flexionEnd), describe() + ": flexion_start and flexion_end must be finite [deg]");
  else if (flexionEnd() < flexionStart()) out.error(flexionEnd.location(), describe() + ": flexion_end must be >= flexion_start");
  else if (flexionStep() > 0 && (flexionEnd() - flexionStart()) / flexionStep() > kMaxFlexionFrames)
    out.error(flexionStep.location(), describe() + ": flexion_step " + flexionStep.text() + " deg from " + flexionStart.text() + " to " + flexionEnd.text() +
                                          " deg would make more than " + std::to_string(kMaxFlexionFrames) + " quasi-static frames",
              "use a step of 0.1 deg or more");
  if (laxityLoadSteps() < 1) out.error(laxityLoadSteps.location(), describe() + ": laxity_load_steps must be >= 1");
  if (!(forceTolerance() > 0)) out.error(forceTolerance.location(), describe() + ": force_tolerance must be > 0");
  if (!(momentTolerance() > 0)) out.error(momentTolerance.location(), describe() + ": moment_tolerance must be > 0");
  if (maxIterations() < 1) out.error(maxIterations.location(), describe() + ": max_iterations must be >= 1");
  if (quadricepsForce() < 0) out.error(quadricepsForce.location(), describe() + ": quadriceps_force must be >= 0");
}

void PassiveMechanicsTool::run(Registry& registry, PluginLoader& pluginLoader, const ToolOptions& options) {
  const auto wallStart = std::chrono::steady_clock::now();
  const std::string modelPath = resolve(modelFile());
  const std::unique_ptr<Model> built = loadAndBuildModel(registry, pluginLoader, options);
  Model& model = *built;

  // Coordinates and bodies.
  const Coordinate* flexion = model.findCoordinate(flexionCoordinate());
  if (!flexion) throw InputError(flexionCoordinate.location().str() + ": flexion_coordinate '" + flexionCoordinate() + "' is not in " + modelPath);
  std::vector<const Coordinate*> free;
  for (const auto& name : freeCoordinates()) {
    const Coordinate* c = model.findCoordinate(name);
    if (!c) throw InputError(freeCoordinates.location().str() + ": free_coordinates: '" + name + "' is not in " + modelPath);
    free.push_back(c);
  }
  const SimTK::MobilizedBody* tibia = findBody(model, tibiaBody());
  const SimTK::MobilizedBody* femur = findBody(model, femurBody());
  const SimTK::MobilizedBody* patella = findBody(model, patellaBody());

  // The loads of one settle: quadriceps tension, compression, and the laxity test load.
  struct TestLoad {
    SimTK::Vec3 force_T{0}, torque_T{0};  // in the tibia frame
  };
  TestLoad test;
  const SimTK::Vec3 pQuadFemur = toVec3(quadricepsOrigin()), pQuadPatella = toVec3(quadricepsInsertion());
  const LoadFunction loads = [&](const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& F) {
    if (patella && femur && quadricepsForce() > 0) {
      const SimTK::Vec3 a = patella->findStationLocationInGround(s, pQuadPatella), b = femur->findStationLocationInGround(s, pQuadFemur);
      patella->applyForceToBodyPoint(s, pQuadPatella, quadricepsForce() * (b - a).normalize(), F);
    }
    const SimTK::Rotation& R_GT = tibia->getBodyRotation(s);
    tibia->applyForceToBodyPoint(s, SimTK::Vec3(0), R_GT * (test.force_T + SimTK::Vec3(0, tibialCompression(), 0)), F);
    tibia->applyBodyTorque(s, R_GT * test.torque_T, F);
  };
  SettlerOptions settlerOptions;
  settlerOptions.forceTolerance = forceTolerance();
  settlerOptions.momentTolerance = momentTolerance();
  settlerOptions.maxIterations = maxIterations();
  const QuasiStaticSettler settler(model, free, settlerOptions);
  // The drawer test's settler: the free coordinates less those the test holds (drawer_fixed_coordinates).
  std::vector<const Coordinate*> drawerFree;
  for (const Coordinate* c : free)
    if (std::find(drawerFixedCoordinates().begin(), drawerFixedCoordinates().end(), c->name()) == drawerFixedCoordinates().end())
      drawerFree.push_back(c);
  for (const auto& name : drawerFixedCoordinates())
    if (!model.findCoordinate(name) || std::none_of(free.begin(), free.end(), [&](const Coordinate* c) { return c->name() == name; }))
      throw InputError(drawerFixedCoordinates.location().str() + ": drawer_fixed_coordinates: '" + name + "' is not one of free_coordinates");
  const QuasiStaticSettler drawerSettler(model, drawerFree, settlerOptions);

  // Outputs of every force.
  const ForceOutputs forceOutputs(model);
  const std::vector<std::string>& outputLabels = forceOutputs.labels();
  auto computeOutputs = [&](const SimTK::State& s) {
    std::vector<double> row;
    forceOutputs.compute(s, row);
    return row;
  };

  const std::string outDir = createResultsDirectory(options);
  const std::string stem = name().empty() ? "passive_flexion" : name();
  const std::string base = (fs::path(outDir) / stem).string();

  // 1. Passive flexion.
  ReportData report;
  report.title = stem;
  report.modelFile = modelPath;
  report.outputLabels = outputLabels;
  for (const Coordinate* c : free) report.freeNames.push_back(c->name()), report.freeRotational.push_back(isRotational(*c));
  report.forceTolerance = forceTolerance();
  report.momentTolerance = momentTolerance();
  report.quadricepsForce = patella ? quadricepsForce() : 0;
  report.tibialCompression = tibialCompression();

  std::vector<std::string> kinLabels{"time", flexion->name()};
  for (const Coordinate* c : free) kinLabels.push_back(c->name());
  io::StreamWriterOptions kinOptions;
  kinOptions.name = stem + "_kinematics";
  kinOptions.inDegrees = true;
  kinOptions.description = {"Passive flexion, quasi-static. time = knee flexion [deg]; rotations in degrees, translations in metres."};
  io::StorageStreamWriter kinWriter(base + "_kinematics.sto", kinLabels, kinOptions);
  std::vector<std::string> outLabels{"time"};
  outLabels.insert(outLabels.end(), outputLabels.begin(), outputLabels.end());
  io::StreamWriterOptions outOptions;
  outOptions.name = stem + "_outputs";
  outOptions.description = {"Force outputs (SI) at each quasi-static frame. time = knee flexion [deg]."};
  io::StorageStreamWriter outWriter(base + "_outputs.sto", outLabels, outOptions);
  // Per frame, each row whole: a killed run keeps the rows of the frames it finished, a failed write is reported.
  io::TextStreamWriter conv(base + "_convergence.csv");
  conv.write("flexion_deg,converged,iterations,residual_evaluations,max_force_residual_N,max_moment_residual_Nm,message\n");

  SimTK::State s = model.initialState();
  std::vector<SimTK::State> frameStates;
  const int frames = static_cast<int>(std::floor((flexionEnd() - flexionStart()) / flexionStep() + 1e-9)) + 1;
  for (int k = 0; k < frames; ++k) {
    const double angle = flexionStart() + k * flexionStep();
    model.setCoordinateValue(s, *flexion, angle * kDeg);
    SettleResult r = settler.settle(s, loads);
    if (k > 0) {
      const double previous = angle - flexionStep();
      retryInSubsteps(settler, loads, frameStates.back(), s, r, [&](SimTK::State& st, double fraction) {
        model.setCoordinateValue(st, *flexion, (previous + flexionStep() * fraction) * kDeg);
      });
    }
    (void)settler.residual(s, loads);  // realize the final pose at Dynamics
    FrameRecord rec;
    rec.flexionDeg = angle;
    rec.result = r;
    for (const Coordinate* c : free) rec.freeValues.push_back(model.coordinateValue(s, *c));
    rec.outputs = computeOutputs(s);
    report.frames.push_back(rec);
    frameStates.push_back(s);

    std::vector<double> kin{angle};
    for (std::size_t i = 0; i < free.size(); ++i) kin.push_back(isRotational(*free[i]) ? rec.freeValues[i] / kDeg : rec.freeValues[i]);
    kinWriter.appendRow(angle, kin);
    outWriter.appendRow(angle, rec.outputs);
    // A frame costs a quasi-static solve: hand each one to the OS, so a killed run keeps every frame it finished.
    kinWriter.flush();
    outWriter.flush();
    std::ostringstream convRow;
    convRow << angle << "," << (r.converged ? "yes" : "NO") << "," << r.iterations << "," << r.residualEvaluations << "," << r.maxForceResidual << ","
            << r.maxMomentResidual << ",\"" << r.message << "\"\n";
    conv.write(convRow.str());
    if (!r.converged)
      options.say("  WARNING: flexion " + shortNumber(angle) + " deg did not converge (" + r.message + "; max residual " +
                  shortNumber(r.maxForceResidual) + " N, " + shortNumber(r.maxMomentResidual) + " N m)");
    else if (!options.quiet)
      options.say("  flexion " + std::to_string(static_cast<int>(std::lround(angle))) + " deg: converged in " + std::to_string(r.iterations) +
                  " iterations");
  }
  kinWriter.close();
  outWriter.close();
  conv.close();

  // 2. Laxity tests.
  std::ostringstream lax;  // written whole when the tests are done (io::writeWholeFile)
  // Every force magnitude (ligament bundles, contacts: the ".force" outputs) at each laxity point, so that the
  // restraint that carries a test load can be read off the file.
  std::vector<std::size_t> forceColumns;
  lax << "test,flexion_deg,load,load_units,adduction_deg,internal_rotation_deg,anterior_mm,converged,max_force_residual_N,max_moment_residual_Nm";
  for (std::size_t i = 0; i < outputLabels.size(); ++i)
    if (outputLabels[i].size() > 6 && outputLabels[i].compare(outputLabels[i].size() - 6, 6, ".force") == 0) {
      forceColumns.push_back(i);
      lax << "," << outputLabels[i] << "_N";
    }
  lax << "\n";
  const SimTK::Vec3 ex(1, 0, 0), ey(0, 1, 0);
  struct Test {
    std::string name, units;
    double magnitude;
    bool isForce;
    SimTK::Vec3 axis;
    const QuasiStaticSettler* settler;
  };
  std::vector<Test> tests = {{"anterior-posterior", "N", anteriorForce(), true, ex, &settler},
                             {"varus-valgus", "N m", varusMoment(), false, ex, &settler},
                             {"internal-external", "N m", internalMoment(), false, ey, &settler}};
  // The drawer again with drawer_fixed_coordinates held at their unloaded values (an apparatus that holds the foot).
  if (!drawerFixedCoordinates().empty()) tests.insert(tests.begin() + 1, {"anterior-posterior-held", "N", anteriorForce(), true, ex, &drawerSettler});
  const Coordinate* add = model.findCoordinate("knee_add_r");
  const Coordinate* rot = model.findCoordinate("knee_rot_r");
  for (double angle : laxityFlexionAngles()) {
    // Start from the nearest passive-flexion frame.
    std::size_t nearest = 0;
    for (std::size_t k = 0; k < report.frames.size(); ++k)
      if (std::abs(report.frames[k].flexionDeg - angle) < std::abs(report.frames[nearest].flexionDeg - angle)) nearest = k;
    SimTK::State baseline = frameStates.empty() ? model.initialState() : frameStates[nearest];
    model.setCoordinateValue(baseline, *flexion, angle * kDeg);
    test = TestLoad{};
    const SettleResult r0 = settler.settle(baseline, loads);
    if (!r0.converged) options.say("  WARNING: laxity baseline at " + shortNumber(angle) + " deg did not converge (" + r0.message + ")");
    model.system().realize(baseline, SimTK::Stage::Position);
    const SimTK::Vec3 p0 = tibia->getBodyOriginLocation(baseline);
    const double add0 = add ? model.coordinateValue(baseline, *add) : 0, rot0 = rot ? model.coordinateValue(baseline, *rot) : 0;
    for (const Test& t : tests) {
      LaxityCurve curve;
      curve.test = t.name;
      curve.units = t.units;
      curve.flexionDeg = angle;
      for (int sign : {-1, 1}) {
        SimTK::State st = baseline;
        double previousLoad = 0;
        for (int step = (sign < 0 ? 1 : 0); step <= laxityLoadSteps(); ++step) {
          const double load = sign * t.magnitude * step / laxityLoadSteps();
          auto applyLoad = [&](double value) {
            test = TestLoad{};
            (t.isForce ? test.force_T : test.torque_T) = value * t.axis;
          };
          const SimTK::State before = st;
          applyLoad(load);
          SettleResult r = t.settler->settle(st, loads);
          if (step > 0)
            retryInSubsteps(*t.settler, loads, before, st, r, [&](SimTK::State&, double fraction) {
              applyLoad(previousLoad + (load - previousLoad) * fraction);
            });
          previousLoad = load;
          model.system().realize(st, SimTK::Stage::Position);
          const SimTK::Vec3 d_T = ~tibia->getBodyRotation(st) * (tibia->getBodyOriginLocation(st) - p0);
          LaxityPoint pt;
          pt.load = load;
          pt.adductionDeg = add ? (model.coordinateValue(st, *add) - add0) / kDeg : 0;
          pt.internalDeg = rot ? (model.coordinateValue(st, *rot) - rot0) / kDeg : 0;
          pt.anteriorMm = d_T[0] * 1000;
          pt.converged = r.converged;
          curve.points.push_back(pt);
          lax << t.name << "," << angle << "," << load << "," << t.units << "," << pt.adductionDeg << "," << pt.internalDeg << "," << pt.anteriorMm << ","
              << (r.converged ? "yes" : "NO") << "," << r.maxForceResidual << "," << r.maxMomentResidual;
          if (!forceColumns.empty()) {
            (void)settler.residual(st, loads);  // realize the settled pose at Dynamics for the outputs
            const std::vector<double> row = computeOutputs(st);
            for (std::size_t i : forceColumns) lax << "," << row[i];
          }
          lax << "\n";
          if (!r.converged)
            options.say("  WARNING: laxity " + t.name + " at " + shortNumber(angle) + " deg, load " + shortNumber(load) + " " + t.units +
                        " did not converge (" + r.message + "; max residual " + shortNumber(r.maxForceResidual) + " N, " +
                        shortNumber(r.maxMomentResidual) + " N m)");
        }
        if (sign < 0) std::reverse(curve.points.begin(), curve.points.end());
      }
      report.laxity.push_back(curve);
    }
    options.say("  laxity tests at " + std::to_string(static_cast<int>(std::lround(angle))) + " deg done");
  }
  io::writeWholeFile(base + "_laxity.csv", lax.str());

  report.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  const std::string html = writeReport(report, outDir, stem);
  {
    // The validation table as data (batch studies collect its model column: batch Metric statistic row).
    auto cell = [](const std::string& text) {
      std::string q = "\"";
      for (char c : text) q += c == '"' ? std::string("\"\"") : std::string(1, c);
      return q + "\"";
    };
    std::ostringstream v;
    v << "quantity,model,published,within,source\n";
    for (const auto& c : knee::validate(report))
      v << cell(c.quantity) << "," << cell(c.model) << "," << cell(c.published) << "," << (c.pass ? "yes" : "no") << "," << cell(c.source) << "\n";
    io::writeWholeFile(base + "_validation.csv", v.str());
  }
  int failed = 0;
  for (const auto& f : report.frames) failed += f.result.converged ? 0 : 1;
  options.say("passive mechanics: " + std::to_string(report.frames.size()) + " flexion frames (" + std::to_string(failed) + " not converged), " +
              std::to_string(report.laxity.size()) + " laxity curves, " + std::to_string(report.wallSeconds) + " s");
  options.say("report: " + html);
}

}  // namespace kneesim::knee
