// ElasticFoundationContact as a Simbody force on generated meshes: statics against the analytic
// sphere-on-layer force, equal and opposite body loads, energy.
#include "TestSupport.h"
#include "geometry/MeshGenerators.h"
#include "geometry/cuda/ContactBackend.h"
#include "simulation/StepIntegrator.h"
#include "framework/XmlComponentReader.h"
#include "tools/Tool.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

using namespace kneesim;

namespace {

void writeStl(const std::string& path, const geometry::TriangleMesh& m) {
  std::ofstream out(path);
  out << "solid generated\n";
  for (const auto& t : m.triangles) {
    out << "facet normal 0 0 0\nouter loop\n";
    for (int k = 0; k < 3; ++k) {
      const auto& v = m.vertices_B[static_cast<std::size_t>(t[k])];
      out.precision(17);
      out << "vertex " << v[0] << " " << v[1] << " " << v[2] << "\n";
    }
    out << "endloop\nendfacet\n";
  }
  out << "endsolid generated\n";
}

// A ball (rigid sphere, radius R) on a vertical slider above a fixed flat elastic layer.
std::string ballOnPlate(const std::string& dir, double mass, double y0, const std::string& law,
                        const std::string& extraContactXml = "") {
  return R"(<OpenSimDocument Version="40000"><Model name="ball"><gravity>0 -9.80665 0</gravity><Ground name="ground"/>
<BodySet name="bodyset"><objects><Body name="ball"><mass>)" + std::to_string(mass) + R"(</mass><inertia>1e-3 1e-3 1e-3 0 0 0</inertia></Body></objects></BodySet>
<JointSet name="jointset"><objects><SliderJoint name="drop"><socket_parent_frame>vertical</socket_parent_frame><socket_child_frame>ball_vertical</socket_child_frame>
<coordinates><Coordinate name="y"><default_value>)" + std::to_string(y0) + R"(</default_value></Coordinate></coordinates>
<frames><PhysicalOffsetFrame name="vertical"><socket_parent>/ground</socket_parent><orientation>0 0 1.5707963267948966</orientation></PhysicalOffsetFrame>
<PhysicalOffsetFrame name="ball_vertical"><socket_parent>/bodyset/ball</socket_parent><orientation>0 0 1.5707963267948966</orientation></PhysicalOffsetFrame></frames>
</SliderJoint></objects></JointSet>
<ContactGeometrySet name="contactgeometryset"><objects>
<Smith2018ContactMesh name="ball_surface"><socket_frame>/bodyset/ball</socket_frame><mesh_file>)" + dir + R"(/ball.stl</mesh_file>
<elastic_modulus>5e6</elastic_modulus><poissons_ratio>0.45</poissons_ratio><thickness>0.002</thickness></Smith2018ContactMesh>
<Smith2018ContactMesh name="plate"><socket_frame>/ground</socket_frame><orientation>-1.5707963267948966 0 0</orientation><mesh_file>)" + dir + R"(/plate.stl</mesh_file>
<elastic_modulus>5e6</elastic_modulus><poissons_ratio>0.45</poissons_ratio><thickness>0.002</thickness></Smith2018ContactMesh>
</objects></ContactGeometrySet>
<ForceSet name="forceset"><objects><Smith2018ArticularContactForce name="contact">
<socket_casting_mesh>/contactgeometryset/plate</socket_casting_mesh><socket_target_mesh>/contactgeometryset/ball_surface</socket_target_mesh>
<min_proximity>0</min_proximity><max_proximity>0.004</max_proximity><elastic_foundation_formulation>)" + law +
         R"(</elastic_foundation_formulation><use_lumped_contact_model>true</use_lumped_contact_model>)" + extraContactXml + R"(
</Smith2018ArticularContactForce></objects></ForceSet></Model></OpenSimDocument>)";
}

// The ball-on-plate model with the contact's <broadphase> set to `kind`.
std::string withBroadphaseOf(std::string xml, const std::string& kind) {
  xml.insert(xml.find("<use_lumped_contact_model>"), "<broadphase>" + kind + "</broadphase>");
  return xml;
}

std::string makeMeshes(double R) {
  const std::string dir = test::tempDirectory("ballplate");
  writeStl(dir + "/ball.stl", geometry::makeIcosphere(R, 5));
  writeStl(dir + "/plate.stl", geometry::makeGridPatch(160, 160, 0.04, 0.04));
  return dir;
}

}  // namespace

