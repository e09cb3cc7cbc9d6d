#pragma once
// Files written once, whole, at the end of a run (reports, plots, summaries, pressure-map frames): written
// under a temporary name and renamed into place, so a crash or a full disk never leaves half a file, and
// an earlier complete file stays until the new one is whole.
#include <string>
#include <string_view>

namespace kneesim::io {

// Throws FileAccessError naming the path and the system's reason if the file cannot be written.
void writeWholeFile(const std::string& path, std::string_view bytes);

// Creates the folder `path` (and its parents) for the output files of `purpose` ("the contact's VTP pressure maps").
// Throws FileAccessError naming the folder, what it is for and the system's reason (a file in the way, a
// read-only mount, no permission).
void createFolder(const std::string& path, const std::string& purpose);

}  // namespace kneesim::io
