#include "CoordinateMap.h"

#include <sstream>

namespace kneesim::contact {

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string part; std::getline(in, part, sep);) out.push_back(part);
  return out;
}

}  // namespace

std::string CoordinateMapProperty::parseText(const std::string& text) {
  std::vector<std::string> words;
  if (auto e = property_text::parse(text, words); !e.empty()) return e;
  std::vector<CoordinateMapEntry> entries;
  for (const std::string& word : words) {
    const auto parts = split(word, ':');
    if (parts.size() < 2 || parts.size() > 4 || parts[0].empty() || parts[1].empty())
      return "entry '" + word + "' is not COLUMN:COORDINATE[:SCALE[:OFFSET]]";
    CoordinateMapEntry entry{parts[0], parts[1]};
    if (parts.size() > 2)
      if (auto e = property_text::parse(parts[2], entry.scale); !e.empty()) return "entry '" + word + "': SCALE " + e;
    if (parts.size() > 3) {
      if (parts[3] == "first") entry.offsetFromFirst = true;
      else if (auto e = property_text::parse(parts[3], entry.offset); !e.empty()) return "entry '" + word + "': OFFSET " + e + " or first";
    }
    entries.push_back(entry);
  }
  entries_ = std::move(entries);
  return "";
}

std::string CoordinateMapProperty::text() const {
  std::string s;
  for (const CoordinateMapEntry& e : entries_) {
    s += (s.empty() ? "" : " ") + e.column + ":" + e.coordinate + ":" + property_text::format(e.scale) + ":" +
         (e.offsetFromFirst ? std::string("first") : property_text::format(e.offset));
  }
  return s;
}

}  // namespace kneesim::contact
