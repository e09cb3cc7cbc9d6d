#pragma once
// A wrapping surface fixed on a body (cylinder, ellipsoid, sphere, torus). Paths of muscles
// and ligaments wrap over them; this base holds the pose and the OpenSim flags.
#include "framework/EnumProperty.h"
#include "model/ModelComponent.h"

#include <cstdint>

namespace kneesim {

// The side of a wrap surface a path may wrap on (OpenSim's quadrant): anywhere, or where one coordinate of the
// surface's frame has one sign.
enum class WrapQuadrant : std::uint8_t { All, PlusX, MinusX, PlusY, MinusY, PlusZ, MinusZ };
// all, +x (or x), -x, +y (or y), -y, +z (or z), -z.
const Choices<WrapQuadrant>& wrapQuadrantChoices();

class WrapObject : public ModelComponent {
 public:
  static constexpr const char* ClassTypeName = "WrapObject";
  Property<bool> active{this, "active", true, "", "Whether paths wrap over it"};
  Property<Vec3d> xyzBodyRotation{this, "xyz_body_rotation", {0, 0, 0}, "rad", "Body-fixed X-Y-Z orientation in the body"};
  Property<Vec3d> translation{this, "translation", {0, 0, 0}, "m", "Position in the body"};
  EnumProperty<WrapQuadrant> quadrant{this, "quadrant", WrapQuadrant::All, wrapQuadrantChoices(), "Side of the surface paths may wrap on"};
  IgnoredProperty appearance{this, "Appearance", "display only"};
  IgnoredProperty displayPreference{this, "display_preference", "display only (OpenSim 3)"};
};

}  // namespace kneesim
