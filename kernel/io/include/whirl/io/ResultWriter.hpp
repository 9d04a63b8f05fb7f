#pragma once
/// @file ResultWriter.hpp
/// The renderings of Results: the aligned text report (tables with "name [unit]" headers and
/// the report lines between them), one CSV file per table (17 significant digits), and
/// results.json (info, settings, plugins, warnings, evaluations and every table that is not
/// CSV-only). All numbers go through whirl/core/NumberText.hpp.
#include <ostream>
#include <string>
#include <vector>

#include "whirl/analysis/Results.hpp"
#include "whirl/core/Export.hpp"

namespace whirl {

/// "name [unit]" (or "name" for a column without unit).
WHIRL_API std::string columnHeader(const Column& c);

/// A table as aligned text: its title, the header and the rows ("  (none)" if empty).
WHIRL_API void printTable(const Table& t, std::ostream& out);
/// The report entries of `r` in order (tables printed, lines written with a newline).
WHIRL_API void printReport(const Results& r, std::ostream& out);

/// Write one table as CSV, or the results as JSON, to `path` (writeFileAtomically(): Error
/// naming the file and the reason if it cannot be written).
WHIRL_API void writeCsv(const Table& t, const std::string& path);
WHIRL_API void writeJson(const Results& r, const std::string& path);

/// Writes every table as DIR/NAME.csv and DIR/results.json (creating DIR); returns the file
/// names written, CSV-only tables last, results.json at the end. Error at the first file (or
/// the folder) that cannot be written.
WHIRL_API std::vector<std::string> writeResults(const Results& r, const std::string& dir);

}  // namespace whirl
