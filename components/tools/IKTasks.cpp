#include "tools/IKTasks.h"

#include <cmath>

namespace kneesim {

const Choices<IKValueType>& ikValueTypeChoices() {
  static const Choices<IKValueType> choices{{{IKValueType::DefaultValue, "default_value", {}},
                                             {IKValueType::ManualValue, "manual_value", {}},
                                             {IKValueType::FromFile, "from_file", {}}}};
  return choices;
}

void IKTask::validate(DiagnosticList& out) const {
  if (!(weight() >= 0) || !std::isfinite(weight()))
    out.error(locationOf(weight), describe() + ": weight " + weight.text() + " is not a finite number >= 0",
              "give a weight >= 0 (0 keeps the task out of the objective), or <apply>false</apply>");
}

}  // namespace kneesim
