#pragma once
// Choices for one build of a model that the user makes outside the model file: kneesim's command line
// (--broadphase) or a tool's options. They reach the components through ModelBuildContext::options at
// topology time, never through the environment.
#include "geometry/ContactBackendKind.h"

#include <optional>

namespace kneesim {

struct ModelBuildOptions {
  // Overrides every contact's <broadphase> when set.
  std::optional<geometry::ContactBackend> broadphase;
  // Threads that evaluate a state's independent parts together (kneesim's --threads; Model.h says which parts): 1,
  // the default, evaluates them one after the other. The results are the same to the bit for any number.
  int threads = 1;
};

}  // namespace kneesim
