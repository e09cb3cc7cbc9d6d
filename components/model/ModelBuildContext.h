#pragma once
// What components see while the model builds its Simbody system (topology time only).
#include "model/Coordinate.h"
#include "model/Frame.h"
#include "model/ModelBuildOptions.h"

#include <Simbody.h>

#include <map>

namespace kneesim {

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

  // Filled by the model as it builds.
  std::map<const PhysicalFrame*, SimTK::MobilizedBodyIndex> bodyIndex;
  std::map<const Coordinate*, CoordinateAddress> coordinateIndex;
};

}  // namespace kneesim
