// Stability of the damped modes (damped_modes): damping ratio and logarithmic decrement versus
// speed, one curve per mode (followed across speeds within its window and whirl); and the
// damped mode shapes as orbits at the action stations, one figure per mode at one speed
// (damped_modes_shapes, damped_critical_speeds_shapes).
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "Figures.hpp"
#include "whirl/rotor/analyses/DampedTables.hpp"

namespace whirl::rotor_figures {

namespace {

/// The rows of `rows` grouped by the text of column `c`, in order of first appearance.
std::vector<std::vector<std::size_t>> subgroups(const Table& t, const std::vector<std::size_t>& rows, int c) {
  std::vector<std::string> keys;
  std::vector<std::vector<std::size_t>> out;
  for (std::size_t r : rows) {
    const std::string k = text(t.rows[r][std::size_t(c)]);
    const auto it = std::find(keys.begin(), keys.end(), k);
    if (it == keys.end()) {
      keys.push_back(k);
      out.push_back({r});
    } else out[std::size_t(it - keys.begin())].push_back(r);
  }
  return out;
}

/// The order-preserving assignment of the sorted values `a` to the sorted values `b`
/// (a.size() <= b.size()) with the least sum of |a_i - b_j|: the index into b of each a.
/// (For distances on a line an optimal assignment preserves the order.)
std::vector<std::size_t> matchInOrder(const std::vector<double>& a, const std::vector<double>& b) {
  const std::size_t n = a.size(), m = b.size();
  const double inf = std::numeric_limits<double>::infinity();
  // cost[i][j]: the least cost of assigning a[0..i) into b[0..j)
  std::vector<std::vector<double>> cost(n + 1, std::vector<double>(m + 1, inf));
  for (std::size_t j = 0; j <= m; ++j) cost[0][j] = 0.0;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = i; j <= m; ++j)
      cost[i][j] = std::min(cost[i][j - 1], cost[i - 1][j - 1] + std::fabs(a[i - 1] - b[j - 1]));
  std::vector<std::size_t> out(n);
  for (std::size_t i = n, j = m; i > 0; --j) {
    if (j > i && cost[i][j] == cost[i][j - 1]) continue;  // b[j-1] left out
    out[--i] = j - 1;
  }
  return out;
}

/// A damped mode followed across speeds: its rows of the damped_modes table, in speed order.
struct Track {
  std::vector<std::size_t> rows;
  std::vector<std::size_t> speeds;  ///< index of each row's speed among the speeds of its group
  int number = 0;                   ///< within its window and whirl, by mean frequency (1 = lowest)
};

/// The modes of each window and whirl of a damped_modes table followed across speeds: at each
/// speed the modes are assigned, in frequency order, to the modes of the speeds before (the
/// least total frequency change); a mode with no partner starts a new one. With the same number
/// of modes at every speed this is the mode number within the speed, window and whirl.
std::vector<Track> modeTracks(const Table& t) {
  using namespace tables::damped_modes;
  const int sp = requireColumn(t, Speed), fr = requireColumn(t, AbsS), w = requireColumn(t, Window),
            wh = requireColumn(t, Whirl);
  auto freq = [&](std::size_t r) { return number(t.rows[r][std::size_t(fr)]); };
  std::vector<Track> out;
  for (const auto& [key, g] : groupRows(t, {w, wh})) {
    std::vector<Track> tracks;
    const auto speeds = subgroups(t, g, sp);
    for (std::size_t k = 0; k < speeds.size(); ++k) {
      std::vector<std::size_t> modes = speeds[k];
      std::stable_sort(modes.begin(), modes.end(), [&](std::size_t a, std::size_t b) { return freq(a) < freq(b); });
      std::vector<std::size_t> order(tracks.size());
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::stable_sort(order.begin(), order.end(),
                       [&](std::size_t a, std::size_t b) { return freq(tracks[a].rows.back()) < freq(tracks[b].rows.back()); });
      std::vector<double> mf, tf;
      for (std::size_t r : modes) mf.push_back(freq(r));
      for (std::size_t i : order) tf.push_back(freq(tracks[i].rows.back()));
      std::vector<long> track_of(modes.size(), -1);
      if (mf.size() <= tf.size()) {
        const auto m = matchInOrder(mf, tf);
        for (std::size_t i = 0; i < m.size(); ++i) track_of[i] = long(order[m[i]]);
      } else {
        const auto m = matchInOrder(tf, mf);
        for (std::size_t i = 0; i < m.size(); ++i) track_of[m[i]] = long(order[i]);
      }
      for (std::size_t i = 0; i < modes.size(); ++i) {
        if (track_of[i] < 0) {
          track_of[i] = long(tracks.size());
          tracks.emplace_back();
        }
        tracks[std::size_t(track_of[i])].rows.push_back(modes[i]);
        tracks[std::size_t(track_of[i])].speeds.push_back(k);
      }
    }
    auto mean = [&](const Track& tr) {
      double s = 0.0;
      for (std::size_t r : tr.rows) s += freq(r);
      return s / double(tr.rows.size());
    };
    std::stable_sort(tracks.begin(), tracks.end(), [&](const Track& a, const Track& b) { return mean(a) < mean(b); });
    for (std::size_t i = 0; i < tracks.size(); ++i) tracks[i].number = int(i + 1);
    for (auto& tr : tracks) out.push_back(std::move(tr));
  }
  return out;
}

std::string whirlOf(const Table& t, std::size_t row) {
  return text(t.rows[row][std::size_t(requireColumn(t, tables::damped_modes::Whirl))]);
}

/// "window 2, coupled, mode 1": the identity of a tracked mode.
std::string modeName(const Table& t, const Track& tr) {
  using namespace tables::damped_modes;
  return "window " + text(t.rows[tr.rows.front()][std::size_t(requireColumn(t, Window))]) + ", " +
         whirlOf(t, tr.rows.front()) + ", mode " + std::to_string(tr.number);
}

Figure versusSpeed(const Table& t, int column, const std::string& name, const std::string& title, const std::string& ylabel) {
  using namespace tables::damped_modes;
  const int sp = requireColumn(t, Speed), y = requireColumn(t, column), fr = requireColumn(t, AbsS),
            w = requireColumn(t, Window);
  Figure f{figureName(name, t), title, "speed [rpm]", ylabel, false, false, false, {}, {"set xzeroaxis lt -1 lw 1.5 lc rgb 'red'"},
           "One curve per damped mode, followed across speeds within its frequency window and whirl (by nearest "
           "|s| / 2pi, the undamped-equivalent natural frequency of the eigenvalue s; the legend gives it at the first "
           "speed where the mode was found); backward whirl dashed; "
           "a mode found at one speed only is a single large marker; a break in a curve: the mode was not found at "
           "that speed. Below the red zero line a mode is unstable."};
  const auto tracks = modeTracks(t);
  std::vector<std::string> windows;
  int lt = 0;
  for (const Track& tr : tracks) {
    const std::size_t r0 = tr.rows.front();
    const std::string win = text(t.rows[r0][std::size_t(w)]);
    if (std::find(windows.begin(), windows.end(), win) == windows.end()) windows.push_back(win);
    static const int kPoints[] = {7, 5, 9, 11, 13};  // circle, square, triangles, diamond: one per window
    const int pt = kPoints[std::size_t(std::find(windows.begin(), windows.end(), win) - windows.begin()) % 5];
    const std::string colour = " lt " + std::to_string(lt++ % 8 + 1);
    const std::string label = modeName(t, tr) + " (|s| / 2pi " + shortNumber(number(t.rows[r0][std::size_t(fr)]), 5) + " Hz at " +
                              shortNumber(number(t.rows[r0][std::size_t(sp)]), 5) + " rpm)";
    Series s{label, {}, {}, "", {}};
    for (std::size_t i = 0; i < tr.rows.size(); ++i) {
      if (i > 0 && tr.speeds[i] != tr.speeds[i - 1] + 1) {  // not found at the speeds between: a break
        s.x.push_back(std::nan(""));
        s.y.push_back(std::nan(""));
      }
      s.x.push_back(number(t.rows[tr.rows[i]][std::size_t(sp)]));
      s.y.push_back(number(t.rows[tr.rows[i]][std::size_t(y)]));
    }
    const bool backward = whirlOf(t, r0) == "backward";
    if (tr.rows.size() == 1) {
      s.title += ", found at 1 speed";
      s.style = "points pt " + std::to_string(pt) + " ps 1.8 lw 2" + colour;
    } else {
      s.style = "linespoints lw 2 pt " + std::to_string(pt) + " ps 1.1" + colour + (backward ? " dt 2" : "");
    }
    f.series.push_back(std::move(s));
  }
  return f;
}

/// The damped Campbell diagram: the damped natural frequency Im s / 2pi of every tracked mode
/// against speed, the line style by the mode's orbit direction (forward solid, backward dashed,
/// mixed dotted: the direction most of its points have), the points coloured by log decrement
/// (red: unstable), and the 1x order line. Drawn when the table has more than one speed.
std::optional<Figure> dampedCampbell(const Table& t) {
  using namespace tables::damped_modes;
  const int sp = requireColumn(t, Speed), im = requireColumn(t, ImS), orbit = requireColumn(t, Orbit),
            ld = requireColumn(t, LogDecrement);
  const auto speeds = columnValues(t, sp, allRows(t));
  const auto [lo, hi] = std::minmax_element(speeds.begin(), speeds.end());
  if (speeds.empty() || !(*hi > *lo)) return std::nullopt;
  Figure f{figureName("damped_campbell", t), "Damped Campbell diagram", "speed [rpm]",
           "damped natural frequency Im s / 2pi [Hz]", false, false, false, {}, {},
           "Every damped mode of the run followed across speeds (as in the stability figures), at its damped natural "
           "frequency Im s / 2pi; solid: forward whirl, dashed: backward whirl, dotted: mixed (the direction of the "
           "orbits at the action stations, most of the mode's points); dots coloured by logarithmic decrement (green: "
           "stable, amber: 0, red: unstable); grey: the 1x order line (frequency = speed)."};
  double top = 0.0, dmin = 0.0, dmax = 0.0;
  for (const Track& tr : modeTracks(t)) {
    Series s{"", {}, {}, "", {}};
    int forward = 0, backward = 0;
    for (std::size_t i = 0; i < tr.rows.size(); ++i) {
      const auto& row = t.rows[tr.rows[i]];
      if (i > 0 && tr.speeds[i] != tr.speeds[i - 1] + 1) {
        s.x.push_back(std::nan(""));
        s.y.push_back(std::nan(""));
        s.z.push_back(std::nan(""));
      }
      s.x.push_back(number(row[std::size_t(sp)]));
      s.y.push_back(number(row[std::size_t(im)]));
      s.z.push_back(number(row[std::size_t(ld)]));
      top = std::max(top, s.y.back());
      if (std::isfinite(s.z.back())) dmin = std::min(dmin, s.z.back()), dmax = std::max(dmax, s.z.back());
      const std::string o = text(row[std::size_t(orbit)]);
      forward += o == "forward";
      backward += o == "backward";
    }
    const int n = int(tr.rows.size());
    const char* dash = 2 * forward > n ? "1" : (2 * backward > n ? "2" : "3");
    s.title = modeName(t, tr);  // "window 1, forward, mode 2"; a coupled problem's modes get their orbit
    if (whirlOf(t, tr.rows.front()) == "coupled")
      s.title += 2 * forward > n ? " (forward)" : (2 * backward > n ? " (backward)" : " (mixed)");
    s.style = std::string("linespoints lw 1.5 pt 7 ps 1.1 dt ") + dash + " palette";
    f.series.push_back(std::move(s));
  }
  const double range = std::max({std::fabs(dmin), dmax, 1e-3});  // symmetric: amber is log dec 0
  f.series.push_back(Series{"1x order", {*lo, *hi}, {*lo / 60.0, *hi / 60.0}, "lines lw 1.5 dt 4 lc rgb '#606060'", {}});
  f.commands = {"set key outside top center horizontal box opaque font ',10'",
                "set cbrange [" + shortNumber(-range, 6) + ":" + shortNumber(range, 6) + "]",
                "set cblabel 'log decrement [-]'", "set palette defined (0 '#d62728', 0.5 '#ffbf00', 1 '#2ca02c')",
                "set xrange [" + shortNumber(*lo, 12) + ":" + shortNumber(*hi, 12) + "]",
                "set yrange [0:" + shortNumber(1.05 * std::max(top, 1e-9), 8) + "]"};
  return f;
}

/// The rows of one damped mode in a shapes table: consecutive rows of one |s| / 2pi and speed,
/// each action DOF once.
std::vector<std::vector<std::size_t>> shapeBlocks(const Table& t) {
  using namespace tables::damped_shapes;
  const int fr = requireColumn(t, AbsS), sp = requireColumn(t, Speed), st = requireColumn(t, Station),
            dof = requireColumn(t, Dof);
  std::vector<std::vector<std::size_t>> out;
  std::vector<std::string> seen;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const std::string where = text(t.rows[r][std::size_t(st)]) + " " + text(t.rows[r][std::size_t(dof)]);
    const bool same = !out.empty() && text(t.rows[out.back().front()][std::size_t(fr)]) == text(t.rows[r][std::size_t(fr)]) &&
                      text(t.rows[out.back().front()][std::size_t(sp)]) == text(t.rows[r][std::size_t(sp)]) &&
                      std::find(seen.begin(), seen.end(), where) == seen.end();
    if (!same) {
      out.emplace_back();
      seen.clear();
    }
    out.back().push_back(r);
    seen.push_back(where);
  }
  return out;
}

