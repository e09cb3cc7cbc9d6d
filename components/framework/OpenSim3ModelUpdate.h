#pragma once
// Reads OpenSim 3.x (and 2.x) model files by rewriting their XML, in place and before any component is made, into
// the OpenSim 4.0 layout, as OpenSim's own reader updates old documents (written from the two file formats as
// opensim-core's 3.3 and 4.0 models use them; no OpenSim code). What changes:
//
//   3.x                                                  4.0
//   <BodySet> <Body name="ground"> (the body with        <Ground name="ground"> (its wrap objects kept); paths to
//     an empty <Joint/>)                                 it are /ground
//   <Body> <inertia_xx>..<inertia_yz>                    <inertia>xx yy zz xy xz yz</inertia>
//   <Body> <Joint> <SliderJoint name="j">                <JointSet> <SliderJoint name="j"> in body order, with
//       <parent_body>P</parent_body>                       <socket_parent_frame>P_offset</socket_parent_frame>
//       <location_in_parent> <orientation_in_parent>       <socket_child_frame>B_offset</socket_child_frame>
//       <location> <orientation>                           <frames> <PhysicalOffsetFrame name="P_offset">
//       <CoordinateSet><objects><Coordinate>..               <socket_parent>/ground or /bodyset/P, <translation>,
//       <reverse>true</reverse>                              <orientation>; and B_offset on /bodyset/B
//                                                          <coordinates><Coordinate>..; reverse=true swaps the
//                                                          two frame sockets (the coordinates then move the
//                                                          parent relative to the child, as in 3.x)
//   <Coordinate> <motion_type>, <initial_value>          dropped (the joint type decides the motion type)
//   <PathPoint> (and Conditional-, MovingPathPoint)      <socket_parent_frame>/bodyset/NAME (or /ground);
//     <body>NAME</body>, <coordinate>C</coordinate>      <socket_coordinate>/jointset/J/C (x_, y_, z_ alike)
//   <Marker> <body>NAME</body>                           <socket_parent_frame>/bodyset/NAME
//   <ContactGeometry...> <body_name>NAME</body_name>     <socket_frame>/bodyset/NAME
//   <VisibleObject> (bodies, paths, markers)             dropped: display only (one warning counts them)
//   <FreeJoint> <use_euler_angles>                       dropped (4.0's FreeJoint always uses X-Y-Z angles)
//
// <objects>/<groups> sets and <isDisabled> read as they are. Elements are renamed and moved rather than rebuilt,
// so they keep their parse line; the few new ones (the offset frames, the frame sockets, the JointSet) are given the
// line of the 3.x element they stand for in `lineOf`, so every error about a converted element still names the
// line the user wrote.
#include "framework/Diagnostics.h"

#include <map>
#include <string>

namespace tinyxml2 { class XMLElement; }

namespace kneesim {

struct OpenSim3Update {
  // Elements the update created, with the line of the 3.x element each stands for.
  std::map<const tinyxml2::XMLElement*, int> lineOf;
};

// Rewrites `model` (the <Model> of a document of `version` < 40000) into the 4.0 layout. Problems the update
// itself finds (a body with two joints) go to `out` at `file`:line; one warning says the file was converted.
void updateOpenSim3Model(tinyxml2::XMLElement& model, int version, const std::string& file, OpenSim3Update& update,
                         DiagnosticList& out);

}  // namespace kneesim
