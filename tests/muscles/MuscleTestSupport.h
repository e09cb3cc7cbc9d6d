#pragma once
// The test registry with the ligaments plugin (GeometryPath and its points) and the muscles plugin
// loaded, as the host loads them; inline muscle models; a constant control source.
#include "TestSupport.h"
#include "model/Force.h"

#include <memory>
#include <string>

namespace kneesim::test {

inline Registry& muscleRegistry() {
  loadMusclePlugins();
  return registry();
}

// test::modelFromXml, after loading the plugins.
inline std::unique_ptr<Model> muscleModelFromXml(const std::string& xml, const std::string& file = "inline.osim") {
  muscleRegistry();
  return modelFromXml(xml, file);
}

// The same excitation for every actuator at every time.
class ConstantControls : public ControlSource {
 public:
  explicit ConstantControls(double value) : value_(value) {}
  double control(int, const SimTK::State&) const override { return value_; }

 private:
  double value_;
};

}  // namespace kneesim::test
