#pragma once
// One varied quantity of a batch study (<Variation> in a <BatchTool>'s <variations>).
//
//   <Variation name="layer_thickness">
//     <properties>model:/contactgeometryset/femur_condyles/thickness model:/contactgeometryset/tibia_plateau/thickness</properties>
//     <values>0.001 0.002 0.003</values>            a list; or <range>start end step</range>; or a distribution:
//     <distribution>uniform</distribution> <lower>0.9</lower> <upper>1.1</upper> <relative>true</relative>
//   </Variation>
//
// properties: where the value goes: "model:" (the base setup's model), "setup:" (the base setup itself) or
// "setupN:" (the N-th setup of the case's sequence, BatchTool.h; setup1: is setup:), then a component path and a
// property name; a path segment "*" matches every child at that level ("model:/forceset/*/linear_stiffness":
// every force with that property); PROPERTY[i] is element i (from 0) of a property of several numbers
// ("model:/bodyset/femur_r/femur_implant/orientation[0]": the first of a frame's three X-Y-Z angles), the
// other elements keeping their values.
// A list or range is one column of summary.csv (the variation's name), its value put into every property
// named. A distribution draws each property independently per case (seed, case and property decide the
// draw), one column per property: NAME.COMPONENT (NAME alone for one property).
// factors: one per entry of properties, multiplying the value put there (a total thickness split 0.5/0.5
// between two layers); the column holds the value before the factors.
// fixed: not varied, one text for every case (a choice such as the pressure law, a flag): the base setup
// or model changed for the whole batch, with no column in summary.csv.
// relative: the values are factors of each property's value in the base model or setup (1.1 = +10 %); the
// columns then hold the factors.
// additive: the values are added to each property's value in the base model or setup (times its factor), so
// that a change is written without knowing the base value ("+1 deg about the frame's parent X axis":
// orientation[0] with values in degrees and the factor pi/180); the columns then hold the changes.
#include "framework/Component.h"
#include "framework/EnumProperty.h"

#include <string>
#include <vector>

namespace kneesim::batch {

enum class Distribution { None, Normal, Uniform, TruncatedNormal };
const Choices<Distribution>& distributionChoices();

class Variation : public Component {
  KNEESIM_COMPONENT(Variation)
 public:
  Property<std::vector<std::string>> properties{this, "properties", Required{}, "",
                                                "model:PATH/PROPERTY or setup:PATH/PROPERTY, each; '*' in a path matches every child"};
  Property<std::vector<double>> values{this, "values", std::vector<double>{}, "", "The values, in the property's units (or factors, relative)"};
  Property<std::vector<double>> range{this, "range", std::vector<double>{}, "", "start end step: start, start+step, ... up to end (inclusive)"};
  EnumProperty<Distribution> distribution{this, "distribution", Distribution::None, distributionChoices(),
                                          "none (values or range), normal, uniform, truncated_normal"};
  Property<double> mean{this, "mean", 0.0, "", "normal, truncated_normal: mean"};
  Property<double> standardDeviation{this, "standard_deviation", 0.0, "", "normal, truncated_normal: standard deviation (>= 0)"};
  Property<double> lower{this, "lower", 0.0, "", "uniform: lower bound; truncated_normal: lower truncation"};
  Property<double> upper{this, "upper", 0.0, "", "uniform: upper bound; truncated_normal: upper truncation"};
  Property<bool> relative{this, "relative", false, "", "Values are factors of the base value of each property"};
  Property<bool> additive{this, "additive", false, "", "Values (times the factors) are added to the base value of each property"};
  Property<std::vector<double>> factors{this, "factors", std::vector<double>{}, "",
                                        "One per entry of properties: the value put there is value x factor (0.5 0.5 splits a total "
                                        "between two layers); empty: 1 for every entry"};
  Property<std::string> fixed{this, "fixed", "", "",
                              "Text put into every property named, in every case (a choice or flag, e.g. nonlinear); no column"};

  void validate(DiagnosticList& out) const override;
  bool sampled() const { return distribution() != Distribution::None; }
  bool isFixed() const { return fixed.isSet(); }
  // The list or range values (not for distributions).
  std::vector<double> listedValues() const;
};

// A draw of a distributed variation, for case `caseIndex` and property `propertyIndex` of the batch: the same
// inputs give the same number on every machine (splitmix64 hashing, Box-Muller, rejection for truncation).
double drawSample(const Variation& v, unsigned long long seed, int propertyIndex, int caseIndex);

}  // namespace kneesim::batch
