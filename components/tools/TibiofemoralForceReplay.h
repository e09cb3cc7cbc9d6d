#pragma once
// The tibiofemoral forces an instrumented tibial tray measures (issue 17), replayed from a simulation's states:
// per state, the compressive force on the tibial insert along the tibia's long axis, per compartment and in total,
//   F_k = -f_k,B . a_B,   k = medial, lateral;   F_total = F_medial + F_lateral
// f_k,B: the contact force on the casting surface (the insert) over region k, in the casting body's frame B (an
// ElasticFoundationContact's outputs REGION_casting_force_x/_y/_z, its two regions by region_names, medial and
// lateral); a_B the tibia's long axis in B (OpenSim: +y, proximal). This assumes, as DM.osim, Lenhart 2015 and the
// JAM models do, that the insert (or tibial cartilage) is the casting mesh and is fixed to the tibia. Positive is
// compression: the femoral component pushes the insert distally, along -a.
//
// TibiofemoralForcesTool writes them as CSV, one row per row of a states (or coordinates) file:
//   time,medial_N,lateral_N,total_N
// in the file's own time (the trial's, for CMC of a trial), each row handed to the OS as it is computed
// (a failure keeps the rows before it). Run it as
//   kneesim tool TibiofemoralForcesTool model_file=DM.osim states_file=RUN_states.sto results_directory=OUT
// It needs only the states, so it also serves runs that wrote no force outputs; `kneesim knee-report` (tools/
// KneeGaitReport.h) writes the same file from a run's NAME_forces.sto.
#include "io/TextStreamWriter.h"
#include "io/StorageTable.h"
#include "model/Model.h"
#include "tools/ModelTool.h"

#include <Simbody.h>

#include <string>

namespace kneesim {

struct TibiofemoralForceRow {
  double time = 0;                         // [s]
  double medial = 0, lateral = 0, total = 0;  // [N], compressive
};

// The law above, written once for the replay and for a run's force outputs (tools/TibiofemoralForces.h): the
// compression on the insert of the contact force f_B on it, along the tibia's long axis a_B. [N]
inline double insertCompression(const SimTK::Vec3& f_B, const SimTK::UnitVec3& a_B) { return -SimTK::dot(f_B, a_B); }

// The forces of one contact at a state (realized to Position or further).
class TibiofemoralForceProbe {
 public:
  // Throws InputError naming the model file and the fix when the model has no such force or the force has no
  // medial/lateral casting-force outputs.
  TibiofemoralForceProbe(const Model& model, const std::string& contactName, const SimTK::Vec3& longAxis_B = SimTK::Vec3(0, 1, 0));
  TibiofemoralForceRow at(const SimTK::State& s) const;

 private:
  const Force* contact_ = nullptr;
  SimTK::UnitVec3 a_B_;
  std::size_t medial_ = 0, lateral_ = 0;  // index of REGION_casting_force_x among the contact's outputs
  std::size_t outputCount_ = 0;
};

// The CSV file: header `time,medial_N,lateral_N,total_N`, then one row per write(), handed to the OS whole.
class TibiofemoralForcesCsv {
 public:
  // Throws FileAccessError naming the path.
  explicit TibiofemoralForcesCsv(const std::string& path);
  void write(const TibiofemoralForceRow& row);
  void close() { file_.close(); }
  const std::string& path() const { return file_.path(); }
  static constexpr const char* kHeader = "time,medial_N,lateral_N,total_N";

 private:
  io::TextStreamWriter file_;
};

// Sets the coordinates (and speeds, and auxiliary states, where the table has them) of row `row` of `table`
// on s: columns /jointset/J/C/value (OpenSim 4 states) or C (a coordinates .mot; degrees where inDegrees).
// Returns how many coordinates the table set.
int setStateFromRow(const Model& model, const io::StorageTable& table, std::size_t row, SimTK::State& s);

class TibiofemoralForcesTool : public ModelTool {
  KNEESIM_COMPONENT(TibiofemoralForcesTool)
 public:
  TibiofemoralForcesTool() : ModelTool("./") {}
  Property<std::string> statesFile{this, "states_file", Required{}, "",
                                   "States (.sto, e.g. CMC's NAME_states.sto) or coordinates (.mot), relative to the setup file"};
  Property<std::string> contactForce{this, "contact_force", "knee_contact", "", "The tibiofemoral contact force (an ElasticFoundationContact)"};
  Property<Vec3d> tibiaLongAxis{this, "tibia_long_axis", {0, 1, 0}, "",
                                "The tibia's long axis in the frame of the body the insert (casting mesh) is fixed to, proximally (OpenSim: +y)"};
  Property<std::string> outputFile{this, "output_file", "tibiofemoral_forces.csv", "", "The CSV, in results_directory"};

  void validate(DiagnosticList& out) const override;
  void run(Registry& registry, PluginLoader& plugins, const ToolOptions& options) override;
};

void registerTibiofemoralForcesTypes(Registry& registry);

}  // namespace kneesim
