#include "framework/XmlComponentReader.h"

#include "framework/OpenSim3ModelUpdate.h"

#include <algorithm>
#include <cctype>
#include <tinyxml2.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace kneesim {

struct XmlComponentReader::Context {
  std::string file;
  ReadResult* result;
  // Given but wrong (bad value, unplaceable component): already reported, not "missing" too.
  std::set<const PropertyBase*> unreadable;
  // Line of the first component of each (list, type, name), to report a second one with the same name.
  std::map<std::tuple<const ComponentHolderBase*, std::string, std::string>, int> firstSibling;
  // The model's <defaults>: the default object of each type, by tag (OpenSim 4: every object of that type
  // starts from its values). The elements live in the parsed document, which outlives the read.
  std::map<std::string, const tinyxml2::XMLElement*> defaults;
  // Types whose default is being applied now: a default holding an object of its own type stops there.
  std::set<std::string> applyingDefault;
  // The scratch objects the defaults were checked on, kept to the end so that no later holder shares an address
  // with one of theirs (firstSibling is keyed by holder).
  std::vector<std::unique_ptr<Component>> checkedDefaults;
  // Elements an OpenSim 3.x update created, at the line of the element each stands for.
  const std::map<const tinyxml2::XMLElement*, int>* createdLines = nullptr;
  SourceLocation at(const tinyxml2::XMLElement& e) const {
    if (createdLines)
      if (auto it = createdLines->find(&e); it != createdLines->end()) return {file, it->second};
    return {file, e.GetLineNum()};
  }
};

XmlComponentReader::XmlComponentReader(const Registry& registry, ReadOptions options)
    : registry_(registry), options_(std::move(options)) {}

ReadResult XmlComponentReader::readFile(const std::string& path, const std::string& expectedClass) const {
  std::error_code notADirectory;
  if (std::filesystem::is_directory(path, notADirectory)) {
    ReadResult r;
    r.diagnostics.error({path, 0}, path + " is a directory, not a file",
                        "give the path of the " + expectedClass + " file inside it");
    return r;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    ReadResult r;
    r.diagnostics.error({path, 0}, "cannot open file", "check the path; relative paths are taken from the current directory or the setup file's folder");
    return r;
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  return readDocument(buffer.str(), path, expectedClass);
}

ReadResult XmlComponentReader::readString(const std::string& xml, const std::string& pseudoPath,
                                          const std::string& expectedClass) const {
  return readDocument(xml, pseudoPath, expectedClass);
}

ReadResult XmlComponentReader::readDocument(const std::string& xml, const std::string& path,
                                            const std::string& expectedClass) const {
  ReadResult result;
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) == tinyxml2::XML_ERROR_EMPTY_DOCUMENT) {
    result.diagnostics.error({path, 0}, "the file is empty (no XML in it)",
                             "give the " + expectedClass + " file, or write its <" + expectedClass + "> element");
    return result;
  }
  if (doc.ErrorID() != tinyxml2::XML_SUCCESS) {
    result.diagnostics.error({path, doc.ErrorLineNum()}, std::string("malformed XML: ") + doc.ErrorStr(),
                             "fix the XML syntax at this line (unclosed or mismatched tag?)");
    return result;
  }
  Context ctx{path, &result, {}, {}, {}, {}, {}};
  const tinyxml2::XMLElement* top = doc.RootElement();
  if (!top) {
    result.diagnostics.error({path, 0}, "no root element (the file holds only a declaration or comments)",
                             "put the " + (expectedClass.empty() ? std::string("setup") : "<" + expectedClass + ">") +
                                 " in it, inside <OpenSimDocument Version=\"40000\">, or give the right file");
    return result;
  }
  OpenSim3Update update;
  if (std::string(top->Name()) == "OpenSimDocument") {
    result.documentVersion = top->IntAttribute("Version", 0);
    top = top->FirstChildElement();
    if (!top) {
      result.diagnostics.error({path, doc.RootElement()->GetLineNum()}, "OpenSimDocument is empty",
                               expectedClass.empty() ? "put the setup's element (e.g. <ForwardTool>) inside it"
                                                     : "put a <" + expectedClass + "> element inside it");
      return result;
    }
  }
  // OpenSim 3.x and 2.x models are read as OpenSim 4.0 would write them (OpenSim3ModelUpdate.h).
  if (result.documentVersion != 0 && result.documentVersion < 40000 && std::string(top->Name()) == "Model") {
    updateOpenSim3Model(*doc.RootElement()->FirstChildElement(), result.documentVersion, path, update, result.diagnostics);
    ctx.createdLines = &update.lineOf;
  }
  const TypeEntry* entry = registry_.find(top->Name());
  if (expectedClass.empty() && !entry) {
    const std::string guess = registry_.nearest(top->Name());
    result.diagnostics.error(ctx.at(*top), std::string("<") + top->Name() + "> is not a known type",
                             (guess.empty() ? "" : "did you mean '" + guess + "'? Or ") + "load the plugin that provides it");
    return result;
  }
  if (!expectedClass.empty() && (!entry || entry->className != expectedClass)) {
    result.diagnostics.error(ctx.at(*top),
                             std::string("expected a <") + expectedClass + "> here, found <" + top->Name() + ">",
                             "is this the right file?");
    return result;
  }
  if (const tinyxml2::XMLElement* defaults = top->FirstChildElement("defaults")) registerDefaults(*defaults, ctx);
  result.root = createFrom(*top, ctx);
  if (!result.root) return result;
  connectSockets(*result.root, result.diagnostics);
  validateTree(*result.root, result.diagnostics, ctx.unreadable);
  loadTreeData(*result.root, result.diagnostics);
  return result;
}