TEST_CASE("BallRestsWhereTheFoundationForceBalancesItsWeight") {
  test::pluginLoader().load(std::string(KNEESIM_PLUGIN_DIR) + "/libkneesim_contact.so");
  const double R = 0.01, h = 0.004, K = (1 - 0.45) * 5e6 / ((1 + 0.45) * (1 - 0.9));
  const double delta = 2e-4;  // penetration [m]
  // Linear law over the spherical cap: F = K/h * integral of (delta - R + sqrt(R^2 - r^2)) 2 pi r dr.
  const double a2 = 2 * R * delta - delta * delta;
  const double F = K / h * (M_PI * (delta - R) * a2 + 2 * M_PI / 3 * (R * R * R - std::pow(R - delta, 3)));
  const double mass = F / 9.80665;
  const std::string dir = makeMeshes(R);
  auto model = test::modelFromXml(ballOnPlate(dir, mass, R - delta, "linear"), dir + "/ball.osim");
  model->build();
  SimTK::State s = model->initialState();
  model->system().realize(s, SimTK::Stage::Acceleration);
  const double udot = s.getUDot()[0];
  INFO("analytic force " << F << " N, mass " << mass << " kg, acceleration " << udot);
  // The mesh resolves the contact patch (radius 2 mm) with triangles of ~0.25 mm: 2% of g.
  CHECK(std::abs(udot) < 0.02 * 9.80665);
}

TEST_CASE("TheForceOnTheCastingBodyInItsFrameIsTheBallsWeightSplitByRegion") {
  test::pluginLoader().load(std::string(KNEESIM_PLUGIN_DIR) + "/libkneesim_contact.so");
  const std::string dir = makeMeshes(0.01);
  auto model = test::modelFromXml(ballOnPlate(dir, 0.5, 0.01 - 2e-4, "linear"), dir + "/ball.osim");
  model->build();
  SimTK::State s = model->initialState();
  model->system().realize(s, SimTK::Stage::Velocity);
  const Force& contact = *model->forces().front();
  const auto names = contact.outputNames();
  std::vector<double> v(names.size());
  contact.computeOutputs(s, v.data());
  auto value = [&](const std::string& name) {
    const auto it = std::find(names.begin(), names.end(), name);
    REQUIRE(it != names.end());
    return v[static_cast<std::size_t>(it - names.begin())];
  };
  // The plate is the casting mesh on ground (its body frame is ground's): the ball pushes it down, along -y,
  // and the regions (split at the plate's centroid, the ball's centre above it) share that force.
  CHECK(value("casting_force_y") < 0);
  CHECK(value("casting_force_y") == Approx(value("force_y")));
  CHECK(value("medial_casting_force_y") + value("lateral_casting_force_y") == Approx(value("casting_force_y")));
  CHECK(value("medial_casting_force_y") < 0);
  CHECK(value("lateral_casting_force_y") < 0);
}

TEST_CASE("DroppedBallKeepsItsEnergyOnTheElasticLayer") {
  test::pluginLoader().load(std::string(KNEESIM_PLUGIN_DIR) + "/libkneesim_contact.so");
  const std::string dir = makeMeshes(0.01);
  auto model = test::modelFromXml(ballOnPlate(dir, 0.5, 0.0101, "nonlinear"), dir + "/ball.osim");
  model->build();
  simulation::IntegratorSettings settings;
  settings.accuracy = 1e-7;
  auto integrator = simulation::makeIntegrator(simulation::IntegratorKind::RungeKuttaMerson, model->system(), settings);
  integrator->initialize(model->initialState());
  const double e0 = model->system().calcEnergy(integrator->getState());
  double lowest = 1, worst = 0;
  for (int k = 1; k <= 60; ++k) {
    integrator->stepTo(0.0005 * k);
    const SimTK::State& s = integrator->getState();
    lowest = std::min(lowest, s.getQ()[0]);
    worst = std::max(worst, std::abs(model->system().calcEnergy(s) - e0));
  }
  INFO("lowest " << lowest << " energy error " << worst << " of " << e0);
  CHECK(lowest < 0.01);  // it reached the layer and penetrated
  // The foundation springs act along the plate normal, so the energy they store is exact here: 0.1 %.
  CHECK(worst < 1e-3 * 0.5 * 9.80665 * 0.0101);
}

