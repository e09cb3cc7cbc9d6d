// XmlComponentWriter: what it writes, XmlComponentReader reads back to the same tree.
#include "TestSupport.h"
#include "framework/XmlComponentReader.h"
#include "framework/XmlComponentWriter.h"

#include <catch2/catch.hpp>

#include <set>
#include <string>
#include <vector>

using namespace kneesim;
using Catch::Matchers::Contains;

namespace {

// The plugins whose types the real models use; muscles are not covered yet and are skipped on read.
Registry& fullRegistry() {
  static const bool loaded = [] {
    test::pluginLoader().load(std::string(KNEESIM_PLUGIN_DIR) + "/libkneesim_ligaments.so");
    test::pluginLoader().load(std::string(KNEESIM_PLUGIN_DIR) + "/libkneesim_contact.so");
    return true;
  }();
  (void)loaded;
  return test::registry();
}

// Skipped on read, as the real-model tests skip them: muscles are not covered yet; lenhart2015's contact
// meshes name a femoral cartilage file that is not in the shared data (tests/ligaments skips them too).
const std::set<std::string> kMuscles = {"Millard2012EquilibriumMuscle", "Thelen2003Muscle"};
const std::set<std::string> kMusclesAndContact = {"Millard2012EquilibriumMuscle", "Smith2018ArticularContactForce",
                                                  "Smith2018ContactMesh"};

ReadResult readModel(const std::string& text, const std::string& path, const std::set<std::string>& skipTypes) {
  ReadOptions options;
  options.skipTypes = skipTypes;
  ReadResult r = XmlComponentReader(fullRegistry(), options).readString(text, path, "Model");
  INFO(r.diagnostics.format(Severity::Error));
  REQUIRE_FALSE(r.diagnostics.hasErrors());
  REQUIRE(r.root);
  return r;
}

// The first line where two listings differ, for the failure message.
std::string firstDifference(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  for (std::size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
    const std::string x = i < a.size() ? a[i] : "(end)", y = i < b.size() ? b[i] : "(end)";
    if (x != y) return "line " + std::to_string(i) + ":\n  read:    " + x + "\n  re-read: " + y;
  }
  return "";
}

// Reads the file, writes the tree, reads that text back (under the same path, so relative files resolve
// alike) and compares every component, value property text and socket path.
void checkRoundTrip(const std::string& relative, const std::set<std::string>& skipTypes, std::size_t minimumLines) {
  const std::string path = test::realData(relative);
  if (path.empty()) return;
  const ReadResult first = readModel(test::readFileText(path), path, skipTypes);
  WriteOptions options;
  options.documentVersion = first.documentVersion;
  const std::string written = XmlComponentWriter(options).writeString(*first.root);
  const ReadResult second = readModel(written, path, skipTypes);
  CHECK(second.documentVersion == first.documentVersion);
  CHECK(second.skipped.empty());  // the skipped components were not in the tree, so they are not written
  const auto a = test::treeListing(*first.root), b = test::treeListing(*second.root);
  INFO(firstDifference(a, b));
  CHECK(a.size() >= minimumLines);
  CHECK(a == b);
}

}  // namespace

TEST_CASE("GrandChallengeDMReadWrittenAndReadAgainIsTheSameTree") {
  checkRoundTrip("tka-grand-challenge-DM/DM.osim", kMuscles, 4500);  // 4,890 lines: ligaments and contact included
}

TEST_CASE("Lenhart2015ReadWrittenAndReadAgainIsTheSameTree") {
  checkRoundTrip("lenhart2015/lenhart2015.osim", kMusclesAndContact, 3500);  // 3,591 lines: ligaments included
}

TEST_CASE("Gait2354ReadWrittenAndReadAgainIsTheSameTree") {
  checkRoundTrip("gait2354/gait2354_simbody.osim", kMuscles, 900);  // 933 lines
}

TEST_CASE("WrittenModelUsesOpenSimFormsAndOmitsWhatWasNeverSet") {
  const auto model = test::modelFromXml(test::pendulumModelXml(2.0, 0.5, 0.25));
  const std::string xml = XmlComponentWriter(WriteOptions{40000, "made by -- a test"}).writeString(*model);
  CHECK_THAT(xml, Contains("<?xml version=\"1.0\" encoding=\"UTF-8\"?>"));
  CHECK_THAT(xml, Contains("<!-- made by - - a test -->"));
  CHECK_THAT(xml, Contains("<OpenSimDocument Version=\"40000\">"));
  CHECK_THAT(xml, Contains("<BodySet name=\"bodyset\">"));  // an object property in OpenSim's unwrapped form
  CHECK_THAT(xml, Contains("<mass>2</mass>"));
  CHECK_THAT(xml, Contains("<socket_parent_frame>/ground</socket_parent_frame>"));
  CHECK_THAT(xml, Contains("<coordinates>"));                // a list property around its items
  CHECK_THAT(xml, !Contains("default_speed_value"));        // left at its default, so not written
  CHECK_THAT(xml, !Contains("<groups"));                    // ignored on read, dropped on write
  CHECK(test::treeListing(*test::modelFromXml(xml)) == test::treeListing(*model));
}

TEST_CASE("TextWithMarkupCharactersIsEscapedAndReadsBackUnchanged") {
  auto model = test::modelFromXml(test::pendulumModelXml(1.0, 1.0, 0.0));
  model->credits.set("a <test> & more");
  const std::string xml = XmlComponentWriter(WriteOptions{0, ""}).writeString(*model);
  CHECK_THAT(xml, !Contains("OpenSimDocument"));
  CHECK_THAT(xml, Contains("<credits>a &lt;test&gt; &amp; more</credits>"));
  CHECK(test::modelFromXml(xml)->credits() == "a <test> & more");
}

TEST_CASE("WritingIntoAMissingFolderNamesThePath") {
  const auto model = test::modelFromXml(test::pendulumModelXml(1.0, 1.0, 0.0));
  CHECK_THROWS_WITH(XmlComponentWriter().writeFile("/nonexistent-folder/model.osim", *model),
                    Contains("/nonexistent-folder/model.osim") && Contains("cannot create the file") &&
                        Contains("No such file or directory"));
}
