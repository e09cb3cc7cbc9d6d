#include "io/TextStreamWriter.h"

#include <cerrno>
#include <stdexcept>

#include "io/detail/FileOutput.h"

namespace kneesim::io {

TextStreamWriter::TextStreamWriter(const std::string& path) : path_(path) {
  errno = 0;
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) detail::throwFromErrno(path, "create the file");
  // Unbuffered: each write() is handed over whole, and a failed one leaves nothing in a stdio buffer.
  std::setvbuf(file_, nullptr, _IONBF, 0);
}

TextStreamWriter::~TextStreamWriter() {
  try {
    close();
  } catch (...) {
    // close() reports the error to callers who ask.
  }
}

void TextStreamWriter::write(std::string_view text) {
  if (!file_) throw std::logic_error("TextStreamWriter for '" + path_ + "' is already closed");
  if (!detail::appendWholeOrCutBack(file_, text, committedBytes_))
    detail::throwFromErrno(path_, "write to the file (it keeps what was written before)");
}

void TextStreamWriter::close() {
  if (!file_) return;
  std::FILE* file = file_;
  file_ = nullptr;
  errno = 0;
  if (std::fclose(file) != 0) detail::throwFromErrno(path_, "finish writing the file");
}

}  // namespace kneesim::io
