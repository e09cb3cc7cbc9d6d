// tests/support/RealData.h: a missing real-data file fails the test unless the user skips real data.
#include "RealData.h"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <optional>
#include <string>

namespace {

// Sets an environment variable for one scope and puts the old value back.
class ScopedEnvironment {
 public:
  ScopedEnvironment(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value) setenv(name, value, 1);
    else unsetenv(name);
  }
  ~ScopedEnvironment() {
    if (old_) setenv(name_, old_->c_str(), 1);
    else unsetenv(name_);
  }
  ScopedEnvironment(const ScopedEnvironment&) = delete;
  ScopedEnvironment& operator=(const ScopedEnvironment&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

}  // namespace

using namespace kneesim::test;

TEST_CASE("RealDataOutsideTheDataFolderIsMissingUnlessSkippingIsAskedFor") {
  ScopedEnvironment folder("KNEESIM_SHARED_DATA", "/nonexistent-kneesim-data");
  {
    ScopedEnvironment skip("KNEESIM_SKIP_REAL_DATA", nullptr);
    const RealDataLookup r = lookUpRealData("gait2354/gait2354_simbody.osim");
    CHECK(r.status == RealDataStatus::Missing);
    CHECK(r.path == "/nonexistent-kneesim-data/gait2354/gait2354_simbody.osim");
  }
  {
    ScopedEnvironment skip("KNEESIM_SKIP_REAL_DATA", "1");
    CHECK(lookUpRealData("gait2354/gait2354_simbody.osim").status == RealDataStatus::Skipped);
  }
  {
    ScopedEnvironment skip("KNEESIM_SKIP_REAL_DATA", "0");  // only "1" skips
    CHECK(lookUpRealData("gait2354/gait2354_simbody.osim").status == RealDataStatus::Missing);
  }
}

TEST_CASE("RealDataThatIsThereIsPresentWhateverTheSkipSetting") {
  ScopedEnvironment folder("KNEESIM_SHARED_DATA", KNEESIM_SOURCE_DIR);  // any folder with known files
  ScopedEnvironment skip("KNEESIM_SKIP_REAL_DATA", "1");
  const RealDataLookup r = lookUpRealData("README.md");
  CHECK(r.status == RealDataStatus::Present);
  CHECK(r.path == std::string(KNEESIM_SOURCE_DIR) + "/README.md");
  CHECK(realData("README.md") == r.path);
}
