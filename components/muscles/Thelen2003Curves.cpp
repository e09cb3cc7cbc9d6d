#include "muscles/Thelen2003Curves.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace kneesim::muscles {
namespace {

constexpr double kToeForce = 0.33;  // F_toe (Thelen 2003, Eq. 5)
constexpr double kToeShape = 3.0;   // k_toe (Thelen 2003, Eq. 5)

const Thelen2003CurveParameters& validated(const Thelen2003CurveParameters& p) {
  const auto positive = [](double v, const char* name) {
    if (!(v > 0.0))
      throw std::invalid_argument(std::string("Thelen2003Muscle: ") + name + " must be > 0, got " + std::to_string(v));
  };
  positive(p.FmaxTendonStrain, "FmaxTendonStrain");
  positive(p.FmaxMuscleStrain, "FmaxMuscleStrain");
  positive(p.KshapeActive, "KshapeActive");
  positive(p.KshapePassive, "KshapePassive");
  positive(p.Af, "Af");
  if (!(p.Flen > 1.0))
    throw std::invalid_argument("Thelen2003Muscle: Flen must be > 1, got " + std::to_string(p.Flen));
  if (!(p.fv_linear_extrap_threshold * p.Flen > 1.0 && p.fv_linear_extrap_threshold < 1.0))
    throw std::invalid_argument("Thelen2003Muscle: fv_linear_extrap_threshold must be in (1/Flen, 1), got " +
                                std::to_string(p.fv_linear_extrap_threshold));
  return p;
}

}  // namespace

Thelen2003Curves::Thelen2003Curves(const Thelen2003CurveParameters& parameters) : p_(validated(parameters)) {
  const double e0 = p_.FmaxTendonStrain;
  const double e3 = std::exp(3.0);
  eToe_ = 99.0 * e0 * e3 / (166.0 * e3 - 67.0);
  kLin_ = (1.0 - kToeForce) / (e0 - eToe_);
}

double Thelen2003Curves::activeForceLength(double l) const {
  return std::exp(-(l - 1.0) * (l - 1.0) / p_.KshapeActive);
}
double Thelen2003Curves::activeForceLengthDerivative(double l) const {
  return -2.0 * (l - 1.0) / p_.KshapeActive * activeForceLength(l);
}

double Thelen2003Curves::passiveForceLength(double l) const {
  if (l <= 1.0) return 0.0;
  return std::expm1(p_.KshapePassive * (l - 1.0) / p_.FmaxMuscleStrain) / std::expm1(p_.KshapePassive);
}
double Thelen2003Curves::passiveForceLengthDerivative(double l) const {
  if (l <= 1.0) return 0.0;
  const double k = p_.KshapePassive / p_.FmaxMuscleStrain;
  return k * std::exp(k * (l - 1.0)) / std::expm1(p_.KshapePassive);
}
double Thelen2003Curves::passiveEnergy(double l) const {
  if (l <= 1.0) return 0.0;
  const double k = p_.KshapePassive / p_.FmaxMuscleStrain;
  return (std::expm1(k * (l - 1.0)) / k - (l - 1.0)) / std::expm1(p_.KshapePassive);
}

double Thelen2003Curves::tendonForceLength(double lT) const {
  const double e = lT - 1.0;
  if (e <= 0.0) return 0.0;
  if (e <= eToe_) return kToeForce * std::expm1(kToeShape * e / eToe_) / std::expm1(kToeShape);
  return kLin_ * (e - eToe_) + kToeForce;
}
double Thelen2003Curves::tendonForceLengthDerivative(double lT) const {
  const double e = lT - 1.0;
  if (e <= 0.0) return 0.0;
  if (e <= eToe_) return kToeForce * kToeShape / eToe_ * std::exp(kToeShape * e / eToe_) / std::expm1(kToeShape);
  return kLin_;
}
double Thelen2003Curves::tendonEnergy(double lT) const {
  const double e = lT - 1.0;
  if (e <= 0.0) return 0.0;
  const auto toe = [this](double s) {  // int_0^s of the toe's exponential
    return kToeForce / std::expm1(kToeShape) * (eToe_ / kToeShape * std::expm1(kToeShape * s / eToe_) - s);
  };
  if (e <= eToe_) return toe(e);
  const double d = e - eToe_;
  return toe(eToe_) + kToeForce * d + 0.5 * kLin_ * d * d;
}

namespace {

// Eq. 6-7 in the multiplier f, and its derivative, with k = 0.25 + 0.75 a.
struct Branch {
  double v, dvdf;
};
Branch thelenBranch(const Thelen2003CurveParameters& p, double k, double f) {
  if (f <= 1.0) {
    const double b = 1.0 + f / p.Af;
    return {k * (f - 1.0) / b, k / b - k * (f - 1.0) / (b * b) / p.Af};
  }
  const double c = (2.0 + 2.0 / p.Af) / (p.Flen - 1.0);
  const double b = c * (p.Flen - f);
  return {k * (f - 1.0) / b, k / b + k * (f - 1.0) / (b * b) * c};
}

}  // namespace

double Thelen2003Curves::fiberVelocity(double a, double f) const {
  const double k = 0.25 + 0.75 * a;
  const double fE = p_.fv_linear_extrap_threshold * p_.Flen;
  if (f < 0.0) {
    const Branch at = thelenBranch(p_, k, 0.0);
    return at.v + at.dvdf * f;
  }
  if (f > fE) {
    const Branch at = thelenBranch(p_, k, fE);
    return at.v + at.dvdf * (f - fE);
  }
  return thelenBranch(p_, k, f).v;
}

double Thelen2003Curves::fiberVelocityDerivative(double a, double f) const {
  const double k = 0.25 + 0.75 * a;
  const double fE = p_.fv_linear_extrap_threshold * p_.Flen;
  return thelenBranch(p_, k, f < 0.0 ? 0.0 : (f > fE ? fE : f)).dvdf;
}

double Thelen2003Curves::forceVelocity(double a, double v) const {
  const double k = 0.25 + 0.75 * a;
  const double fE = p_.fv_linear_extrap_threshold * p_.Flen;
  const Branch c0 = thelenBranch(p_, k, 0.0);
  const Branch e0 = thelenBranch(p_, k, fE);
  if (v <= c0.v) return 0.0;                        // f would be < 0: clamped (OpenSim calcfvInv)
  if (v >= e0.v) return fE + (v - e0.v) / e0.dvdf;  // the eccentric tangent
  if (v <= 0.0) {                                   // v = k (f - 1) / (1 + f/Af)
    const double w = v / k;
    return (1.0 + w) / (1.0 - w / p_.Af);
  }
  const double c = v * (2.0 + 2.0 / p_.Af) / k;  // v = k (f - 1)(Flen - 1) / ((2 + 2/Af)(Flen - f))
  return (c * p_.Flen + p_.Flen - 1.0) / (c + p_.Flen - 1.0);
}

}  // namespace kneesim::muscles
