#pragma once
/// @file ReportLayoutImpl.hpp
/// The pieces of printReportLayout shared by its items, internal to whirl::io: the report's
/// number format and the rows of a speed group's tables (ReportLayout.cpp, items 1.0-13.0),
/// used by the Level II items 14.0-22.0 (ReportLevelTwo.cpp).
#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "whirl/analysis/Results.hpp"
#include "whirl/io/deck/Deck.hpp"

namespace whirl::deck::detail {

using ResultTable = Table;
using RunRecord = Results;

/// A number as the report's printouts show it (FORTRAN E12.4: "  0.5920E+04").
std::string e12(double v);

/// An output item's heading: its number and title.
void item(std::ostream& os, const std::string& number_text, const std::string& title);

/// What the layout reads: the records of the deck's parts and, per speed group (0-based), the
/// part that computed it.
struct Runs {
  const std::vector<RunRecord>& records;
  std::vector<std::size_t> part_of_group;
};

/// A column of a layout table: the report's heading, its unit text, the declared column.
struct Col {
  std::string name, unit;
  int column;
};

/// The rows of speed group gi of the tables of `spec` (by their speed and frequency columns,
/// `speed` / `frequency` declared columns or -1).
void groupRows(std::ostream& os, const Runs& runs, const TableSpecPtr& spec, int speed, int frequency, int station,
               std::size_t gi, const SpeedGroup& g, const std::vector<Col>& cols, const std::string& empty,
               const std::vector<int>& only_stations = {});

/// The Level II items 14.0-22.0.
void levelTwoItems(const Deck& d, const Runs& runs, std::ostream& os);

}  // namespace whirl::deck::detail
