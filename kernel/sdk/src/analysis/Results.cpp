#include "whirl/analysis/Results.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>

#include "whirl/core/Error.hpp"
#include "whirl/core/NumberText.hpp"

namespace whirl {

std::string ColumnUnit::label(const Units& units) const {
  return quantity ? prefix + units.label(*quantity) + text : text;
}

namespace {

/// "transmissibility_{axis}" with fields {axis: x} -> "transmissibility_x".
std::string fill(std::string s, const std::map<std::string, std::string>& fields) {
  for (const auto& [key, value] : fields) {
    const std::string token = "{" + key + "}";
    for (std::size_t at = s.find(token); at != std::string::npos; at = s.find(token, at + value.size()))
      s.replace(at, token.size(), value);
  }
  return s;
}

}  // namespace

bool TableSpec::names(const std::string& table_name) const {
  const std::size_t open = name.find('{');
  if (open == std::string::npos) return table_name == name;
  const std::size_t close = name.find('}', open);
  const std::string prefix = name.substr(0, open), suffix = name.substr(close + 1);
  return table_name.size() > prefix.size() + suffix.size() && table_name.compare(0, prefix.size(), prefix) == 0 &&
         table_name.compare(table_name.size() - suffix.size(), suffix.size(), suffix) == 0;
}

TableSpecPtr declareTable(std::string name, std::string title, std::vector<ColumnSpec> columns, TableOutput output,
                          CompareRows compare) {
  auto t = std::make_shared<TableSpec>();
  t->name = std::move(name);
  t->title = std::move(title);
  t->columns = std::move(columns);
  t->output = output;
  t->compare = compare;
  return t;
}

ColumnSpec keyColumn(std::string name, ColumnUnit unit, int precision) {
  return ColumnSpec{std::move(name), std::move(unit), precision, ColumnRole::Key, false, false, false};
}
ColumnSpec modeColumn(std::string name) {
  return ColumnSpec{std::move(name), ColumnUnit::fixed(""), 6, ColumnRole::Mode, false, false, false};
}
ColumnSpec methodColumn(std::string name) {
  return ColumnSpec{std::move(name), ColumnUnit::fixed(""), 6, ColumnRole::Method, false, false, false};
}
ColumnSpec valueColumn(std::string name, ColumnUnit unit, int precision, bool tracked) {
  return ColumnSpec{std::move(name), std::move(unit), precision, ColumnRole::Value, tracked, false, false};
}
ColumnSpec infoColumn(std::string name, ColumnUnit unit, int precision) {
  return ColumnSpec{std::move(name), std::move(unit), precision, ColumnRole::Info, false, false, false};
}

int Table::column(int spec_column) const {
  for (std::size_t c = 0; c < columns.size(); ++c)
    if (columns[c].spec == spec_column) return int(c);
  return -1;
}

std::vector<int> Table::columns_of(int spec_column) const {
  std::vector<int> out;
  for (std::size_t c = 0; c < columns.size(); ++c)
    if (columns[c].spec == spec_column) out.push_back(int(c));
  return out;
}

Table makeTable(const TableSpecPtr& spec, const Units& units, const std::map<std::string, std::string>& fields,
                const std::vector<int>& include) {
  return makeTable(spec, units, fields, {}, include);
}

Table makeTable(const TableSpecPtr& spec, const Units& units, const std::map<std::string, std::string>& fields,
                const std::map<int, std::vector<std::string>>& repeated, const std::vector<int>& include) {
  Table t;
  t.spec = spec;
  t.name = fill(spec->name, fields);
  t.title = fill(spec->title, fields);
  for (std::size_t c = 0; c < spec->columns.size(); ++c) {
    const ColumnSpec& cs = spec->columns[c];
    if (cs.repeated) {
      if (const auto it = repeated.find(int(c)); it != repeated.end())
        for (const auto& n : it->second) t.columns.push_back(Column{n, cs.unit.label(units), cs.precision, int(c)});
      continue;
    }
    if (cs.optional && std::find(include.begin(), include.end(), int(c)) == include.end()) continue;
    t.columns.push_back(Column{fill(cs.name, fields), cs.unit.label(units), cs.precision, int(c)});
  }
  return t;
}

void addColumn(Table& t, const Units& units, int spec_column, const std::string& name) {
  const ColumnSpec& cs = t.spec->columns.at(std::size_t(spec_column));
  t.columns.push_back(Column{name, cs.unit.label(units), cs.precision, spec_column});
}

int Results::store(Table t) {
  tables.push_back(std::move(t));
  return int(tables.size()) - 1;
}

void Results::print(int index) { report.push_back(ReportEntry{index, ""}); }

void Results::add(Table t) {
  const bool printed = t.output() == TableOutput::Report;
  const int index = store(std::move(t));
  if (printed) print(index);
}

void Results::line(std::string text) { report.push_back(ReportEntry{-1, std::move(text)}); }

void Results::warn(const std::string& text) {
  warnings.push_back(text);
  line("  warning: " + text);
}

void Results::append(Results other) {
  const int offset = int(tables.size());
  for (auto& t : other.tables) tables.push_back(std::move(t));
  for (auto& e : other.report) report.push_back(ReportEntry{e.table < 0 ? -1 : e.table + offset, std::move(e.text)});
  for (auto& w : other.warnings) warnings.push_back(std::move(w));
  for (const auto& [k, v] : other.evaluations) evaluations[k] += v;
  for (auto& [k, v] : other.info) info[k] = std::move(v);
  for (auto& [k, v] : other.plugins) plugins[k] = std::move(v);
  for (auto& [k, v] : other.settings) settings[k] = std::move(v);
  analysis_seconds += other.analysis_seconds;
}

const Table* Results::find(const std::string& name) const {
  for (const auto& t : tables)
    if (t.name == name) return &t;
  return nullptr;
}

std::vector<const Table*> Results::tablesOf(const TableSpecPtr& spec) const {
  std::vector<const Table*> out;
  for (const auto& t : tables) {
    if (t.spec == spec) out.push_back(&t);
  }
  return out;
}

double number(const Cell& c) {
  if (const auto* d = std::get_if<double>(&c)) return *d;
  if (const auto* i = std::get_if<long>(&c)) return double(*i);
  const std::string& s = std::get<std::string>(c);
  if (s.empty()) return std::numeric_limits<double>::quiet_NaN();
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  return *end == '\0' ? v : std::numeric_limits<double>::quiet_NaN();
}

std::string text(const Cell& c) {
  if (const auto* s = std::get_if<std::string>(&c)) return *s;
  if (const auto* i = std::get_if<long>(&c)) return std::to_string(*i);
  return significant(std::get<double>(c), 6);
}

}  // namespace whirl
