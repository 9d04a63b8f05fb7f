#pragma once
/// @file MarkdownTable.hpp
/// A Table as a Markdown (GitHub) table: header "name [unit]", numbers with the
/// column's significant digits, blanks for missing numbers, '|' escaped.
#include <ostream>
#include <string>

#include "whirl/analysis/Results.hpp"
#include "whirl/core/Export.hpp"

namespace whirl::compare {

WHIRL_API void writeMarkdown(const Table& t, std::ostream& out);

}  // namespace whirl::compare
