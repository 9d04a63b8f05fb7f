#pragma once
/// @file Results.hpp
/// The result schema. Every analysis declares its tables (TableSpec: name, title, columns with
/// their quantity or unit, their role, and what `whirl compare` follows) when it is registered,
/// and fills instances of them (Table) when it runs. Everything that reads results — the CSV
/// and JSON writers, the text report, `whirl compare`, the figures, the seed report's layout —
/// reads the declaration: columns are found by their declared position, never by their title.
///
/// Values in a Table are in the run's output units (the unit label of each column says which);
/// text cells carry words (whirl sense, stability, bearing names).
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "whirl/core/Export.hpp"
#include "whirl/core/Units.hpp"

namespace whirl {

/// The unit of a column: a physical quantity, labelled in the run's output units (optionally
/// with a suffix, "lbf*in" + "/G"), or a fixed label ("Hz", "rpm", "deg", "-" dimensionless,
/// "" for text and counts).
struct WHIRL_API ColumnUnit {
  std::optional<Quantity> quantity;
  std::string text;    ///< the fixed label, or the suffix after the quantity's label
  std::string prefix;  ///< before the quantity's label ("rad/(" for a twist per torque)

  static ColumnUnit of(Quantity q, std::string suffix = "", std::string prefix = "") {
    return {q, std::move(suffix), std::move(prefix)};
  }
  static ColumnUnit fixed(std::string label) { return {std::nullopt, std::move(label), ""}; }
  std::string label(const Units& units) const;
};

/// What a column is to the readers of a table.
enum class ColumnRole {
  Key,     ///< with the table's other keys, identifies the group a row belongs to (speed, whirl, station, axis)
  Mode,    ///< the mode number: identifies a row within its group where the analysis numbers its modes
  Method,  ///< which method produced the row (damped strategy, shock solver): not part of its identity
  Value,   ///< a computed result
  Info,    ///< describes the row (error estimate, notes) but is not a result anyone compares
};

struct WHIRL_API ColumnSpec {
  std::string name;  ///< e.g. "frequency" (a header is "name [unit]"); may hold "{field}" parts
  ColumnUnit unit;
  int precision = 6;  ///< significant digits in the text report (CSV and JSON carry 17)
  ColumnRole role = ColumnRole::Value;
  bool tracked = false;   ///< `whirl compare` follows this value (the first tracked one matches rows)
  bool repeated = false;  ///< stands for one or more columns named at run time (Campbell curves)
  bool optional = false;  ///< present only when the run needs it (an isolator's rotational stiffness)
};

/// Where a table goes.
enum class TableOutput {
  Report,  ///< printed in the text report, written as CSV and into results.json
  Files,   ///< CSV and results.json only (mode shapes, response curves)
  CsvOnly, ///< CSV only (long time histories)
};

/// How `whirl compare` matches the rows of two runs of a table.
enum class CompareRows {
  None,   ///< not compared
  Roots,  ///< several rows per group (modes, peaks): by mode number, else by the first tracked value
  Rows,   ///< one row per group (extremes)
};

struct WHIRL_API TableSpec {
  /// File stem ("natural_frequencies"); "{field}" parts are filled when the table is made
  /// ("transmissibility_{axis}"). An analysis instance appends "@label".
  std::string name;
  std::string title;  ///< heading; may hold "{field}" parts too
  std::vector<ColumnSpec> columns;
  TableOutput output = TableOutput::Report;
  CompareRows compare = CompareRows::None;

