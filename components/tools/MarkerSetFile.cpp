#include "tools/MarkerSetFile.h"

#include "framework/XmlComponentReader.h"

#include <tinyxml2.h>

#include <map>
#include <set>

namespace kneesim {

namespace {

std::string textOf(const tinyxml2::XMLElement& e) { return property_text::trim(e.GetText() ? e.GetText() : ""); }

// OpenSim 3 names the body; OpenSim 4 gives a frame path.
std::string framePathOfBody(const std::string& body) { return body == "ground" ? "/ground" : "/bodyset/" + body; }

// Display-only content of a marker (OpenSim 3 and 4), not used by KneeSim.
const std::set<std::string>& displayTags() {
  static const std::set<std::string> tags{"fixed", "attached_geometry", "VisibleObject", "color", "Appearance", "frame_geometry"};
  return tags;
}

std::unique_ptr<Marker> readMarker(const tinyxml2::XMLElement& e, const std::string& file) {
  const SourceLocation at{file, e.GetLineNum()};
  const char* name = e.Attribute("name");
  if (!name || !*name) throw InputError(at.str() + ": <Marker> has no name; give it one, e.g. <Marker name=\"R_Asis\">");
  auto marker = std::make_unique<Marker>();
  marker->setName(name);
  marker->setLocation(at);
  bool hasFrame = false, hasLocation = false;
  for (const auto* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) {
    const std::string tag = c->Name();
    const SourceLocation where{file, c->GetLineNum()};
    if (tag == "socket_parent_frame" || tag == "body") {
      marker->parentFrame.setPath(tag == "body" ? framePathOfBody(textOf(*c)) : textOf(*c), where);
      hasFrame = true;
    } else if (tag == "location") {
      Vec3d p{};
      if (const std::string problem = property_text::parse(textOf(*c), p); !problem.empty())
        throw InputError(where.str() + ": <location> of marker '" + std::string(name) + "': " + problem + "; give three numbers in metres");
      marker->locationInFrame.set(p);
      marker->locationInFrame.markSet(where);
      hasLocation = true;
    } else if (!displayTags().count(tag)) {
      throw InputError(where.str() + ": unknown element <" + tag + "> in marker '" + std::string(name) +
                       "'; a marker has <socket_parent_frame> (or OpenSim 3's <body>), <location> and <fixed>");
    }
  }
  if (!hasFrame)
    throw InputError(at.str() + ": marker '" + std::string(name) + "' names no frame; add <socket_parent_frame>/bodyset/BODY</socket_parent_frame>");
  if (!hasLocation) throw InputError(at.str() + ": marker '" + std::string(name) + "' has no <location>; add its position in its frame (m)");
  return marker;
}

}  // namespace

int addMarkerSetFile(Model& model, const std::string& file) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(file.c_str()) != tinyxml2::XML_SUCCESS)
    throw InputError(file + (doc.ErrorLineNum() > 0 ? ":" + std::to_string(doc.ErrorLineNum()) : std::string()) +
                     ": the marker set file cannot be read (" + std::string(doc.ErrorStr() ? doc.ErrorStr() : "") +
                     "); check the path and that it is an XML <MarkerSet>");
  const tinyxml2::XMLElement* set = doc.RootElement();
  if (set && std::string(set->Name()) == "OpenSimDocument") set = set->FirstChildElement("MarkerSet");
  if (!set || std::string(set->Name()) != "MarkerSet")
    throw InputError(file + ":" + std::to_string(doc.RootElement() ? doc.RootElement()->GetLineNum() : 1) +
                     ": the marker set file holds no <MarkerSet>; give a file whose root (or <OpenSimDocument>'s child) is <MarkerSet>");
  const tinyxml2::XMLElement* objects = set->FirstChildElement("objects");
  if (!objects) throw InputError(file + ":" + std::to_string(set->GetLineNum()) + ": <MarkerSet> has no <objects>; put the <Marker> elements in <objects>");

  std::map<std::string, std::unique_ptr<Marker>> fromFile;
  std::vector<std::string> order;
  for (const auto* e = objects->FirstChildElement(); e; e = e->NextSiblingElement()) {
    if (std::string(e->Name()) != "Marker")
      throw InputError(file + ":" + std::to_string(e->GetLineNum()) + ": <" + e->Name() + "> in a marker set; only <Marker> belongs there");
    auto marker = readMarker(*e, file);
    const std::string name = marker->name();
    if (fromFile.count(name))
      throw InputError(file + ":" + std::to_string(e->GetLineNum()) + ": marker '" + name + "' is given twice; keep one");
    order.push_back(name);
    fromFile[name] = std::move(marker);
  }

  // The model's markers that the file does not replace, then the file's markers.
  if (!model.markerSet) model.markerSet.set(std::make_unique<MarkerSet>());
  MarkerSet& markers = *model.markerSet.get();
  for (auto& kept : markers.objects.release())
    if (!fromFile.count(kept->name())) markers.objects.add(std::move(kept));
  for (const std::string& name : order) markers.objects.add(std::move(fromFile[name]));

  DiagnosticList problems;
  connectSockets(model, problems);
  validateTree(model, problems);
  if (problems.hasErrors()) throw InputError("after adding the markers of " + file + ", the model has errors:", problems);
  return static_cast<int>(order.size());
}

}  // namespace kneesim
