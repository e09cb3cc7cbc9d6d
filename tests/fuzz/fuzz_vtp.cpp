// libFuzzer harness of the VTP reader (FuzzMesh.h). Run: tests/fuzz/run_fuzzers.sh SECONDS vtp
#include "FuzzMesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return kneesim::fuzz::fuzzMeshReader("fuzz.vtp", data, size);
}
