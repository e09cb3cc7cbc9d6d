// The writers of run outputs that are not tables: TextStreamWriter (logs, per-frame CSV) keeps whole pieces only,
// and a failed write or folder names the path and the reason (issue 14: outputs never left truncated as if whole).
#include <catch2/catch.hpp>

#include <string>

#include "IoTestSupport.h"
#include "io/FileErrors.h"
#include "io/TextStreamWriter.h"
#include "io/WholeFile.h"

using kneesim::io::FileAccessError;
using kneesim::io::TextStreamWriter;
using kneesim::io::test::exitStatusUnderFileSizeLimit;
using kneesim::io::test::readText;
using kneesim::io::test::ScratchFolder;

namespace {

std::string numberedLine(int i) { return "frame " + std::to_string(i) + ",converged,12,48,1e-9,2e-10,\"ok\"\n"; }

}  // namespace

TEST_CASE("TextStreamWriterHandsEachPieceToTheFileAtOnce") {
  ScratchFolder folder("text_stream");
  const std::string path = folder.path("log.txt");
  TextStreamWriter writer(path);
  writer.write("first line\n");
  CHECK(readText(path) == "first line\n");  // before close: a killed run keeps it
  writer.write(numberedLine(1));
  writer.close();
  CHECK(readText(path) == "first line\n" + numberedLine(1));
  CHECK_THROWS_AS(writer.write("late"), std::logic_error);
}

TEST_CASE("TextStreamWriterInAMissingFolderNamesThePathAndTheReason") {
  ScratchFolder folder("text_stream_missing");
  const std::string path = folder.path("no/such/folder/log.txt");
  CHECK_THROWS_WITH(TextStreamWriter(path), Catch::Contains(path) && Catch::Contains("No such file or directory"));
}

#ifdef KNEESIM_IO_TEST_CAN_FORK
TEST_CASE("TextStreamWriterOnAFullDiskEndsAfterAWholePieceAndSaysWhere") {
  // A real short write: the child's file-size limit makes write(2) stop mid-line with EFBIG, as a full disk does
  // with ENOSPC. The file must end after a whole line, and the error must name the file.
  ScratchFolder folder("text_stream_full");
  const std::string path = folder.path("convergence.csv");
  const int status = exitStatusUnderFileSizeLimit(3000, [&] {
    try {
      TextStreamWriter writer(path);
      for (int i = 0; i < 10000; ++i) writer.write(numberedLine(i));
    } catch (const FileAccessError& e) {
      return std::string(e.what()).find(path) != std::string::npos ? 0 : 4;
    }
    return 3;  // the limit was never hit
  });
  CHECK(status == 0);
  const std::string text = readText(path);
  REQUIRE(text.size() > 100);
  CHECK(text.size() <= 3000);
  CHECK(text.back() == '\n');
  // Every line is one the writer wrote, in order.
  std::size_t at = 0;
  for (int i = 0; at < text.size(); ++i) {
    const std::string expected = numberedLine(i);
    REQUIRE(text.compare(at, expected.size(), expected) == 0);
    at += expected.size();
  }
}
#endif

TEST_CASE("AnOutputFolderThatCannotBeMadeNamesItsPurposeAndTheReason") {
  ScratchFolder folder("output_folder");
  const std::string inTheWay = folder.write("knee_contact_vtp", "a file, not a folder");
  CHECK_THROWS_WITH(kneesim::io::createFolder(inTheWay, "the VTP pressure maps of contact 'knee'"),
                    Catch::Contains(inTheWay) && Catch::Contains("VTP pressure maps of contact 'knee'") &&
                        Catch::Contains("a file of that name is in the way"));
  CHECK_THROWS_WITH(kneesim::io::createFolder(inTheWay + "/below", "the maps"),
                    Catch::Contains(inTheWay + "/below") && Catch::Contains("Not a directory"));
  const std::string fine = folder.path("a/b/c");
  kneesim::io::createFolder(fine, "the maps");
  CHECK(std::filesystem::is_directory(fine));
}
