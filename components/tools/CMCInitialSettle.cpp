#include "tools/CMCInitialSettle.h"

#include "framework/Diagnostics.h"
#include "framework/SourceLocation.h"
#include "model/Model.h"

#include <chrono>
#include <cmath>
#include <sstream>

namespace kneesim {

SettlerOptions initialSettleOptions() {
  SettlerOptions o;
  o.forceTolerance = 0.1;    // [N] (header: against ~700 N of body-weight loads)
  o.momentTolerance = 0.01;  // [N m]
  o.maxIterations = 100;     // a millimetre out of contact takes ~10 steps of the settler's 2 mm limit; 100 leaves room for stalls
  return o;
}

InitialSettleReport settleInitialFreeCoordinates(const Model& model, SimTK::State& s, const std::vector<std::size_t>& free,
                                                 const SettlerOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const auto coords = model.coordinates();
  InitialSettleReport report;
  std::vector<const Coordinate*> settled;
  for (std::size_t i : free) {
    const Coordinate* c = coords.at(i);
    if (c->locked()) {
      report.locked.push_back(c->name());
      continue;
    }
    settled.push_back(c);
    report.names.push_back(c->name());
    report.rotational.push_back(c->motionType() != Coordinate::MotionType::Translational);
    report.before.push_back(model.coordinateValue(s, *c));
  }
  if (settled.empty()) return report;

  // Speeds are zero for the settle (the settler's residual sets u = 0); kept to restore the held coordinates'.
  const SimTK::Vector u = s.getU();
  QuasiStaticSettler settler(model, settled, options);
  // The muscles' fibre lengths in equilibrium with their paths at every trial pose (header: a held fibre length
  // makes the tendon a stiff spring on the knee's motion).
  if (!model.auxiliaryStates().empty()) settler.setPoseHook([&model](SimTK::State& st) { model.equilibrateAuxiliaryStates(st); });
  report.residualBefore = settler.residual(s, nullptr);
  report.result = settler.settle(s, nullptr);
  report.residualAfter = settler.residual(s, nullptr);  // also leaves the fibre lengths in equilibrium with the settled pose
  for (const Coordinate* c : settled) report.after.push_back(model.coordinateValue(s, *c));

  // Every speed back but the free coordinates' (zero: header).
  s.updU() = u;
  for (const Coordinate* c : settled) model.setCoordinateSpeed(s, *c, 0);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

std::string InitialSettleReport::text() const {
  std::ostringstream out;
  if (names.empty()) {
    out << "initial settle: no free coordinate to settle";
  } else {
    out << "initial settle of the free coordinates at initial_time (quasi-static, others held at the desired kinematics): "
        << (result.converged ? "converged" : "NOT converged (" + result.message + "; the pose of least residual is kept)") << ", "
        << result.iterations << " iterations, " << result.residualEvaluations << " residual evaluations, " << seconds << " s; largest residual "
        << result.maxForceResidual << " N, " << result.maxMomentResidual << " N m";
  }
  if (!locked.empty()) {
    out << "\ninitial settle: locked in the model, left alone:";
    for (const std::string& n : locked) out << " " << n;
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    const double k = rotational[i] ? 180 / SimTK::Pi : 1e3;
    const char* unit = rotational[i] ? " deg" : " mm";
    const char* force = rotational[i] ? " N m" : " N";
    out << "\n  " << names[i] << ": " << before[i] * k << " -> " << after[i] * k << unit << " (moved " << (after[i] - before[i]) * k << unit
        << "), residual " << residualBefore[i] << " -> " << residualAfter[i] << force;
  }
  return out.str() + "\n";
}

std::vector<std::size_t> coordinateIndices(const Model& model, const std::vector<std::string>& names, const SourceLocation& where,
                                           const std::string& property) {
  const auto coords = model.coordinates();
  std::vector<std::size_t> out;
  for (const std::string& name : names) {
    std::size_t i = 0;
    while (i < coords.size() && coords[i]->name() != name) ++i;
    if (i == coords.size())
      throw InputError(where.str() + ": <" + property + "> names coordinate '" + name + "', which the model " + model.name() +
                       " lacks; list coordinates of the model (space-separated)");
    out.push_back(i);
  }
  return out;
}

}  // namespace kneesim
