#pragma once
// Helpers shared by the io tests: scratch files, and the shared real-data folder (RealData.h).
#include "RealData.h"

#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

namespace kneesim::io::test {

// A fresh folder for one test case, deleted afterwards. Unique per run so that CTest can run
// test cases in parallel.
class ScratchFolder {
 public:
  explicit ScratchFolder(const std::string& testName) {
    std::random_device entropy;
    const auto ticks = std::chrono::steady_clock::now().time_since_epoch().count();
    folder_ = std::filesystem::temp_directory_path() /
              ("kneesim_io_" + testName + "_" + std::to_string(ticks) + "_" + std::to_string(entropy()));
    std::filesystem::create_directories(folder_);
  }
  ~ScratchFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(folder_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;

  std::string path(const std::string& fileName) const { return (folder_ / fileName).string(); }

  // Writes `content` byte for byte and returns the file's path.
  std::string write(const std::string& fileName, const std::string& content) const {
    const std::string file = path(fileName);
    std::ofstream out(file, std::ios::binary);
    out << content;
    return file;
  }

 private:
  std::filesystem::path folder_;
};

inline std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream content;
  content << in.rdbuf();
  return content.str();
}

}  // namespace kneesim::io::test
