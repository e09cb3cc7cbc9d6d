#pragma once
// Base of everything a model or setup file is made of. A component has a name, a type,
// declared properties and sockets, an owner (parent) and owned children (held by its
// object and list properties). The tree gives every component a path, e.g. /bodyset/femur_r.
#include "framework/Diagnostics.h"
#include "framework/Property.h"
#include "framework/Socket.h"

#include <functional>
#include <string>
#include <vector>

namespace kneesim {

// Put in each concrete component's class body: gives it its registered class name.
#define KNEESIM_COMPONENT(ClassName)                                  \
 public:                                                              \
  static constexpr const char* ClassTypeName = #ClassName;            \
  std::string typeName() const override { return ClassTypeName; }    \
                                                                      \
 private:

class Component {
 public:
  static constexpr const char* ClassTypeName = "Component";
  Component();
  virtual ~Component();
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;

  virtual std::string typeName() const = 0;  // the class name, e.g. "LigamentBundle"
  // The XML tag it was read from, which may be an alias ("Blankevoort1991Ligament").
  std::string sourceTag() const { return sourceTag_.empty() ? typeName() : sourceTag_; }
  void setSourceTag(std::string tag) { sourceTag_ = std::move(tag); }

  const std::string& name() const { return name_; }
  void setName(std::string n) { name_ = std::move(n); }
  const SourceLocation& location() const { return location_; }
  void setLocation(SourceLocation where) { location_ = std::move(where); }
  // Where a property of this component was written, or this component's element when the property kept its
  // default: the place an error about that property points the user to.
  const SourceLocation& locationOf(const PropertyBase& p) const {
    return p.location().known() ? p.location() : location_;
  }
  const SourceLocation& locationOf(const SocketBase& s) const { return s.location().known() ? s.location() : location_; }

  Component* parent() const { return parent_; }
  Component& root();
  const Component& root() const;
  std::string path() const;  // absolute, "/" for the root

  const std::vector<PropertyBase*>& properties() const { return properties_; }
  const std::vector<SocketBase*>& sockets() const { return sockets_; }
  PropertyBase* findProperty(const std::string& name) const;
  SocketBase* findSocket(const std::string& name) const;

  std::vector<Component*> children() const;
  Component* findChild(const std::string& name) const;
  // Resolves an absolute or relative path; nullptr if there is none.
  Component* resolvePath(const std::string& path) const;
  // Depth-first over this component and everything below it.
  void forEach(const std::function<void(Component&)>& visit);
  void forEach(const std::function<void(const Component&)>& visit) const;
  template <class T> std::vector<T*> descendantsOfType() const;

  // Checks property values after reading (ranges, consistency). Errors name this component.
  virtual void validate(DiagnosticList& out) const {}
  // Reads the data files the component names (e.g. a contact mesh) into its model data (fixed
  // from then on), once, after the tree is validated (loadTreeData). Errors name the file and the fix.
  virtual void loadData(DiagnosticList& out) {}

  // Error helper: "<Type> 'name'" for messages.
  std::string describe() const;


 private:
  friend class PropertyBase;
  friend class SocketBase;
  friend void setParentOf(Component&, Component*);

  std::string name_;
  std::string sourceTag_;
  SourceLocation location_;
  Component* parent_ = nullptr;
  std::vector<PropertyBase*> properties_;
  std::vector<SocketBase*> sockets_;

 public:
  // Any component may own further components (OpenSim's <components> list).
  // Declared after the registries above so it can register itself.
  ListProperty<Component> components{this, "components", "Subcomponents owned by this component"};
};

template <class T>
std::vector<T*> Component::descendantsOfType() const {
  std::vector<T*> out;
  forEach([&out](const Component& c) {
    if (auto* t = dynamic_cast<const T*>(&c)) out.push_back(const_cast<T*>(t));
  });
  return out;
}

}  // namespace kneesim
