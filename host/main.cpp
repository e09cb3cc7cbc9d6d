// kneesim: the host executable. It registers the model skeleton, loads plugins, and runs
// one command. Every failure ends in one clear message and a nonzero exit code.
#include "CommandLine.h"
#include "HostSession.h"
#include "InspectCommand.h"
#include "framework/Diagnostics.h"
#include "framework/XmlComponentReader.h"
#include "geometry/cuda/ContactBackend.h"
#include "tools/Tool.h"

#include <cstdlib>
#include <iomanip>
#include <iostream>

#ifndef KNEESIM_VERSION
#define KNEESIM_VERSION "unknown"
#endif

using namespace kneesim;

namespace {

int listTypes(host::HostSession& session) {
  for (const TypeEntry* e : session.registry().entries()) {
    std::cout << std::left << std::setw(34) << e->tag;
    if (e->isAlias()) std::cout << "-> " << std::setw(28) << e->className;
    else std::cout << std::setw(31) << "";
    std::cout << (e->origin == "builtin" ? std::string("builtin") : e->origin.substr(e->origin.find_last_of('/') + 1)) << "\n";
  }
  return 0;
}

// The command line's choices for every model a tool builds (they reach the components through
// ModelBuildContext::options). A bad --broadphase is a usage error (std::invalid_argument).
ModelBuildOptions buildOptions(const host::CommandLine& cl) {
  ModelBuildOptions build;
  if (!cl.broadphase.empty()) build.broadphase = geometry::parseContactBackend(cl.broadphase);
  return build;
}

int run(host::HostSession& session, const host::CommandLine& cl) {
  if (cl.arguments.size() != 1) throw InputError("usage: kneesim run SETUP.xml");
  ToolOptions options;
  options.extraSkipTypes = cl.skipTypes;
  options.integratorOverride = cl.integrator;
  options.resultsDirectoryOverride = cl.resultsDirectory;
  options.build = buildOptions(cl);
  options.quiet = cl.quiet;
  runToolSetup(cl.arguments[0], session.registry(), session.plugins(), options);
  return 0;
}

// kneesim tool TYPE key=value ...: a tool set up from the command line instead of a file.
int runToolFromCommandLine(host::HostSession& session, const std::string& type, const std::vector<std::string>& assignments,
                           const host::CommandLine& cl) {
  auto component = session.registry().create(type);
  auto* tool = dynamic_cast<Tool*>(component.get());
  if (!tool) throw InputError("'" + type + "' is not a registered tool (see kneesim list-types)");
  DiagnosticList problems;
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
    if (!problem.empty()) throw InputError(type + " property " + p->name() + ": " + problem);
    p->markSet({"<command line>", 0});
  }
  validateTree(*tool, problems);
  if (problems.hasErrors()) throw InputError(type + " from the command line has errors:", problems);
  ToolOptions options;
  options.extraSkipTypes = cl.skipTypes;
  options.resultsDirectoryOverride = cl.resultsDirectory;
  options.build = buildOptions(cl);
  options.quiet = cl.quiet;
  tool->run(session.registry(), session.plugins(), options);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const host::CommandLine cl = host::parseCommandLine(argc, argv);
    if (cl.command == "help") { std::cout << host::usage(); return 0; }
    if (cl.command == "version") { std::cout << "kneesim " << KNEESIM_VERSION << "\n"; return 0; }
    host::HostSession session(cl);
    if (cl.command == "list-types") return listTypes(session);
    if (cl.command == "inspect") {
      if (cl.arguments.size() != 1) throw InputError("usage: kneesim inspect MODEL.osim");
      return host::inspectModel(cl.arguments[0], session, cl, std::cout);
    }
    if (cl.command == "run") return run(session, cl);
    if (cl.command == "tool") {
      if (cl.arguments.empty()) throw InputError("usage: kneesim tool TYPE key=value ...");
      return runToolFromCommandLine(session, cl.arguments[0], {cl.arguments.begin() + 1, cl.arguments.end()}, cl);
    }
    if (cl.command == "joint-mechanics") return runToolFromCommandLine(session, "JointMechanicsTool", cl.arguments, cl);
    std::cerr << "kneesim: unknown command '" << cl.command << "' (see kneesim --help)\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "kneesim: " << e.what() << "\n";
    return 2;
  } catch (const InputError& e) {
    std::cerr << "kneesim: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "kneesim: error: " << e.what() << "\n";
    return 1;
  }
}
