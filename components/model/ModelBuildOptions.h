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
};

}  // namespace kneesim
