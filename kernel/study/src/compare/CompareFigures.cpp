// `whirl compare`: error versus refinement (log-log), one line per compared quantity (per
// mode), for every numeric study key that was varied (compare.csv / compare.json, table
// "comparison": quantity, the varied keys, value, reference, ..., relative difference).
#include <algorithm>
#include <cmath>

#include "whirl/analysis/FigureTools.hpp"
#include "whirl/study/compare/Compare.hpp"
#include "whirl/study/compare/CompareTables.hpp"

namespace whirl::compare {

namespace {

double parsed(const std::string& s) {
  try {
    std::size_t used = 0;
    const double v = std::stod(s, &used);
    return used == s.size() ? v : NAN;
  } catch (const std::exception&) {
    return NAN;
  }
}

/// "a; b; c, d" -> its parts (quantity id fields, then the other varied keys' values).
std::vector<std::string> parts(const std::string& name) {
  std::vector<std::string> out(1);
  for (std::size_t i = 0; i < name.size(); ++i) {
    if ((name[i] == ';' || name[i] == ',') && i + 1 < name.size() && name[i + 1] == ' ') {
      out.emplace_back();
      ++i;
    } else {
      out.back() += name[i];
    }
  }
  return out;
}

/// Legend entries keep only the parts that differ between series; the common parts go to the title.
void shortenLegend(Figure& f) {
  std::vector<std::vector<std::string>> p;
  for (const auto& s : f.series) p.push_back(parts(s.title));
  std::vector<std::string> common;
  std::vector<bool> varies(p.front().size(), false);
  for (std::size_t k = 0; k < varies.size(); ++k) {
    for (const auto& q : p) varies[k] = varies[k] || q.size() != p.front().size() || q[k] != p.front()[k];
    if (!varies[k]) common.push_back(p.front()[k]);
  }
  for (std::size_t i = 0; i < f.series.size(); ++i) {
    std::string t;
    for (std::size_t k = 0; k < p[i].size(); ++k)
      if (k >= varies.size() || varies[k]) t += (t.empty() ? "" : ", ") + p[i][k];
    f.series[i].title = t.empty() ? f.series[i].title : t;
  }
  std::string c;
  for (const auto& x : common) c += (c.empty() ? "" : ", ") + x;
  if (!c.empty())
    f.commands.push_back("set label " + gnuplotText(c) + " at graph 0.98, graph 0.04 right font ',10' tc rgb '#404040'");
}

}  // namespace

std::vector<Figure> compareFigures(const FigureInput& in) {
  using namespace tables::comparison;
  const auto all = in.results.tablesOf(spec());
  if (all.empty() || all.front()->rows.empty()) return {};
  const Table* t = all.front();
  const int rel = requireColumn(*t, RelativeDifference), status = requireColumn(*t, Status);
  const std::vector<int> axes = t->columns_of(tables::comparison::Axis), orders = t->columns_of(Order);
  std::vector<Figure> out;
  for (int axis : axes) {
    const std::string key = t->columns[std::size_t(axis)].name;
    if (std::none_of(orders.begin(), orders.end(), [&](int c) { return t->columns[std::size_t(c)].name == "order in " + key; }))
      continue;  // not a numeric key
    Figure f{"compare_" + key, "Error versus " + key, key, "|relative difference to the reference| [-]", true, true,
             false, {}, {},
             "Relative difference of each compared quantity to the reference versus " + key +
                 " (log-log: the slope is the observed order of convergence; the reference itself is left out)."};
    for (char& ch : f.name)
      if (ch == '.') ch = '_';
    std::vector<int> group = {requireColumn(*t, tables::comparison::Quantity)};
    for (int other : axes)
      if (other != axis) group.push_back(other);
    for (const auto& [name, rows] : groupRows(*t, group)) {
      Series s{name, {}, {}, "linespoints lw 2 pt 7 ps 1", {}};
      for (std::size_t r : rows) {
        const double x = parsed(text(t->rows[r][std::size_t(axis)]));
        const double e = std::fabs(number(t->rows[r][std::size_t(rel)]));
        if (text(t->rows[r][std::size_t(status)]) != "ok" || !std::isfinite(x) || !(e > 0.0)) continue;
        s.x.push_back(x);
        s.y.push_back(e);
      }
      if (s.x.size() >= 1) f.series.push_back(std::move(s));
    }
    if (f.series.empty()) continue;
    shortenLegend(f);
    std::vector<double> ticks;
    for (const auto& se : f.series)
      for (double x : se.x)
        if (std::find(ticks.begin(), ticks.end(), x) == ticks.end()) ticks.push_back(x);
    std::string tics;
    for (double x : ticks) tics += (tics.empty() ? "" : ", ") + shortNumber(x, 10);
    f.commands.push_back("set xtics (" + tics + ")");
    f.commands.push_back("set format x '%g'");
    const auto [lo, hi] = std::minmax_element(ticks.begin(), ticks.end());
    f.commands.push_back("set xrange [" + shortNumber(*lo / 1.1, 10) + ":" + shortNumber(*hi * 1.1, 10) + "]");
    f.commands.push_back("set key inside left bottom box opaque");
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace whirl::compare
