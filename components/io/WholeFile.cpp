#include "io/WholeFile.h"

#include "io/FileErrors.h"
#include "io/detail/FileOutput.h"

#include <filesystem>
#include <system_error>

namespace kneesim::io {

void writeWholeFile(const std::string& path, std::string_view bytes) {
  detail::ReplacingFileWriter writer(path);
  writer.write(bytes);
  writer.commit();
}

void createFolder(const std::string& path, const std::string& purpose) {
  std::error_code error;
  if (std::filesystem::exists(path, error) && !std::filesystem::is_directory(path, error))
    throw FileAccessError(path, "cannot create the folder for " + purpose +
                                    ": a file of that name is in the way. Move or delete the file, or write the results elsewhere");
  std::filesystem::create_directories(path, error);
  if (error)
    throw FileAccessError(path, "cannot create the folder for " + purpose + " (" + error.message() +
                                    "). Check that its parent folder exists and is writable, or write the results elsewhere");
}

}  // namespace kneesim::io
