#include "framework/InputFiles.h"

#include "framework/PropertyValue.h"

namespace kneesim {

namespace fs = std::filesystem;

void rebaseInputFiles(Component& root, const std::function<std::string(const std::string&)>& find, const fs::path& folder) {
  root.forEach([&](Component& c) {
    for (PropertyBase* p : c.properties()) {
      auto* value = dynamic_cast<ValuePropertyBase*>(p);
      const std::string& n = p->name();
      const bool fileLike = n == "plugins" || (n.size() > 5 && n.compare(n.size() - 5, 5, "_file") == 0) ||
                            (n.size() > 6 && n.compare(n.size() - 6, 6, "_files") == 0);
      if (!value || !fileLike || value->text().empty()) continue;
      std::vector<std::string> entries;
      property_text::parse(value->text(), entries);
      bool changed = false;
      for (std::string& e : entries) {
        if (fs::path(e).is_absolute()) continue;
        const std::string found = find(e);
        if (found.empty()) continue;
        e = fs::weakly_canonical(fs::absolute(found)).lexically_relative(fs::weakly_canonical(folder)).string();
        changed = true;
      }
      if (changed) value->parseText(property_text::format(entries));
    }
  });
}

}  // namespace kneesim
