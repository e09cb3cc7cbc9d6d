#pragma once
// What components see while the model builds its Simbody system (topology time only).
#include "model/Coordinate.h"
#include "model/Frame.h"
#include "model/ModelBuildOptions.h"
#include "model/ModelElement.h"

#include <Simbody.h>

#include <map>
#include <vector>

namespace kneesim {

class Actuator;
class Model;

struct CoordinateAddress {
  SimTK::MobilizedBodyIndex mobod;
  SimTK::MobilizerQIndex q;
  SimTK::MobilizerUIndex u;
};

class ModelBuildContext {
 public:
  ModelBuildContext(const Model& model, SimTK::MultibodySystem& system, SimTK::SimbodyMatterSubsystem& matter,
                    SimTK::GeneralForceSubsystem& forces, ModelBuildOptions options = {})
      : model(model), system(system), matter(matter), forces(forces), options(std::move(options)) {}

  const Model& model;
  SimTK::MultibodySystem& system;
  SimTK::SimbodyMatterSubsystem& matter;
  SimTK::GeneralForceSubsystem& forces;
  const ModelBuildOptions options;  // the user's choices for this build (command line, tool options)

  // The mobilized body a physical frame is fixed to (Ground for ground frames).
  const SimTK::MobilizedBody& mobilizedBody(const PhysicalFrame& frame) const;
  CoordinateAddress address(const Coordinate& coordinate) const;

  // Registers the element `component` made (see ModelElement.h); one per component.
  void addElement(const Component& component, ModelElement& element);
  // Registers `element`'s ModelElement::computeAhead as work the model may do ahead on several threads at each state
  // realized to Velocity (ModelBuildOptions::threads > 1), while the force `owner` (whose element reads the values) is
  // enabled. `large`: far costlier than a path (a contact's ray queries), listed first, so that the threads share the
  // paths after it rather than one waiting for it at the end.
  void addAheadWork(const ModelElement& element, SimTK::ForceIndex owner, bool large = false) {
    aheadWork.insert(large ? aheadWork.begin() + static_cast<std::ptrdiff_t>(largeAheadWork++) : aheadWork.end(), {&element, owner});
  }
  // The position of an actuator in Model::actuators(): its index in the model's control source.
  int actuatorIndex(const Actuator& actuator) const;

  // Filled by the model as it builds.
  std::map<const PhysicalFrame*, SimTK::MobilizedBodyIndex> bodyIndex;
  std::map<const Coordinate*, CoordinateAddress> coordinateIndex;
  std::map<const Actuator*, int> actuatorIndices;
  std::map<const Component*, ModelElement*> elements;  // not owned
  struct AheadWork {
    const ModelElement* element;
    SimTK::ForceIndex owner;
  };
  std::vector<AheadWork> aheadWork;  // the large ones first
  std::size_t largeAheadWork = 0;
};

}  // namespace kneesim
