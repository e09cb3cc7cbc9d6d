#pragma once
// Real data from other groups (../shared/data) in tests. A test that needs a file asks for it here:
// present, it gets the path; missing, the test fails, because a check that cannot run has not passed.
// A user without the data sets KNEESIM_SKIP_REAL_DATA=1: the test then prints one line
//   SKIPPED (KNEESIM_SKIP_REAL_DATA=1): <test case>: <file>
// and returns early; CTest (cmake/KneeSimTest.cmake) counts it as skipped, and its summary lists it.
// KNEESIM_SHARED_DATA in the environment moves the data folder (the device machine keeps it elsewhere);
// the build's default is ../shared/data beside the checkout.
//
// Header only (Catch2 and the standard library), so every test area can use it, the geometry core's included.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

namespace kneesim::test {

// The line CTest's SKIP_REGULAR_EXPRESSION matches; nothing else prints it.
inline constexpr const char* kRealDataSkippedTag = "SKIPPED (KNEESIM_SKIP_REAL_DATA=1): ";

// The data folder: $KNEESIM_SHARED_DATA when set, else the build's default.
inline std::string realDataRoot() {
  const char* env = std::getenv("KNEESIM_SHARED_DATA");
  return env && *env ? std::string(env) : std::string(KNEESIM_SHARED_DATA);
}

// Whether the user asked to skip the tests that need real data.
inline bool skippingRealData() {
  const char* env = std::getenv("KNEESIM_SKIP_REAL_DATA");
  return env && std::string(env) == "1";
}

enum class RealDataStatus { Present, Missing, Skipped };

struct RealDataLookup {
  std::string path;  // absolute path of the file, whether or not it exists
  RealDataStatus status;
};

// Where `relative` (a file or folder under the data folder) is and what to do about it. No side effects.
inline RealDataLookup lookUpRealData(const std::string& relative) {
  const std::string path = (std::filesystem::path(realDataRoot()) / relative).string();
  if (std::filesystem::exists(path)) return {path, RealDataStatus::Present};
  return {path, skippingRealData() ? RealDataStatus::Skipped : RealDataStatus::Missing};
}

// The path of `relative` under the data folder. Missing: FAILs the running test, naming the file and the fix.
// Missing with KNEESIM_SKIP_REAL_DATA=1: prints the SKIPPED line and returns "" (the caller returns; Catch2 v2
// has no SKIP).
inline std::string realData(const std::string& relative) {
  const RealDataLookup found = lookUpRealData(relative);
  switch (found.status) {
    case RealDataStatus::Present:
      return found.path;
    case RealDataStatus::Skipped:
      std::cout << kRealDataSkippedTag << Catch::getResultCapture().getCurrentTestName() << ": " << found.path << std::endl;
      return "";
    case RealDataStatus::Missing:
      break;
  }
  FAIL("real data not found: " << found.path
                               << "\n  put the shared data there (or point KNEESIM_SHARED_DATA at its folder), or set "
                                  "KNEESIM_SKIP_REAL_DATA=1 to skip the tests that need it");
  return "";
}

}  // namespace kneesim::test
