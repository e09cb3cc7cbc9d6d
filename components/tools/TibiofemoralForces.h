#pragma once
// The tibiofemoral contact forces of a co-simulation as the instrumented implant measures them: the
// compressive load on the tibial insert along the tibia's long axis, medial, lateral and total [N], over
// the trial's own time. Taken from a contact's outputs in a force-outputs table (NAME_forces.sto, written
// by CMCTool and ForwardTool; plugins/contact/ElasticFoundationContact.h) by the replay's law
// (insertCompression, tools/TibiofemoralForceReplay.h) with the long axis a_B = y:
//   compression = -REGION_casting_force . y,
// REGION_casting_force_x/_y/_z the force on the casting body in its own frame. This assumes what DM.osim, Lenhart
// 2015 and the JAM models do: the tibial insert (or cartilage) is the casting mesh, fixed to the tibia,
// whose y axis is its long axis (OpenSim's segment convention: y proximal), so the femur pushes it along -y.
// The regions are the contact's region_names (medial lateral by default): medial + lateral = total.
#include "io/StorageTable.h"
#include "tools/KneeForceAgreement.h"

#include <string>

namespace kneesim {

// The contact among the table's forces that has medial and lateral casting-force outputs: `preferred` if
// given, else the only one, else the only one whose name holds "knee", "tf" or "tibi" (DM's knee_contact,
// not pf_contact). Throws InputError naming the file, the candidates and the fix (--contact NAME).
std::string tibiofemoralContactName(const io::StorageTable& forces, const std::string& preferred = "");

// The forces of contact `contact` (tibiofemoralContactName). Throws InputError naming the file and the
// missing column, and what writes it.
gait::KneeForces tibiofemoralForces(const io::StorageTable& forces, const std::string& contact);

// Writes `time,medial_N,lateral_N,total_N` (the header exactly so), one row per sample. Throws
// io::FileAccessError naming the file if it cannot be written.
void writeTibiofemoralForcesCsv(const std::string& path, const gait::KneeForces& forces);

}  // namespace kneesim
