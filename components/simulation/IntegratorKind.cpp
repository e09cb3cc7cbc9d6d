#include "simulation/IntegratorKind.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace kneesim::simulation {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

std::string joinedNames() {
  std::string out;
  for (const auto& n : validIntegratorNames()) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

bool isOpenSimOnlyIntegrator(const std::string& name) {
  // OpenSim's Manager offers these too; users coming from OpenSim setup files
  // deserve to be told they are known but not provided, rather than "unknown".
  static const char* const names[] = {"expliciteuler",      "rungekutta2",       "rungekutta3",
                                      "rungekuttafeldberg", "semiexpliciteuler", "semiexpliciteuler2",
                                      "verlet"};
  const std::string key = lower(trim(name));
  for (const char* n : names)
    if (key == n) return true;
  return false;
}

const std::vector<std::string>& validIntegratorNames() {
  static const std::vector<std::string> names{"RungeKuttaMerson", "CPodes", "CVODE"};
  return names;
}

std::string toString(IntegratorKind kind) {
  switch (kind) {
    case IntegratorKind::RungeKuttaMerson: return "RungeKuttaMerson";
    case IntegratorKind::CPodes: return "CPodes";
    case IntegratorKind::CVODE: return "CVODE";
  }
  return "unknown";
}

IntegratorKind parseIntegratorKind(const std::string& name) {
  const std::string key = lower(trim(name));
  if (key == "rungekuttamerson") return IntegratorKind::RungeKuttaMerson;
  if (key == "cpodes") return IntegratorKind::CPodes;
  if (key == "cvode") return IntegratorKind::CVODE;
  if (isOpenSimOnlyIntegrator(key))
    throw std::invalid_argument("integrator '" + name +
                                "' is an OpenSim integrator that KneeSim does not provide; "
                                "valid names are: " + joinedNames());
  throw std::invalid_argument("unknown integrator '" + name + "'; valid names are: " +
                              joinedNames());
}

}  // namespace kneesim::simulation
