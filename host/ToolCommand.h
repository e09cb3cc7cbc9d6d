#pragma once
// kneesim run SETUP.xml, and kneesim tool TYPE key=value ... (a tool set up on the command line). Both take
// the same command-line choices (--skip-type, --integrator, --broadphase, --results-dir, --quiet).
#include "HostSession.h"
#include "tools/Tool.h"

#include <string>
#include <vector>

namespace kneesim::host {

// The command line's choices for a tool. Throws std::invalid_argument for an unknown integrator or broadphase.
ToolOptions toolOptions(const CommandLine& cl);
int runSetupCommand(HostSession& session, const CommandLine& cl);
int runToolCommand(HostSession& session, const std::string& type, const std::vector<std::string>& assignments, const CommandLine& cl);

}  // namespace kneesim::host
