#include "batch/CaseOutputs.h"

#include "framework/InputFiles.h"
#include "tools/ModelTool.h"

#include <algorithm>

namespace kneesim::batch::detail {

namespace fs = std::filesystem;

std::size_t setupIndex(const std::string& prefix) {
  if (prefix.rfind("setup", 0) != 0) return 0;
  const std::string n = prefix.substr(5);
  if (n.empty()) return 1;
  if (n.size() > 4 || !std::all_of(n.begin(), n.end(), [](char c) { return c >= '0' && c <= '9'; })) return 0;
  return static_cast<std::size_t>(std::stoul(n));
}

fs::path resultsFolderOf(const Tool& tool) {
  std::string folder;
  if (auto* m = dynamic_cast<const ModelTool*>(&tool)) folder = m->resultsDirectory();
  else if (auto* p = dynamic_cast<const ValuePropertyBase*>(tool.findProperty("results_directory"))) folder = p->text();
  if (folder.empty()) return {};
  return fs::weakly_canonical(fs::absolute(tool.resolve(folder)));
}

bool isInside(const fs::path& path, const fs::path& folder, bool orEqual) {
  const fs::path rest = path.lexically_relative(folder);
  if (rest.empty() || *rest.begin() == "..") return false;
  return orEqual || rest != ".";
}

void pointOutputsIntoCase(Tool& tool, const std::vector<fs::path>& outputFolders, const fs::path& caseFolder) {
  // The case's file of an entry inside an output folder (empty if it is in none).
  auto caseFile = [&](const std::string& entry) -> fs::path {
    const fs::path at = fs::weakly_canonical(fs::absolute(fs::path(entry).is_absolute() ? entry : tool.resolve(entry)));
    for (const fs::path& folder : outputFolders)
      if (isInside(at, folder, false)) return caseFolder / "results" / at.lexically_relative(folder);
    return {};
  };
  // Absolute outputs first made relative to the setup, so that the one rebase below points every output into the case.
  const fs::path setupFolder = fs::weakly_canonical(fs::absolute(tool.resolve(".")));
  forEachFilePath(tool, [&](std::string& e) {
    if (fs::path(e).is_absolute() && !caseFile(e).empty()) e = fs::weakly_canonical(e).lexically_relative(setupFolder).string();
  });
  rebaseInputFiles(tool, [&](const std::string& f) {
    const fs::path own = caseFile(f);
    if (!own.empty()) return own.string();
    const std::string p = tool.resolve(f);
    return fs::exists(p) ? p : std::string();
  }, caseFolder);
}

}  // namespace kneesim::batch::detail
