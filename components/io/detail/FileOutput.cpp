#include "io/detail/FileOutput.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <unistd.h>

#include "io/FileErrors.h"

namespace kneesim::io::detail {

void throwFromErrno(const std::string& path, const std::string& action) {
  const int reason = errno;
  throw FileAccessError(path, "cannot " + action + " (" +
                                  (reason ? std::strerror(reason) : "unknown reason") +
                                  "). Check that the folder exists, is writable and has space");
}

bool appendWholeOrCutBack(std::FILE* file, std::string_view bytes, long& committedBytes) {
  errno = 0;
  if (std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size() && std::fflush(file) == 0) {
    committedBytes = std::ftell(file);
    return true;
  }
  const int reason = errno;
  std::clearerr(file);
  if (::ftruncate(::fileno(file), committedBytes) == 0) (void)std::fseek(file, 0, SEEK_END);
  errno = reason;
  return false;
}

ReplacingFileWriter::ReplacingFileWriter(const std::string& path)
    : path_(path), partialPath_(path + ".partial") {
  errno = 0;
  file_ = std::fopen(partialPath_.c_str(), "wb");
  if (!file_) throwFromErrno(partialPath_, "create the file");
}

ReplacingFileWriter::~ReplacingFileWriter() {
  if (!file_) return;
  std::fclose(file_);
  std::remove(partialPath_.c_str());
}

void ReplacingFileWriter::write(std::string_view bytes) {
  errno = 0;
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    throwFromErrno(partialPath_, "write to the file");
  }
}

void ReplacingFileWriter::commit() {
  errno = 0;
  const int closeResult = std::fclose(file_);
  file_ = nullptr;
  if (closeResult != 0) {
    const int reason = errno;
    std::remove(partialPath_.c_str());
    errno = reason;
    throwFromErrno(partialPath_, "finish writing the file");
  }
  std::error_code error;
  std::filesystem::rename(partialPath_, path_, error);
  if (error) {
    std::remove(partialPath_.c_str());
    throw FileAccessError(path_, "cannot move the finished file into place (" + error.message() +
                                     "). Check that the path is not a folder and is writable");
  }
}

}  // namespace kneesim::io::detail
