#include <catch2/catch.hpp>

#include <stdexcept>
#include <string>
#include <vector>

#include "IoTestSupport.h"
#include "io/FileErrors.h"
#include "io/StorageReader.h"
#include "io/StorageStreamWriter.h"
#include "io/StorageWriter.h"

using kneesim::io::readStorage;
using kneesim::io::StorageStreamWriter;
using kneesim::io::StorageTable;
using kneesim::io::StreamWriterOptions;
using kneesim::io::test::readText;
using kneesim::io::test::ScratchFolder;

namespace {

const std::vector<std::string> kLabels = {"time", "knee_flex_r", "knee_add_r"};

std::vector<double> valuesAt(std::size_t i) { return {0.5 * static_cast<double>(i), -0.25 * static_cast<double>(i)}; }
double timeAt(std::size_t i) { return 0.01 * static_cast<double>(i); }

// The rows must be exactly rows 0..n-1 as appended, to the 8 decimals written.
void checkRowsAsAppended(const StorageTable& table) {
  for (std::size_t i = 0; i < table.rowCount(); ++i) {
    INFO("row " << i);
    REQUIRE(table.rows[i].size() == 3);
    CHECK(table.rows[i][0] == Approx(timeAt(i)).margin(1e-8));
    CHECK(table.rows[i][1] == Approx(valuesAt(i)[0]).margin(1e-8));
    CHECK(table.rows[i][2] == Approx(valuesAt(i)[1]).margin(1e-8));
  }
}

}  // namespace

TEST_CASE("StreamWriterKeepsRowsWhenNotClosed") {
  ScratchFolder folder("stream_open");
  const std::string path = folder.path("running.sto");
  StorageStreamWriter writer(path, kLabels, StreamWriterOptions{"forward simulation", true, 8, {}, {}, 1 << 20});
  for (std::size_t i = 0; i < 40; ++i) writer.appendRow(timeAt(i), valuesAt(i));
  writer.flush();
  for (std::size_t i = 40; i < 45; ++i) writer.appendRow(timeAt(i), valuesAt(i));  // still in memory

  // A second reader while the writer is open, as after a crash: the flushed rows are all there
  // and nRows agrees with them.
  const StorageTable during = readStorage(path);
  CHECK(during.name == "forward simulation");
  CHECK(during.inDegrees);
  CHECK(during.rowCount() == 40);
  CHECK(during.warnings.empty());
  checkRowsAsAppended(during);

  writer.close();
  const StorageTable after = readStorage(path);
  CHECK(after.rowCount() == 45);
  CHECK(after.warnings.empty());
  checkRowsAsAppended(after);
}

#ifdef KNEESIM_IO_TEST_CAN_FORK
TEST_CASE("StreamWriterFileSurvivesAProcessDyingMidRun") {
  ScratchFolder folder("stream_crash");
  const std::string path = folder.path("crashed.sto");
  const std::size_t appended = 737;
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    // A run that dies without closing or destroying its writer; the small buffer makes the
    // writer hand rows to the OS many times on its own.
    auto* writer = new StorageStreamWriter(path, kLabels, StreamWriterOptions{"", false, 8, {}, {}, 300});
    for (std::size_t i = 0; i < appended; ++i) {
      writer->appendRow(timeAt(i), valuesAt(i));
      if (i == 499) writer->flush();
    }
    _exit(0);
  }
  int status = 0;
  REQUIRE(waitpid(child, &status, 0) == child);
  REQUIRE(WIFEXITED(status));

  const StorageTable table = readStorage(path);
  CHECK(table.rowCount() >= 500);       // everything up to the explicit flush
  CHECK(table.rowCount() < appended);   // the rows still in memory died with the process
  CHECK(table.warnings.empty());        // nRows was kept in step with the rows on disk
  checkRowsAsAppended(table);
}
#endif

