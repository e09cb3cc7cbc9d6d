#pragma once
// Which integrator advances a forward simulation, and its names as setup files and the command line
// give them. No Simbody here, so that tools and the host can name the choice cheaply.
//   RungeKuttaMerson  Simbody's explicit, error-controlled RK 4(5)
//   CPodes            Simbody's wrapper of CPODES, BDF + Newton
//   CVODE             SUNDIALS CVODE 6, BDF + Newton + dense LU
#include <string>
#include <vector>

namespace kneesim::simulation {

enum class IntegratorKind { RungeKuttaMerson, CPodes, CVODE };

// Case-insensitive, surrounding white space ignored. Accepts "RungeKuttaMerson",
// "CPodes" and "CVODE". Anything else (including OpenSim integrator names that
// KneeSim does not provide, e.g. "SemiExplicitEuler2") throws std::invalid_argument
// whose message lists the valid names.
IntegratorKind parseIntegratorKind(const std::string& name);
std::string toString(IntegratorKind kind);
const std::vector<std::string>& validIntegratorNames();
// Whether `name` (any case, trimmed) is one of OpenSim's integrators that KneeSim does not provide
// (ExplicitEuler, RungeKutta2, SemiExplicitEuler2, ...): users of OpenSim setup files are told so.
bool isOpenSimOnlyIntegrator(const std::string& name);

}  // namespace kneesim::simulation
