#pragma once
/// @file ResultsReader.hpp
/// Reads back what `whirl run` wrote (results.json, or compare.json of `whirl compare`) for
/// `whirl report DIR`: the tables with their declarations (every declared table of the
/// registry's analyses for the run's model kind, and the comparison tables), so the figures
/// read them as they read a run's in-memory results.
#include <string>

#include "whirl/analysis/Results.hpp"
#include "whirl/plugin/Registry.hpp"
#include "whirl/core/Export.hpp"

namespace whirl::report {

/// Parses DIR/results.json (or DIR/compare.json), then adds every DIR/*.csv that it does not
/// hold (e.g. shock time histories). InputError naming the file if it is missing or malformed,
/// or if a table does not fit its declaration (results of another version).
WHIRL_API Results readResults(const std::string& dir, const Registry& registry);

/// A CSV file written by writeCsv: header "name [unit]", numbers and text (no declaration).
WHIRL_API Table readCsvTable(const std::string& path);

}  // namespace whirl::report
