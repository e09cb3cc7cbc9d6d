#pragma once
// Writes a version-1 storage file row by row while a simulation runs, so that the rows computed
// so far survive if the run fails or the process dies.
//
// Rows are collected in memory and handed to the operating system in whole rows (never part of a
// row) whenever `bufferBytes` have accumulated, on flush() and on close(). Each time, the header's
// nRows is rewritten in place: it is written as a fixed-width field ("nRows=0" followed by
// spaces) so it can grow without moving the data. A file left behind by a crash therefore holds
// only complete rows and reads with readStorage(); if the crash fell between writing rows and
// fixing nRows, readStorage() trusts the rows and notes the disagreement in table.warnings.
// Rows still in memory when the process dies are lost: call flush() at checkpoints that matter.
//
// Not thread-safe: one thread appends.
#include <cstddef>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "io/StorageTable.h"

namespace kneesim::io {

struct StreamWriterOptions {
  std::string name;         // first header line; "" uses the file name
  bool inDegrees = false;   // written as inDegrees=yes|no
  int precision = 8;        // digits after the decimal point, as writeStorage(..., version 1)
  std::vector<std::pair<std::string, std::string>> header;  // extra key=value header lines
  std::vector<std::string> description;                     // extra free-text header lines
  std::size_t bufferBytes = 1 << 16;  // pending row text handed to the OS at this size
};

class StorageStreamWriter {
 public:
  // Creates (or replaces) the file and writes the header. `labels` are all column labels, the
  // time column first (as StorageTable::labels), e.g. {"time", "knee_flex_r", "knee_add_r"}.
  // Throws std::invalid_argument for labels or options writeStorage() would refuse, and
  // FileAccessError naming the path if the file cannot be created.
  StorageStreamWriter(const std::string& path, std::vector<std::string> labels,
                      StreamWriterOptions options = {});

  // Closes the file (see close()); errors are swallowed here because destructors must not throw,
  // so call close() yourself to hear about them.
  ~StorageStreamWriter();

  StorageStreamWriter(const StorageStreamWriter&) = delete;
  StorageStreamWriter& operator=(const StorageStreamWriter&) = delete;

  // Adds one row. values.size() must be labels.size() - 1 (time is separate), else
  // std::invalid_argument. Throws std::logic_error after close(), FileAccessError if writing fails;
  // then the rows not yet written are dropped and the file is cut back to its last whole row.
  void appendRow(double time, const std::vector<double>& values);

  // Hands all pending rows to the operating system and updates nRows in the header.
  // Throws FileAccessError if writing fails.
  void flush();

  // flush(), then closes the file. Further calls do nothing. Throws FileAccessError on failure.
  void close();

  bool isOpen() const { return file_ != nullptr; }
  std::size_t rowCount() const { return rowCount_; }  // rows appended so far
  const std::string& path() const { return path_; }

 private:
  void writePending();
  void rewriteRowCount(std::size_t rowCount);

  std::string path_;
  std::size_t columnCount_ = 0;
  int precision_ = 8;
  std::size_t bufferBytes_ = 0;
  std::FILE* file_ = nullptr;
  long rowCountOffset_ = 0;  // byte offset of the nRows digits in the file
  std::size_t rowCount_ = 0;
  std::size_t rowCountInFile_ = 0;  // what nRows in the file says now
  // The file's length and rows after the last write that went through whole: a failed write (disk full,
  // file-size limit) is cut back to here, so the file always ends after a whole row.
  long committedBytes_ = 0;
  std::size_t committedRows_ = 0;
  std::string pending_;
};

}  // namespace kneesim::io
