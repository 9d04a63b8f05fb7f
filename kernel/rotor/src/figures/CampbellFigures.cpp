// Campbell diagram: forward (solid) and backward (dashed) whirl curves, the requested order
// lines and their exact crossings (critical speeds), from the campbell and campbell_crossings
// tables; the damped modes of the same run as dots coloured by damping ratio.
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "Figures.hpp"
#include "whirl/rotor/analyses/CampbellTables.hpp"
#include "whirl/rotor/analyses/DampedTables.hpp"

namespace whirl::rotor_figures {

namespace {

/// The table of `spec` with the same instance label as `t` (nullptr if none).
const Table* sameInstance(const Results& r, const TableSpecPtr& spec, const Table& t) {
  const auto at = t.name.find('@');
  const std::string label = at == std::string::npos ? "" : t.name.substr(at);
  for (const Table* x : r.tablesOf(spec)) {
    const auto xa = x->name.find('@');
    if ((xa == std::string::npos ? "" : x->name.substr(xa)) == label) return x;
  }
  return nullptr;
}

/// A list setting of the analysis instance that made `t` ([NAME@LABEL] over [NAME]).
std::vector<double> instanceSetting(const Results& r, const std::string& base, const Table& t, const std::string& key,
                                    const std::vector<double>& fallback) {
  const auto at = t.name.find('@');
  if (at != std::string::npos && r.settings.count(base + t.name.substr(at) + "." + key))
    return settingList(r, base + t.name.substr(at) + "." + key, fallback);
  return settingList(r, base + "." + key, fallback);
}

Figure campbell(const FigureInput& in, const Table& t) {
  Figure f;
  f.name = figureName("campbell", t);
  f.title = "Campbell diagram";
  f.xlabel = "speed [rpm]";
  f.ylabel = "whirl frequency [Hz]";
  f.caption = "Whirl frequencies versus speed, forward whirl solid and backward whirl dashed (same colour: same "
              "mode number); order lines dotted/dashed in grey; circles: exact order-line crossings (labelled: the 1x critical speeds).";
  const int sp = requireColumn(t, tables::campbell::Speed);
  const auto rows = allRows(t);
  const auto speed = columnValues(t, sp, rows);
  double top = 0.0;
  for (int col : t.columns_of(tables::campbell::Curve)) {
    const std::string& n = t.columns[std::size_t(col)].name;
    const bool forward = !n.empty() && n[0] == 'F';
    const int mode = std::max(1, std::atoi(n.c_str() + 1));
    Series s = tableSeries(std::string(forward ? "forward " : "backward ") + n.substr(1), t, sp, col, rows,
                           "lines lw 2 lt " + std::to_string((mode - 1) % 8 + 1) + (forward ? " dt 1" : " dt 2"));
    for (double y : s.y)
      if (std::isfinite(y)) top = std::max(top, y);
    f.series.push_back(std::move(s));
  }
  const double fmax = instanceSetting(in.results, "campbell", t, "f_max_hz", {1.05 * top}).front();
  const double x0 = speed.front(), x1 = speed.back();
  int dash = 3;
  for (double r : instanceSetting(in.results, "campbell", t, "orders", {1.0})) {
    // clip the order line to the frequency window so it does not set the scale
    const double xe = std::min(x1, fmax * 60.0 / r);
    f.series.push_back(Series{shortNumber(r) + "x order", {x0, xe}, {r * x0 / 60.0, r * xe / 60.0},
                              std::string("lines lw 1.5 dt ") + std::to_string(dash++) + " lc rgb '#404040'", {}});
  }
  if (const Table* x = sameInstance(in.results, tables::campbell_crossings::spec(), t); x && !x->rows.empty()) {
    using namespace tables::campbell_crossings;
    const int xs = requireColumn(*x, Speed), xf = requireColumn(*x, Frequency), xo = requireColumn(*x, Order);
    f.series.push_back(tableSeries("critical speeds", *x, xs, xf, allRows(*x), "points pt 6 ps 1.6 lw 2 lc rgb 'black'"));
    for (std::size_t r = 0; r < x->rows.size(); ++r) {
      const double s = number(x->rows[r][std::size_t(xs)]), fr = number(x->rows[r][std::size_t(xf)]);
      if (number(x->rows[r][std::size_t(xo)]) != 1.0 || fr > fmax) continue;  // label the 1x critical speeds only
      f.commands.push_back("set label '" + shortNumber(s, 5) + " rpm' at " + shortNumber(s, 10) + "," +
                           shortNumber(fr, 10) + " offset 0.6,-0.9 font ',9' tc rgb '#404040'");
    }
  }
  // optional: the damped modes of the same run, coloured by their damping ratio
  const auto damped = in.results.tablesOf(tables::damped_modes::spec());
  if (!damped.empty() && !damped.front()->rows.empty()) {
    using namespace tables::damped_modes;
    const Table& d = *damped.front();
    const auto dr = allRows(d);
    Series s = tableSeries("damped modes (colour: damping ratio)", d, requireColumn(d, Speed), requireColumn(d, Frequency),
                           dr, "points pt 7 ps 1.6 palette");
    s.z = columnValues(d, requireColumn(d, Zeta), dr);
    const auto [zlo, zhi] = std::minmax_element(s.z.begin(), s.z.end());
    const double lo = std::min(0.0, *zlo), hi = std::max(*zhi, lo + 1e-3);  // zero (the stability limit) in range
    f.commands.push_back("set cbrange [" + shortNumber(lo, 6) + ":" + shortNumber(hi, 6) + "]");
    f.commands.push_back("set format cb '%.3g'");
    f.series.push_back(std::move(s));
    f.commands.push_back("set cblabel 'damping ratio zeta [-]'");
    f.commands.push_back("set palette defined (0 '#d62728', 0.5 '#ffbf00', 1 '#2ca02c')");
    f.caption += " Filled dots: damped modes of the same run, coloured by damping ratio.";
  }
  f.commands.push_back("set xrange [" + shortNumber(x0, 12) + ":" + shortNumber(x1, 12) + "]");
  f.commands.push_back("set yrange [0:" + shortNumber(fmax, 12) + "]");
  return f;
}

}  // namespace

std::vector<Figure> campbellFigures(const FigureInput& in) {
  std::vector<Figure> out;
  for (const Table* t : in.results.tablesOf(tables::campbell::spec()))
    if (!t->rows.empty()) out.push_back(campbell(in, *t));
  return out;
}

}  // namespace whirl::rotor_figures
