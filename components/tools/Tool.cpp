#include "tools/Tool.h"

#include "framework/XmlComponentReader.h"

#include <filesystem>
#include <iostream>

namespace kneesim {

namespace fs = std::filesystem;

void ToolOptions::say(const std::string& message) const {
  if (quiet) return;
  if (log) log(message); else std::cout << message << std::endl;
}

std::string Tool::resolve(const std::string& relative) const {
  if (relative.empty() || fs::path(relative).is_absolute() || !location().known()) return relative;
  const fs::path dir = fs::path(location().file).parent_path();
  return (dir.empty() ? fs::path(relative) : dir / relative).lexically_normal().string();
}

void runToolSetup(const std::string& setupFile, Registry& registry, PluginLoader& plugins, const ToolOptions& options) {
  // Any registered root: the element inside <OpenSimDocument> (or the root itself) names the tool.
  ReadResult read = XmlComponentReader(registry).readFile(setupFile, "");
  if (read.diagnostics.hasErrors()) throw InputError("setup file " + setupFile + " has errors:", read.diagnostics);
  auto* tool = dynamic_cast<Tool*>(read.root.get());
  if (!tool)
    throw InputError(read.root->location().str() + ": <" + read.root->sourceTag() + "> is a component, not a tool that can be run" +
                     " (a setup file holds a tool, e.g. <ForwardTool>)");
  for (const auto& d : read.diagnostics.all())
    if (d.severity == Severity::Warning) options.say(d.format());
  tool->run(registry, plugins, options);
}

}  // namespace kneesim
