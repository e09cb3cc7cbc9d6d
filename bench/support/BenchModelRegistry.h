#pragma once
// The registry the model benchmarks read models and setups with: KneeSim's model and tool types and the named
// plugins (e.g. {"opensim_basics", "ligaments", "muscles"}), loaded as the host loads them. Header-only, so that
// the benches that use it need no more than kneesim_tools and their KNEESIM_PLUGIN_DIR compile definition.
#include "framework/PluginLoader.h"
#include "model/ModelTypes.h"
#include "tools/ForwardTool.h"

#include <initializer_list>
#include <string>

namespace kneesim::bench {

struct ModelRegistry {
  Registry registry;
  PluginLoader plugins{registry};
  explicit ModelRegistry(std::initializer_list<const char*> pluginNames) {
    registerModelTypes(registry);
    registerToolTypes(registry);
    for (const char* name : pluginNames) plugins.load(std::string(KNEESIM_PLUGIN_DIR) + "/libkneesim_" + name + ".so");
  }
};

}  // namespace kneesim::bench
