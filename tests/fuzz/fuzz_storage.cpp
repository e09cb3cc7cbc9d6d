// libFuzzer harness of the OpenSim storage (.sto/.mot) reader. A read either throws FileFormatError or
// gives a table whose rows all have one value per label. Run: tests/fuzz/run_fuzzers.sh SECONDS storage
#include "io/FileErrors.h"
#include "io/StorageReader.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const kneesim::io::StorageTable table =
        kneesim::io::readStorageText(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.sto");
    if (table.labels.empty() || table.rows.empty()) __builtin_trap();
    for (const auto& row : table.rows) {
      if (row.size() != table.labels.size()) __builtin_trap();
    }
    for (std::size_t i = 1; i < table.rows.size(); ++i) {
      if (table.rows[i].front() < table.rows[i - 1].front()) __builtin_trap();  // times never decrease
    }
  } catch (const kneesim::io::FileFormatError&) {
  }
  return 0;
}