namespace {

bool looksLikeTypeName(const std::string& tag) { return !tag.empty() && std::isupper(static_cast<unsigned char>(tag[0])); }

std::string elementText(const tinyxml2::XMLElement& e) {
  const char* t = e.GetText();
  return t ? t : "";
}

std::string didYouMean(const std::string& suggestion) {
  return suggestion.empty() ? "" : "did you mean '" + suggestion + "'?";
}

std::vector<std::string> propertyNames(const Component& c) {
  std::vector<std::string> names;
  for (auto* p : c.properties()) names.push_back(p->name());
  for (auto* s : c.sockets()) names.push_back(s->xmlTag());
  return names;
}

}  // namespace

std::unique_ptr<Component> XmlComponentReader::createFrom(const tinyxml2::XMLElement& element, Context& ctx) const {
  auto component = registry_.create(element.Name());
  if (!component) return nullptr;
  component->setLocation(ctx.at(element));
  if (const char* n = element.Attribute("name")) component->setName(n);
  const auto byDefault = ctx.defaults.find(element.Name());
  if (byDefault != ctx.defaults.end() && !ctx.applyingDefault.count(byDefault->first))
    applyDefault(*byDefault->second, element, *component, ctx);
  readInto(element, *component, ctx);
  return component;
}

void XmlComponentReader::registerDefaults(const tinyxml2::XMLElement& defaults, Context& ctx) const {
  for (const auto* d = defaults.FirstChildElement(); d; d = d->NextSiblingElement()) {
    const std::string tag = d->Name();
    if (options_.skipTypes.count(tag)) continue;  // its objects are skipped and listed where they are
    if (!registry_.has(tag)) {
      // OpenSim keeps a default of every type it knows; one we lack matters only where the type is used, and
      // each such object is reported at its own line.
      ctx.result->diagnostics.warning(ctx.at(*d), "<defaults> holds a default <" + tag + ">, a type not known here: ignored",
                                      "load the plugin that provides " + tag + " if the model uses it");
      continue;
    }
    const auto [first, inserted] = ctx.defaults.emplace(tag, d);
    if (!inserted) {
      ctx.result->diagnostics.error(ctx.at(*d),
                                    "<defaults> holds two default <" + tag + "> (first at line " +
                                        std::to_string(first->second->GetLineNum()) + ")",
                                    "keep one of them: each type has one default object");
      continue;
    }
    // Its values are checked once, here, on a scratch object: a wrong value is reported at its line in
    // <defaults>, not again for every object that takes it.
    auto scratch = registry_.create(tag);
    ctx.applyingDefault.insert(tag);
    readInto(*d, *scratch, ctx);
    ctx.applyingDefault.erase(tag);
    ctx.checkedDefaults.push_back(std::move(scratch));
  }
}

