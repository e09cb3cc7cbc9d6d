#include "tools/CMCTaskSet.h"

#include <cmath>

namespace kneesim {

void CMC_Joint::validate(DiagnosticList& out) const {
  for (const auto* p : {&kp, &kv, &ka, &weight})
    if ((*p)().empty())
      out.error(locationOf(*p), describe() + ": <" + p->name() + "> is empty", "give three numbers, e.g. 100 1 1");
  for (double w : weight())
    if (!(w >= 0) || !std::isfinite(w))
      out.error(locationOf(weight), describe() + ": <weight> must be >= 0 and finite", "e.g. 1 1 1");
  for (const auto& a : active())
    if (a != "true" && a != "false")
      out.error(locationOf(active), describe() + ": <active> holds '" + a + "'",
                "give three flags true or false, e.g. true false false");
}

}  // namespace kneesim
