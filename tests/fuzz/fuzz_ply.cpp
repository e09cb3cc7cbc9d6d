// libFuzzer harness of the PLY reader (FuzzMesh.h). Run: tests/fuzz/run_fuzzers.sh SECONDS ply
#include "FuzzMesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return kneesim::fuzz::fuzzMeshReader("fuzz.ply", data, size);
}
