#include "tools/ResultsDirectory.h"

#include "framework/Diagnostics.h"

#include <filesystem>
#include <cerrno>
#include <cstdio>
#include <system_error>

namespace kneesim {

namespace fs = std::filesystem;

void createResultsDirectory(const std::string& dir) {
  std::error_code ec;
  const fs::path path(dir);
  if (fs::exists(path, ec) && !fs::is_directory(path, ec))
    throw InputError("results directory '" + dir + "' is a file, not a folder; choose another <results_directory> or --results-dir");
  fs::create_directories(path, ec);
  if (ec)
    throw InputError("results directory '" + dir + "' cannot be created: " + ec.message() +
                     "; choose a writable folder with <results_directory> or --results-dir");
  // A folder we cannot write into fails later, at the first file, with a less clear message.
  const fs::path probe = path / ".kneesim_write_test";
  {
    FILE* f = std::fopen(probe.string().c_str(), "w");
    if (!f)
      throw InputError("results directory '" + dir + "' is not writable: " + std::error_code(errno, std::generic_category()).message() +
                       "; choose a writable folder with <results_directory> or --results-dir");
    std::fclose(f);
  }
  fs::remove(probe, ec);
}

}  // namespace kneesim
