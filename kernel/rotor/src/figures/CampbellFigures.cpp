// Campbell diagram: forward (solid) and backward (dashed) whirl curves, the requested order
// lines and the exact crossings of the drawn curves with them (forward: circles, the 1x ones
// labelled as critical speeds; backward: triangles), from the campbell and campbell_crossings
// tables; the damped modes of the same run as dots coloured by damping ratio. The legend is
// above the plot so that the colour box alone takes width from it.
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "Figures.hpp"
#include "whirl/rotor/analyses/CampbellTables.hpp"
#include "whirl/rotor/analyses/DampedTables.hpp"

namespace whirl::rotor_figures {

namespace {

/// A list setting of the analysis instance that made `t` ([NAME@LABEL] over [NAME]).
std::vector<double> instanceSetting(const Results& r, const std::string& base, const Table& t, const std::string& key,
                                    const std::vector<double>& fallback) {
  const auto at = t.name.find('@');
  if (at != std::string::npos && r.settings.count(base + t.name.substr(at) + "." + key))
    return settingList(r, base + t.name.substr(at) + "." + key, fallback);
  return settingList(r, base + "." + key, fallback);
}

/// True if a curve of the Campbell table with whirl sense `sense` ('F', 'B') crosses the order
/// line `order` near `speed`: between two grid speeds its chord crosses the line at a speed
/// within one grid interval of `speed`.
bool onDrawnCurve(const Table& t, int sp, char sense, double order, double speed) {
  for (int col : t.columns_of(tables::campbell::Curve)) {
    const std::string& n = t.columns[std::size_t(col)].name;
    if (n.empty() || n[0] != sense) continue;
    for (std::size_t k = 0; k + 1 < t.rows.size(); ++k) {
      const double x0 = number(t.rows[k][std::size_t(sp)]), x1 = number(t.rows[k + 1][std::size_t(sp)]);
      const double g0 = number(t.rows[k][std::size_t(col)]) - order * x0 / 60.0,
                   g1 = number(t.rows[k + 1][std::size_t(col)]) - order * x1 / 60.0;
      if (!std::isfinite(g0) || !std::isfinite(g1) || g0 * g1 > 0.0 || g0 == g1) continue;
      const double at = x0 + (x1 - x0) * g0 / (g0 - g1);
      if (std::fabs(at - speed) <= std::fabs(x1 - x0)) return true;
    }
  }
  return false;
}

Figure campbell(const FigureInput& in, const Table& t) {
  Figure f;
  f.name = figureName("campbell", t);
  f.title = "Campbell diagram";
  f.xlabel = "speed [rpm]";
  f.ylabel = "whirl frequency [Hz]";
  f.caption = "Whirl frequencies versus speed, forward whirl solid and backward whirl dashed (same colour: same "
              "mode number); order lines dotted/dashed in grey; circles: exact crossings of the forward whirl curves "
              "with the order lines, the 1x ones (the critical speeds of unbalance) labelled in rpm; grey triangles: "
              "backward whirl crossings (excited by unbalance only through anisotropic supports; not labelled). "
              "Only the crossings of the curves drawn are marked.";
  f.commands.push_back("set key outside top center horizontal box opaque font ',11'");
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
    const int xs = requireColumn(*x, Speed), xf = requireColumn(*x, Frequency), xo = requireColumn(*x, Order),
              xw = requireColumn(*x, Whirl);
    // a crossing is drawn where a drawn curve crosses its order line (the table also holds the
    // crossings of modes beyond `modes`, and above the frequency window)
    std::vector<std::size_t> forward, backward;
    for (std::size_t r = 0; r < x->rows.size(); ++r) {
      const double s = number(x->rows[r][std::size_t(xs)]), fr = number(x->rows[r][std::size_t(xf)]),
                   order = number(x->rows[r][std::size_t(xo)]);
      const std::string whirl = text(x->rows[r][std::size_t(xw)]);
      if (!(fr <= fmax) || (whirl != "forward" && whirl != "backward")) continue;
      if (!onDrawnCurve(t, sp, whirl == "forward" ? 'F' : 'B', order, s)) continue;
      (whirl == "forward" ? forward : backward).push_back(r);
    }
    if (!forward.empty())
      f.series.push_back(tableSeries("forward whirl crossings", *x, xs, xf, forward, "points pt 6 ps 1.6 lw 2 lc rgb 'black'"));
    if (!backward.empty())
      f.series.push_back(
          tableSeries("backward whirl crossings", *x, xs, xf, backward, "points pt 8 ps 1.4 lw 1.5 lc rgb '#707070'"));
    for (std::size_t r : forward) {  // label the 1x forward crossings: the critical speeds of unbalance
      if (number(x->rows[r][std::size_t(xo)]) != 1.0) continue;
      const double s = number(x->rows[r][std::size_t(xs)]), fr = number(x->rows[r][std::size_t(xf)]);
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
    Series s = tableSeries("damped modes, |s| / 2pi (colour: damping ratio)", d, requireColumn(d, Speed), requireColumn(d, AbsS),
                           dr, "points pt 7 ps 1.6 palette");
    s.z = columnValues(d, requireColumn(d, Zeta), dr);
    const auto [zlo, zhi] = std::minmax_element(s.z.begin(), s.z.end());
    const double lo = std::min(0.0, *zlo), hi = std::max(*zhi, lo + 1e-3);  // zero (the stability limit) in range
    f.commands.push_back("set cbrange [" + shortNumber(lo, 6) + ":" + shortNumber(hi, 6) + "]");
    f.series.push_back(std::move(s));
    f.commands.push_back("set cblabel 'damping ratio zeta [-]'");
    f.commands.push_back("set palette defined (0 '#d62728', 0.5 '#ffbf00', 1 '#2ca02c')");
    f.ylabel = "whirl frequency; damped modes: |s| / 2pi [Hz]";
    f.caption += " Filled dots: damped modes of the same run at their |s| / 2pi (the undamped-equivalent natural "
                 "frequency of the eigenvalue s; the damped natural frequency Im s / 2pi is in damped_modes.csv), "
                 "coloured by damping ratio.";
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
