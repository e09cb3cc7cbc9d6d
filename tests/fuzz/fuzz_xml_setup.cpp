// libFuzzer harness of XmlComponentReader on a setup file (root <ForwardTool>; FuzzXml.h).
// Run: tests/fuzz/run_fuzzers.sh SECONDS xml_setup
#include "FuzzXml.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return kneesim::fuzz::fuzzXmlReader("fuzz.xml", "ForwardTool", data, size);
}
