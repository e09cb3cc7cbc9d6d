#include "batch/PropertyPath.h"

#include "framework/Diagnostics.h"
#include "framework/PropertyValue.h"
#include "framework/Registry.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace kneesim::batch::detail {

namespace {

// "a, b or c": up to three names nearest to `word` by edit distance.
std::string nearestNames(const std::string& word, std::vector<std::string> names) {
  std::sort(names.begin(), names.end(), [&](const std::string& a, const std::string& b) {
    const auto da = editDistance(word, a), db = editDistance(word, b);
    return da != db ? da < db : a < b;
  });
  names.erase(std::unique(names.begin(), names.end()), names.end());
  std::string s;
  for (std::size_t i = 0; i < names.size() && i < 3; ++i) s += (i ? (i + 1 == std::min<std::size_t>(3, names.size()) ? " or " : ", ") : "") + names[i];
  return s;
}

std::vector<std::string> split(const std::string& path) {
  std::vector<std::string> out;
  std::string part;
  std::istringstream in(path);
  while (std::getline(in, part, '/'))
    if (!part.empty()) out.push_back(part);
  return out;
}

// Whether a property holds numbers by element: a Vec3 ("3 numbers") or a list ("list of numbers").
bool ofNumbers(const ValuePropertyBase& p) {
  const std::string type = p.typeDescription();
  return type == "3 numbers" || type == "list of numbers";
}

// "orientation[0]" -> ("orientation", 0); "mass" -> ("mass", -1). Throws for a malformed index.
std::pair<std::string, int> splitElement(const std::string& last, const std::string& spec, const std::string& where) {
  const std::size_t open = last.find('[');
  if (open == std::string::npos) return {last, -1};
  const std::string index = last.substr(open + 1, last.size() >= open + 2 ? last.size() - open - 2 : 0);
  const bool digits = !index.empty() && std::all_of(index.begin(), index.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (last.back() != ']' || !digits || index.size() > 6)
    throw InputError(where + ": '" + spec + "': '" + last + "' is not PROPERTY[INDEX]; write the element's index from 0 in brackets, e.g. orientation[0]");
  return {last.substr(0, open), std::stoi(index)};
}

std::vector<double> numbersOf(const ValuePropertyBase& property) {
  std::vector<double> v;
  property_text::parse(property.text(), v);
  return v;
}

}  // namespace

double elementValue(const ValuePropertyBase& property, int element) {
  const std::vector<double> v = numbersOf(property);
  return element >= 0 && element < static_cast<int>(v.size()) ? v[static_cast<std::size_t>(element)] : std::nan("");
}

std::string withElement(const ValuePropertyBase& property, int element, double value, std::string& problem) {
  std::vector<double> v = numbersOf(property);
  problem.clear();
  if (element < 0 || element >= static_cast<int>(v.size())) {
    problem = "it has no element " + std::to_string(element) + " (it holds " + std::to_string(v.size()) + ")";
    return property.text();
  }
  v[static_cast<std::size_t>(element)] = value;
  return property_text::format(v);
}

std::vector<PropertyRef> findProperties(Component& root, const std::string& spec, const std::string& where) {
  const std::vector<std::string> parts = split(spec.substr(spec.find(':') + 1));
  if (parts.empty()) throw InputError(where + ": '" + spec + "' names no property (write model:/PATH/PROPERTY or setup:/PATH/PROPERTY)");
  std::vector<Component*> level{&root};
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    std::vector<Component*> next;
    std::vector<std::string> names;
    for (Component* c : level)
      for (Component* child : c->children()) {
        names.push_back(child->name());
        if (parts[i] == "*" || child->name() == parts[i]) next.push_back(child);
      }
    if (next.empty()) {
      const std::string at = level.size() == 1 ? (level[0]->path() == "/" ? std::string("the root") : level[0]->path()) : "any of them";
      throw InputError(where + ": '" + spec + "': " + at + " has no component '" + parts[i] + "'" +
                       (names.empty() ? std::string(" (it has none)") : "; nearest: " + nearestNames(parts[i], names)));
    }
    level = std::move(next);
  }
  const auto [name, element] = splitElement(parts.back(), spec, where);
  std::vector<PropertyRef> out;
  std::vector<std::string> names;
  for (Component* c : level) {
    for (PropertyBase* p : c->properties()) {
      names.push_back(p->name());
      if (p->name() == name) {
        auto* value = dynamic_cast<ValuePropertyBase*>(p);
        if (!value)
          throw InputError(where + ": '" + spec + "': " + p->name() + " of " + c->describe() + " holds components, not a number");
        if (element >= 0 && !ofNumbers(*value))
          throw InputError(where + ": '" + spec + "': " + p->name() + " of " + c->describe() + " is of type " + value->typeDescription() +
                           ", not several numbers, so it has no element [" + std::to_string(element) + "]; vary it whole (" +
                           p->name() + ")");
        const std::size_t count = numbersOf(*value).size();
        if (element >= 0 && element >= static_cast<int>(count))
          throw InputError(where + ": '" + spec + "': " + p->name() + " of " + c->describe() + " holds " + std::to_string(count) +
                           " numbers (" + value->text() + "), so it has no element [" + std::to_string(element) + "]; elements count from 0: give [0] to [" +
                           std::to_string(count > 0 ? count - 1 : 0) + "]");
        out.push_back({c, value, element});
      }
    }
  }
  if (out.empty()) {
    const std::string owner = level.size() == 1 ? level[0]->describe() : std::to_string(level.size()) + " components matched";
    throw InputError(where + ": '" + spec + "' names no property: " + owner + " has no property '" + name + "'; nearest: " + nearestNames(name, names));
  }
  return out;
}

}  // namespace kneesim::batch::detail
