// libFuzzer harness of the OBJ reader (FuzzMesh.h). Run: tests/fuzz/run_fuzzers.sh SECONDS obj
#include "FuzzMesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return kneesim::fuzz::fuzzMeshReader("fuzz.obj", data, size);
}
