#include "whirl/analysis/FigureTools.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "whirl/core/Error.hpp"
#include "whirl/core/NumberText.hpp"

namespace whirl {

RowGroups groupRows(const Table& t, const std::vector<int>& columns) {
  RowGroups g;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    std::string key;
    for (int c : columns) key += (key.empty() ? "" : ", ") + text(t.rows[r][std::size_t(c)]);
    auto it = std::find_if(g.begin(), g.end(), [&](const auto& e) { return e.first == key; });
    if (it == g.end()) g.push_back({key, {r}});
    else it->second.push_back(r);
  }
  return g;
}

std::vector<std::size_t> allRows(const Table& t) {
  std::vector<std::size_t> r(t.rows.size());
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = i;
  return r;
}

std::vector<double> columnValues(const Table& t, int column, const std::vector<std::size_t>& rows) {
  std::vector<double> v;
  v.reserve(rows.size());
  for (std::size_t r : rows) v.push_back(number(t.rows[r][std::size_t(column)]));
  return v;
}

Series tableSeries(const std::string& title, const Table& t, int x, int y, const std::vector<std::size_t>& rows,
                   const std::string& style) {
  return Series{title, columnValues(t, x, rows), columnValues(t, y, rows), style, {}};
}

Series orbitEllipse(const std::string& title, double a, double b, double inclination_deg, const std::string& style) {
  Series s{title, {}, {}, style, {}};
  const double al = inclination_deg * M_PI / 180.0;
  for (int k = 0; k <= 96; ++k) {
    const double t = 2.0 * M_PI * k / 96.0;
    s.x.push_back(a * std::cos(t) * std::cos(al) - b * std::sin(t) * std::sin(al));
    s.y.push_back(a * std::cos(t) * std::sin(al) + b * std::sin(t) * std::cos(al));
  }
  return s;
}

std::string shortNumber(double v, int digits) { return significant(v, digits); }

bool anyPositive(const std::vector<double>& v) {
  return std::any_of(v.begin(), v.end(), [](double x) { return std::isfinite(x) && x != 0.0; });
}

std::vector<double> settingList(const Results& r, const std::string& key, const std::vector<double>& fallback) {
  const auto it = r.settings.find(key);
  if (it == r.settings.end()) return fallback;
  std::vector<double> out;
  std::string item;
  for (char c : it->second + ",") {
    if (c != ',') {
      item += c;
      continue;
    }
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    while (end && (*end == ' ' || *end == '\t')) ++end;
    if (item.find_first_not_of(" \t") == std::string::npos) {
      item.clear();
      continue;
    }
    if (!end || *end != '\0')
      throw InputError("figures: setting " + key + " = '" + it->second + "' is not a list of numbers");
    out.push_back(v);
    item.clear();
  }
  return out.empty() ? fallback : out;
}

std::string axisLabel(const Column& c) { return c.unit.empty() ? c.name : c.name + " [" + c.unit + "]"; }

const Table* sameInstance(const Results& r, const TableSpecPtr& spec, const Table& t) {
  const auto label = [](const std::string& name) {
    const auto at = name.find('@');
    return at == std::string::npos ? std::string() : name.substr(at);
  };
  for (const Table* x : r.tablesOf(spec))
    if (label(x->name) == label(t.name)) return x;
  return nullptr;
}

int requireColumn(const Table& t, int spec_column) {
  const int c = t.column(spec_column);
  if (c < 0) {
    const std::string what = t.spec && spec_column >= 0 && std::size_t(spec_column) < t.spec->columns.size()
                                 ? t.spec->columns[std::size_t(spec_column)].name
                                 : std::to_string(spec_column);
    throw InputError("figures: table '" + t.name + "' has no column '" + what + "' (results of another version?)");
  }
  return c;
}

}  // namespace whirl
