#pragma once
// Elastic-foundation (discrete element) pressure laws for articular cartilage, and the energy they store.
// Written once, for the CPU evaluator, the CUDA kernels (KNEESIM_HD: compiled by nvcc for the device too) and
// the contact force's potential energy.
//
// A cartilage layer of thickness h [m] on a rigid bone, compressed by d [m] (d > 0: overlap), carries
//   linear:       p = K d / h
//   logarithmic:  p = -K ln(1 - d/h)      (Blankevoort et al. 1991; An et al. 1990; thesis Eq. 2)
// with the confined-compression modulus K [Pa] (confinedModulus(), ElasticFoundation.h). The log law stiffens
// without bound as d -> h; the two agree to first order: p_log / p_lin = 1 + d/(2h) + O((d/h)^2).
//
// Cap of the log law: above the strain d/h = kLogLawLinearStrain (κ = 0.99) the law continues along its tangent,
//   p = K [ -ln(1 - κ) + (d/h - κ) / (1 - κ) ],
// so p is finite, C^1 and increasing for every d (p(κ) = 4.6 K, slope 100 K/h). Depths that large are outside
// the model's validity; the cap only keeps an integrator that overshoots from meeting an infinity.
//
// Energy per unit area of a layer, e(d) = integral of p over the depth from 0 to d [J/m^2]:
//   linear:       e = K d^2 / (2h)
//   logarithmic:  e = K h [ (1 - x) ln(1 - x) + x ],  x = d/h <= κ (ln(1 - x) as log1p(-x): the bracket is
//                 x^2/2 + O(x^3), so small strains keep their digits);  above κ, e(κ h) plus the integral of the
//                 tangent: K h [ -ln(1 - κ) (x - κ) + (x - κ)^2 / (2 (1 - κ)) ].
//
// Two formulations for a contact pair (casting layer 1, target layer 2):
//   lumped:             one layer of thickness h = h1 + h2 with the casting layer's modulus K1.
//   variable thickness: two layers in series, each with its own K_i, h_i, at equal pressure:
//                       d = d1 + d2, p = p1(d1) = p2(d2). Linear: p = d / (h1/K1 + h2/K2) (closed form).
//                       Log: solved for p by Newton on g(p) = d1(p) + d2(p) - d, with d_i(p) the inverse law
//                       (concave, increasing), started at the linear solution (a lower bound, so the iterates
//                       rise monotonically to the root) and kept inside the bracket
//                       [p_lin, p_lin / (1 - κ)], with bisection if a step would leave it.
//                       Energy: the layers are springs in series, so e = e1(d1) + e2(d2) (closed form given the
//                       solved d1).
// A layer of thickness 0 is rigid (it takes no part of d). h1 + h2 must be > 0.
//
// Rounding: the host path is plain C library math (log1p, expm1, exp), the device path CUDA's; both evaluate
// the same expressions in the same order, so the linear law is bitwise the same on both sides and the log law
// agrees to the last bits of log1p/expm1.
#include "geometry/HostDevice.h"

#include <cmath>
#include <cstdint>
#if !defined(__CUDA_ARCH__)
#include <algorithm>
#endif

