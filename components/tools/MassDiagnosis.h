#pragma once
// Why a model's mass matrix may be singular, in the user's terms: which bodies have a mass Simbody cannot
// invert (a massless body that moves with no massive body beyond it, or masses far outside the model's
// range). Used when the integrator cannot start, so the message names the body and its value instead of
// Simbody's internal one.
#include "model/Model.h"

#include <string>

namespace kneesim {

// "" if nothing is suspicious; else one line per body, e.g.
//   "Body 'b' (model.osim:12): mass 0 kg, and no body with mass moves beyond it".
std::string describeMassProblems(const Model& model);

}  // namespace kneesim