/// One figure per damped mode: the orbit of each action station (deflection), at the highest
/// speed of the run (damped_modes) or at each mode's own critical speed (damped_critical_speeds).
/// `modes`: the mode table of the same instance (whirl, window, damping ratio), if its rows are
/// the modes of the shapes table in the same order.
std::vector<Figure> orbitShapes(const Table& t, const Table* modes, bool critical, const std::string& base) {
  using namespace tables::damped_shapes;
  const int fr = requireColumn(t, AbsS), sp = requireColumn(t, Speed), st = requireColumn(t, Station),
            dof = requireColumn(t, Dof), ma = requireColumn(t, Major), mi = requireColumn(t, Minor),
            in = requireColumn(t, Inclination);
  const auto blocks = shapeBlocks(t);
  if (blocks.empty()) return {};
  // the identity of each block's mode, when the mode table lists the same modes in the same order
  std::vector<std::string> identity(blocks.size());
  std::vector<double> zeta(blocks.size(), std::nan(""));
  if (modes && modes->rows.size() == blocks.size()) {
    namespace dm = tables::damped_modes;
    const int mf = requireColumn(*modes, dm::AbsS), ms = requireColumn(*modes, dm::Speed),
              mz = requireColumn(*modes, dm::Zeta);
    bool same = true;
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      const auto& row = t.rows[blocks[b].front()];
      const auto& m = modes->rows[b];
      same = same && std::fabs(number(m[std::size_t(mf)]) - number(row[std::size_t(fr)])) <=
                         1e-9 * std::fabs(number(row[std::size_t(fr)])) &&
             std::fabs(number(m[std::size_t(ms)]) - number(row[std::size_t(sp)])) <=
                 1e-9 * std::max(1.0, std::fabs(number(row[std::size_t(sp)])));
    }
    if (same) {
      if (critical) {  // each mode at its own speed: numbered within its window and whirl
        for (const auto& [key, g] : groupRows(*modes, {requireColumn(*modes, dm::Window), requireColumn(*modes, dm::Whirl)}))
          for (std::size_t i = 0; i < g.size(); ++i)
            identity[g[i]] = "window " + text(modes->rows[g[i]][std::size_t(requireColumn(*modes, dm::Window))]) + ", " +
                             whirlOf(*modes, g[i]) + ", mode " + std::to_string(i + 1);
      } else {
        for (const Track& tr : modeTracks(*modes))
          for (std::size_t r : tr.rows) identity[r] = modeName(*modes, tr);
      }
      for (std::size_t b = 0; b < blocks.size(); ++b) zeta[b] = number(modes->rows[b][std::size_t(mz)]);
    }
  }
  double top = -std::numeric_limits<double>::infinity();
  for (const auto& b : blocks) top = std::max(top, number(t.rows[b.front()][std::size_t(sp)]));
  std::vector<std::size_t> chosen;
  for (std::size_t b = 0; b < blocks.size(); ++b)
    if (critical || number(t.rows[blocks[b].front()][std::size_t(sp)]) == top) chosen.push_back(b);
  std::vector<std::string> stations;  // one colour per station, the same in every figure
  std::vector<Figure> out;
  for (std::size_t k = 0; k < chosen.size(); ++k) {
    const std::size_t b = chosen[k];
    const auto& r0 = t.rows[blocks[b].front()];
    Figure f;
    f.name = figureName(chosen.size() == 1 ? base : base + "_" + std::to_string(k + 1), t);
    const std::string hz = "|s| / 2pi " + shortNumber(number(r0[std::size_t(fr)]), 5) + " Hz",
                      rpm = shortNumber(number(r0[std::size_t(sp)]), 5) + " rpm";
    f.title = (critical ? "Damped critical speed " + rpm + ": " + hz : "Damped mode at " + rpm + ": " + hz) +
              (std::isfinite(zeta[b]) ? ", zeta " + shortNumber(zeta[b], 4) : "") +
              (identity[b].empty() ? "" : " (" + identity[b] + ")");
    f.xlabel = "x (normalised) [-]";
    f.ylabel = "y (normalised) [-]";
    f.equal_axes = true;
    f.caption = std::string("Orbit of each action station in this damped mode") +
                (critical ? "" : " at the highest speed of the run (" + t.name + ".csv holds every speed)") +
                ": ellipses from the major and signed minor semi-axes and the inclination (largest deflection = 1); "
                "solid: forward whirl, dashed: backward whirl, the arrowhead shows the sense of travel.";
    double size = 0.0;
    for (std::size_t r : blocks[b]) size = std::max(size, std::fabs(number(t.rows[r][std::size_t(ma)])));
    for (std::size_t r : blocks[b]) {
      const auto& row = t.rows[r];
      if (text(row[std::size_t(dof)]) != "deflection") continue;
      const std::string station = text(row[std::size_t(st)]);
      if (std::find(stations.begin(), stations.end(), station) == stations.end()) stations.push_back(station);
      const std::string lt =
          std::to_string(std::size_t(std::find(stations.begin(), stations.end(), station) - stations.begin()) % 8 + 1);
      const double a = number(row[std::size_t(ma)]), m = number(row[std::size_t(mi)]),
                   al = number(row[std::size_t(in)]) * M_PI / 180.0;
      const bool line = !(std::fabs(m) > 1e-9 * std::fabs(a));
      const std::string sense = line ? "straight line" : (m > 0 ? "forward" : "backward");
      f.series.push_back(orbitEllipse("station " + station + ", " + sense, a, m, number(row[std::size_t(in)]),
                                      "lines lw 2 lt " + lt + (m < 0 && !line ? " dt 2" : "")));
      if (line) continue;
      // the arrowhead at the end of the major axis, along the motion there (+minor axis for forward)
      const double px = a * std::cos(al), py = a * std::sin(al), e = 0.06 * size;
      const double dx = -std::sin(al) * (m > 0 ? 1 : -1), dy = std::cos(al) * (m > 0 ? 1 : -1);
      f.commands.push_back("set arrow from " + shortNumber(px - e * dx, 10) + "," + shortNumber(py - e * dy, 10) + " to " +
                           shortNumber(px + e * dx, 10) + "," + shortNumber(py + e * dy, 10) +
                           " head filled size screen 0.018,25 lw 2 lt " + lt + " front");
    }
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace

std::vector<Figure> dampedModeFigures(const FigureInput& in) {
  std::vector<Figure> out;
  for (const Table* t : in.results.tablesOf(tables::damped_modes::spec())) {
    if (t->rows.empty()) continue;
    out.push_back(versusSpeed(*t, tables::damped_modes::Zeta, "stability_damping_ratio", "Stability: damping ratio versus speed",
                              "damping ratio zeta [-]"));
    out.push_back(versusSpeed(*t, tables::damped_modes::LogDecrement, "stability_log_decrement",
                              "Stability: logarithmic decrement versus speed", "log decrement [-]"));
    if (auto campbell = dampedCampbell(*t)) out.push_back(std::move(*campbell));
  }
  for (const Table* t : in.results.tablesOf(tables::damped_shapes::spec()))
    if (!t->rows.empty())
      for (auto& f : orbitShapes(*t, sameInstance(in.results, tables::damped_modes::spec(), *t), false, "damped_modes_orbits"))
        out.push_back(std::move(f));
  return out;
}

std::vector<Figure> dampedCriticalSpeedFigures(const FigureInput& in) {
  std::vector<Figure> out;
  for (const Table* t : in.results.tablesOf(tables::damped_shapes::criticalSpec()))
    if (!t->rows.empty())
      for (auto& f : orbitShapes(*t, sameInstance(in.results, tables::damped_modes::criticalSpec(), *t), true,
                                 "damped_critical_speeds_orbits"))
        out.push_back(std::move(f));
  return out;
}

}  // namespace whirl::rotor_figures
