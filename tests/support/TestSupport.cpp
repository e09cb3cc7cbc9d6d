#include "TestSupport.h"

#include "framework/XmlComponentReader.h"
#include "model/ModelTypes.h"
#include "tools/ForwardTool.h"

#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

namespace kneesim::test {

namespace fs = std::filesystem;

namespace {
struct Environment {
  Registry registry;
  PluginLoader loader{registry};
  Environment() {
    registerModelTypes(registry);
    registerToolTypes(registry);
    loader.load(std::string(KNEESIM_PLUGIN_DIR) + "/libkneesim_opensim_basics.so");
  }
};
Environment& environment() {
  static Environment env;
  return env;
}
}  // namespace

Registry& registry() { return environment().registry; }
PluginLoader& pluginLoader() { return environment().loader; }

void loadMusclePlugins() {
  static const bool loaded = [] {
    pluginLoader().load(std::string(KNEESIM_PLUGIN_DIR) + "/libkneesim_ligaments.so");
    pluginLoader().load(std::string(KNEESIM_PLUGIN_DIR) + "/libkneesim_muscles.so");
    return true;
  }();
  (void)loaded;
}

std::vector<double> stateSnapshot(const Model& model, const SimTK::State& s) {
  model.system().realize(s, SimTK::Stage::Acceleration);
  std::vector<double> v;
  for (const Force* f : model.forces()) {
    std::vector<double> out(f->outputNames().size());
    f->computeOutputs(s, out.data());
    v.insert(v.end(), out.begin(), out.end());
  }
  for (int i = 0; i < s.getNU(); ++i) v.push_back(s.getUDot()[i]);
  v.push_back(model.system().calcPotentialEnergy(s));
  return v;
}

std::vector<std::vector<double>> interleavedSnapshots(const Model& model, SimTK::State& a, SimTK::State& b) {
  model.system().realize(a, SimTK::Stage::Acceleration);
  model.system().realize(b, SimTK::Stage::Acceleration);
  return {stateSnapshot(model, a), stateSnapshot(model, b), stateSnapshot(model, a)};
}

std::unique_ptr<Model> modelFromXml(const std::string& xml, const std::string& file) {
  XmlComponentReader reader(registry());
  ReadResult r = reader.readString(xml, file, "Model");
  INFO(r.diagnostics.format(Severity::Error));
  REQUIRE_FALSE(r.diagnostics.hasErrors());
  REQUIRE(r.root);
  return std::unique_ptr<Model>(static_cast<Model*>(r.root.release()));
}

std::vector<std::string> treeListing(const Component& root) {
  std::vector<std::string> lines;
  root.forEach([&lines](const Component& c) {
    const std::string at = c.path();
    lines.push_back(at + " <" + c.sourceTag() + " name=\"" + c.name() + "\">");
    for (const SocketBase* s : c.sockets())
      if (!s->path().empty()) lines.push_back(at + "." + s->xmlTag() + " -> " + s->path());
    for (const PropertyBase* p : c.properties())
      if (p->kind() == PropertyKind::Value && p->isSet())
        lines.push_back(at + "." + p->name() + " = " + static_cast<const ValuePropertyBase*>(p)->text());
  });
  return lines;
}

std::string tempDirectory(const std::string& tag) {
  static std::mt19937_64 rng(std::random_device{}());
  const fs::path dir = fs::temp_directory_path() / ("kneesim-" + tag + "-" + std::to_string(rng() % 1000000000));
  fs::create_directories(dir);
  return dir.string();
}

CommandOutput runCapturingOutput(const std::string& commandLine) {
  CommandOutput out;
  FILE* pipe = popen((commandLine + " 2>&1").c_str(), "r");
  if (!pipe) return out;
  std::array<char, 4096> buffer{};
  while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe)) out.text.append(buffer.data(), n);
  const int status = pclose(pipe);
  if (WIFEXITED(status)) out.exitCode = WEXITSTATUS(status);
  return out;
}

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::string readFileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string pendulumModelXml(double mass, double length, double theta0, const std::string& extraForces) {
  std::ostringstream x;
  x.precision(17);
  x << R"(<?xml version="1.0" encoding="UTF-8"?>
<OpenSimDocument Version="40000">
  <Model name="pendulum">
    <gravity>0 -9.80665 0</gravity>
    <Ground name="ground"/>
    <BodySet name="bodyset"><objects>
      <Body name="bob">
        <mass>)" << mass << R"(</mass>
        <mass_center>0 0 0</mass_center>
        <inertia>0 0 0 0 0 0</inertia>
      </Body>
    </objects></BodySet>
    <JointSet name="jointset"><objects>
      <PinJoint name="pivot">
        <socket_parent_frame>/ground</socket_parent_frame>
        <socket_child_frame>bob_offset</socket_child_frame>
        <coordinates>
          <Coordinate name="theta"><default_value>)" << theta0 << R"(</default_value></Coordinate>
        </coordinates>
        <frames>
          <PhysicalOffsetFrame name="bob_offset">
            <socket_parent>/bodyset/bob</socket_parent>
            <translation>0 )" << length << R"( 0</translation>
          </PhysicalOffsetFrame>
        </frames>
      </PinJoint>
    </objects></JointSet>
    <ForceSet name="forceset"><objects>)" << extraForces << R"(</objects></ForceSet>
  </Model>
</OpenSimDocument>
)";
  return x.str();
}

double rootMeanSquare(const std::vector<double>& v, std::size_t from) {
  if (from >= v.size()) return 0;
  double sum = 0;
  for (std::size_t i = from; i < v.size(); ++i) sum += v[i] * v[i];
  return std::sqrt(sum / static_cast<double>(v.size() - from));
}

}  // namespace kneesim::test
