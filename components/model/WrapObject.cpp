#include "model/WrapObject.h"

namespace kneesim {

const Choices<WrapQuadrant>& wrapQuadrantChoices() {
  // OpenSim writes "+x" or "x" for the positive side.
  static const Choices<WrapQuadrant> choices{{{WrapQuadrant::All, "all", {}},
                                              {WrapQuadrant::PlusX, "+x", {"x"}},
                                              {WrapQuadrant::MinusX, "-x", {}},
                                              {WrapQuadrant::PlusY, "+y", {"y"}},
                                              {WrapQuadrant::MinusY, "-y", {}},
                                              {WrapQuadrant::PlusZ, "+z", {"z"}},
                                              {WrapQuadrant::MinusZ, "-z", {}}}};
  return choices;
}

}  // namespace kneesim
