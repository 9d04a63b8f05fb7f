#include "whirl/core/CsvReader.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "whirl/core/Error.hpp"
#include "whirl/core/Files.hpp"

namespace whirl {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

}  // namespace

// ---------------------------------------------------------------------------------------
// CsvReader

CsvReader CsvReader::open(const std::string& path, const std::string& what, const CsvFormat& format) {
  return CsvReader(readInputFile(path, what), path, format);
}

CsvReader::CsvReader(std::string text, std::string name, const CsvFormat& format)
    : text_(std::move(text)), file_(std::move(name)), format_(format) {}

std::vector<std::string> CsvReader::splitQuoted(const std::string& line) const {
  std::vector<std::string> out;
  std::string cell;
  bool quoted = false, was_quoted = false;
  auto finish = [&] {
    out.push_back(was_quoted ? cell : trim(cell));
    cell.clear();
    was_quoted = false;
  };
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c != '"') cell += c;
      else if (i + 1 < line.size() && line[i + 1] == '"') cell += '"', ++i;
      else quoted = false;
    } else if (c == '"') {
      quoted = was_quoted = true;
      cell.clear();  // blanks before the opening quote are not part of the cell
    } else if (format_.separators.find(c) != std::string::npos) {
      if (!(format_.merge_separators && trim(cell).empty() && !was_quoted)) finish();
      else cell.clear();
    } else if (!was_quoted) {
      cell += c;  // text after a closing quote is ignored
    }
  }
  if (quoted) throw InputError(file_ + ":" + std::to_string(line_) + ": a quoted cell is not closed");
  if (!(format_.merge_separators && trim(cell).empty() && !was_quoted)) finish();
  return out;
}

std::vector<std::string> CsvReader::split(const std::string& line) const {
  if (format_.quotes) return splitQuoted(line);
  std::vector<std::string> out;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = line.find_first_of(format_.separators, begin);
    std::string cell = trim(line.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
    if (!(format_.merge_separators && cell.empty())) out.push_back(std::move(cell));
    if (end == std::string::npos) return out;
    begin = end + 1;
  }
}

bool CsvReader::next(CsvRecord& record) {
  while (pos_ < text_.size()) {
    const std::size_t eol = text_.find('\n', pos_);
    std::string line = text_.substr(pos_, eol == std::string::npos ? std::string::npos : eol - pos_);
    pos_ = eol == std::string::npos ? text_.size() : eol + 1;
    ++line_;
    const std::string s = trim(line);
    if (format_.metadata && s.rfind("#!", 0) == 0) {
      const auto eq = s.find('=');
      if (eq == std::string::npos)
        throw InputError(file_ + ":" + std::to_string(line_) + ": metadata line needs '#! key = value'");
      metadata_[trim(s.substr(2, eq - 2))] = trim(s.substr(eq + 1));
      continue;
    }
    if (s.empty() || s[0] == '#') continue;
    record.line = line_;
    record.cells = split(s);
    record.text = std::move(line);
    return true;
  }
  return false;
}

std::string CsvReader::where(const CsvRecord& record) const { return file_ + ":" + std::to_string(record.line); }

std::optional<double> CsvReader::number(const std::string& cell) {
  if (cell.empty()) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (*end != '\0' || errno == ERANGE) return std::nullopt;
  return v;
}

// ---------------------------------------------------------------------------------------
// CsvTable

CsvTable CsvTable::read(const std::string& path) {
  CsvReader csv = CsvReader::open(path, "table file");
  return CsvTable(csv);
}

CsvTable CsvTable::parse(const std::string& text, const std::string& name) {
  CsvReader csv(text, name);
  return CsvTable(csv);
}

CsvTable::CsvTable(CsvReader& csv) : file_(csv.file()) {
  CsvRecord record;
  bool header = false;
  while (csv.next(record)) {
    if (header) {
      readRow(csv, record);
    } else {
      readHeader(csv, record);
      header = true;
    }
  }
  if (!header) throw InputError(file_ + ": the table has no header line");
  if (lines_.empty()) throw InputError(file_ + ": the table has no data rows");
  metadata_ = csv.metadata();
}

