#pragma once
// Where a case's setups find their files (private to the batch area): the setups of a case's sequence share the
// case's results folder, so a path inside one setup's results_directory (the IK's motion that the CMC setup reads)
// names an output of the case, and must point into the case's own results folder, never back to the inputs.
#include "tools/Tool.h"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace kneesim::batch::detail {

// "setup" -> 1, "setupN" -> N (N >= 1), anything else -> 0: the setup a variation's prefix names.
std::size_t setupIndex(const std::string& prefix);

// The tool's results folder (its results_directory resolved against its setup file), canonical; empty if it has none.
std::filesystem::path resultsFolderOf(const Tool& tool);

// Whether `path` lies inside `folder` (or is it, when orEqual). Both canonical.
bool isInside(const std::filesystem::path& path, const std::filesystem::path& folder, bool orEqual);

// Rewrites the tool's file paths for the case folder `caseFolder`: an entry inside one of `outputFolders` (relative
// or absolute) becomes results/REST (the same file of the case's own results); any other relative entry that names
// an existing file points back to it from the case folder (rebaseInputFiles); the rest stay as they are.
void pointOutputsIntoCase(Tool& tool, const std::vector<std::filesystem::path>& outputFolders, const std::filesystem::path& caseFolder);

}  // namespace kneesim::batch::detail
