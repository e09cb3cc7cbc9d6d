#pragma once
// A fresh directory for one test's files (its name has spaces, as users' folders do), removed at the end.
#include <filesystem>
#include <random>
#include <string>
#include <system_error>

#include <unistd.h>

namespace kneesim::test {

struct TempDir {
  std::filesystem::path path;
  // The directory "<temp>/kneesim <label> <pid>-<random>".
  explicit TempDir(const std::string& label) {
    std::random_device rd;
    path = std::filesystem::temp_directory_path() /
           ("kneesim " + label + " " + std::to_string(::getpid()) + "-" + std::to_string(rd()));
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (path / name).string(); }
};

}  // namespace kneesim::test