TEST_CASE("ForwardSimulationWritesContactOutputsAndAPressureMapSeries") {
  test::pluginLoader().load(std::string(KNEESIM_PLUGIN_DIR) + "/libkneesim_contact.so");
  const std::string dir = makeMeshes(0.01);
  test::writeFile(dir + "/ball.osim", ballOnPlate(dir, 0.5, 0.0101, "linear"));
  test::writeFile(dir + "/setup.xml", "<OpenSimDocument Version=\"40000\"><ForwardTool name=\"drop\"><model_file>ball.osim</model_file>"
                                      "<final_time>0.02</final_time><reporting_interval>0.002</reporting_interval>"
                                      "<visualization_interval>5</visualization_interval></ForwardTool></OpenSimDocument>");
  ToolOptions options;
  options.quiet = true;
  runToolSetup(dir + "/setup.xml", test::registry(), test::pluginLoader(), options);
  const std::string pvd = test::readFileText(dir + "/results/drop_contact.pvd");
  // Reports 0, 5, 10 of 11: three frames, each a casting mesh with its pressures.
  CHECK(std::count(pvd.begin(), pvd.end(), '\n') == 3 + 5);  // 5 lines of XML around the entries
  CHECK(test::readFileText(dir + "/results/drop_contact_vtp/contact_2_casting.vtp").find("pressure_Pa") != std::string::npos);
  const std::string forces = test::readFileText(dir + "/results/drop_forces.sto");
  CHECK(forces.find("contact.medial_force") != std::string::npos);
}

TEST_CASE("APressureMapFolderThatCannotBeCreatedIsNamedWithTheReason") {
  // A file where the contact's VTP folder would go: the run stops at the first frame, naming the folder and why.
  test::pluginLoader().load(std::string(KNEESIM_PLUGIN_DIR) + "/libkneesim_contact.so");
  const std::string dir = makeMeshes(0.01);
  test::writeFile(dir + "/ball.osim", ballOnPlate(dir, 0.5, 0.0101, "linear"));
  test::writeFile(dir + "/setup.xml", "<OpenSimDocument Version=\"40000\"><ForwardTool name=\"drop\"><model_file>ball.osim</model_file>"
                                      "<final_time>0.004</final_time><reporting_interval>0.002</reporting_interval>"
                                      "<visualization_interval>1</visualization_interval></ForwardTool></OpenSimDocument>");
  std::filesystem::create_directories(dir + "/results");
  test::writeFile(dir + "/results/drop_contact_vtp", "in the way");
  ToolOptions options;
  options.quiet = true;
  CHECK_THROWS_WITH(runToolSetup(dir + "/setup.xml", test::registry(), test::pluginLoader(), options),
                    Catch::Contains("results/drop_contact_vtp") && Catch::Contains("VTP pressure maps of contact 'contact'") &&
                        Catch::Contains("a file of that name is in the way"));
}

TEST_CASE("ForwardSimulationIsTheSameWithAndWithoutTemporalCoherence") {
  // temporal_coherence (on by default, automatic slack) reuses lists between steps; the dropped ball's whole forward
  // simulation (states and every force output) must be byte for byte that of the plain traversal, of a zero slack
  // and of a given one.
  test::pluginLoader().load(std::string(KNEESIM_PLUGIN_DIR) + "/libkneesim_contact.so");
  const std::string dir = makeMeshes(0.01);
  std::vector<std::string> forces, states;
  for (const std::string& extra : {std::string(), std::string("<temporal_coherence>false</temporal_coherence>"),
                                   std::string("<coherence_slack>0</coherence_slack>"),
                                   std::string("<coherence_slack>5e-05</coherence_slack>")}) {
    const std::string name = "drop" + std::to_string(forces.size());
    test::writeFile(dir + "/" + name + ".osim", ballOnPlate(dir, 0.5, 0.0101, "nonlinear", extra));
    test::writeFile(dir + "/" + name + ".xml", "<OpenSimDocument Version=\"40000\"><ForwardTool name=\"" + name +
                                                   "\"><model_file>" + name + ".osim</model_file><final_time>0.02</final_time>"
                                                   "<reporting_interval>0.001</reporting_interval></ForwardTool></OpenSimDocument>");
    ToolOptions options;
    options.quiet = true;
    runToolSetup(dir + "/" + name + ".xml", test::registry(), test::pluginLoader(), options);
    forces.push_back(test::readFileText(dir + "/results/" + name + "_forces.sto"));
    states.push_back(test::readFileText(dir + "/results/" + name + "_states.sto"));
    // The file names differ by the tool's name only: compare from the header's end.
    forces.back() = forces.back().substr(forces.back().find("endheader"));
    states.back() = states.back().substr(states.back().find("endheader"));
  }
  REQUIRE(forces[0].size() > 1000);
  CHECK(forces[0].find("contact.medial_force") != std::string::npos);
  CHECK(forces[0] == forces[1]);
  CHECK(forces[0] == forces[2]);
  CHECK(forces[0] == forces[3]);
  CHECK(states[0] == states[1]);
  CHECK(states[0] == states[2]);
  CHECK(states[0] == states[3]);
}

