#include "framework/OpenSim3ModelUpdate.h"

#include <tinyxml2.h>

#include <cstring>
#include <vector>

namespace kneesim {

namespace {

using tinyxml2::XMLElement;

std::string trimmed(const char* text) {
  if (!text) return "";
  std::string s = text;
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
}

std::string textOf(const XMLElement* e) { return e ? trimmed(e->GetText()) : ""; }
std::string nameOf(const XMLElement& e) { return trimmed(e.Attribute("name")); }

std::vector<XMLElement*> children(XMLElement& parent, const char* name = nullptr) {
  std::vector<XMLElement*> out;
  for (XMLElement* c = parent.FirstChildElement(name); c; c = c->NextSiblingElement(name)) out.push_back(c);
  return out;
}

// The members of a 3.x set: the children of its <objects> (none without one).
std::vector<XMLElement*> setMembers(XMLElement& set) {
  XMLElement* objects = set.FirstChildElement("objects");
  return objects ? children(*objects) : std::vector<XMLElement*>{};
}

class Updater {
 public:
  Updater(XMLElement& model, const std::string& file, OpenSim3Update& update, DiagnosticList& out)
      : model_(model), file_(file), update_(update), out_(out) {}

  void run(int version) {
    XMLElement* bodySet = model_.FirstChildElement("BodySet");
    if (bodySet) {
      const std::vector<XMLElement*> bodies = setMembers(*bodySet);
      findGround(bodies);
      for (XMLElement* body : bodies) recordCoordinates(*body);
      for (XMLElement* body : bodies) updateBody(*body, *bodySet);
    }
    if (!model_.FirstChildElement("Ground")) {
      XMLElement* ground = created("Ground", model_.GetLineNum());
      ground->SetAttribute("name", "ground");
      model_.InsertFirstChild(ground);
    }
    updateTree(model_);
    std::string what = "OpenSim " + std::string(version >= 30000 ? "3.x" : "2.x") + " document (Version " +
                       std::to_string(version) + "): converted on read to the OpenSim 4.0 layout (joints with offset "
                       "frames, path point frames)";
    if (displayElements_ > 0) what += "; " + std::to_string(displayElements_) + " display element(s) (VisibleObject) ignored";
    out_.warning({file_, model_.GetLineNum()}, what,
                 "to read it without converting it each time, open and save it once in OpenSim 4.x");
  }

 private:
  XMLElement* created(const char* tag, int line) {
    XMLElement* e = model_.GetDocument()->NewElement(tag);
    update_.lineOf[e] = line;
    return e;
  }
  XMLElement* createdWithText(const char* tag, const std::string& text, int line) {
    XMLElement* e = created(tag, line);
    e->SetText(text.c_str());
    return e;
  }
  // 3.x has no Ground: it is the body without a joint (an empty <Joint/>), the first in the set.
  void findGround(const std::vector<XMLElement*>& bodies) {
    for (XMLElement* body : bodies) {
      if (std::strcmp(body->Name(), "Body") != 0) continue;
      const XMLElement* joint = body->FirstChildElement("Joint");
      if (!joint || !joint->FirstChildElement()) {
        groundName_ = nameOf(*body);
        groundBody_ = body;
        return;
      }
    }
  }

  std::string framePath(const std::string& body) const {
    if (body == groundName_ || body == "ground") return "/ground";
    return "/bodyset/" + body;
  }

  std::string coordinatePath(const std::string& coordinate) const {
    auto it = jointOfCoordinate_.find(coordinate);
    return it == jointOfCoordinate_.end() ? coordinate : "/jointset/" + it->second + "/" + coordinate;
  }

  void recordCoordinates(XMLElement& body) {
    XMLElement* holder = body.FirstChildElement("Joint");
    XMLElement* joint = holder ? holder->FirstChildElement() : nullptr;
    XMLElement* coordinateSet = joint ? joint->FirstChildElement("CoordinateSet") : nullptr;
    if (!coordinateSet) return;
    for (XMLElement* c : setMembers(*coordinateSet)) jointOfCoordinate_[nameOf(*c)] = nameOf(*joint);
  }

