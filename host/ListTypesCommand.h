#pragma once
// kneesim list-types: every registered type and its plugin; kneesim list-types TYPE: that type's
// properties (type, allowed values of choices, default, units, doc) and sockets, from their declarations.
#include "HostSession.h"

#include <ostream>
#include <string>

namespace kneesim::host {

int listTypes(const Registry& registry, std::ostream& out);
// Returns 1 (after a message with the nearest name) if there is no such type.
int describeType(const Registry& registry, const std::string& type, std::ostream& out);

}  // namespace kneesim::host
