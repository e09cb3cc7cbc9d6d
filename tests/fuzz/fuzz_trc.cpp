// libFuzzer harness of the .trc marker reader. A read either throws FileFormatError or gives one position
// per marker and frame. Run: tests/fuzz/run_fuzzers.sh SECONDS trc
#include "io/FileErrors.h"
#include "io/TrcReader.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const kneesim::io::TrcTable table =
        kneesim::io::readTrcText(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.trc");
    if (table.positions.size() != table.markerNames.size()) __builtin_trap();
    if (table.frameNumbers.size() != table.times.size()) __builtin_trap();
    for (const auto& trajectory : table.positions) {
      if (trajectory.size() != table.times.size()) __builtin_trap();
    }
  } catch (const kneesim::io::FileFormatError&) {
  }
  return 0;
}
