#pragma once
/// @file CsvReader.hpp
/// The one reader of numeric CSV text in Whirl. Two layers:
///
/// CsvReader splits text into records, one per data line, and is all a format needs:
/// - lines are numbered from 1 as in the file; blank lines and lines whose first non-blank
///   character is '#' are skipped;
/// - with CsvFormat::metadata, a line `#! key = value` is kept as metadata instead
///   (InputError "file:line: metadata line needs '#! key = value'" without '=');
/// - every other line is a record: its cells split at the format's separators and trimmed
///   of blanks, and its text as written (for messages).
/// Cells become numbers only through CsvReader::number(), the one rule for what a number is.
/// Used by the isolator's time histories and PSD tables (whirl/isolator/TimeHistoryReader.hpp)
/// and by the report's reader of result folders (quoted text cells).
///
/// CsvTable is the numeric table with units in its header that the bearing plugins read
/// (coefficient tables, dimensionless fluid-film tables, stiffness-versus-speed tables):
/// - separators: ',' only, empty cells kept; `#! key = value` metadata
///   (e.g. `#! length_over_diameter = 0.5`);
/// - the first record is the header: column names, each optionally followed by its unit in
///   brackets: `speed [rpm], kxx [lbf/in], bxx [lbf*s/in]`; dimensionless columns carry
///   `[-]` or no unit;
/// - every following record holds one finite number per column.
/// Every error is an InputError naming the file, the line, the column and the value.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "whirl/core/Export.hpp"
#include "whirl/core/Units.hpp"

namespace whirl {

/// How a CsvReader splits a line into cells.
struct CsvFormat {
  /// Each of these characters ends a cell.
  std::string separators = ",";
  /// True: a run of separators counts as one and no cell is empty (columns separated by
  /// blanks). False: every separator ends a cell and empty cells are kept ("1,,2" has three).
  bool merge_separators = false;
  /// True: `#! key = value` lines are metadata. False: they are comments like any '#' line.
  bool metadata = true;
  /// True: a cell may be quoted ("a, b"): separators inside are text, "" is one quote, and the
  /// text between the quotes is kept as written (not trimmed). Whirl's own result tables quote
  /// their text cells this way.
  bool quotes = false;
};

/// One data line of a CSV text.
struct CsvRecord {
  int line = 0;                    ///< 1-based line number in the file
  std::vector<std::string> cells;  ///< trimmed of blanks
  std::string text;                ///< the line as written
};

class WHIRL_API CsvReader {
 public:
  /// Reads the file `path`; InputError "<path>: cannot open <what>" if it cannot be opened.
  static CsvReader open(const std::string& path, const std::string& what, const CsvFormat& format = {});
  /// `text` as the contents of a file called `name` (the name used in messages).
  CsvReader(std::string text, std::string name, const CsvFormat& format = {});

  /// The next record; false after the last one. Metadata lines on the way are kept (and a
  /// malformed one is reported) in the order of the file.
  bool next(CsvRecord& record);

  const std::string& file() const { return file_; }
  /// "file:line" of a record.
  std::string where(const CsvRecord& record) const;
  /// The `#! key = value` lines read so far (all of them once next() has returned false).
  const std::map<std::string, std::string>& metadata() const { return metadata_; }

  /// A cell as a number: the whole cell is one strtod number that neither overflows nor
  /// underflows. "inf" and "nan" are numbers here: callers that need finite values say so.
  static std::optional<double> number(const std::string& cell);

 private:
  std::vector<std::string> split(const std::string& line) const;
  std::vector<std::string> splitQuoted(const std::string& line) const;

  std::string text_, file_;
  CsvFormat format_;
  std::size_t pos_ = 0;
  int line_ = 0;
  std::map<std::string, std::string> metadata_;
};

struct CsvColumn {
  std::string name;
  std::string unit;  ///< text inside the brackets, "" if none
};

class WHIRL_API CsvTable {
 public:
  /// Read and parse a file; InputError if it cannot be opened or is malformed.
  static CsvTable read(const std::string& path);
  /// Parse text; `name` stands for the file name in messages.
  static CsvTable parse(const std::string& text, const std::string& name);

  const std::string& file() const { return file_; }
  const std::vector<CsvColumn>& columns() const { return columns_; }
  std::size_t rowCount() const { return lines_.size(); }
  /// Index of a column by name, -1 if absent.
  int find(const std::string& name) const;
  /// Raw values of column `index` (as written).
  const std::vector<double>& values(int index) const { return data_[std::size_t(index)]; }
  /// "file:line" of a data row.
  std::string where(std::size_t row) const;
  /// Metadata `#! key = value` lines.
  const std::map<std::string, std::string>& metadata() const { return metadata_; }
  /// "file: column 'name'".
  std::string whereColumn(int index) const;

  /// Values of column `index` converted to SI for quantity q. Speeds and frequencies are
  /// converted to rad/s. InputError if the unit is missing or is not a unit of q.
  std::vector<double> si(int index, Quantity q) const;

  /// Multiplier from `unit` to SI for quantity q (us or si label of q; "-" or "" for
  /// Dimensionless). Speed: rpm, rad/s; Frequency: Hz, rad/s (result in rad/s).
  /// `where` names the place in messages.
  static double unitFactor(Quantity q, const std::string& unit, const std::string& where);
  /// "N/m, lbf/in": the labels accepted for q, for messages.
  static std::string acceptedUnits(Quantity q);

 private:
  explicit CsvTable(CsvReader& csv);
  void readHeader(const CsvReader& csv, const CsvRecord& header);
  void readRow(const CsvReader& csv, const CsvRecord& row);

  std::string file_;
  std::vector<CsvColumn> columns_;
  std::vector<std::vector<double>> data_;  // by column
  std::vector<int> lines_;                 // file line of every row
  std::map<std::string, std::string> metadata_;
};

}  // namespace whirl