void XmlComponentReader::applyDefault(const tinyxml2::XMLElement& defaultElement, const tinyxml2::XMLElement& element,
                                      Component& component, Context& ctx) const {
  // What the object gives itself wins: the default's children that set the same property or socket are left out.
  std::set<const void*> ownTargets;
  for (const auto* child = element.FirstChildElement(); child; child = child->NextSiblingElement())
    if (const void* target = targetOf(*child, component)) ownTargets.insert(target);
  // The default's problems were reported when it was registered: here they go to a scratch list.
  ReadResult scratch;
  ReadResult* const result = ctx.result;
  std::set<const PropertyBase*> unreadable;
  std::swap(unreadable, ctx.unreadable);
  ctx.result = &scratch;
  ctx.applyingDefault.insert(defaultElement.Name());
  readInto(defaultElement, component, ctx, &ownTargets);
  ctx.applyingDefault.erase(defaultElement.Name());
  ctx.result = result;
  std::swap(unreadable, ctx.unreadable);
}

const void* XmlComponentReader::targetOf(const tinyxml2::XMLElement& child, const Component& component) const {
  const std::string tag = child.Name();
  if (tag.rfind("socket_", 0) == 0) return component.findSocket(tag.substr(7));
  if (PropertyBase* property = component.findProperty(tag)) return property;
  if (registry_.has(tag)) return objectPropertyFor(child, component);
  return nullptr;
}

ComponentHolderBase* XmlComponentReader::objectPropertyFor(const tinyxml2::XMLElement& child,
                                                           const Component& component) const {
  // <Type name="property">: the object property named by the name attribute, or the single object property that
  // accepts this type.
  if (const char* nameAttribute = child.Attribute("name"))
    if (auto* p = dynamic_cast<ComponentHolderBase*>(component.findProperty(nameAttribute)))
      if (p->kind() == PropertyKind::Object) return p;
  auto probe = registry_.create(child.Name());
  if (!probe) return nullptr;
  for (auto* p : component.properties())
    if (auto* h = dynamic_cast<ComponentHolderBase*>(p))
      if (h->kind() == PropertyKind::Object && h->accepts(*probe)) return h;
  return nullptr;
}

bool XmlComponentReader::readChildComponent(const tinyxml2::XMLElement& element, ComponentHolderBase& holder,
                                            const Component& owner, Context& ctx) const {
  const std::string tag = element.Name();
  if (options_.skipTypes.count(tag)) {
    const char* n = element.Attribute("name");
    ctx.result->skipped.push_back({tag, n ? n : "", ctx.at(element)});
    return true;  // listed, not an error
  }
  if (!registry_.has(tag)) {
    const std::string suggestion = didYouMean(registry_.nearest(tag));
    ctx.result->diagnostics.error(ctx.at(element), "unknown type <" + tag + "> in " + owner.describe(),
                                  (suggestion.empty() ? "" : suggestion + " Or ") +
                                      "load the plugin that provides it, or pass --skip-type " + tag);
    return false;
  }
  auto child = createFrom(element, ctx);
  if (!holder.accepts(*child)) {
    ctx.result->diagnostics.error(ctx.at(element),
                                  "<" + tag + "> cannot be placed in '" + holder.name() + "' of " + owner.describe(),
                                  std::string("it needs a ") + holder.acceptedTypeName());
    return false;
  }
  // Paths name components: two siblings of one type and name could not be told apart.
  if (holder.kind() == PropertyKind::List && !child->name().empty()) {
    const auto [first, inserted] =
        ctx.firstSibling.emplace(std::make_tuple(&holder, tag, child->name()), ctx.at(element).line);
    if (!inserted) {
      ctx.result->diagnostics.error(ctx.at(element),
                                    "two <" + tag + "> named '" + child->name() + "' in '" + holder.name() + "' of " +
                                        owner.describe() + ": lines " + std::to_string(first->second) + " and " +
                                        std::to_string(ctx.at(element).line),
                                    "rename one of them (names must be unique among siblings), or delete the copy");
    }
  }
  holder.adopt(std::move(child));
  return true;
}

