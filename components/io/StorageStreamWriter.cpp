#include "io/StorageStreamWriter.h"

#include <cerrno>
#include <stdexcept>

#include "io/detail/FileOutput.h"
#include "io/detail/StorageFormat.h"

namespace kneesim::io {
namespace {

// Wide enough for any row count a size_t can hold.
constexpr std::size_t kRowCountWidth = 20;

}  // namespace

StorageStreamWriter::StorageStreamWriter(const std::string& path, std::vector<std::string> labels,
                                         StreamWriterOptions options)
    : path_(path), columnCount_(labels.size()), precision_(options.precision),
      bufferBytes_(options.bufferBytes) {
  if (precision_ < 0 || precision_ > 100) {
    throw std::invalid_argument("precision " + std::to_string(precision_) + " is outside 0..100");
  }
  StorageTable layout;
  layout.name = std::move(options.name);
  layout.labels = std::move(labels);
  layout.inDegrees = options.inDegrees;
  layout.header = std::move(options.header);
  layout.description = std::move(options.description);
  detail::checkWritable(layout);

  const detail::Version1Header header = detail::formatVersion1Header(
      layout, detail::nameForWriting(layout, path), 0, kRowCountWidth);
  errno = 0;
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) detail::throwFromErrno(path, "create the file");
  // Unbuffered: pending_ is our buffer, and a failed write must not leave bytes in a stdio buffer that a
  // later flush would append after the cut.
  std::setvbuf(file_, nullptr, _IONBF, 0);
  rowCountOffset_ = static_cast<long>(header.rowCountOffset);
  pending_ = header.text;
  try {
    writePending();
  } catch (...) {
    std::fclose(file_);  // the destructor does not run for a constructor that throws
    file_ = nullptr;
    throw;
  }
}

StorageStreamWriter::~StorageStreamWriter() {
  try {
    close();
  } catch (...) {
    // Nothing sensible to do in a destructor; close() reports the error to callers who ask.
  }
}

void StorageStreamWriter::appendRow(double time, const std::vector<double>& values) {
  if (!file_) throw std::logic_error("StorageStreamWriter for '" + path_ + "' is already closed");
  if (values.size() + 1 != columnCount_) {
    throw std::invalid_argument("StorageStreamWriter for '" + path_ + "': row has " +
                                std::to_string(values.size()) + " values besides time, expected " +
                                std::to_string(columnCount_ - 1));
  }
  detail::appendVersion1Row(pending_, time, values.data(), values.size(), precision_);
  ++rowCount_;
  if (pending_.size() >= bufferBytes_) writePending();
}

void StorageStreamWriter::flush() {
  if (!file_) return;
  writePending();
}

void StorageStreamWriter::close() {
  if (!file_) return;
  // Even if the last write fails, the file must be closed exactly once.
  std::FILE* file = file_;
  try {
    writePending();
  } catch (...) {
    std::fclose(file);
    file_ = nullptr;
    throw;
  }
  file_ = nullptr;
  errno = 0;
  if (std::fclose(file) != 0) detail::throwFromErrno(path_, "finish writing the file");
}

void StorageStreamWriter::writePending() {
  errno = 0;
  if (!pending_.empty()) {
    // Whole rows or nothing: a failed write is cut off and its rows forgotten.
    if (!detail::appendWholeOrCutBack(file_, pending_, committedBytes_)) {
      const int error = errno;
      pending_.clear();
      rowCount_ = committedRows_;
      if (rowCountInFile_ != rowCount_) {
        try {
          rewriteRowCount(rowCount_);  // overwrites digits in place: needs no new space
        } catch (...) {
        }
      }
      errno = error;
      detail::throwFromErrno(path_, "write to the file (it keeps the " + std::to_string(committedRows_) + " whole rows written before)");
    }
    pending_.clear();
    committedRows_ = rowCount_;
  }
  // The rows are with the OS before nRows counts them, so nRows never exceeds the rows present.
  if (rowCountInFile_ != rowCount_) rewriteRowCount(rowCount_);
}

void StorageStreamWriter::rewriteRowCount(std::size_t rowCount) {
  const std::string text = detail::formatRowCount(rowCount, kRowCountWidth);
  errno = 0;
  if (std::fseek(file_, rowCountOffset_, SEEK_SET) != 0 ||
      std::fwrite(text.data(), 1, text.size(), file_) != text.size() ||
      std::fseek(file_, 0, SEEK_END) != 0 || std::fflush(file_) != 0) {
    detail::throwFromErrno(path_, "update nRows in the header");
  }
  rowCountInFile_ = rowCount;
}

}  // namespace kneesim::io
