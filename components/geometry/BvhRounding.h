#pragma once
// Outward rounding of doubles to floats, for conservative float boxes (BvhBuild.cpp, ContactRayTree.cpp).
#include <cstdint>
#include <cstring>

namespace kneesim::geometry::bvh_rounding {

// The float one step towards -infinity (sign > 0 means towards +infinity) from a finite f.
inline float stepFloat(float f, int sign) {
  if (f == 0.0f) return sign > 0 ? 1.4e-45f : -1.4e-45f;
  std::uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  const bool up = (f > 0) == (sign > 0);  // away from zero: increase the magnitude
  bits = up ? bits + 1 : bits - 1;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

// Largest float <= x, smallest float >= x (x finite and within float range).
inline float floatDown(double x) {
  const float f = static_cast<float>(x);
  return static_cast<double>(f) > x ? stepFloat(f, -1) : f;
}
inline float floatUp(double x) {
  const float f = static_cast<float>(x);
  return static_cast<double>(f) < x ? stepFloat(f, +1) : f;
}

}  // namespace kneesim::geometry::bvh_rounding
