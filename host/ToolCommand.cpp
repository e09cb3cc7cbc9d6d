#include "ToolCommand.h"

#include "framework/XmlComponentReader.h"
#include "geometry/cuda/ContactBackend.h"
#include "tools/ForwardTool.h"

#include <filesystem>

namespace kneesim::host {

ToolOptions toolOptions(const CommandLine& cl) {
  ToolOptions options;
  options.extraSkipTypes = cl.skipTypes;
  if (!cl.integrator.empty()) options.integrator = integratorChoices().parseOrThrow(cl.integrator, "--integrator");
  if (!cl.broadphase.empty()) options.build.broadphase = geometry::parseContactBackend(cl.broadphase);
  options.build.threads = cl.threads;
  options.resultsDirectoryOverride = cl.resultsDirectory;
  options.quiet = cl.quiet;
  for (const auto& p : cl.plugins) options.plugins.push_back(std::filesystem::absolute(p).lexically_normal().string());
  options.noDefaultPlugins = cl.noDefaultPlugins;
  return options;
}

int runSetupCommand(HostSession& session, const CommandLine& cl) {
  if (cl.arguments.size() != 1) throw InputError("usage: kneesim run SETUP.xml");
  runToolSetup(cl.arguments[0], session.registry(), session.plugins(), toolOptions(cl));
  return 0;
}

int runToolCommand(HostSession& session, const std::string& type, const std::vector<std::string>& assignments, const CommandLine& cl) {
  const ToolOptions options = toolOptions(cl);
  auto component = session.registry().create(type);
  auto* tool = dynamic_cast<Tool*>(component.get());
  if (!tool) throw InputError("'" + type + "' is not a registered tool (see kneesim list-types)");
  for (const auto& a : assignments) {
    const auto eq = a.find('=');
    if (eq == std::string::npos) throw InputError("expected key=value, got '" + a + "'");
    auto* p = dynamic_cast<ValuePropertyBase*>(tool->findProperty(a.substr(0, eq)));
    if (!p) {
      std::vector<std::string> names;
      for (auto* q : tool->properties()) names.push_back(q->name());
      const std::string guess = nearestName(a.substr(0, eq), names);
      throw InputError(type + " has no property '" + a.substr(0, eq) + "'" + (guess.empty() ? "" : "; did you mean '" + guess + "'?"));
    }
    const std::string problem = p->parseText(a.substr(eq + 1));
    if (!problem.empty())
      throw InputError(type + " property " + p->name() + ": " + problem + " (it must be " + p->typeDescription() + ")");
    p->markSet({"<command line>", 0});
  }
  DiagnosticList problems;
  validateTree(*tool, problems);
  if (problems.hasErrors()) throw InputError(type + " from the command line has errors:", problems);
  tool->run(session.registry(), session.plugins(), options);
  return 0;
}

}  // namespace kneesim::host
