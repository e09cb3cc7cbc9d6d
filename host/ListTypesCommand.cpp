#include "ListTypesCommand.h"

#include <iomanip>

namespace kneesim::host {

int listTypes(const Registry& registry, std::ostream& out) {
  for (const TypeEntry* e : registry.entries()) {
    out << std::left << std::setw(34) << e->tag;
    if (e->isAlias()) out << "-> " << std::setw(28) << e->className;
    else out << std::setw(31) << "";
    out << (e->origin == "builtin" ? std::string("builtin") : e->origin.substr(e->origin.find_last_of('/') + 1)) << "\n";
  }
  return 0;
}

int describeType(const Registry& registry, const std::string& type, std::ostream& out) {
  const TypeEntry* entry = registry.find(type);
  auto component = registry.create(type);
  if (!entry || !component) {
    const std::string guess = registry.nearest(type);
    out << "kneesim: no type '" << type << "'" << (guess.empty() ? "" : "; did you mean '" + guess + "'?") << " (see kneesim list-types)\n";
    return 1;
  }
  out << entry->tag << (entry->isAlias() ? " -> " + entry->className : "") << ": " << entry->doc << "\n";
  for (const PropertyBase* p : component->properties()) {
    out << "  " << std::left << std::setw(30) << p->name() << " " << p->typeDescription();
    if (!p->units().empty()) out << " [" << p->units() << "]";
    if (p->required()) out << ", required";
    else if (const auto* v = dynamic_cast<const ValuePropertyBase*>(p); v && !v->text().empty()) out << ", default " << v->text();
    out << "\n  " << std::setw(30) << "" << " " << p->doc() << "\n";
  }
  for (const SocketBase* s : component->sockets())
    out << "  " << std::left << std::setw(30) << s->xmlTag() << " path of a " << s->connecteeTypeName() << (s->required() ? ", required" : "") << "\n";
  return 0;
}

}  // namespace kneesim::host
