// libFuzzer harness of XmlComponentReader on a model file (root <Model>; FuzzXml.h).
// Run: tests/fuzz/run_fuzzers.sh SECONDS xml_model
#include "FuzzXml.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return kneesim::fuzz::fuzzXmlReader("fuzz.osim", "Model", data, size);
}
