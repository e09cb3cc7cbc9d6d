#pragma once
// The body of both XML fuzzers: XmlComponentReader on the bytes as a document whose root must create
// `expectedClass`, with the stand-in types of FuzzComponents.h. The reader never throws for bad content, a
// read without errors has a root, and every diagnostic must format; anything else is a finding.
#include "FuzzComponents.h"
#include "framework/XmlComponentReader.h"

#include <cstddef>
#include <cstdint>
#include <string>

namespace kneesim::fuzz {

inline int fuzzXmlReader(const char* pseudoPath, const char* expectedClass, const std::uint8_t* data,
                         std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  const ReadResult result = XmlComponentReader(fuzzRegistry()).readString(xml, pseudoPath, expectedClass);
  const std::string report = result.diagnostics.format(Severity::Info);
  if (!result.diagnostics.hasErrors() && !result.root) __builtin_trap();  // no root and no reason given
  if (result.root) result.root->forEach([](const Component& c) { (void)c.path(); });
  (void)report;
  return 0;
}

}  // namespace kneesim::fuzz
