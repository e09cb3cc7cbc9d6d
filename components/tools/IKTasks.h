#pragma once
// The tasks of an inverse-kinematics setup, as OpenSim's <IKTaskSet> writes them:
//   <IKMarkerTask name="R.ASIS"><apply>true</apply><weight>10</weight></IKMarkerTask>
//   <IKCoordinateTask name="subtalar_angle_r"><apply>true</apply><weight>1000</weight>
//     <value_type>default_value</value_type><value>0</value></IKCoordinateTask>
// A marker task names a marker of the model and a column of the .trc; a coordinate task names a
// coordinate of the model and the value it should keep (its default, a manual value, or a column of
// coordinate_file). The weights enter the objective of InverseKinematicsSolver.h.
#include "framework/EnumProperty.h"
#include "model/ComponentSet.h"

namespace kneesim {

class IKTask : public ModelComponent {
 public:
  static constexpr const char* ClassTypeName = "IKTask";
  Property<bool> apply{this, "apply", true, "", "Whether the solve uses this task"};
  Property<double> weight{this, "weight", 1.0, "", "Weight of the task's squared error in the objective (>= 0)"};
  void validate(DiagnosticList& out) const override;
};

class IKMarkerTask : public IKTask {
  KNEESIM_COMPONENT(IKMarkerTask)
};

enum class IKValueType { DefaultValue, ManualValue, FromFile };
const Choices<IKValueType>& ikValueTypeChoices();

class IKCoordinateTask : public IKTask {
  KNEESIM_COMPONENT(IKCoordinateTask)
 public:
  EnumProperty<IKValueType> valueType{this, "value_type", IKValueType::DefaultValue, ikValueTypeChoices(),
                                      "Target: the coordinate's default_value, <value>, or its column of coordinate_file"};
  // OpenSim uses the number as it stands (no degree conversion), as KneeSim does.
  Property<double> value{this, "value", 0.0, "rad or m", "Target for value_type manual_value"};
};

KNEESIM_DEFINE_SET(IKTaskSet, IKTask)

}  // namespace kneesim
