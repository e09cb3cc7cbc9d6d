#include "geometry/ElasticFoundation.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace kneesim::geometry {

double confinedModulus(const ElasticMaterial& m) {
  if (!(m.youngsModulus > 0) || !std::isfinite(m.youngsModulus))
    throw std::invalid_argument("ElasticMaterial: youngsModulus must be > 0 [Pa], got " +
                                std::to_string(m.youngsModulus));
  if (!(m.poissonsRatio > -1 && m.poissonsRatio < 0.5))
    throw std::invalid_argument("ElasticMaterial: poissonsRatio must be in (-1, 0.5), got " +
                                std::to_string(m.poissonsRatio));
  const double nu = m.poissonsRatio;
  return (1 - nu) * m.youngsModulus / ((1 + nu) * (1 - 2 * nu));
}

}  // namespace kneesim::geometry
