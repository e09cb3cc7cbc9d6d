// libFuzzer harness of the STL reader (FuzzMesh.h). Run: tests/fuzz/run_fuzzers.sh SECONDS stl
#include "FuzzMesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return kneesim::fuzz::fuzzMeshReader("fuzz.stl", data, size);
}
