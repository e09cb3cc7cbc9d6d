#include "muscles/FixedWidthPennation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace kneesim::muscles {

FixedWidthPennation::FixedWidthPennation(const FixedWidthPennationParameters& p) {
  const double halfPi = 2.0 * std::atan(1.0);
  if (!(p.optimal_fiber_length > 0.0))
    throw std::invalid_argument("optimal_fiber_length must be > 0 m, got " + std::to_string(p.optimal_fiber_length));
  if (!(p.maximum_pennation_angle > 0.0 && p.maximum_pennation_angle <= halfPi))
    throw std::invalid_argument("maximum_pennation_angle must be in (0, pi/2] rad, got " +
                                std::to_string(p.maximum_pennation_angle));
  if (!(p.pennation_angle_at_optimal >= 0.0 && p.pennation_angle_at_optimal < p.maximum_pennation_angle))
    throw std::invalid_argument("pennation_angle must be in [0, maximum_pennation_angle) rad (below 90 deg), got " +
                                std::to_string(p.pennation_angle_at_optimal));
  if (!(p.minimum_fiber_length_floor >= 0.0))
    throw std::invalid_argument("minimum fiber length must be >= 0 m, got " +
                                std::to_string(p.minimum_fiber_length_floor));
  height_ = p.optimal_fiber_length * std::sin(p.pennation_angle_at_optimal);
  minimumFiberLength_ = std::max(p.minimum_fiber_length_floor, height_ / std::sin(p.maximum_pennation_angle));
}

double FixedWidthPennation::fiberLength(double muscleTendonLength, double tendonLength) const {
  const double along = muscleTendonLength - tendonLength;
  if (!(along > 0.0)) return minimumFiberLength_;
  return std::max(minimumFiberLength_, std::hypot(height_, along));
}

double FixedWidthPennation::pennationAngle(double fiberLength) const {
  return std::asin(std::clamp(height_ / std::max(fiberLength, minimumFiberLength_), 0.0, 1.0));
}

double FixedWidthPennation::cosPennation(double fiberLength) const {
  const double l = std::max(fiberLength, minimumFiberLength_);
  if (!(l > 0.0)) return 1.0;  // h = 0 and no floor: a parallel-fibred muscle of zero length
  return std::sqrt(std::max(0.0, l * l - height_ * height_)) / l;
}

double FixedWidthPennation::fiberLengthAlongTendon(double fiberLength) const {
  const double l = std::max(fiberLength, minimumFiberLength_);
  return std::sqrt(std::max(0.0, l * l - height_ * height_));
}

double FixedWidthPennation::fiberVelocity(double fiberLength, double alongTendonVelocity) const {
  return cosPennation(fiberLength) * alongTendonVelocity;
}

double FixedWidthPennation::pennationAngularVelocity(double fiberLength, double fiberVelocity) const {
  const double c = cosPennation(fiberLength);
  const double l = std::max(fiberLength, minimumFiberLength_);
  if (!(l > 0.0) || !(c > 0.0)) return 0.0;
  return -(height_ / (l * c)) * fiberVelocity / l;
}

}  // namespace kneesim::muscles
