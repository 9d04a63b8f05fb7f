#pragma once
/// @file ResultTable.hpp
/// The result types of the command line: the library's result schema (whirl/analysis/Results.hpp)
/// and its writers (whirl/io/ResultWriter.hpp).
#include "whirl/analysis/Results.hpp"
#include "whirl/io/ResultWriter.hpp"

namespace whirl::app {
using whirl::Cell;
using whirl::Column;
using ResultTable = whirl::Table;
using RunRecord = whirl::Results;
}  // namespace whirl::app
