#pragma once
// Markers from a separate <MarkerSet> file (KneeSim extension <marker_set_file> of the IK setup), as
// DM's DM_markers.xml or the marker files of OpenSim's scale tool. Both layouts are read:
//   OpenSim 4: <Marker name="R_Asis"><socket_parent_frame>/bodyset/pelvis</socket_parent_frame><location>x y z</location>
//   OpenSim 3: <Marker name="R_Asis"><body>pelvis</body><location>x y z</location><fixed>false</fixed>
// with or without an <OpenSimDocument> around the set. A marker of the file replaces the model's marker of
// the same name and the others are added, as OpenSim's Model::updateMarkerSet does.
#include "model/Model.h"

#include <string>

namespace kneesim {

// Adds the file's markers to `model` (before build) and connects them. Throws InputError as
// "FILE:LINE: problem; fix" for an unreadable file, a marker without a name, frame or location, or a
// frame the model lacks. Returns how many markers the file held.
int addMarkerSetFile(Model& model, const std::string& file);

}  // namespace kneesim