void XmlComponentReader::readInto(const tinyxml2::XMLElement& element, Component& component, Context& ctx,
                                  const std::set<const void*>* leaveOut) const {
  auto& diags = ctx.result->diagnostics;
  // The line where each property or socket of this element was first given: a second one is an error
  // (it would otherwise silently win).
  std::map<const void*, int> givenAt;
  auto givenTwice = [&](const void* key, const std::string& tag, const SourceLocation& where) {
    const auto [first, inserted] = givenAt.emplace(key, where.line);
    if (inserted) return false;
    diags.error(where, "<" + tag + "> of " + component.describe() + " is given twice (first at line " +
                           std::to_string(first->second) + ")",
                "keep one of them: the second would otherwise replace the first");
    return true;
  };
  for (const auto* child = element.FirstChildElement(); child; child = child->NextSiblingElement()) {
    const std::string tag = child->Name();
    const SourceLocation where = ctx.at(*child);
    if (leaveOut && leaveOut->count(targetOf(*child, component))) continue;

    if (tag.rfind("socket_", 0) == 0) {
      if (SocketBase* socket = component.findSocket(tag.substr(7))) {
        if (givenTwice(socket, tag, where)) continue;
        socket->setPath(property_text::trim(elementText(*child)), where);
      } else {
        diags.error(where, "unknown socket <" + tag + "> in " + component.describe(),
                    didYouMean(nearestName(tag, propertyNames(component))));
      }
      continue;
    }

    if (PropertyBase* property = component.findProperty(tag)) {
      if (property->kind() != PropertyKind::List && property->kind() != PropertyKind::Ignored &&
          givenTwice(property, tag, where))
        continue;
      switch (property->kind()) {
        case PropertyKind::Value: {
          auto* value = static_cast<ValuePropertyBase*>(property);
          const std::string problem = value->parseText(elementText(*child));
          if (!problem.empty()) {
            diags.error(where, "property <" + tag + "> of " + component.describe() + ": " + problem,
                        "it must be " + value->typeDescription() + (value->units().empty() ? "" : " in " + value->units()));
            ctx.unreadable.insert(value);
          } else {
            value->markSet(where);
          }
          break;
        }
        case PropertyKind::Ignored:
          property->markSet(where);
          break;
        case PropertyKind::Object:
        case PropertyKind::List: {
          auto* holder = static_cast<ComponentHolderBase*>(property);
          int count = 0;
          for (const auto* item = child->FirstChildElement(); item; item = item->NextSiblingElement()) {
            if (property->kind() == PropertyKind::Object && ++count > 1) {
              diags.error(ctx.at(*item), "property <" + tag + "> of " + component.describe() + " holds one component, found more",
                          "keep one");
              break;
            }
            if (!readChildComponent(*item, *holder, component, ctx) && holder->kind() == PropertyKind::Object)
              ctx.unreadable.insert(holder);
          }
          break;
        }
      }
      continue;
    }

    if (registry_.has(tag) || options_.skipTypes.count(tag)) {
      // <Type name="property">: an object property named by the name attribute, or the
      // single object property that accepts this type.
      const char* nameAttribute = child->Attribute("name");
      ComponentHolderBase* target = options_.skipTypes.count(tag) ? nullptr : objectPropertyFor(*child, component);
      if (options_.skipTypes.count(tag)) {
        ctx.result->skipped.push_back({tag, nameAttribute ? nameAttribute : "", where});
      } else if (!target) {
        diags.error(where, "<" + tag + "> is not allowed in " + component.describe(),
                    "remove it, or check that it belongs to this element");
      } else if (!givenTwice(target, tag, where)) {
        if (!readChildComponent(*child, *target, component, ctx)) ctx.unreadable.insert(target);
      }
      continue;
    }

    if (looksLikeTypeName(tag)) {
      const std::string suggestion = registry_.nearest(tag);
      diags.error(where, "unknown type <" + tag + "> in " + component.describe(),
                  (suggestion.empty() ? "" : didYouMean(suggestion) + " Or ") +
                      "load the plugin that provides it, or pass --skip-type " + tag);
    } else {
      diags.error(where, "unknown property <" + tag + "> in " + component.describe(),
                  didYouMean(nearestName(tag, propertyNames(component))));
    }
  }
}

