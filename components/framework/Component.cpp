#include "framework/Component.h"

#include <sstream>
#include <stdexcept>

namespace kneesim {

PropertyBase::PropertyBase(Component* owner, std::string name, std::string units, std::string doc, bool required)
    : owner_(owner), name_(std::move(name)), units_(std::move(units)), doc_(std::move(doc)), required_(required) {
  owner->properties_.push_back(this);
}

std::string ComponentHolderBase::typeDescription() const {
  return std::string(kind() == PropertyKind::List ? "list of " : "") + acceptedTypeName();
}

SocketBase::SocketBase(Component* owner, std::string name, std::string doc, bool required)
    : name_(std::move(name)), doc_(std::move(doc)), required_(required) {
  owner->sockets_.push_back(this);
}

void throwUnconnectedSocket(const SocketBase& s) {
  throw std::logic_error("socket '" + s.name() + "' (path '" + s.path() + "') is not connected");
}

void setParentOf(Component& child, Component* parent) { child.parent_ = parent; }

Component::Component() = default;
Component::~Component() = default;

Component& Component::root() {
  Component* c = this;
  while (c->parent_) c = c->parent_;
  return *c;
}
const Component& Component::root() const { return const_cast<Component*>(this)->root(); }

std::string Component::path() const {
  if (!parent_) return "/";
  const std::string up = parent_->path();
  return (up == "/" ? "/" : up + "/") + name_;
}

PropertyBase* Component::findProperty(const std::string& name) const {
  for (auto* p : properties_)
    if (p->name() == name) return p;
  return nullptr;
}

SocketBase* Component::findSocket(const std::string& name) const {
  for (auto* s : sockets_)
    if (s->name() == name) return s;
  return nullptr;
}

std::vector<Component*> Component::children() const {
  std::vector<Component*> out;
  for (auto* p : properties_)
    if (auto* holder = dynamic_cast<ComponentHolderBase*>(p))
      for (auto* c : holder->items()) out.push_back(c);
  return out;
}

Component* Component::findChild(const std::string& name) const {
  for (auto* c : children())
    if (c->name() == name) return c;
  return nullptr;
}

Component* Component::resolvePath(const std::string& path) const {
  const Component* at = this;
  std::size_t pos = 0;
  if (!path.empty() && path[0] == '/') {
    at = &root();
    pos = 1;
  }
  while (pos <= path.size()) {
    const auto next = path.find('/', pos);
    const std::string part = path.substr(pos, next == std::string::npos ? std::string::npos : next - pos);
    if (part == "..") {
      at = at->parent_;
      if (!at) return nullptr;
    } else if (!part.empty() && part != ".") {
      at = at->findChild(part);
      if (!at) return nullptr;
    }
    if (next == std::string::npos) break;
    pos = next + 1;
  }
  return const_cast<Component*>(at);
}

void Component::forEach(const std::function<void(Component&)>& visit) {
  visit(*this);
  for (auto* c : children()) c->forEach(visit);
}

void Component::forEach(const std::function<void(const Component&)>& visit) const {
  visit(*this);
  for (const auto* c : children()) static_cast<const Component*>(c)->forEach(visit);
}

std::string Component::describe() const {
  std::ostringstream s;
  s << sourceTag() << " '" << (name_.empty() ? std::string("(unnamed)") : name_) << "'";
  return s.str();
}

}  // namespace kneesim
