#pragma once
// Shared helpers for tests: a registry with the shipped plugins, inline models, real data (RealData.h).
#include "framework/PluginLoader.h"
#include "framework/Registry.h"
#include "model/Model.h"
#include "RealData.h"  // realData(): a file of ../shared/data, or the test fails (or is skipped)

#include <memory>
#include <string>
#include <vector>

namespace kneesim::test {

// Builtin types plus the opensim_basics plugin, loaded the way the host loads it.
Registry& registry();
PluginLoader& pluginLoader();
// Loads the ligaments plugin (GeometryPath and its points) and the muscles plugin into registry(), once, as the
// host loads them: for tests that read whole real models. The test target must depend on both plugins.
void loadMusclePlugins();

// Reads a model from XML text; REQUIREs that it has no errors. `file` names it in messages.
std::unique_ptr<Model> modelFromXml(const std::string& xml, const std::string& file = "inline.osim");

// Every force's outputs, then the accelerations and the potential energy, at s (realized to
// Acceleration): what two evaluations of a model must agree on bit for bit.
std::vector<double> stateSnapshot(const Model& model, const SimTK::State& s);
// The snapshots of two States of one model evaluated interleaved: both realized to Acceleration
// (a then b), then a's snapshot, b's, and a's again (all three returned).
std::vector<std::vector<double>> interleavedSnapshots(const Model& model, SimTK::State& a, SimTK::State& b);

// One line per component, value property and socket of the tree, depth first: "path <Tag>", "path.prop = text"
// (value properties that were read or set), "path.socket_x -> path". Two trees are the same model file content
// when their listings are equal.
std::vector<std::string> treeListing(const Component& root);

// A fresh empty directory under the system temp folder.
std::string tempDirectory(const std::string& tag);

void writeFile(const std::string& path, const std::string& text);

// A shell command line run with stdout and stderr captured together; exitCode -1 if it could not run or
// did not exit normally.
struct CommandOutput {
  int exitCode = -1;
  std::string text;
};
CommandOutput runCapturingOutput(const std::string& commandLine);
std::string readFileText(const std::string& path);

// The root mean square of v[from..], 0 for none: the tracking and agreement figures the tests bound.
double rootMeanSquare(const std::vector<double>& v, std::size_t from = 0);

// A pendulum: a point mass (mass m) on a massless rod of length L about ground's Z axis,
// released at angle theta0; written as an OpenSim 4 model.
std::string pendulumModelXml(double mass, double length, double theta0, const std::string& extraForces = "");

}  // namespace kneesim::test
