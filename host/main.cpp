// kneesim: the host executable. It registers the model skeleton, loads plugins, and runs
// one command. Every failure ends in one clear message and a nonzero exit code.
#include "BatchCommand.h"
#include "CommandLine.h"
#include "GaitCycleCommand.h"
#include "HostSession.h"
#include "InspectCommand.h"
#include "KneeReportCommand.h"
#include "ListTypesCommand.h"
#include "MrModelCommand.h"
#include "SegmentCommand.h"
#ifdef KNEESIM_HAVE_IMAGING
#include "PickCommand.h"
#endif
#include "ToolCommand.h"
#include "framework/Diagnostics.h"

#include <cstdlib>
#include <iostream>

#ifndef KNEESIM_VERSION
#define KNEESIM_VERSION "unknown"
#endif

using namespace kneesim;

int main(int argc, char** argv) {
  try {
    const host::CommandLine cl = host::parseCommandLine(argc, argv);
    if (cl.command == "help") { std::cout << host::usage(); return 0; }
    if (cl.command.empty()) { std::cerr << host::usage(); return 2; }  // a usage error, as a wrong command is
    if (cl.command == "version") { std::cout << "kneesim " << KNEESIM_VERSION << "\n"; return 0; }
#ifdef KNEESIM_HAVE_IMAGING
    // segment --pick IMAGE: the point-picking page; needs no model and no plugins.
    if (host::isPickRequest(cl)) return host::runPickCommand(cl, std::cout);
#endif
    host::HostSession session(cl);
    if (cl.command == "list-types") {
      if (cl.arguments.size() > 1) throw InputError("usage: kneesim list-types [TYPE]");
      return cl.arguments.empty() ? host::listTypes(session.registry(), std::cout)
                                  : host::describeType(session.registry(), cl.arguments[0], std::cout);
    }
    if (cl.command == "inspect") {
      if (cl.arguments.size() != 1) throw InputError("usage: kneesim inspect MODEL.osim");
      return host::inspectModel(cl.arguments[0], session, cl, std::cout);
    }
    if (cl.command == "run") return host::runSetupCommand(session, cl);
    if (cl.command == "batch") return host::runBatchCommand(session, cl);
    if (cl.command == "tool") {
      if (cl.arguments.empty()) throw InputError("usage: kneesim tool TYPE key=value ...");
      return host::runToolCommand(session, cl.arguments[0], {cl.arguments.begin() + 1, cl.arguments.end()}, cl);
    }
    if (cl.command == "gait-cycle") return host::printGaitCycle(cl.arguments, session, std::cout);
    if (cl.command == "segment") return host::runSegmentCommand(session, cl);
    if (cl.command == "knee-report") return host::runKneeReportCommand(session, cl, std::cout);
    if (cl.command == "mr-model") return host::runMrModelCommand(session, cl);
    if (cl.command == "joint-mechanics") return host::runToolCommand(session, "JointMechanicsTool", cl.arguments, cl);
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
