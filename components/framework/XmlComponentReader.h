#pragma once
// Reads a component tree from an OpenSim-style XML document (the .osim and setup file layout of OpenSim,
// opensim-core, Apache-2.0; written from its files and documentation, no OpenSim code). Every problem is collected
// (unknown types and properties, wrong value types, missing required values, dangling socket
// paths) with its file:line, so one run shows the user everything to fix.
#include "framework/Component.h"
#include "framework/Registry.h"

#include <map>
#include <memory>
#include <set>
#include <tuple>
#include <string>
#include <vector>

namespace tinyxml2 { class XMLElement; }

namespace kneesim {

struct ReadOptions {
  // Types the user asked to leave out (--skip-type); they are listed, never silently dropped.
  std::set<std::string> skipTypes;
};

struct SkippedComponent {
  std::string tag, name;
  SourceLocation where;
};

struct ReadResult {
  std::unique_ptr<Component> root;
  DiagnosticList diagnostics;
  std::vector<SkippedComponent> skipped;
  int documentVersion = 0;  // OpenSimDocument Version attribute, 0 if absent
};

class XmlComponentReader {
 public:
  XmlComponentReader(const Registry& registry, ReadOptions options = {});

  // Reads the document at `path`. The root object (the child of <OpenSimDocument>, or the
  // document root itself) must create a `expectedClass` (e.g. "Model"). Sockets are connected
  // and every component validated. An empty `expectedClass` takes any registered type (a setup file
  // names its tool); the caller checks what it got. Never throws for bad content: see result.diagnostics.
  ReadResult readFile(const std::string& path, const std::string& expectedClass) const;
  ReadResult readString(const std::string& xml, const std::string& pseudoPath,
                        const std::string& expectedClass) const;

 private:
  struct Context;
  // Reads the element's children into `component`; children that set a property or socket in `leaveOut` are
  // passed over (a default's values the object gives itself).
  void readInto(const tinyxml2::XMLElement& element, Component& component, Context& ctx,
                const std::set<const void*>* leaveOut = nullptr) const;
  // <defaults>: the default object of each type (OpenSim 4). Every object of that type read afterwards, at any
  // depth, first takes the default's values, then its own (applyDefault). A default of a type we do not know is
  // one warning; a default no object uses is fine, as in OpenSim.
  void registerDefaults(const tinyxml2::XMLElement& defaults, Context& ctx) const;
  void applyDefault(const tinyxml2::XMLElement& defaultElement, const tinyxml2::XMLElement& element,
                    Component& component, Context& ctx) const;
  // The property or socket a child element sets, nullptr if none.
  const void* targetOf(const tinyxml2::XMLElement& child, const Component& component) const;
  // The object property that a <Type ...> child element fills, nullptr if none.
  ComponentHolderBase* objectPropertyFor(const tinyxml2::XMLElement& child, const Component& component) const;
  // False when an error was reported (unknown type, or a type the holder does not accept).
  bool readChildComponent(const tinyxml2::XMLElement& element, ComponentHolderBase& holder,
                          const Component& owner, Context& ctx) const;
  std::unique_ptr<Component> createFrom(const tinyxml2::XMLElement& element, Context& ctx) const;
  ReadResult readDocument(const std::string& xml, const std::string& path, const std::string& expectedClass) const;

  const Registry& registry_;
  ReadOptions options_;
};

// Resolves every socket in the tree below `root`; reports dangling and mistyped paths.
void connectSockets(Component& root, DiagnosticList& out);
// Required properties and sockets present, and each component's own validate(). Properties in
// `unreadable` were given but already reported as wrong: they are not reported again as missing, and
// their components' validate() is not run on the defaults left in their place.
void validateTree(const Component& root, DiagnosticList& out,
                  const std::set<const PropertyBase*>& unreadable = {});
// Each component's loadData(): the data files it names (e.g. contact meshes), after validation.
void loadTreeData(Component& root, DiagnosticList& out);

}  // namespace kneesim
