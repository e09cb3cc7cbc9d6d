// The Grand Challenge DM and Lenhart 2015 models load unmodified; the types we do not
// cover yet are skipped on request and listed.
#include "TestSupport.h"
#include "tools/ModelLoading.h"

#include <catch2/catch.hpp>

#include <map>

using namespace kneesim;

namespace {

std::map<std::string, int> countSkipped(const std::vector<SkippedComponent>& skipped) {
  std::map<std::string, int> counts;
  for (const auto& s : skipped) ++counts[s.tag];
  return counts;
}

const std::set<std::string> kNotYetCovered = {"Millard2012EquilibriumMuscle", "Blankevoort1991Ligament",
                                               "Smith2018ArticularContactForce", "Smith2018ContactMesh"};

}  // namespace

TEST_CASE("GrandChallengeDMLoadsAndBuildsWithTheSkippedTypesListed") {
  const std::string path = test::realData("tka-grand-challenge-DM/DM.osim");
  if (path.empty()) return;
  ModelLoadOptions options;
  options.skipTypes = kNotYetCovered;
  LoadedModel loaded = loadModel(path, test::registry(), options);
  const auto counts = countSkipped(loaded.skipped);
  CHECK(counts.at("Blankevoort1991Ligament") == 149);
  CHECK(counts.at("Millard2012EquilibriumMuscle") == 44);  // the 45th is the <defaults> template
  CHECK(counts.at("Smith2018ArticularContactForce") == 2);
  CHECK(counts.at("Smith2018ContactMesh") == 3);
  CHECK(loaded.model->joints().size() == 23);
  CHECK(loaded.model->coordinates().size() == 52);
  CHECK(loaded.model->forces().size() == 11);  // SpringGeneralizedForce
  // The knee is a 6-dof CustomJoint.
  CHECK(loaded.model->jointSet.get()->objects.begin()[12]->name() == "knee_r");
  CHECK(loaded.model->jointSet.get()->objects.begin()[12]->coordinates.size() == 6);
  // Display meshes are absent: one warning, not an error.
  CHECK(loaded.diagnostics.count(Severity::Warning) == 1);
  loaded.model->build();
  const SimTK::State s = loaded.model->initialState();
  CHECK(loaded.model->matter().getNumBodies() == 24);
  CHECK(std::isfinite(loaded.model->system().calcEnergy(s)));
}

TEST_CASE("Lenhart2015LoadsAndBuildsWithTheSkippedTypesListed") {
  const std::string path = test::realData("lenhart2015/lenhart2015.osim");
  if (path.empty()) return;
  ModelLoadOptions options;
  options.skipTypes = kNotYetCovered;
  LoadedModel loaded = loadModel(path, test::registry(), options);
  const auto counts = countSkipped(loaded.skipped);
  CHECK(counts.at("Blankevoort1991Ligament") == 76);
  CHECK(counts.at("Smith2018ContactMesh") == 3);
  CHECK(loaded.model->bodies().size() == 25);
  loaded.model->build();
  CHECK(std::isfinite(loaded.model->system().calcEnergy(loaded.model->initialState())));
}

TEST_CASE("WithoutSkippingTheUncoveredTypesAreErrorsAtTheirLines") {
  const std::string path = test::realData("lenhart2015/lenhart2015.osim");
  if (path.empty()) return;
  try {
    loadModel(path, test::registry());
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    const std::string what = e.what();
    CHECK_THAT(what, Catch::Contains("lenhart2015.osim:") && Catch::Contains("unknown type <Blankevoort1991Ligament>"));
    CHECK(e.diagnostics().count(Severity::Error) == 44 + 76 + 2 + 3);
  }
}
