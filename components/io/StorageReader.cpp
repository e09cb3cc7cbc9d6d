#include "io/StorageReader.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string_view>
#include <vector>

#include "io/FileErrors.h"
#include "io/detail/CellSplitting.h"
#include "io/detail/NumberText.h"
#include "io/detail/StorageHeader.h"
#include "io/detail/TextLines.h"

namespace kneesim::io {
namespace {

using detail::LineCursor;
using detail::StorageHeaderFacts;

// Large nRows values are only a hint for reserving memory; a wrong header must not cost gigabytes.
constexpr long long kMaxRowsToReserve = 10'000'000;

std::string located(const std::string& path, std::size_t line, const std::string& text) {
  return path + ":" + std::to_string(line) + ": " + text;
}

std::string quoted(std::string_view text) { return "'" + std::string(text) + "'"; }

// Returns the line number of the label line.
std::size_t readColumnLabels(LineCursor& cursor, const std::string& path, StorageTable& table) {
  std::string_view line;
  if (!cursor.nextNonBlank(line)) {
    throw FileFormatError(path, std::max<std::size_t>(cursor.lineNumber(), 1),
                          "the file ends after 'endheader' without a line of column labels",
                          "Add a tab-separated line of column labels, starting with 'time', after 'endheader'");
  }
  std::vector<std::string_view> cells;
  detail::splitCells(line, cells);
  double number = 0.0;
  if (detail::parseDouble(cells.front(), number)) {
    throw FileFormatError(path, cursor.lineNumber(),
                          "the line after 'endheader' holds numbers where the column labels should be",
                          "Add a tab-separated line of column labels, starting with 'time', after 'endheader'");
  }
  for (std::string_view cell : cells) {
    // OpenSim ignores empty label cells, e.g. from doubled tabs; so do we.
    if (!cell.empty()) table.labels.emplace_back(cell);
  }
  return cursor.lineNumber();
}

void checkColumnCount(const std::string& path, const StorageHeaderFacts& facts,
                      std::size_t labelLine, const StorageTable& table) {
  if (!facts.columnCount || *facts.columnCount == static_cast<long long>(table.labels.size())) return;
  throw FileFormatError(
      path, labelLine,
      "there are " + std::to_string(table.labels.size()) + " column labels, but line " +
          std::to_string(facts.columnCountLine) + " of the header says nColumns=" +
          std::to_string(*facts.columnCount) + " (nColumns counts the time column)",
      "Correct nColumns in the header, or the line of column labels");
}

// Times must be finite and never decrease. A repeated time is accepted with a warning: OpenSim's
// analyses write one when an integration restarts at an event.
void checkTime(const std::string& path, std::size_t line, const StorageTable& table, double time,
               std::size_t& repeatedTimes, std::size_t& firstRepeatLine, double& firstRepeatedTime) {
  if (!std::isfinite(time)) {
    throw FileFormatError(path, line, "the time (column " + quoted(table.labels.front()) +
                                          ") of this row is not a finite number",
                          "Write the time in seconds in the first column");
  }
  if (table.rows.empty()) return;
  const double previous = table.rows.back().front();
  if (time < previous) {
    std::string times;
    detail::appendShortest(times, time);
    times += " after ";
    detail::appendShortest(times, previous);
    throw FileFormatError(path, line, "time goes backwards here (" + times + ")",
                          "Sort the rows by time, or remove the rows that repeat an earlier part of the motion");
  }
  if (time == previous && repeatedTimes++ == 0) {
    firstRepeatLine = line;
    firstRepeatedTime = time;
  }
}

void readDataRows(LineCursor& cursor, const std::string& path, const StorageHeaderFacts& facts,
                  std::size_t contentSize, StorageTable& table) {
  const std::size_t width = table.labels.size();
  if (facts.rowCount) {
    // A row takes at least two bytes per value, so a wrong nRows cannot reserve more than the file could hold.
    const auto rowsThatFit = static_cast<long long>(contentSize / (2 * width));
    table.rows.reserve(static_cast<std::size_t>(std::min({*facts.rowCount, kMaxRowsToReserve, rowsThatFit})));
  }
  std::vector<std::string_view> cells;
  std::string_view line;
  std::size_t repeatedTimes = 0, firstRepeatLine = 0;
  double firstRepeatedTime = 0.0;
  while (cursor.nextNonBlank(line)) {
    const std::size_t number = cursor.lineNumber();
    detail::splitCells(line, cells);
    if (cells.size() != width) {
      throw FileFormatError(
          path, number,
          "this row has " + std::to_string(cells.size()) + " values, but there are " +
              std::to_string(width) + " column labels",
          cells.size() < width
              ? "Add the missing values (write nan for an unknown value); if the file was cut off "
                "while being written, delete this incomplete last row"
              : "Remove the extra values, or add labels for them to the line of column labels");
    }
    std::vector<double> row(width);
    for (std::size_t j = 0; j < width; ++j) {
      if (cells[j].empty()) {
        throw FileFormatError(path, number,
                              "the value in column " + quoted(table.labels[j]) + " is empty",
                              "Write a number there (or nan for an unknown value)");
      }
      if (!detail::parseDouble(cells[j], row[j])) {
        throw FileFormatError(path, number,
                              "the value " + quoted(cells[j]) + " in column " +
                                  quoted(table.labels[j]) + " is not a number",
                              "Write a decimal number with '.' as the decimal point, e.g. 1.25 or -3e-4");
      }
    }
    checkTime(path, number, table, row.front(), repeatedTimes, firstRepeatLine, firstRepeatedTime);
    table.rows.push_back(std::move(row));
  }
  if (table.rows.empty()) {
    throw FileFormatError(path, std::max<std::size_t>(cursor.lineNumber(), 1),
                          "the file has column labels but no data rows",
                          "Add the data rows after the line of labels (a file cut off while being written "
                          "must be written again)");
  }
  if (repeatedTimes > 0) {
    std::string time;
    detail::appendShortest(time, firstRepeatedTime);
    table.warnings.push_back(located(path, firstRepeatLine,
                                     "time " + time + " repeats the previous row's time" +
                                         (repeatedTimes > 1 ? " (and " + std::to_string(repeatedTimes - 1) +
                                                                  " more rows repeat their predecessor's time)"
                                                            : std::string()) +
                                         "; interpolation takes the later row"));
  }
}

void noteSuspiciousLabels(const std::string& path, std::size_t labelLine, StorageTable& table) {
  if (table.labels.front() != "time") {
    table.warnings.push_back(located(path, labelLine,
                                     "the first column is " + quoted(table.labels.front()) +
                                         ", not 'time'; it is used as the time column"));
  }
}

// A repeated label would make the second column unreachable by name.
void checkLabelsUnique(const std::string& path, std::size_t labelLine, const StorageTable& table) {
  std::map<std::string_view, std::size_t> firstColumn;
  for (std::size_t j = 0; j < table.labels.size(); ++j) {
    const auto [at, inserted] = firstColumn.emplace(table.labels[j], j);
    if (!inserted) {
      throw FileFormatError(path, labelLine,
                            "the label " + quoted(table.labels[j]) + " names both column " +
                                std::to_string(at->second + 1) + " and column " + std::to_string(j + 1),
                            "Give every column its own label");
    }
  }
}

void noteHeaderDisagreements(const std::string& path, const StorageHeaderFacts& facts,
                             StorageTable& table) {
  if (facts.rowCount && *facts.rowCount != static_cast<long long>(table.rows.size())) {
    table.warnings.push_back(located(
        path, facts.rowCountLine,
        "the header says nRows=" + std::to_string(*facts.rowCount) + " but the file holds " +
            std::to_string(table.rows.size()) + " data rows; the rows present are used"));
  }
  if (facts.rangeStart && !table.rows.empty()) {
    const double first = table.rows.front().front();
    const double last = table.rows.back().front();
    const double tolerance = 1e-6 * std::max({1.0, std::fabs(first), std::fabs(last)});
    if (std::fabs(first - *facts.rangeStart) > tolerance || std::fabs(last - *facts.rangeEnd) > tolerance) {
      table.warnings.push_back(located(path, facts.rangeLine,
                                       "the header range does not match the first and last time in the data"));
    }
  }
}

}  // namespace

StorageTable readStorage(const std::string& path) {
  return readStorageText(detail::readWholeFile(path), path);
}

StorageTable readStorageText(std::string_view content, const std::string& path) {
  LineCursor cursor(content);
  StorageTable table;
  table.sourceFile = path;
  const StorageHeaderFacts facts = detail::readStorageHeader(cursor, path, table);
  const std::size_t labelLine = readColumnLabels(cursor, path, table);
  checkColumnCount(path, facts, labelLine, table);
  checkLabelsUnique(path, labelLine, table);
  readDataRows(cursor, path, facts, content.size(), table);
  noteSuspiciousLabels(path, labelLine, table);
  noteHeaderDisagreements(path, facts, table);
  return table;
}

}  // namespace kneesim::io
