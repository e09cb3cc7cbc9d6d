#pragma once
// The read batch behind a BatchPlan (private to the batch area): the batch setup, the case's setups (the base
// setup, then the next_setup_files) and the base setup's model as component trees, and where each parameter's
// value goes. The trees are those of the case folders:
// their file paths already point from a case folder (cases/case_K) to the inputs, and applyCase puts one
// case's values in. Not for concurrent use (one case at a time per process).
#include "batch/BatchTool.h"
#include "framework/XmlComponentReader.h"

#include <memory>
#include <string>
#include <vector>

namespace kneesim::batch::detail {

// One property a parameter writes.
struct Target {
  bool inModel = false;
  Component* component = nullptr;
  ValuePropertyBase* property = nullptr;
  int element = -1;      // the element of a property of several numbers (PropertyPath.h); -1: the whole property
  double base = 0;       // its value (or its element's) in the base model or setup
  double factor = 1;     // the variation's factor of this entry of its properties
  bool integer = false;  // an integer property: values must be whole numbers
  std::string where;     // "model:/forceset/ACLam/linear_stiffness", "model:/.../orientation[0]", for messages
};

// One column of summary.csv: a list/range variation (every property it names) or one property of a distribution.
struct Parameter {
  std::string name;
  const Variation* variation = nullptr;
  std::vector<Target> targets;
  int drawIndex = 0;  // distributions: the property's index in the batch (decides its draws)
};

// One setup of a case's sequence, and the file it is written to in the case folder.
struct Step {
  ReadResult setup;      // root: a Tool
  std::string caseFile;  // "setup.xml" (the base setup), "setup_2.xml", ...
};

struct PlanData {
  ReadResult batch;  // root: the BatchTool
  const BatchTool* tool = nullptr;
  std::vector<Step> steps;  // steps[0]: the base setup; run in order, all in the case's folder
  ReadResult model;  // root: the base setup's Model (when the tool has one)
  bool modelVaried = false;
  std::vector<Parameter> parameters;
};

// Puts case values (plan.values[k], one per parameter) into the trees. Throws InputError naming the case,
// the property and the problem for a value the property cannot take (a fraction for an integer, text it
// refuses).
void applyCase(const PlanData& data, const std::vector<double>& values, int caseIndex);

}  // namespace kneesim::batch::detail
