#pragma once
// Helpers shared by the io tests: scratch files, and the shared real-data folder (RealData.h).
#include "RealData.h"
#include "TempDir.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#if defined(__unix__) || defined(__APPLE__)
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#define KNEESIM_IO_TEST_CAN_FORK 1
#endif

namespace kneesim::io::test {

// A fresh folder for one test case, deleted afterwards. Unique per run so that CTest can run
// test cases in parallel.
class ScratchFolder {
 public:
  explicit ScratchFolder(const std::string& testName) : dir_("io " + testName) {}

  std::string path(const std::string& fileName) const { return dir_.file(fileName); }

  // Writes `content` byte for byte and returns the file's path.
  std::string write(const std::string& fileName, const std::string& content) const {
    const std::string file = path(fileName);
    std::ofstream out(file, std::ios::binary);
    out << content;
    return file;
  }

 private:
  kneesim::test::TempDir dir_;  // the one temporary-folder helper of the tests
};

inline std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream content;
  content << in.rdbuf();
  return content.str();
}

#ifdef KNEESIM_IO_TEST_CAN_FORK
// Runs `body` in a child process whose files cannot grow past `bytes` (RLIMIT_FSIZE): write(2) then stops short
// with EFBIG, as a full disk stops it with ENOSPC. Returns body's result as the child's exit status, -1 if the
// child did not exit normally.
inline int exitStatusUnderFileSizeLimit(rlim_t bytes, const std::function<int()>& body) {
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    std::signal(SIGXFSZ, SIG_IGN);  // the write fails with EFBIG instead of killing the process
    const rlimit limit{bytes, bytes};
    setrlimit(RLIMIT_FSIZE, &limit);
    _exit(body());
  }
  int status = 0;
  REQUIRE(waitpid(child, &status, 0) == child);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
#endif

}  // namespace kneesim::io::test