  /// True if `table_name` (without an instance label) is an instance of this spec's name.
  bool names(const std::string& table_name) const;
};

using TableSpecPtr = std::shared_ptr<const TableSpec>;

/// Declaration helpers: `declareTable("critical_speeds", "Undamped critical speeds", {
///     keyColumn("order", ColumnUnit::fixed("-")), modeColumn("mode"),
///     valueColumn("speed", ColumnUnit::fixed("rpm"), 10, true), ...}, TableOutput::Report, CompareRows::Roots)`.
WHIRL_API TableSpecPtr declareTable(std::string name, std::string title, std::vector<ColumnSpec> columns,
                                    TableOutput output = TableOutput::Report, CompareRows compare = CompareRows::None);
WHIRL_API ColumnSpec keyColumn(std::string name, ColumnUnit unit = ColumnUnit::fixed(""), int precision = 6);
WHIRL_API ColumnSpec modeColumn(std::string name = "mode");
WHIRL_API ColumnSpec methodColumn(std::string name);
WHIRL_API ColumnSpec valueColumn(std::string name, ColumnUnit unit, int precision = 6, bool tracked = false);
WHIRL_API ColumnSpec infoColumn(std::string name, ColumnUnit unit = ColumnUnit::fixed(""), int precision = 6);

/// One column of a table as made: its header and text precision, and the declared column it
/// is an instance of.
struct WHIRL_API Column {
  std::string name;
  std::string unit;   ///< "" for text columns, "-" for dimensionless numbers
  int precision = 6;
  int spec = -1;      ///< index into TableSpec::columns (-1: a table read without its declaration)
};

using Cell = std::variant<double, long, std::string>;

struct WHIRL_API Table {
  std::string name;   ///< file stem, e.g. "natural_frequencies" or "resonances@near_sync"
  std::string title;  ///< heading in the report
  std::vector<Column> columns;
  std::vector<std::vector<Cell>> rows;
  TableSpecPtr spec;  ///< the declaration (null for a table read back from a file nobody declared)

  /// Index of the first column made from declared column `spec_column`; -1 if absent.
  int column(int spec_column) const;
  /// Every column made from a (repeated) declared column.
  std::vector<int> columns_of(int spec_column) const;
  /// Where it goes (Report if undeclared).
  TableOutput output() const { return spec ? spec->output : TableOutput::Report; }
};

/// A table of `spec` in `units`: name, title and column names with their "{field}" parts
/// filled from `fields`, every column that is neither repeated nor optional; optional columns whose
/// declared index is in `include` are added too. Repeated columns are added with addColumn.
WHIRL_API Table makeTable(const TableSpecPtr& spec, const Units& units,
                          const std::map<std::string, std::string>& fields = {},
                          const std::vector<int>& include = {});
/// The same with the instances of repeated columns at their declared place: `repeated` maps a
/// repeated column's declared index to the names of its instances.
WHIRL_API Table makeTable(const TableSpecPtr& spec, const Units& units, const std::map<std::string, std::string>& fields,
                          const std::map<int, std::vector<std::string>>& repeated, const std::vector<int>& include = {});
/// Appends an instance of declared column `spec_column` named `name` (a repeated column).
WHIRL_API void addColumn(Table& t, const Units& units, int spec_column, const std::string& name);

/// One entry of the text report, in order: a table, or a line of text (notes, warnings,
/// blank lines).
struct ReportEntry {
  int table = -1;    ///< index into Results::tables, or -1 for a line
  std::string text;  ///< the line (without the newline)
};

/// What an analysis (or a whole run) produced. Prints nothing itself: writers read it.
struct WHIRL_API Results {
  std::map<std::string, std::string> info;      ///< run facts (model, units, Level I statistics ...)
  std::map<std::string, std::string> settings;  ///< study settings as read (a whole run)
  std::map<std::string, std::string> plugins;   ///< role -> "key parameters (file)" (a whole run)
  std::vector<Table> tables;
  std::vector<ReportEntry> report;
  std::vector<std::string> warnings;
  /// Cost per table: characteristic-function (or right-hand-side) evaluations.
  std::map<std::string, long> evaluations;
  double analysis_seconds = 0.0;  ///< wall time of the analyses (set-up and output excluded)

  /// Appends a table; it is printed in the text report (at this point) if its output is Report.
  void add(Table t);
  /// Appends a table without printing it; returns its index (for print).
  int store(Table t);
  /// Prints table `index` in the text report at this point.
  void print(int index);
  /// Appends a line to the text report.
  void line(std::string text);
  /// A warning: kept, and printed as "  warning: ..." at this point of the report.
  void warn(const std::string& text);
  /// Appends everything of `other` (its report after this one's).
  void append(Results other);

  /// The table called `name`, or nullptr.
  const Table* find(const std::string& name) const;
  /// Every table declared by `spec` (instances included), in order.
  std::vector<const Table*> tablesOf(const TableSpecPtr& spec) const;
};

/// A cell as a number (NaN for text that is not a number) and as its text.
WHIRL_API double number(const Cell& c);
WHIRL_API std::string text(const Cell& c);

}  // namespace whirl