namespace {

// Suggests a component elsewhere in the tree with the same last path element.
std::string findByLastName(const Component& root, const std::string& path) {
  const std::string last = path.substr(path.find_last_of('/') + 1);
  std::string found;
  root.forEach([&](const Component& c) {
    if (found.empty() && c.name() == last && c.parent()) found = c.path();
  });
  return found;
}

}  // namespace

void connectSockets(Component& root, DiagnosticList& out) {
  root.forEach([&](Component& c) {
    for (SocketBase* socket : c.sockets()) {
      if (socket->path().empty()) continue;  // missing required sockets are reported by validateTree
      Component* target = c.resolvePath(socket->path());
      // OpenSim 4.0 files resolve some relative paths from an enclosing component.
      for (Component* from = c.parent(); !target && from && socket->path()[0] != '/'; from = from->parent())
        target = from->resolvePath(socket->path());
      if (!target) {
        const std::string guess = findByLastName(root, socket->path());
        out.error(socket->location(),
                  "socket <" + socket->xmlTag() + "> of " + c.describe() + ": no component at path '" + socket->path() + "'",
                  guess.empty() ? std::string("give the path of an existing ") + socket->connecteeTypeName()
                                : "did you mean '" + guess + "'?");
      } else if (!socket->accepts(*target)) {
        out.error(socket->location(),
                  "socket <" + socket->xmlTag() + "> of " + c.describe() + ": '" + socket->path() + "' is a " +
                      target->typeName() + ", but a " + socket->connecteeTypeName() + " is needed",
                  "point it at a " + std::string(socket->connecteeTypeName()));
      } else {
        socket->bind(target);
      }
    }
  });
}

void loadTreeData(Component& root, DiagnosticList& out) {
  root.forEach([&](Component& c) { c.loadData(out); });
}

void validateTree(const Component& root, DiagnosticList& out, const std::set<const PropertyBase*>& unreadable) {
  root.forEach([&](const Component& c) {
    std::vector<std::string> unreadableNames;
    for (const PropertyBase* p : c.properties()) {
      if (unreadable.count(p)) {
        unreadableNames.push_back(p->name());
        continue;
      }
      if (p->required() && !p->isSet())
        out.error(c.location(), "missing required property <" + p->name() + "> in " + c.describe(),
                  "add <" + p->name() + "> (" + p->typeDescription() + (p->units().empty() ? "" : ", " + p->units()) + ")");
    }
    for (const SocketBase* s : c.sockets())
      if (s->required() && s->path().empty())
        out.error(c.location(), "missing required socket <" + s->xmlTag() + "> in " + c.describe(),
                  std::string("give the path of a ") + s->connecteeTypeName());
    if (unreadableNames.empty()) {
      c.validate(out);
      return;
    }
    // The component's own checks still run (a setup's other mistakes are reported together), but what they say
    // about a property left at its default in place of the wrong value would be noise: such lines are dropped.
    DiagnosticList own;
    c.validate(own);
    for (const Diagnostic& d : own.all()) {
      const bool aboutUnreadable = std::any_of(unreadableNames.begin(), unreadableNames.end(), [&](const std::string& name) {
        for (std::size_t at = d.message.find(name); at != std::string::npos; at = d.message.find(name, at + 1)) {
          const auto isNameChar = [](char ch) { return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_'; };
          const bool startsWord = at == 0 || !isNameChar(d.message[at - 1]);
          const bool endsWord = at + name.size() >= d.message.size() || !isNameChar(d.message[at + name.size()]);
          if (startsWord && endsWord) return true;
        }
        return false;
      });
      if (!aboutUnreadable) d.severity == Severity::Error ? out.error(d.where, d.message, d.fix)
                                                          : d.severity == Severity::Warning ? out.warning(d.where, d.message, d.fix)
                                                                                            : out.info(d.where, d.message);
    }
  });
}

}  // namespace kneesim
