#pragma once
// The input files of a document written into another folder (a batch's case folder, a tool's edited copy of a
// model): its relative paths re-pointed from that folder.
#include "framework/Component.h"

#include <filesystem>
#include <functional>
#include <string>

namespace kneesim {

// Calls `edit` with every entry of the tree's file paths (value properties named *_file, *_files or plugins, each
// entry of a list); the entries it changes are written back.
void forEachFilePath(Component& root, const std::function<void(std::string& entry)>& edit);

// Rewrites the relative input file paths of the tree (value properties named *_file, *_files or plugins) that `find`
// resolves to an existing file, so that they point to the same files from `folder`. Paths `find` does not
// resolve (outputs, names looked up in a search path) are left as they are.
void rebaseInputFiles(Component& root, const std::function<std::string(const std::string&)>& find, const std::filesystem::path& folder);

}  // namespace kneesim
