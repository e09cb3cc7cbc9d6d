#include "framework/InputFiles.h"

#include "framework/PropertyValue.h"

namespace kneesim {

namespace fs = std::filesystem;

void forEachFilePath(Component& root, const std::function<void(std::string& entry)>& edit) {
  root.forEach([&](Component& c) {
    for (PropertyBase* p : c.properties()) {
      auto* value = dynamic_cast<ValuePropertyBase*>(p);
      const std::string& n = p->name();
      const bool fileLike = n == "plugins" || (n.size() > 5 && n.compare(n.size() - 5, 5, "_file") == 0) ||
                            (n.size() > 6 && n.compare(n.size() - 6, 6, "_files") == 0);
      if (!value || !fileLike || value->text().empty()) continue;
      // A one-file property is one entry, spaces and all ("Femoral Component contact.stl"); a list splits at spaces.
      const bool one = value->typeDescription() == property_text::typeName<std::string>();
      std::vector<std::string> entries;
      if (one) entries = {value->text()};
      else property_text::parse(value->text(), entries);
      const std::vector<std::string> before = entries;
      for (std::string& e : entries) edit(e);
      if (entries != before) value->parseText(one ? entries[0] : property_text::format(entries));
    }
  });
}

void rebaseInputFiles(Component& root, const std::function<std::string(const std::string&)>& find, const fs::path& folder) {
  forEachFilePath(root, [&](std::string& e) {
    if (fs::path(e).is_absolute()) return;
    const std::string found = find(e);
    if (found.empty()) return;
    e = fs::weakly_canonical(fs::absolute(found)).lexically_relative(fs::weakly_canonical(folder)).string();
  });
}

}  // namespace kneesim