namespace kneesim::geometry {

// The values are the GPU parameter block's int32 codes (GpuContactTypes.h: kGpuLaw*, kGpuFormulation*).
enum class PressureLaw : std::uint8_t {
  Linear = 0,       // p = K d / h
  Logarithmic = 1,  // p = -K ln(1 - d/h), capped above d/h = 0.99
};

enum class ContactFormulation : std::uint8_t {
  Lumped = 0,             // h = h1 + h2, casting material
  VariableThickness = 1,  // two layers in series, each with its own material and thickness
};

constexpr double kLogLawLinearStrain = 0.99;  // κ: strain above which the log law is linearised (see above)

namespace pressure_law_detail {
// max/min as each side wrote them before the law was shared (std::max on the host, fmax on the device): the
// same values for the non-NaN arguments the Newton bracket sees.
#if defined(__CUDA_ARCH__)
KNEESIM_HD double larger(double a, double b) { return fmax(a, b); }
KNEESIM_HD double smaller(double a, double b) { return fmin(a, b); }
#else
KNEESIM_HD double larger(double a, double b) { return std::max(a, b); }
KNEESIM_HD double smaller(double a, double b) { return std::min(a, b); }
#endif
}  // namespace pressure_law_detail

// Pressure [Pa] of one layer (modulus K [Pa], thickness h > 0 [m]) compressed by d [m]; 0 for d <= 0.
KNEESIM_HD double layerPressure(PressureLaw law, double K, double h, double d) {
  if (!(d > 0)) return 0;
  const double x = d / h;
  if (law == PressureLaw::Linear) return K * x;
  constexpr double kappa = kLogLawLinearStrain;
  if (x <= kappa) return -K * log1p(-x);
  return K * (-log1p(-kappa) + (x - kappa) / (1 - kappa));
}

// Its inverse: the compression d [m] of the layer at pressure p >= 0 [Pa]. 0 for h == 0 (rigid).
KNEESIM_HD double layerDepth(PressureLaw law, double K, double h, double p) {
  if (!(p > 0) || h == 0) return 0;
  if (law == PressureLaw::Linear) return p * h / K;
  constexpr double kappa = kLogLawLinearStrain;
  const double pCap = -K * log1p(-kappa);
  if (p <= pCap) return -h * expm1(-p / K);
  return h * (kappa + (1 - kappa) * (p - pCap) / K);
}

// d(layerDepth)/dp [m/Pa].
KNEESIM_HD double layerCompliance(PressureLaw law, double K, double h, double p) {
  if (h == 0) return 0;
  if (law == PressureLaw::Linear) return h / K;
  constexpr double kappa = kLogLawLinearStrain;
  const double pCap = -K * log1p(-kappa);
  return p <= pCap ? (h / K) * exp(-p / K) : (h / K) * (1 - kappa);
}

// Energy per unit area [J/m^2] stored in one layer compressed by d [m]: the integral of layerPressure over the
// depth from 0 to d; 0 for d <= 0.
KNEESIM_HD double layerEnergy(PressureLaw law, double K, double h, double d) {
  if (!(d > 0)) return 0;
  if (law == PressureLaw::Linear) return 0.5 * K * d * d / h;
  constexpr double kappa = kLogLawLinearStrain;
  const double x = d / h;
  if (x <= kappa) return K * h * ((1 - x) * log1p(-x) + x);
  const double beyond = x - kappa;
  return K * h * ((1 - kappa) * log1p(-kappa) + kappa - log1p(-kappa) * beyond + beyond * beyond / (2 * (1 - kappa)));
}

// Pressure [Pa] of two layers in series compressed together by d [m]; d1 (optional) receives layer 1's share.
KNEESIM_HD double seriesPressure(PressureLaw law, double K1, double h1, double K2, double h2, double d,
                                 double* d1 = nullptr) {
  if (!(d > 0)) {
    if (d1) *d1 = 0;
    return 0;
  }
  // One rigid layer: the other takes all of d.
  if (h2 == 0) {
    if (d1) *d1 = d;
    return layerPressure(law, K1, h1, d);
  }
  if (h1 == 0) {
    if (d1) *d1 = 0;
    return layerPressure(law, K2, h2, d);
  }
  const double c = h1 / K1 + h2 / K2;  // series compliance at p = 0 [m/Pa]
  const double pLinear = d / c;
  if (law == PressureLaw::Linear) {
    if (d1) *d1 = pLinear * h1 / K1;
    return pLinear;
  }
  // Newton on g(p) = d1(p) + d2(p) - d: g is increasing and concave, its slope is at least (1 - κ) c, so the root
  // lies in [pLinear, pLinear / (1 - κ)].
  constexpr double kappa = kLogLawLinearStrain;
  double lo = pLinear, hi = pLinear / (1 - kappa), p = pLinear;
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double g = layerDepth(law, K1, h1, p) + layerDepth(law, K2, h2, p) - d;
    if (g == 0) break;
    if (g < 0) lo = pressure_law_detail::larger(lo, p);
    else hi = pressure_law_detail::smaller(hi, p);
    const double slope = layerCompliance(law, K1, h1, p) + layerCompliance(law, K2, h2, p);
    double next = p - g / slope;
    if (!(next >= lo && next <= hi)) next = 0.5 * (lo + hi);
    if (fabs(next - p) <= 1e-15 * next) {
      p = next;
      break;
    }
    p = next;
  }
  if (d1) *d1 = layerDepth(law, K1, h1, p);
  return p;
}

// Energy per unit area [J/m^2] of two layers in series compressed together by d [m]: e1(d1) + e2(d - d1) at the
// solved split d1 (springs in series store the sum of their energies).
KNEESIM_HD double seriesEnergy(PressureLaw law, double K1, double h1, double K2, double h2, double d) {
  double d1 = 0;
  seriesPressure(law, K1, h1, K2, h2, d, &d1);
  return layerEnergy(law, K1, h1, d1) + layerEnergy(law, K2, h2, d - d1);
}

// The pressure [Pa] of one casting triangle (thickness h1, modulus K1) overlapping the target (h2, K2) by d [m].
// Lumped: layerPressure(law, K1, h1 + h2, d). Variable thickness: seriesPressure.
KNEESIM_HD double contactPressure(PressureLaw law, ContactFormulation formulation, double K1, double h1, double K2,
                                  double h2, double d) {
  if (formulation == ContactFormulation::Lumped) return layerPressure(law, K1, h1 + h2, d);
  return seriesPressure(law, K1, h1, K2, h2, d);
}

// The energy per unit area [J/m^2] behind contactPressure: its integral over the depth from 0 to d.
KNEESIM_HD double contactEnergy(PressureLaw law, ContactFormulation formulation, double K1, double h1, double K2,
                                double h2, double d) {
  if (formulation == ContactFormulation::Lumped) return layerEnergy(law, K1, h1 + h2, d);
  return seriesEnergy(law, K1, h1, K2, h2, d);
}

}  // namespace kneesim::geometry
