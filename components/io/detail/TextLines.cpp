#include "io/detail/TextLines.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <memory>

#include "io/FileErrors.h"
#include "io/detail/CellSplitting.h"

namespace kneesim::io::detail {

std::string readWholeFile(const std::string& path) {
  std::error_code notADirectory;
  if (std::filesystem::is_directory(path, notADirectory)) {
    throw FileAccessError(path, "it is a directory, not a file. Give the path of the file inside it");
  }
  errno = 0;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) {
    const int reason = errno;
    throw FileAccessError(path, std::string("cannot open the file for reading (") +
                                    (reason ? std::strerror(reason) : "unknown reason") +
                                    "). Check that the path is right and the file is readable");
  }
  // Read straight into a string of the file's size: no regrowth copies for large files. The loop
  // still reads to the end in case the file grows (or the size is unknown, as for a pipe).
  std::error_code sizeError;
  const auto expectedSize = std::filesystem::file_size(path, sizeError);
  std::string content(sizeError ? 0 : static_cast<std::size_t>(expectedSize), '\0');
  std::size_t filled = std::fread(content.data(), 1, content.size(), file.get());
  content.resize(filled);
  char chunk[1 << 16];
  while ((filled = std::fread(chunk, 1, sizeof chunk, file.get())) > 0) content.append(chunk, filled);
  if (std::ferror(file.get())) {
    throw FileAccessError(path, "reading the file failed part-way (is it a directory, or on a "
                                "disconnected drive?)");
  }
  return content;
}

LineCursor::LineCursor(std::string_view text) : text_(text) {
  constexpr std::string_view byteOrderMark = "\xEF\xBB\xBF";
  if (text_.substr(0, byteOrderMark.size()) == byteOrderMark) position_ = byteOrderMark.size();
}

bool LineCursor::next(std::string_view& line) {
  if (position_ >= text_.size()) return false;
  const char* start = text_.data() + position_;
  const std::size_t remaining = text_.size() - position_;
  const void* newline = std::memchr(start, '\n', remaining);
  const std::size_t length =
      newline ? static_cast<std::size_t>(static_cast<const char*>(newline) - start) : remaining;
  line = std::string_view(start, length);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  position_ += length + (newline ? 1 : 0);
  ++lineNumber_;
  return true;
}

bool LineCursor::nextNonBlank(std::string_view& line) {
  while (next(line)) {
    if (!trimWhitespace(line).empty()) return true;
  }
  return false;
}

}  // namespace kneesim::io::detail