void CsvTable::readHeader(const CsvReader& csv, const CsvRecord& header) {
  const std::string at = csv.where(header);
  for (const auto& c : header.cells) {
    CsvColumn col;
    const auto open = c.find('[');
    if (open != std::string::npos) {
      const auto close = c.find(']', open);
      if (close == std::string::npos || trim(c.substr(close + 1)) != "")
        throw InputError(at + ": header cell '" + c + "' is malformed; write 'name [unit]'");
      col.name = trim(c.substr(0, open));
      col.unit = trim(c.substr(open + 1, close - open - 1));
    } else {
      col.name = c;
    }
    if (col.name.empty()) throw InputError(at + ": empty column name in the header");
    for (const auto& other : columns_)
      if (other.name == col.name) throw InputError(at + ": column '" + col.name + "' appears twice");
    columns_.push_back(col);
  }
  data_.resize(columns_.size());
}

void CsvTable::readRow(const CsvReader& csv, const CsvRecord& row) {
  const std::string at = csv.where(row);
  if (row.cells.size() != columns_.size()) {
    throw InputError(at + ": " + std::to_string(row.cells.size()) + " values, the header has " +
                     std::to_string(columns_.size()) + " columns");
  }
  for (std::size_t c = 0; c < row.cells.size(); ++c) {
    const std::optional<double> v = CsvReader::number(row.cells[c]);
    if (!v || !std::isfinite(*v)) {
      throw InputError(at + ": column '" + columns_[c].name + "' value '" + row.cells[c] +
                       "' is not a finite number");
    }
    data_[c].push_back(*v);
  }
  lines_.push_back(row.line);
}

int CsvTable::find(const std::string& name) const {
  for (std::size_t c = 0; c < columns_.size(); ++c)
    if (columns_[c].name == name) return int(c);
  return -1;
}

std::string CsvTable::where(std::size_t row) const { return file_ + ":" + std::to_string(lines_.at(row)); }

std::string CsvTable::whereColumn(int index) const {
  return file_ + ": column '" + columns_.at(std::size_t(index)).name + "'";
}

std::vector<double> CsvTable::si(int index, Quantity q) const {
  const double f = unitFactor(q, columns_.at(std::size_t(index)).unit, whereColumn(index));
  std::vector<double> out = values(index);
  for (double& v : out) v *= f;
  return out;
}

double CsvTable::unitFactor(Quantity q, const std::string& unit, const std::string& where) {
  if (q == Quantity::Dimensionless) {
    if (unit.empty() || unit == "-") return 1.0;
    throw InputError(where + ": unit '" + unit + "' given for a dimensionless quantity; write [-]");
  }
  if (unit.empty())
    throw InputError(where + ": the unit is missing; write it in brackets, e.g. [" + Units(UnitSystem::SI).label(q) +
                     "]; valid: " + acceptedUnits(q));
  if (q == Quantity::Speed) {
    if (unit == "rpm") return kTwoPi / 60.0;
    if (unit == "rad/s") return 1.0;
  } else if (q == Quantity::Frequency) {
    if (unit == "Hz") return kTwoPi;
    if (unit == "rad/s") return 1.0;
  } else {
    const Units us(UnitSystem::US), si(UnitSystem::SI);
    if (unit == si.label(q)) return si.factor(q);
    if (unit == us.label(q)) return us.factor(q);
  }
  throw InputError(where + ": unit '" + unit + "' is not valid here; valid: " + acceptedUnits(q));
}

std::string CsvTable::acceptedUnits(Quantity q) {
  if (q == Quantity::Dimensionless) return "-";
  if (q == Quantity::Speed) return "rpm, rad/s";
  if (q == Quantity::Frequency) return "Hz, rad/s";
  const std::string si = Units(UnitSystem::SI).label(q), us = Units(UnitSystem::US).label(q);
  return si == us ? si : si + ", " + us;
}

}  // namespace whirl