TEST_CASE("BroadphaseGpuWithoutAGpuIsAClearErrorAndAutoFallsBackToTheCpu") {
  test::pluginLoader().load(std::string(KNEESIM_PLUGIN_DIR) + "/libkneesim_contact.so");
  const std::string dir = makeMeshes(0.01);
  auto withBroadphase = [&](const std::string& kind) {
    return test::modelFromXml(withBroadphaseOf(ballOnPlate(dir, 0.5, 0.0099, "linear"), kind), dir + "/ball.osim");
  };
  std::string why;
  const bool gpu = geometry::gpuAvailable(&why);
  auto automatic = withBroadphase("auto");
  automatic->build();  // picks the GPU if usable, else the CPU with one log line
  SimTK::State s = automatic->initialState();
  automatic->system().realize(s, SimTK::Stage::Acceleration);
  CHECK(s.getUDot()[0] > -9.80665);  // the contact pushes back
  if (gpu) {
    WARN("a GPU is present (" << why << "); the no-GPU error is not exercised here");
    return;
  }
  auto forced = withBroadphase("gpu");
  CHECK_THROWS_WITH(forced->build(), Catch::Contains("broadphase gpu") && Catch::Contains("ball.osim") && Catch::Contains("use cpu"));
}

TEST_CASE("BroadphaseIsReadInAnyCaseAndAnUnknownOneIsAnErrorAtItsLine") {
  test::pluginLoader().load(std::string(KNEESIM_PLUGIN_DIR) + "/libkneesim_contact.so");
  const std::string dir = makeMeshes(0.01);
  auto withBroadphase = [&](const std::string& kind) { return withBroadphaseOf(ballOnPlate(dir, 0.5, 0.0099, "Linear"), kind); };
  // The command line's choice (ModelBuildOptions::broadphase) overrides the model's: cpu on a model that asks for the GPU.
  auto model = test::modelFromXml(withBroadphase("GPU"), dir + "/ball.osim");
  model->build(ModelBuildOptions{geometry::ContactBackend::Cpu});
  SimTK::State s = model->initialState();
  model->system().realize(s, SimTK::Stage::Acceleration);
  CHECK(s.getUDot()[0] > -9.80665);
  const ReadResult bad = XmlComponentReader(test::registry()).readString(withBroadphase("cuda"), dir + "/ball.osim", "Model");
  const std::string errors = bad.diagnostics.format(Severity::Error);
  CHECK_THAT(errors, Catch::Contains("ball.osim:") && Catch::Contains("<broadphase>") && Catch::Contains("'cuda' is not known") &&
                         Catch::Contains("one of cpu, gpu, auto"));
}

namespace {

// The ball at height y (both heights are in contact with the plate).
std::unique_ptr<Model> builtBall(const std::string& dir, double y0, const std::string& law) {
  auto m = test::modelFromXml(ballOnPlate(dir, 0.5, y0, law), dir + "/ball.osim");
  m->build();
  return m;
}

SimTK::State ballAt(const Model& m, double y) {
  SimTK::State s = m.initialState();
  m.setCoordinateValue(s, *m.findCoordinate("y"), y);
  return s;
}

}  // namespace