#ifdef KNEESIM_IO_TEST_CAN_FORK
TEST_CASE("StreamWriterOnAFullDiskKeepsWholeRowsOnly") {
  // A real short write: the child's file-size limit (RLIMIT_FSIZE) makes write(2) stop mid-row with EFBIG,
  // as a full disk stops it with ENOSPC. The file must end after a whole row that the reader accepts.
  ScratchFolder folder("stream_full");
  const std::string path = folder.path("full.sto");
  const int status = kneesim::io::test::exitStatusUnderFileSizeLimit(5000, [&] {
    try {
      StorageStreamWriter writer(path, kLabels, StreamWriterOptions{"", false, 8, {}, {}, 700});
      for (std::size_t i = 0; i < 10000; ++i) writer.appendRow(timeAt(i), valuesAt(i));
      writer.close();
    } catch (const kneesim::io::FileAccessError& e) {
      return std::string(e.what()).find("whole rows") != std::string::npos ? 0 : 4;
    }
    return 3;  // the limit was never hit
  });
  CHECK(status == 0);
  const StorageTable table = readStorage(path);
  CHECK(table.rowCount() > 10);
  CHECK(table.warnings.empty());  // nRows agrees with the rows present
  checkRowsAsAppended(table);
  const std::string text = readText(path);
  REQUIRE_FALSE(text.empty());
  CHECK(text.back() == '\n');
}
#endif

TEST_CASE("StreamWriterCloseFixesNRows") {
  ScratchFolder folder("stream_close");
  const std::string path = folder.path("closed.sto");
  {
    StorageStreamWriter writer(path, kLabels);
    for (std::size_t i = 0; i < 1234; ++i) writer.appendRow(timeAt(i), valuesAt(i));
    CHECK(writer.rowCount() == 1234);
  }  // the destructor closes
  const std::string text = readText(path);
  // nRows stays in its fixed-width field of 20 characters.
  CHECK_THAT(text, Catch::Contains("\nnRows=1234" + std::string(16, ' ') + "\n"));
  const StorageTable table = readStorage(path);
  CHECK(table.rowCount() == 1234);
  CHECK(table.warnings.empty());
  CHECK(table.name == "closed.sto");
}

TEST_CASE("StreamWriterWritesTheSameRowsAsWriteStorage") {
  ScratchFolder folder("stream_same");
  StorageTable table;
  table.name = "same";
  table.labels = kLabels;
  for (std::size_t i = 0; i < 100; ++i) {
    std::vector<double> row = valuesAt(i);
    row.insert(row.begin(), timeAt(i));
    table.rows.push_back(row);
  }
  const std::string batchPath = folder.path("batch.sto");
  kneesim::io::writeStorage(batchPath, table, 6);

  const std::string streamPath = folder.path("stream.sto");
  StorageStreamWriter writer(streamPath, kLabels, StreamWriterOptions{"same", false, 6, {}, {}, 1000});
  for (std::size_t i = 0; i < 100; ++i) writer.appendRow(timeAt(i), valuesAt(i));
  writer.close();

  // Identical but for the padding after nRows.
  std::string streamed = readText(streamPath);
  const std::string padded = "nRows=100" + std::string(17, ' ') + "\n";
  const auto at = streamed.find(padded);
  REQUIRE(at != std::string::npos);
  streamed.replace(at, padded.size(), "nRows=100\n");
  CHECK(streamed == readText(batchPath));
}

TEST_CASE("StreamWriterRejectsWrongRowLength") {
  ScratchFolder folder("stream_length");
  StorageStreamWriter writer(folder.path("length.sto"), kLabels);
  CHECK_THROWS_AS(writer.appendRow(0.0, {1.0}), std::invalid_argument);
  CHECK_THROWS_AS(writer.appendRow(0.0, {1.0, 2.0, 3.0}), std::invalid_argument);
  writer.appendRow(0.0, {1.0, 2.0});
  CHECK(writer.rowCount() == 1);
}

TEST_CASE("StreamWriterRejectsRowsAfterClose") {
  ScratchFolder folder("stream_closed");
  StorageStreamWriter writer(folder.path("done.sto"), kLabels);
  writer.close();
  CHECK_FALSE(writer.isOpen());
  CHECK_THROWS_AS(writer.appendRow(0.0, {1.0, 2.0}), std::logic_error);
  writer.close();  // a second close does nothing
}

TEST_CASE("StreamWriterRefusesBadLabelsAndMissingFolders") {
  ScratchFolder folder("stream_bad");
  CHECK_THROWS_AS(StorageStreamWriter(folder.path("a.sto"), {"time", "knee flex"}), std::invalid_argument);
  CHECK_THROWS_AS(StorageStreamWriter(folder.path("a.sto"), {}), std::invalid_argument);
  CHECK_THROWS_AS(StorageStreamWriter(folder.path("no/such/folder.sto"), kLabels), kneesim::io::FileAccessError);
}
