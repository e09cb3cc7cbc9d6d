#pragma once
// Reading .trc marker files (PathFileType 4, as written by Cortex, Vicon Nexus and OpenSim):
//   line 1  PathFileType 4 (X/Y/Z) <file name>
//   line 2  DataRate CameraRate NumFrames NumMarkers Units OrigDataRate ...   (keys)
//   line 3  60.00    60.00      151       41         mm    60.00        ...   (values)
//   line 4  Frame# Time <marker 1> <tab> <tab> <marker 2> ...
//   line 5  <tab> <tab> X1 Y1 Z1 X2 Y2 Z2 ...
//   then one row per frame: frame number, time, x y z of each marker; blank cells for markers
//   that were not seen. Cells are tab-separated.
#include <string>
#include <string_view>

#include "io/TrcTable.h"

namespace kneesim::io {

// Reads the whole file. Positions stay in the file's units (table.units); nothing is converted.
// Errors (thrown): FileAccessError naming the path if the file cannot be read; FileFormatError
// "FILE:LINE: problem. Fix." if the first line is not "PathFileType 4", the header lacks DataRate,
// NumFrames, NumMarkers or Units or has a malformed value, the number of marker names differs from
// NumMarkers, a frame number or time is missing or not a number, a time is not after the previous
// frame's, a coordinate is not a number, or
// a row has more values than the markers need.
// Accepted with a note in table.warnings: NumFrames disagreeing with the rows present; rows
// shorter than the markers need (editors strip trailing tabs of rows whose last markers are
// missing): the missing coordinates are NaN.
// The format is Motion Analysis Corporation's Track Row Column (.trc) file, as its software and OpenSim's
// TRCFileAdapter write it; this reader is written from such files, with no code of either.
TrcTable readTrc(const std::string& path);

// The same, for a file's content already in memory; `sourceName` stands for the file in messages and
// in table.sourceFile.
TrcTable readTrcText(std::string_view content, const std::string& sourceName);

}  // namespace kneesim::io
