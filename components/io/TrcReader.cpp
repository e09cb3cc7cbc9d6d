#include "io/TrcReader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <string_view>
#include <vector>

#include "io/FileErrors.h"
#include "io/detail/CellSplitting.h"
#include "io/detail/NumberText.h"
#include "io/detail/TextLines.h"

namespace kneesim::io {
namespace {

using detail::LineCursor;
using detail::TrailingEmptyCells;

constexpr long long kMaxFramesToReserve = 1'000'000;
constexpr std::size_t kLeadingColumns = 2;  // Frame#, Time
constexpr const char* kAxes = "XYZ";

struct TrcCounts {
  long long frames = 0;
  std::size_t framesLine = 0;
  std::size_t markers = 0;
};

std::string quoted(std::string_view text) { return "'" + std::string(text) + "'"; }

std::string located(const std::string& path, std::size_t line, const std::string& text) {
  return path + ":" + std::to_string(line) + ": " + text;
}

bool startsWith(std::string_view text, std::string_view prefix) {
  return text.substr(0, prefix.size()) == prefix;
}

bool equalsIgnoringCase(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

std::string_view nextLineOrFail(LineCursor& cursor, const std::string& path, const std::string& expected) {
  std::string_view line;
  if (!cursor.nextNonBlank(line)) {
    throw FileFormatError(path, std::max<std::size_t>(cursor.lineNumber(), 1),
                          "the file ends where " + expected + " should follow",
                          "A .trc file needs the PathFileType line, a line of header keys, a line of "
                          "their values, a line of marker names and a line of X/Y/Z labels before the data");
  }
  return line;
}

void readPathFileType(LineCursor& cursor, const std::string& path) {
  const std::string_view line = detail::trimWhitespace(nextLineOrFail(cursor, path, "the PathFileType line"));
  constexpr std::string_view kKey = "PathFileType";
  if (!startsWith(line, kKey)) {
    throw FileFormatError(path, cursor.lineNumber(),
                          "the first line should start with 'PathFileType', so this is not a .trc marker file",
                          "Export the markers as .trc (PathFileType 4) from the motion-capture software");
  }
  std::vector<std::string_view> words;
  detail::splitCells(detail::trimWhitespace(line.substr(kKey.size())), words);
  // "PathFileType\t4\t(X/Y/Z)" splits at tabs; "PathFileType  4\t(X/Y/Z)" leaves "4" in a cell with spaces.
  std::string_view type = words.empty() ? std::string_view() : words.front();
  type = type.substr(0, type.find(' '));
  if (type != "4") {
    throw FileFormatError(path, cursor.lineNumber(),
                          "PathFileType " + quoted(type) + " is not supported, only PathFileType 4 (X/Y/Z)",
                          "Export the markers as .trc with PathFileType 4");
  }
}

const std::string* findEntry(const TrcTable& table, std::string_view key) {
  for (const auto& [name, value] : table.header) {
    if (name == key) return &value;
  }
  return nullptr;
}

TrcCounts readHeaderEntries(LineCursor& cursor, const std::string& path, TrcTable& table) {
  std::vector<std::string_view> keys;
  detail::splitCells(nextLineOrFail(cursor, path, "the line of header keys (DataRate ...)"), keys);
  const std::size_t keyLine = cursor.lineNumber();
  std::vector<std::string_view> values;
  detail::splitCells(nextLineOrFail(cursor, path, "the line of header values"), values);
  const std::size_t valueLine = cursor.lineNumber();
  if (keys.size() != values.size()) {
    throw FileFormatError(path, valueLine,
                          "this line has " + std::to_string(values.size()) + " header values but line " +
                              std::to_string(keyLine) + " has " + std::to_string(keys.size()) + " keys",
                          "Give each key (DataRate, CameraRate, NumFrames, NumMarkers, Units, ...) one value");
  }
  for (std::size_t i = 0; i < keys.size(); ++i) table.header.emplace_back(keys[i], values[i]);

  auto required = [&](std::string_view key) -> const std::string& {
    const std::string* value = findEntry(table, key);
    if (!value || value->empty()) {
      throw FileFormatError(path, keyLine, "the header has no " + std::string(key) + " entry",
                            "Add " + std::string(key) + " to the line of keys and its value below it");
    }
    return *value;
  };
  auto badValue = [&](std::string_view key, const std::string& value, const std::string& expected) {
    throw FileFormatError(path, valueLine,
                          "the header value " + std::string(key) + "=" + quoted(value) + " is not " + expected,
                          "Correct the value under " + std::string(key));
  };

  const std::string& dataRate = required("DataRate");
  if (!detail::parseDouble(dataRate, table.dataRate) || !(table.dataRate > 0.0) || !std::isfinite(table.dataRate)) {
    badValue("DataRate", dataRate, "a positive number of frames per second");
  }
  if (const std::string* cameraRate = findEntry(table, "CameraRate")) {
    if (!detail::parseDouble(*cameraRate, table.cameraRate)) badValue("CameraRate", *cameraRate, "a number");
  }
  TrcCounts counts;
  const std::string& frames = required("NumFrames");
  if (!detail::parseInteger(frames, counts.frames) || counts.frames < 0) {
    badValue("NumFrames", frames, "a whole number of zero or more");
  }
  counts.framesLine = valueLine;
  const std::string& markers = required("NumMarkers");
  long long markerCount = 0;
  if (!detail::parseInteger(markers, markerCount) || markerCount < 0) {
    badValue("NumMarkers", markers, "a whole number of zero or more");
  }
  counts.markers = static_cast<std::size_t>(markerCount);
  table.units = required("Units");
  return counts;
}

void readMarkerNames(LineCursor& cursor, const std::string& path, const TrcCounts& counts, TrcTable& table) {
  std::vector<std::string_view> cells;
  detail::splitCells(nextLineOrFail(cursor, path, "the line of marker names (Frame# Time ...)"), cells);
  if (cells.size() < kLeadingColumns || !equalsIgnoringCase(cells[0], "Frame#") ||
      !equalsIgnoringCase(cells[1], "Time")) {
    throw FileFormatError(path, cursor.lineNumber(),
                          "the line of marker names should start with 'Frame#' and 'Time'",
                          "Make line 4 'Frame#<TAB>Time<TAB>marker1<TAB><TAB><TAB>marker2 ...'");
  }
  for (std::size_t i = kLeadingColumns; i < cells.size(); ++i) {
    if (!cells[i].empty()) table.markerNames.emplace_back(cells[i]);
  }
  if (table.markerNames.size() != counts.markers) {
    throw FileFormatError(path, cursor.lineNumber(),
                          "this line names " + std::to_string(table.markerNames.size()) +
                              " markers but the header says NumMarkers=" + std::to_string(counts.markers),
                          "Correct NumMarkers in the header, or the line of marker names");
  }
}

void readCoordinateLabels(LineCursor& cursor, const std::string& path, TrcTable& table) {
  std::vector<std::string_view> cells;
  detail::splitCells(nextLineOrFail(cursor, path, "the line of X/Y/Z labels"), cells);
  const auto labelCount = static_cast<std::size_t>(
      std::count_if(cells.begin(), cells.end(), [](std::string_view cell) { return !cell.empty(); }));
  if (labelCount != 3 * table.markerNames.size()) {
    table.warnings.push_back(located(path, cursor.lineNumber(),
                                     "expected " + std::to_string(3 * table.markerNames.size()) +
                                         " X/Y/Z labels, found " + std::to_string(labelCount)));
  }
}

class FrameRowReader {
 public:
  FrameRowReader(const std::string& path, TrcTable& table) : path_(path), table_(table) {}

  void read(std::string_view line, std::size_t number) {
    detail::splitCells(line, cells_, TrailingEmptyCells::Keep);
    const std::size_t markers = table_.markerNames.size();
    const std::size_t needed = kLeadingColumns + 3 * markers;
    for (std::size_t i = needed; i < cells_.size(); ++i) {
      if (!cells_[i].empty()) {
        fail(number, "this row has values beyond the " + std::to_string(markers) + " markers named in the header",
             "Remove the extra values, or name their markers and correct NumMarkers");
      }
    }
    if (cells_.size() < needed && shortRows_++ == 0) firstShortLine_ = number;

    long long frame = 0;
    if (cells_.empty() || !detail::parseInteger(cells_[0], frame) || frame < std::numeric_limits<int>::min() ||
        frame > std::numeric_limits<int>::max()) {
      fail(number, "the frame number " + quoted(cellOrEmpty(0)) + " is not a whole number up to 2147483647",
           "Write the frame number (1, 2, ...) in the first column");
    }
    double time = 0.0;
    if (cells_.size() < 2 || !detail::parseDouble(cells_[1], time)) {
      fail(number, "the time " + quoted(cellOrEmpty(1)) + " is not a number", "Write the time in seconds in the second column");
    }
    // Inverse kinematics and filtering step through the frames in time order: out-of-order or repeated times are
    // an export mistake (frames pasted twice, a clock reset), not data.
    if (!std::isfinite(time))
      fail(number, "the time " + quoted(cellOrEmpty(1)) + " is not finite", "Write the time in seconds in the second column");
    if (!table_.times.empty() && !(time > table_.times.back()))
      fail(number, "the time " + quoted(cellOrEmpty(1)) + " s is not after the previous frame's " + std::to_string(table_.times.back()) + " s",
           "Sort the frames by time and remove repeated frames");
    table_.frameNumbers.push_back(static_cast<int>(frame));
    table_.times.push_back(time);

    for (std::size_t m = 0; m < markers; ++m) {
      Vec3 position;
      for (std::size_t axis = 0; axis < 3; ++axis) {
        const std::size_t cell = kLeadingColumns + 3 * m + axis;
        position[axis] = coordinate(cell, m, axis, number);
      }
      table_.positions[m].push_back(position);
    }
  }

  void finish() {
    if (shortRows_ > 0) {
      table_.warnings.push_back(located(path_, firstShortLine_,
                                        std::to_string(shortRows_) +
                                            " rows end before their last markers; those coordinates are NaN"));
    }
  }

 private:
  double coordinate(std::size_t cell, std::size_t marker, std::size_t axis, std::size_t number) const {
    if (cell >= cells_.size() || cells_[cell].empty()) return std::numeric_limits<double>::quiet_NaN();
    double value = 0.0;
    if (!detail::parseDouble(cells_[cell], value)) {
      fail(number, "the " + std::string(1, kAxes[axis]) + " coordinate " + quoted(cells_[cell]) + " of marker " +
                       quoted(table_.markerNames[marker]) + " is not a number",
           "Write a number, or leave the cell empty if the marker was not seen");
    }
    return value;
  }

  std::string_view cellOrEmpty(std::size_t i) const { return i < cells_.size() ? cells_[i] : std::string_view(); }

  [[noreturn]] void fail(std::size_t line, const std::string& problem, const std::string& fix) const {
    throw FileFormatError(path_, line, problem, fix);
  }

  const std::string& path_;
  TrcTable& table_;
  std::vector<std::string_view> cells_;
  std::size_t shortRows_ = 0;
  std::size_t firstShortLine_ = 0;
};

void readFrames(LineCursor& cursor, const std::string& path, const TrcCounts& counts, std::size_t contentSize,
                TrcTable& table) {
  // NumFrames is only a hint: a row takes at least two bytes per coordinate, so a wrong header cannot
  // reserve more than the file could hold.
  const long long rowsThatFit = static_cast<long long>(contentSize / (4 + 2 * table.markerNames.size()));
  const auto reserve = static_cast<std::size_t>(std::min({counts.frames, kMaxFramesToReserve, rowsThatFit}));
  table.positions.assign(table.markerNames.size(), {});
  for (auto& trajectory : table.positions) trajectory.reserve(reserve);
  table.times.reserve(reserve);
  table.frameNumbers.reserve(reserve);

  FrameRowReader rows(path, table);
  std::string_view line;
  while (cursor.nextNonBlank(line)) rows.read(line, cursor.lineNumber());
  rows.finish();

  if (counts.frames != static_cast<long long>(table.times.size())) {
    table.warnings.push_back(located(path, counts.framesLine,
                                     "the header says NumFrames=" + std::to_string(counts.frames) +
                                         " but the file holds " + std::to_string(table.times.size()) +
                                         " frames; the frames present are used"));
  }
}

}  // namespace

TrcTable readTrc(const std::string& path) { return readTrcText(detail::readWholeFile(path), path); }

TrcTable readTrcText(std::string_view content, const std::string& path) {
  LineCursor cursor(content);
  TrcTable table;
  table.sourceFile = path;
  readPathFileType(cursor, path);
  const TrcCounts counts = readHeaderEntries(cursor, path, table);
  readMarkerNames(cursor, path, counts, table);
  readCoordinateLabels(cursor, path, table);
  readFrames(cursor, path, counts, content.size(), table);
  return table;
}

}  // namespace kneesim::io
