#pragma once
// Declared-once properties. A component declares each property as a member:
//
//   Property<double> mass{this, "mass", 0.0, "kg", "Mass of the body"};
//
// The declaration registers itself with its owner, so the same declaration drives XML reading,
// validation (type, required, unknown names) and the `list-types` schema.
#include "framework/PropertyValue.h"
#include "framework/SourceLocation.h"

#include <memory>
#include <string>
#include <type_traits>
#include <vector>

namespace kneesim {

class Component;

template <class T>
bool isA(const Component& c) {
  if constexpr (std::is_same_v<T, Component>) return true;
  else return dynamic_cast<const T*>(&c) != nullptr;
}

enum class PropertyKind { Value, Object, List, Ignored };

class PropertyBase {
 public:
  PropertyBase(Component* owner, std::string name, std::string units, std::string doc, bool required);
  virtual ~PropertyBase() = default;
  PropertyBase(const PropertyBase&) = delete;
  PropertyBase& operator=(const PropertyBase&) = delete;

  const std::string& name() const { return name_; }
  const std::string& units() const { return units_; }
  const std::string& doc() const { return doc_; }
  bool required() const { return required_; }
  bool isSet() const { return set_; }
  const SourceLocation& location() const { return location_; }
  void markSet(const SourceLocation& where) { set_ = true; location_ = where; }

  virtual PropertyKind kind() const = 0;
  virtual std::string typeDescription() const = 0;  // for list-types and error messages

 protected:
  Component* owner_;

 private:
  std::string name_, units_, doc_;
  bool required_;
  bool set_ = false;
  SourceLocation location_;
};

// A property whose value is text in the XML: numbers, flags, names, vectors.
class ValuePropertyBase : public PropertyBase {
 public:
  using PropertyBase::PropertyBase;
  PropertyKind kind() const override { return PropertyKind::Value; }
  // Returns "" on success, else what is wrong with the text.
  virtual std::string parseText(const std::string& text) = 0;
  virtual std::string text() const = 0;
};

struct Required {};  // tag: Property<T>{this, "x", Required{}, ...} has no default

template <class T>
class Property : public ValuePropertyBase {
 public:
  Property(Component* owner, const char* name, T defaultValue, const char* units, const char* doc)
      : ValuePropertyBase(owner, name, units, doc, false), value_(std::move(defaultValue)) {}
  Property(Component* owner, const char* name, Required, const char* units, const char* doc)
      : ValuePropertyBase(owner, name, units, doc, true), value_() {}

  const T& get() const { return value_; }
  const T& operator()() const { return value_; }
  void set(T v) { value_ = std::move(v); markSet(location()); }
  // A derived component's own default for an inherited property (OpenSim muscles: min_control 0);
  // from its constructor, before reading. Not marked set.
  void setDefault(T v) { value_ = std::move(v); }

  std::string parseText(const std::string& text) override { return property_text::parse(text, value_); }
  std::string text() const override { return property_text::format(value_); }
  std::string typeDescription() const override { return property_text::typeName<T>(); }

 private:
  T value_;
};

// A property that holds components: one (Object) or many (List). XML forms accepted:
//   <SpatialTransform>..</SpatialTransform>            unnamed object property, tag = type
//   <LinearFunction name="function">..</LinearFunction> named object property, name attribute = property
//   <prescribed_function><Constant>..</Constant></prescribed_function>  wrapped form
//   <coordinates><Coordinate name="q">..</Coordinate>..</coordinates>   list property
class ComponentHolderBase : public PropertyBase {
 public:
  using PropertyBase::PropertyBase;
  virtual bool accepts(const Component& c) const = 0;
  virtual const char* acceptedTypeName() const = 0;
  // Takes ownership; the caller has checked accepts().
  virtual void adopt(std::unique_ptr<Component> c) = 0;
  virtual std::vector<Component*> items() const = 0;
  std::string typeDescription() const override;
};

template <class T>
class ObjectProperty : public ComponentHolderBase {
 public:
  ObjectProperty(Component* owner, const char* name, const char* doc, bool required = false)
      : ComponentHolderBase(owner, name, "", doc, required) {}
  PropertyKind kind() const override { return PropertyKind::Object; }
  bool accepts(const Component& c) const override { return isA<T>(c); }
  const char* acceptedTypeName() const override { return T::ClassTypeName; }
  void adopt(std::unique_ptr<Component> c) override;
  std::vector<Component*> items() const override;

  T* get() const { return object_.get(); }
  explicit operator bool() const { return object_ != nullptr; }
  void set(std::unique_ptr<T> c) { adopt(std::move(c)); }

 private:
  std::unique_ptr<T> object_;
};

template <class T>
class ListProperty : public ComponentHolderBase {
 public:
  ListProperty(Component* owner, const char* name, const char* doc)
      : ComponentHolderBase(owner, name, "", doc, false) {}
  PropertyKind kind() const override { return PropertyKind::List; }
  bool accepts(const Component& c) const override { return isA<T>(c); }
  const char* acceptedTypeName() const override { return T::ClassTypeName; }
  void adopt(std::unique_ptr<Component> c) override;
  std::vector<Component*> items() const override;

  std::size_t size() const { return items_.size(); }
  T& operator[](std::size_t i) const { return *items_[i]; }
  auto begin() const { return items_.begin(); }
  auto end() const { return items_.end(); }
  T& add(std::unique_ptr<T> c) { adopt(std::move(c)); return *items_.back(); }
  // Hands the items over (to move them into another tree); the list is left empty.
  std::vector<std::unique_ptr<T>> release() { return std::move(items_); }

 private:
  std::vector<std::unique_ptr<T>> items_;
};

// Accepted and kept out of the model: display-only content such as <Appearance>.
// Declaring it keeps the unknown-property check strict for everything else.
class IgnoredProperty : public PropertyBase {
 public:
  IgnoredProperty(Component* owner, const char* name, const char* why)
      : PropertyBase(owner, name, "", why, false) {}
  PropertyKind kind() const override { return PropertyKind::Ignored; }
  std::string typeDescription() const override { return "ignored"; }
};

void setParentOf(Component& child, Component* parent);

template <class T>
void ObjectProperty<T>::adopt(std::unique_ptr<Component> c) {
  T* typed = dynamic_cast<T*>(c.get());
  if (!typed) return;
  c.release();
  object_.reset(typed);
  setParentOf(*object_, owner_);
  if (object_->name().empty()) object_->setName(name());
  markSet(object_->location());
}

template <class T>
std::vector<Component*> ObjectProperty<T>::items() const {
  if (!object_) return {};
  return {object_.get()};
}

template <class T>
void ListProperty<T>::adopt(std::unique_ptr<Component> c) {
  T* typed = dynamic_cast<T*>(c.get());
  if (!typed) return;
  c.release();
  items_.emplace_back(typed);
  setParentOf(*items_.back(), owner_);
  markSet(items_.back()->location());
}

template <class T>
std::vector<Component*> ListProperty<T>::items() const {
  std::vector<Component*> out;
  out.reserve(items_.size());
  for (const auto& i : items_) out.push_back(i.get());
  return out;
}

}  // namespace kneesim
