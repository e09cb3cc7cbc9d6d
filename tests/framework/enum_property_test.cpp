// Choices are typed properties: parsed once when the file is read (any case, aliases), written back by
// their canonical name, and an unknown name is an error at file:line that lists the allowed names.
#include "framework/EnumProperty.h"
#include "framework/XmlComponentReader.h"

#include <catch2/catch.hpp>

using namespace kneesim;
using Catch::Contains;

namespace {

enum class Law { Linear, Logarithmic };

const Choices<Law>& lawChoices() {
  static const Choices<Law> choices{{{Law::Linear, "linear", {}}, {Law::Logarithmic, "nonlinear", {"logarithmic"}}},
                                    [](const std::string& t) { return property_text::equalsIgnoringCase(t, "hertz") ? std::string("is not provided yet") : std::string(); }};
  return choices;
}

class LawHolder : public Component {
  KNEESIM_COMPONENT(LawHolder)
 public:
  EnumProperty<Law> law{this, "law", Law::Linear, lawChoices(), "Pressure law"};
};

ReadResult readLaw(const std::string& value) {
  Registry registry;
  registry.add<LawHolder>("a component with one choice");
  return XmlComponentReader(registry).readString("<OpenSimDocument Version=\"40000\">\n<LawHolder name=\"h\">\n<law>" + value +
                                                     "</law>\n</LawHolder></OpenSimDocument>",
                                                 "setup.xml", "LawHolder");
}

Law lawOf(const ReadResult& r) {
  REQUIRE_FALSE(r.diagnostics.hasErrors());
  return static_cast<const LawHolder&>(*r.root).law();
}

}  // namespace

TEST_CASE("EnumPropertyTakesItsCanonicalNameAndKeepsTheDefaultWhenAbsent") {
  CHECK(lawOf(readLaw("nonlinear")) == Law::Logarithmic);
  CHECK(lawOf(readLaw("linear")) == Law::Linear);
  LawHolder fresh;
  CHECK(fresh.law() == Law::Linear);
  CHECK(fresh.law.text() == "linear");
}

TEST_CASE("EnumPropertyAcceptsAliasesAnyCaseAndSurroundingSpace") {
  CHECK(lawOf(readLaw("logarithmic")) == Law::Logarithmic);
  CHECK(lawOf(readLaw("NonLinear")) == Law::Logarithmic);
  CHECK(lawOf(readLaw("  LINEAR\n ")) == Law::Linear);
}

TEST_CASE("EnumPropertyWritesTheCanonicalNameOfAnAlias") {
  const ReadResult r = readLaw("Logarithmic");
  REQUIRE_FALSE(r.diagnostics.hasErrors());
  CHECK(static_cast<const LawHolder&>(*r.root).law.text() == "nonlinear");
}

TEST_CASE("UnknownChoiceIsAReadTimeErrorAtItsLineListingTheAllowedNames") {
  const ReadResult r = readLaw("quadratic");
  REQUIRE(r.diagnostics.count(Severity::Error) == 1);
  const std::string e = r.diagnostics.format(Severity::Error);
  CHECK_THAT(e, Contains("setup.xml:3") && Contains("<law>") && Contains("'quadratic' is not known"));
  CHECK_THAT(e, Contains("one of linear, nonlinear (or logarithmic)"));
  // A name the choices know of but refuse says why.
  CHECK_THAT(readLaw("Hertz").diagnostics.format(Severity::Error), Contains("'Hertz' is not provided yet"));
  CHECK(readLaw("").diagnostics.hasErrors());
}

TEST_CASE("ChoicesParseOrThrowNamesTheValueAndTheAllowedNames") {
  CHECK(lawChoices().parseOrThrow("NONLINEAR", "--law") == Law::Logarithmic);
  CHECK_THROWS_WITH(lawChoices().parseOrThrow("cubic", "--law"),
                    Contains("--law 'cubic' is not known") && Contains("use one of linear, nonlinear"));
}

TEST_CASE("EnumPropertyDescribesItsAllowedValues") {
  LawHolder holder;
  CHECK(holder.law.typeDescription() == "one of linear, nonlinear (or logarithmic)");
}