  XMLElement& jointSetObjects(XMLElement& bodySet) {
    if (!jointObjects_) {
      XMLElement* jointSet = model_.FirstChildElement("JointSet");
      if (!jointSet) {
        jointSet = created("JointSet", bodySet.GetLineNum());
        jointSet->SetAttribute("name", "jointset");
        model_.InsertAfterChild(&bodySet, jointSet);
      }
      jointObjects_ = jointSet->FirstChildElement("objects");
      if (!jointObjects_) {
        jointObjects_ = created("objects", bodySet.GetLineNum());
        jointSet->InsertEndChild(jointObjects_);
      }
    }
    return *jointObjects_;
  }

  void updateBody(XMLElement& body, XMLElement& bodySet) {
    if (&body == groundBody_) {
      // Ground keeps its name and wrap objects; mass, inertia and the empty joint mean nothing there.
      body.SetName("Ground");
      body.SetAttribute("name", "ground");
      for (XMLElement* c : children(body))
        if (std::strcmp(c->Name(), "WrapObjectSet") != 0 && std::strcmp(c->Name(), "VisibleObject") != 0)
          body.DeleteChild(c);
      model_.InsertFirstChild(&body);
      return;
    }
    updateInertia(body);
    XMLElement* holder = body.FirstChildElement("Joint");
    if (!holder) return;  // a body without a joint: reported as unconnected when the model is built
    const std::vector<XMLElement*> joints = children(*holder);
    if (joints.size() > 1)
      out_.error({file_, joints[1]->GetLineNum()}, "body '" + nameOf(body) + "' has " + std::to_string(joints.size()) +
                                                       " joints in its <Joint>; an OpenSim 3 body has one",
                 "keep the joint that connects it to its parent body, and delete the others");
    if (!joints.empty()) updateJoint(*joints[0], nameOf(body), jointSetObjects(bodySet));
    body.DeleteChild(holder);
  }

  // <inertia_xx>..<inertia_yz> (absent ones 0) -> <inertia>, on the line of the first one given.
  void updateInertia(XMLElement& body) {
    static const char* const kParts[] = {"inertia_xx", "inertia_yy", "inertia_zz", "inertia_xy", "inertia_xz", "inertia_yz"};
    XMLElement* first = nullptr;
    std::string values;
    for (const char* part : kParts) {
      XMLElement* e = body.FirstChildElement(part);
      const std::string v = e ? textOf(e) : "0";
      values += (values.empty() ? "" : " ") + (v.empty() ? std::string("0") : v);
      if (e && !first) first = e;
      else if (e) body.DeleteChild(e);
    }
    if (!first) return;
    first->SetName("inertia");
    first->SetText(values.c_str());
  }

  XMLElement& offsetFrame(const std::string& name, const std::string& parentPath, XMLElement* parentSocket,
                          XMLElement* translation, XMLElement* orientation, int line) {
    XMLElement* frame = created("PhysicalOffsetFrame", line);
    frame->SetAttribute("name", name.c_str());
    if (parentSocket) {
      parentSocket->SetName("socket_parent");
      parentSocket->SetText(parentPath.c_str());
      frame->InsertEndChild(parentSocket);
    } else {
      frame->InsertEndChild(createdWithText("socket_parent", parentPath, line));
    }
    if (translation) {
      translation->SetName("translation");
      frame->InsertEndChild(translation);
    }
    if (orientation) {
      orientation->SetName("orientation");
      frame->InsertEndChild(orientation);
    }
    return *frame;
  }

