#include "whirl/study/compare/ResultValues.hpp"

#include "whirl/core/NumberText.hpp"

#include <cstdio>
#include <map>

namespace whirl::compare {

namespace {

std::string text(const Cell& cell, const std::string& unit) {
  if (const auto* s = std::get_if<std::string>(&cell)) return *s;
  const std::string v = std::holds_alternative<long>(cell) ? std::to_string(std::get<long>(cell)) : significant(std::get<double>(cell), 10);
  return v + (unit.empty() || unit == "-" ? "" : " " + unit);
}

bool number(const Cell& cell, double& v) {
  if (const auto* d = std::get_if<double>(&cell)) return v = *d, true;
  if (const auto* i = std::get_if<long>(&cell)) return v = double(*i), true;
  return false;
}

}  // namespace

std::string ResultValue::id() const {
  std::string out = table;
  if (!group.empty()) out += "; " + group;
  if (!mode.empty()) out += "; " + mode;
  return out + "; " + name + (unit.empty() || unit == "-" ? "" : " [" + unit + "]");
}

std::vector<ResultValue> resultValues(const Results& record) {
  std::vector<ResultValue> out;
  for (const auto& t : record.tables) {
    // what to follow and how rows are told apart is the table's declaration (whirl/analysis/Results.hpp)
    if (!t.spec || t.spec->compare == CompareRows::None) continue;
    int mode = -1, method = -1;
    std::vector<int> keys, values;
    for (std::size_t c = 0; c < t.columns.size(); ++c) {
      const ColumnSpec& cs = t.spec->columns.at(std::size_t(t.columns[c].spec));
      if (cs.role == ColumnRole::Mode && mode < 0) mode = int(c);
      if (cs.role == ColumnRole::Method && method < 0) method = int(c);
      if (cs.role == ColumnRole::Key) keys.push_back(int(c));
      if (cs.tracked) values.push_back(int(c));
    }
    if (values.empty()) continue;
    const bool roots = t.spec->compare == CompareRows::Roots;
    std::map<std::string, int> rows_in_group;
    std::string first_method;
    for (const auto& row : t.rows) {
      std::string group;
      for (int c : keys)
        group += (group.empty() ? "" : "; ") + t.columns[std::size_t(c)].name + " " +
                 text(row[std::size_t(c)], t.columns[std::size_t(c)].unit);
      if (method >= 0) {  // a second method in the same run (e.g. solver = both) is kept apart
        const std::string m = text(row[std::size_t(method)], "");
        if (first_method.empty()) first_method = m;
        if (m != first_method) group += (group.empty() ? "" : "; ") + t.columns[std::size_t(method)].name + " " + m;
      }
      const int index = rows_in_group[group]++;
      for (std::size_t k = 0; k < values.size(); ++k) {
        const auto c = std::size_t(values[k]);
        ResultValue v;
        if (!number(row[c], v.value)) continue;
        v.table = t.name;
        v.group = group;
        v.mode = mode >= 0 ? "mode " + text(row[std::size_t(mode)], "") : "";
        v.name = t.columns[c].name;
        v.unit = t.columns[c].unit;
        v.row = index;
        v.match_key = k == 0 && roots;
        out.push_back(std::move(v));
      }
    }
  }
  return out;
}

}  // namespace whirl::compare
