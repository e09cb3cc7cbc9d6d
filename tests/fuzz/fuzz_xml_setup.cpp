// libFuzzer harness of XmlComponentReader on a setup file (expected root <ForwardTool>), with the stand-in types
// of FuzzComponents.h. The reader never throws for bad content; every diagnostic must format. Run:
// tests/fuzz/run_fuzzers.sh SECONDS xml_setup
#include "FuzzComponents.h"
#include "framework/XmlComponentReader.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  const kneesim::ReadResult result =
      kneesim::XmlComponentReader(kneesim::fuzz::fuzzRegistry()).readString(xml, "fuzz.xml", "ForwardTool");
  const std::string report = result.diagnostics.format(kneesim::Severity::Info);
  if (!result.diagnostics.hasErrors() && !result.root) __builtin_trap();  // no model and no reason
  if (result.root) result.root->forEach([](const kneesim::Component& c) { (void)c.path(); });
  (void)report;
  return 0;
}
