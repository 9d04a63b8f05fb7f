#include "whirl/isolator/TimeHistoryReader.hpp"

#include <cmath>

#include "whirl/core/CsvReader.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/core/NumberText.hpp"

namespace whirl::isolator {

namespace {

/// Comma, semicolon, tab or space separated; no metadata lines ('#!' is a comment).
const CsvFormat kFormat{", ;\t\r", true, false};

TimeHistory parseTable(CsvReader& in, double factor, const std::string& first, const std::string& second) {
  const std::string cols = "(" + first + ", " + second + ")";
  const std::string var = first.substr(0, first.find(' '));
  TimeHistory h;
  h.source = in.file();
  CsvRecord r;
  bool header_seen = false;
  while (in.next(r)) {
    const auto& f = r.cells;
    const std::optional<double> t = f.size() >= 2 ? CsvReader::number(f[0]) : std::nullopt;
    const std::optional<double> a = t ? CsvReader::number(f[1]) : std::nullopt;
    if (!a) {
      if (h.time.empty() && !header_seen) {
        header_seen = true;  // one header line before the data
        continue;
      }
      throw InputError(in.where(r) + ": expected two numbers " + cols + ", got '" + r.text + "'");
    }
    if (f.size() > 2)
      throw InputError(in.where(r) + ": expected two columns " + cols + ", got " + std::to_string(f.size()));
    for (std::size_t c = 0; c < 2; ++c)
      if (!std::isfinite(c == 0 ? *t : *a))
        throw InputError(in.where(r) + ": column '" + (c == 0 ? first : second) + "' value '" + f[c] +
                         "' is not a finite number");
    if (!h.time.empty() && !(*t > h.time.back()))
      throw InputError(in.where(r) + ": " + var + " must increase strictly: " + significant(*t, 12) + " follows " +
                       significant(h.time.back(), 12) + " (column " + first + ")");
    h.time.push_back(*t);
    h.accel.push_back(*a * factor);
  }
  if (h.time.size() < 2)
    throw InputError(in.file() + ": a table " + cols + " needs at least two rows; " + std::to_string(h.time.size()) +
                     " found");
  return h;
}

}  // namespace

TimeHistory parseTimeHistory(const std::string& text, const std::string& name, double factor) {
  CsvReader in(text, name, kFormat);
  return parseTable(in, factor, "time [s]", "acceleration");
}

TimeHistory readTimeHistory(const std::string& path, double factor) {
  CsvReader in = CsvReader::open(path, "time-history file", kFormat);
  return parseTable(in, factor, "time [s]", "acceleration");
}

TimeHistory readTwoColumnTable(const std::string& path, const std::string& first, const std::string& second) {
  CsvReader in = CsvReader::open(path, "table file", kFormat);
  return parseTable(in, 1.0, first, second);
}

}  // namespace whirl::isolator
