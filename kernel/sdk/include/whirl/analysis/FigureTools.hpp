#pragma once
/// @file FigureTools.hpp
/// Helpers of the figure makers (AnalysisInfo::figures): row groups, series from declared
/// columns, orbit ellipses, numbers in labels, study settings of the run.
#include <string>
#include <utility>
#include <vector>

#include "whirl/analysis/Figure.hpp"
#include "whirl/analysis/Results.hpp"

namespace whirl {

using RowGroups = std::vector<std::pair<std::string, std::vector<std::size_t>>>;
/// Rows grouped by the text of the given columns ("a, b"), in order of first appearance.
WHIRL_API RowGroups groupRows(const Table& t, const std::vector<int>& columns);
/// Every row index.
WHIRL_API std::vector<std::size_t> allRows(const Table& t);

WHIRL_API std::vector<double> columnValues(const Table& t, int column, const std::vector<std::size_t>& rows);

WHIRL_API Series tableSeries(const std::string& title, const Table& t, int x, int y, const std::vector<std::size_t>& rows,
                             const std::string& style = "lines lw 2");

/// The ellipse of an orbit (major, minor semi-axes, inclination of the major axis [deg]), 97 points.
WHIRL_API Series orbitEllipse(const std::string& title, double major, double minor, double inclination_deg,
                              const std::string& style = "lines lw 2");

/// A number with `digits` significant digits.
WHIRL_API std::string shortNumber(double v, int digits = 4);

/// True if any value is nonzero and finite (log axes cannot show all-zero series).
WHIRL_API bool anyPositive(const std::vector<double>& v);

/// The values of a list setting of the run ("1, 2.5") or `fallback` when it is not set.
WHIRL_API std::vector<double> settingList(const Results& r, const std::string& key, const std::vector<double>& fallback);

/// "name [unit]" of a column, as in the CSV header ("name" if it has no unit).
WHIRL_API std::string axisLabel(const Column& c);

/// The table of `spec` with the same instance label as `t` ("campbell_crossings@low" for
/// "campbell@low"; unlabelled for unlabelled), nullptr if the run has none.
WHIRL_API const Table* sameInstance(const Results& r, const TableSpecPtr& spec, const Table& t);

/// The table's column made from declared column `spec_column`; InputError naming the table if
/// it has none (results read back from a file another version wrote).
WHIRL_API int requireColumn(const Table& t, int spec_column);

}  // namespace whirl
