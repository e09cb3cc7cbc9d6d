#pragma once
#include "CommandLine.h"
#include "HostSession.h"

#include <ostream>

namespace kneesim::host {

// kneesim knee-report RESULTS [--measured FORCES.csv] [--fluoroscopy KINEMATICS.sto] [--cycle T0 T1]
//   [--toe-off T] [--body-weight N | --mass KG | --model MODEL.osim] [--contact NAME] [--out DIR] [--title TEXT]
// The knee co-simulation's outputs and report (tools/KneeGaitReport.h): OUT/tibiofemoral_forces.csv and
// OUT/knee_report.html. Prints the files and the agreement of the total force.
int runKneeReportCommand(HostSession& session, const CommandLine& cl, std::ostream& out);

}  // namespace kneesim::host
