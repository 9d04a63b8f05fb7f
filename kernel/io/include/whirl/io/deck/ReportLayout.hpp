#pragma once
/// @file ReportLayout.hpp
/// Whirl's results printed in the seed report's own layout (AFAPL-TR-78-6 Part I, Sec. 3.3,
/// Tables 13-20): its numbered output items 1.0-22.0 with the report's headings, so that an
/// old printout and a new one can be read side by side. Items the program prints only as
/// diagnostics (10.0 torsional response, 15.0 and 17.0 matrices) are not reproduced.
#include <ostream>
#include <vector>

#include "whirl/analysis/Results.hpp"
#include "whirl/io/deck/Deck.hpp"
#include "whirl/core/Export.hpp"

namespace whirl::deck {

/// `records`: one per part of the deck (in order), as runStudy returned them; `part_groups[k]`:
/// the deck's speed groups (1-based) part k computed. A group's rows come from its own part only
/// (and, for an asynchronous group, from its own analysis instance).
WHIRL_API void printReportLayout(const Deck& d, const std::vector<Results>& records,
                       const std::vector<std::vector<int>>& part_groups, std::ostream& out);

}  // namespace whirl::deck
