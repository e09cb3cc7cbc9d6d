#pragma once
// A text file written a piece at a time while a run goes on (a log, a per-frame CSV). Each write() goes to the
// operating system at once and whole: a killed run keeps every piece written, and a failed write (disk full, a
// file-size limit) is cut back to the end of the last whole piece and reported, so the file never ends in half a
// line. For files written once at the end, use writeWholeFile (WholeFile.h).
#include <cstdio>
#include <string>
#include <string_view>

namespace kneesim::io {

class TextStreamWriter {
 public:
  // Creates (or replaces) the file. Throws FileAccessError naming the path and the system's reason.
  explicit TextStreamWriter(const std::string& path);
  // Closes the file; errors are swallowed here (destructors must not throw): call close() to hear them.
  ~TextStreamWriter();
  TextStreamWriter(const TextStreamWriter&) = delete;
  TextStreamWriter& operator=(const TextStreamWriter&) = delete;

  // Appends `text` whole, or not at all: throws FileAccessError naming the path and the reason. Throws
  // std::logic_error after close().
  void write(std::string_view text);
  // Closes the file. Further calls do nothing. Throws FileAccessError on failure.
  void close();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  long committedBytes_ = 0;  // the file's length after the last whole write
};

}  // namespace kneesim::io
