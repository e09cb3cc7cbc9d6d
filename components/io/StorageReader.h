#pragma once
// Reading OpenSim storage files (.sto, .mot) of every header dialect found in real data:
// version 1 (OpenSim 3/4 Storage), version 3 (OpenSim 4 STOFileAdapter) and the old SIMM
// motion format ("datacolumns N", "datarows N", "range a b"). Tab- or space-separated.
#include <string>
#include <string_view>

#include "io/StorageTable.h"

namespace kneesim::io {

// Reads the whole file into a StorageTable.
//
// Errors (all thrown, nothing is returned half-read):
//  - FileAccessError naming the path if the file cannot be opened or read.
//  - FileFormatError "FILE:LINE: problem. Fix." for: no "endheader" line; a malformed header value
//    (nRows=abc, inDegrees=maybe, DataType other than double, unknown version); no column labels;
//    nColumns disagreeing with the number of labels; a label naming two columns; a row with a
//    different number of values than there are labels; an empty or non-numeric value; a time that
//    is not finite or goes backwards; no data rows at all.
// Accepted, with a one-line note in table.warnings ("FILE:LINE: ..."):
//  - nRows (or datarows) disagreeing with the rows present. The rows present are trusted, so a file
//    whose writer died before fixing nRows is still readable.
//  - a time repeating the previous row's (OpenSim analyses write one at an integration restart);
//  - "range a b" disagreeing with the first and last time; a first column not called "time"
//    (other programs write "Time" or "frame"; the first column is used as time).
// "nan"/"NaN"/"inf" values are read as NaN/infinity (OpenSim writes them); check
// table.hasNonFinite() where they are not acceptable.
// The file format is OpenSim's (Storage and STOFileAdapter of opensim-core, Apache-2.0, SimTK/Stanford);
// this reader is written from the files and that documentation, with no OpenSim code.
StorageTable readStorage(const std::string& path);

// The same, for a file's content already in memory; `sourceName` stands for the file in messages and
// in table.sourceFile.
StorageTable readStorageText(std::string_view content, const std::string& sourceName);

}  // namespace kneesim::io
