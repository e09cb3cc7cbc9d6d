#pragma once
// The joint-mechanics tool's coordinate_map: which file column drives which model coordinate, as
//   COLUMN:COORDINATE[:SCALE[:OFFSET]]     value = SCALE * column + OFFSET   (SCALE 1, OFFSET 0 if left out)
//   COLUMN:COORDINATE:SCALE:first          OFFSET shifts the series so that its first frame lands on the
//                                          coordinate's default value
// entries separated by white space. Parsed once, when the setup is read: a malformed entry or number is an
// error at the setup's file:line.
#include "framework/Property.h"

#include <string>
#include <vector>

namespace kneesim::contact {

struct CoordinateMapEntry {
  std::string column, coordinate;
  double scale = 1, offset = 0;
  bool offsetFromFirst = false;  // OFFSET given as "first"
};

class CoordinateMapProperty : public ValuePropertyBase {
 public:
  CoordinateMapProperty(Component* owner, const char* name, const char* doc) : ValuePropertyBase(owner, name, "", doc, false) {}
  const std::vector<CoordinateMapEntry>& get() const { return entries_; }
  const std::vector<CoordinateMapEntry>& operator()() const { return entries_; }

  std::string parseText(const std::string& text) override;
  std::string text() const override;
  std::string typeDescription() const override { return "list of COLUMN:COORDINATE[:SCALE[:OFFSET|first]]"; }

 private:
  std::vector<CoordinateMapEntry> entries_;
};

}  // namespace kneesim::contact