TEST_CASE("TwoStatesOfOneContactModelEachSeeTheirOwnContact") {
  test::pluginLoader().load(std::string(KNEESIM_PLUGIN_DIR) + "/libkneesim_contact.so");
  const double R = 0.01, y1 = R - 1e-4, y2 = R - 2.5e-4;
  const std::string dir = makeMeshes(R);
  // Each state alone, in a model of its own.
  auto alone1 = builtBall(dir, R, "nonlinear"), alone2 = builtBall(dir, R, "nonlinear");
  const std::vector<double> ref1 = test::stateSnapshot(*alone1, ballAt(*alone1, y1));
  const std::vector<double> ref2 = test::stateSnapshot(*alone2, ballAt(*alone2, y2));
  REQUIRE(ref1[9] > 0);         // contact_area: in contact
  REQUIRE(ref1[1] != ref2[1]);  // force_y: the two poses press differently
  // Both states of one model, evaluated interleaved: forces first, then outputs and energy.
  auto model = builtBall(dir, R, "nonlinear");
  SimTK::State s1 = ballAt(*model, y1), s2 = ballAt(*model, y2);
  const auto got = test::interleavedSnapshots(*model, s1, s2);
  CHECK(got[0] == ref1);
  CHECK(got[1] == ref2);
  CHECK(got[2] == ref1);
}

TEST_CASE("AContactModelReadAndBuiltTwiceGivesBitwiseTheSameContact") {
  test::pluginLoader().load(std::string(KNEESIM_PLUGIN_DIR) + "/libkneesim_contact.so");
  const double R = 0.01;
  const std::string dir = makeMeshes(R);
  auto first = builtBall(dir, R - 1.5e-4, "linear"), second = builtBall(dir, R - 1.5e-4, "linear");
  const std::vector<double> a = test::stateSnapshot(*first, first->initialState());
  CHECK(a[9] > 0);  // contact_area: in contact
  CHECK(test::stateSnapshot(*second, second->initialState()) == a);
  CHECK(test::stateSnapshot(*first, first->initialState()) == a);
}

TEST_CASE("TheBuildOptionsBroadphaseOverridesTheModelsChoice") {
  // kneesim --broadphase reaches the contact through ToolOptions::build -> Model::build.
  test::pluginLoader().load(std::string(KNEESIM_PLUGIN_DIR) + "/libkneesim_contact.so");
  const std::string dir = makeMeshes(0.01);
  auto model = test::modelFromXml(ballOnPlate(dir, 0.5, 0.0099, "linear", "<broadphase>cpu</broadphase>"), dir + "/ball.osim");
  ModelBuildOptions options;
  options.broadphase = geometry::ContactBackend::Gpu;
  if (!geometry::gpuAvailable()) {
    CHECK_THROWS_WITH(model->build(options), Catch::Contains("broadphase gpu"));
    return;
  }
  model->build(options);
  const auto* contact = dynamic_cast<const Force*>(model->forces().front());
  REQUIRE(contact);
  CHECK(contact->typeName() == "ElasticFoundationContact");
  SimTK::State s = model->initialState();
  model->system().realize(s, SimTK::Stage::Acceleration);
  CHECK(s.getUDot()[0] > -9.80665);  // the GPU evaluates the contact
}

TEST_CASE("TheRimFadeRunsOnTheCpuOnlyGpuRefusesItAndAutoSaysSo", "[contact][rim_fade]") {
  // The GPU kernels have no rim fade (ContactOptions::rimFade): an explicit GPU request is an error naming it,
  // whether or not a device is present; auto runs the CPU evaluator and logs why.
  using namespace kneesim::geometry;
  const ElasticMaterial cartilage{5e6, 0.45};  // thesis ch. 6
  const ContactSurface layer(makeGridPatch(4, 4, 0.01, 0.01), 0.002, cartilage), punch(makeGridPatch(4, 4, 0.01, 0.01), 0.002, cartilage);
  ContactOptions options;
  options.rimFade = true;
  try {
    makeContactEvaluator(ContactBackend::Gpu, layer, punch, options);
    FAIL("the GPU backend took the rim fade");
  } catch (const GpuError& e) {
    CHECK_THAT(e.what(), Catch::Contains("rim fade") && Catch::Contains("use cpu or auto"));
  }
  std::vector<std::string> lines;
  const auto eval = makeContactEvaluator(ContactBackend::Auto, layer, punch, options, [&](const std::string& l) { lines.push_back(l); });
  REQUIRE(eval != nullptr);
  REQUIRE(lines.size() == 1);
  CHECK_THAT(lines[0], Catch::Contains("rim fade runs on the CPU only"));
}
