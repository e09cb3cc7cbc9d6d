#pragma once
// Writes a component tree as an OpenSim-style XML document, driven by the same property and socket
// declarations that XmlComponentReader reads: what one writes, the other reads back to the same tree
// (every value property's text, every socket path, the same components with the same names and tags).
//
// What is written, per component (tag: its sourceTag(), so aliases such as Blankevoort1991Ligament stay):
//   - the name attribute, unless the name is empty;
//   - sockets with a path, as <socket_NAME>path</socket_NAME>, in declaration order;
//   - then the properties in declaration order: value properties that were read or set (isSet()), as their
//     text(); a property left at its default is omitted (the reader gives it the same default back);
//     object properties as <Type name="...">, OpenSim's form, where the reader routes that back to the same
//     property, else wrapped as <property><Type name="...">..</Type></property>; list properties as
//     <property> around their items; empty object and list properties are omitted;
//   - ignored properties (display-only content such as <Appearance>) are dropped.
// Numbers are written with 17 significant digits, so they read back bit for bit.
#include "framework/Component.h"

#include <string>

namespace kneesim {

struct WriteOptions {
  // The OpenSimDocument Version attribute (ReadResult::documentVersion of the source); 0 writes no wrapper.
  int documentVersion = 40000;
  // Written as an XML comment before the document element ("" for none). "--" is replaced ("- -").
  std::string headerComment;
};

class XmlComponentWriter {
 public:
  explicit XmlComponentWriter(WriteOptions options = {});

  // The document text.
  std::string writeString(const Component& root) const;
  // Writes the document to `path`, whole (a temporary name, then renamed). Throws io::FileAccessError (a
  // std::runtime_error) naming the path and the system's reason if it cannot be written.
  void writeFile(const std::string& path, const Component& root) const;

 private:
  WriteOptions options_;
};

}  // namespace kneesim
