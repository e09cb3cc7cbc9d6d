#pragma once
// Making the folder a tool writes its results into, with an error a user can act on.
#include <string>

namespace kneesim {

// Creates `dir` and its parents if needed. Throws InputError naming the folder, the system's reason and the
// fix ("results directory 'out' cannot be created: Read-only file system; choose a writable folder with
// <results_directory> or --results-dir").
void createResultsDirectory(const std::string& dir);

}  // namespace kneesim
