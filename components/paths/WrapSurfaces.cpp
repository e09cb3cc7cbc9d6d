#include "paths/WrapSurfaces.h"

namespace kneesim::paths {

namespace {
void requirePositive(const Component& c, const ValuePropertyBase& p, double v, DiagnosticList& out) {
  if (v <= 0) out.error(c.locationOf(p), c.describe() + ": " + p.name() + " must be > 0, got " + p.text(), "give a size in metres");
}
}  // namespace

void WrapCylinder::validate(DiagnosticList& out) const {
  WrapObject::validate(out);
  requirePositive(*this, radius, radius(), out);
  requirePositive(*this, length, length(), out);
}
void WrapEllipsoid::validate(DiagnosticList& out) const {
  WrapObject::validate(out);
  for (double d : dimensions()) requirePositive(*this, dimensions, d, out);
}
void WrapSphere::validate(DiagnosticList& out) const {
  WrapObject::validate(out);
  requirePositive(*this, radius, radius(), out);
}
void WrapTorus::validate(DiagnosticList& out) const {
  WrapObject::validate(out);
  requirePositive(*this, innerRadius, innerRadius(), out);
  requirePositive(*this, outerRadius, outerRadius(), out);
}

}  // namespace kneesim::paths
