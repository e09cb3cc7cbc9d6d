#pragma once
// Helpers shared by the io tests: scratch files, and the shared real-data folder (RealData.h).
#include "RealData.h"
#include "TempDir.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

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

}  // namespace kneesim::io::test
