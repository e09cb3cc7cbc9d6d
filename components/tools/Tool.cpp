#include "tools/Tool.h"

#include "framework/XmlComponentReader.h"

#include <tinyxml2.h>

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
  // Which tool? The first element inside <OpenSimDocument> (or the root) names it.
  tinyxml2::XMLDocument doc;
  if (fs::is_directory(setupFile))
    throw InputError(setupFile + " is a directory, not a file (give the setup file inside it)");
  if (doc.LoadFile(setupFile.c_str()) != tinyxml2::XML_SUCCESS) {
    if (!fs::exists(setupFile)) throw InputError(setupFile + ": cannot open setup file (check the path)");
    throw InputError(setupFile + ":" + std::to_string(doc.ErrorLineNum()) + ": malformed XML: " + doc.ErrorStr());
  }
  const tinyxml2::XMLElement* top = doc.RootElement();
  if (!top) throw InputError(setupFile + ": no root element (the file holds only a declaration or comments)");
  if (std::string(top->Name()) == "OpenSimDocument" && top->FirstChildElement()) top = top->FirstChildElement();
  const TypeEntry* entry = registry.find(top->Name());
  if (!entry) {
    const std::string guess = registry.nearest(top->Name());
    throw InputError(setupFile + ":" + std::to_string(top->GetLineNum()) + ": unknown tool <" + top->Name() + ">" +
                     (guess.empty() ? "; load the plugin that provides it" : "; did you mean '" + guess + "'?"));
  }
  ReadResult read = XmlComponentReader(registry).readFile(setupFile, entry->className);
  if (read.diagnostics.hasErrors()) throw InputError("setup file " + setupFile + " has errors:", read.diagnostics);
  auto* tool = dynamic_cast<Tool*>(read.root.get());
  if (!tool) throw InputError(setupFile + ": <" + std::string(top->Name()) + "> is a component, not a tool that can be run");
  for (const auto& d : read.diagnostics.all())
    if (d.severity == Severity::Warning) options.say(d.format());
  tool->run(registry, plugins, options);
}

}  // namespace kneesim
