#include "muscles/FirstOrderActivation.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace kneesim::muscles {

void validateActivation(const FirstOrderActivationParameters& p) {
  if (!(p.activation_time_constant > 0.0))
    throw std::invalid_argument("activation_time_constant must be > 0 s, got " +
                                std::to_string(p.activation_time_constant));
  if (!(p.deactivation_time_constant > 0.0))
    throw std::invalid_argument("deactivation_time_constant must be > 0 s, got " +
                                std::to_string(p.deactivation_time_constant));
  if (!(p.minimum_activation >= 0.0 && p.minimum_activation < 1.0))
    throw std::invalid_argument("minimum_activation must be in [0, 1), got " + std::to_string(p.minimum_activation));
}

double activationRate(const FirstOrderActivationParameters& p, double excitation, double activation) {
  const double u = std::clamp(excitation, p.minimum_activation, 1.0);
  const double a = std::clamp(activation, p.minimum_activation, 1.0);
  const double tau = (u > a) ? p.activation_time_constant * (0.5 + 1.5 * a)
                             : p.deactivation_time_constant / (0.5 + 1.5 * a);
  return (u - a) / tau;
}

}  // namespace kneesim::muscles
