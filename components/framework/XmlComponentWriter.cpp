#include "framework/XmlComponentWriter.h"

#include "io/WholeFile.h"

#include <tinyxml2.h>

#include <stdexcept>

namespace kneesim {

namespace {

bool isObjectProperty(const PropertyBase* p) { return p && p->kind() == PropertyKind::Object; }

// Whether <Type name="..."> directly in `owner` reads back into `holder` (XmlComponentReader::readInto):
// the tag must not be a property name of the owner; then the name attribute picks an object property of
// that name, and without one the first object property that accepts the type takes it.
bool readsBackUnwrapped(const Component& owner, const ComponentHolderBase& holder, const Component& child) {
  if (owner.findProperty(child.sourceTag())) return false;
  if (!child.name().empty() && child.name() == holder.name()) return true;
  if (!child.name().empty() && isObjectProperty(owner.findProperty(child.name()))) return false;
  for (const PropertyBase* p : owner.properties())
    if (isObjectProperty(p) && static_cast<const ComponentHolderBase*>(p)->accepts(child)) return p == &holder;
  return false;
}

// tinyxml2's printer keeps the element name's pointer until CloseElement: every name passed is a string that
// outlives its element (a property's or component's own, or a local held across both calls).
void writeComponent(tinyxml2::XMLPrinter& out, const Component& c);

void writeProperties(tinyxml2::XMLPrinter& out, const Component& c) {
  for (const SocketBase* s : c.sockets()) {
    if (s->path().empty()) continue;
    const std::string tag = s->xmlTag();
    out.OpenElement(tag.c_str());
    out.PushText(s->path().c_str());
    out.CloseElement();
  }
  for (const PropertyBase* p : c.properties()) {
    switch (p->kind()) {
      case PropertyKind::Value:
        if (!p->isSet()) break;
        out.OpenElement(p->name().c_str());
        out.PushText(static_cast<const ValuePropertyBase*>(p)->text().c_str());
        out.CloseElement();
        break;
      case PropertyKind::Object: {
        const auto* holder = static_cast<const ComponentHolderBase*>(p);
        for (const Component* item : holder->items()) {
          const bool wrapped = !readsBackUnwrapped(c, *holder, *item);
          if (wrapped) out.OpenElement(p->name().c_str());
          writeComponent(out, *item);
          if (wrapped) out.CloseElement();
        }
        break;
      }
      case PropertyKind::List: {
        const auto items = static_cast<const ComponentHolderBase*>(p)->items();
        if (items.empty()) break;
        out.OpenElement(p->name().c_str());
        for (const Component* item : items) writeComponent(out, *item);
        out.CloseElement();
        break;
      }
      case PropertyKind::Ignored:
        break;
    }
  }
}

void writeComponent(tinyxml2::XMLPrinter& out, const Component& c) {
  // XMLPrinter keeps the pointer until CloseElement: the tag must outlive this call's children.
  const std::string tag = c.sourceTag();
  out.OpenElement(tag.c_str());
  if (!c.name().empty()) out.PushAttribute("name", c.name().c_str());
  writeProperties(out, c);
  out.CloseElement();
}

}  // namespace

XmlComponentWriter::XmlComponentWriter(WriteOptions options) : options_(std::move(options)) {}

std::string XmlComponentWriter::writeString(const Component& root) const {
  tinyxml2::XMLPrinter out;
  out.PushDeclaration("xml version=\"1.0\" encoding=\"UTF-8\"");
  if (!options_.headerComment.empty()) {
    std::string comment = " " + options_.headerComment + " ";
    for (std::size_t at = comment.find("--"); at != std::string::npos; at = comment.find("--", at + 3)) comment.replace(at, 2, "- -");
    out.PushComment(comment.c_str());
  }
  if (options_.documentVersion != 0) {
    out.OpenElement("OpenSimDocument");
    out.PushAttribute("Version", options_.documentVersion);
  }
  writeComponent(out, root);
  if (options_.documentVersion != 0) out.CloseElement();
  return out.CStr();
}

void XmlComponentWriter::writeFile(const std::string& path, const Component& root) const {
  const std::string text = writeString(root);
  io::writeWholeFile(path, text);
}

}  // namespace kneesim