  void updateJoint(XMLElement& joint, const std::string& childBody, XMLElement& jointObjects) {
    const int line = joint.GetLineNum();
    XMLElement* parentBody = joint.FirstChildElement("parent_body");
    const std::string parent = textOf(parentBody);
    if (!parentBody)
      out_.error({file_, line}, "joint '" + nameOf(joint) + "' of body '" + childBody + "' has no <parent_body>",
                 "add <parent_body>NAME</parent_body>, the body this one hangs from");
    const std::string parentFrameName = parent + "_offset", childFrameName = childBody + "_offset";

    XMLElement* frames = created("frames", line);
    frames->InsertEndChild(&offsetFrame(parentFrameName, framePath(parent), parentBody,
                                        joint.FirstChildElement("location_in_parent"),
                                        joint.FirstChildElement("orientation_in_parent"), parentBody ? parentBody->GetLineNum() : line));
    frames->InsertEndChild(&offsetFrame(childFrameName, framePath(childBody), nullptr, joint.FirstChildElement("location"),
                                        joint.FirstChildElement("orientation"), line));

    XMLElement* reverse = joint.FirstChildElement("reverse");
    const bool reversed = textOf(reverse) == "true";
    if (reverse) joint.DeleteChild(reverse);
    XMLElement* parentSocket = createdWithText("socket_parent_frame", reversed ? childFrameName : parentFrameName, line);
    XMLElement* childSocket = createdWithText("socket_child_frame", reversed ? parentFrameName : childFrameName, line);
    joint.InsertFirstChild(childSocket);
    joint.InsertFirstChild(parentSocket);

    if (XMLElement* coordinateSet = joint.FirstChildElement("CoordinateSet")) {
      coordinateSet->SetName("coordinates");
      coordinateSet->DeleteAttribute("name");
      for (XMLElement* c : setMembers(*coordinateSet)) {
        for (const char* dropped : {"motion_type", "initial_value"})
          if (XMLElement* e = c->FirstChildElement(dropped)) c->DeleteChild(e);
        coordinateSet->InsertEndChild(c);
      }
      for (const char* set : {"objects", "groups"})
        if (XMLElement* e = coordinateSet->FirstChildElement(set)) coordinateSet->DeleteChild(e);
    }
    if (XMLElement* e = joint.FirstChildElement("use_euler_angles")) joint.DeleteChild(e);
    joint.InsertEndChild(frames);
    jointObjects.InsertEndChild(&joint);
  }

  // Everything below the model that names a body or coordinate by name, and the display-only elements.
  void updateTree(XMLElement& element) {
    for (XMLElement* c : children(element)) {
      const std::string tag = c->Name();
      if (tag == "VisibleObject") {
        ++displayElements_;
        element.DeleteChild(c);
        continue;
      }
      const std::string owner = element.Name();
      const bool isPoint = owner == "PathPoint" || owner == "ConditionalPathPoint" || owner == "MovingPathPoint" ||
                           owner == "Marker";
      if (isPoint && tag == "body") {
        c->SetName("socket_parent_frame");
        c->SetText(framePath(textOf(c)).c_str());
      } else if (tag == "body_name" && owner.rfind("Contact", 0) == 0) {
        c->SetName("socket_frame");
        c->SetText(framePath(textOf(c)).c_str());
      } else if (isPoint && (tag == "coordinate" || tag == "x_coordinate" || tag == "y_coordinate" || tag == "z_coordinate")) {
        c->SetName(("socket_" + tag).c_str());
        c->SetText(coordinatePath(textOf(c)).c_str());
      } else {
        updateTree(*c);
      }
    }
  }

  XMLElement& model_;
  const std::string& file_;
  OpenSim3Update& update_;
  DiagnosticList& out_;
  std::string groundName_ = "ground";
  XMLElement* groundBody_ = nullptr;
  XMLElement* jointObjects_ = nullptr;
  std::map<std::string, std::string> jointOfCoordinate_;
  int displayElements_ = 0;
};

}  // namespace

void updateOpenSim3Model(XMLElement& model, int version, const std::string& file, OpenSim3Update& update,
                         DiagnosticList& out) {
  Updater(model, file, update, out).run(version);
}

}  // namespace kneesim
