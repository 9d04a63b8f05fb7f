// Lateral mode shapes along the shaft (the mode_shapes and critical_speed_shapes tables): the
// station deflections joined by the cubic through each station's deflection and slope, with
// station dots, disks on the axis and bearings as labelled vertical lines.
#include <algorithm>
#include <cmath>

#include "Figures.hpp"
#include "whirl/rotor/RotorModel.hpp"
#include "whirl/rotor/analyses/ModalTables.hpp"

namespace whirl::rotor_figures {

namespace {

using namespace tables::mode_shapes;

/// Two computed shapes are drawn as one curve when their frequencies and station deflections
/// (and slopes times the shaft length) agree to this fraction of the largest deflection: far
/// below what a figure can show, far above the round-off of two solutions of one problem.
constexpr double kSameShape = 1e-6;

/// Hermite cubic between stations through deflection w and slope dw/dz at both ends.
Series hermite(const std::string& title, const std::vector<double>& z, const std::vector<double>& w,
               const std::vector<double>& s, const std::string& style) {
  Series out{title, {}, {}, style, {}};
  for (std::size_t i = 0; i + 1 < z.size(); ++i) {
    const double h = z[i + 1] - z[i];
    const int n = 16;
    for (int k = (i == 0 ? 0 : 1); k <= n; ++k) {
      const double t = double(k) / n;
      const double h00 = 2 * t * t * t - 3 * t * t + 1, h10 = t * t * t - 2 * t * t + t;
      const double h01 = -2 * t * t * t + 3 * t * t, h11 = t * t * t - t * t;
      out.x.push_back(z[i] + t * h);
      out.y.push_back(h00 * w[i] + h10 * h * s[i] + h01 * w[i + 1] + h11 * h * s[i + 1]);
    }
  }
  return out;
}

Figure shapes(const FigureInput& in, const Table& t, const std::vector<std::size_t>& rows, const std::string& name,
              const std::string& title) {
  Figure f;
  f.name = name;
  f.title = title;
  const int zc = requireColumn(t, Z), wc = requireColumn(t, Deflection), sc = requireColumn(t, Slope);
  f.xlabel = axisLabel(t.columns[std::size_t(zc)]);
  f.ylabel = "deflection (largest station value = 1) [-]";
  f.caption = "Deflection along the shaft between stations (cubic through station deflections and slopes), "
              "forward whirl solid, backward dashed; a forward and a backward mode of the same frequency and shape "
              "(at 0 rpm, or without gyroscopic coupling) are one curve named F = B; dots: stations; squares: disks; "
              "dotted lines: bearings and rigid supports.";
  const int mc = requireColumn(t, Mode), fc = requireColumn(t, Frequency), wh = requireColumn(t, tables::mode_shapes::Whirl);
  Table sub = t;
  sub.rows.clear();
  for (std::size_t r : rows) sub.rows.push_back(t.rows[r]);
  // one curve per distinct shape: a backward mode with the frequency and shape of a forward one
  // (at 0 rpm, or without gyroscopic coupling) is the same curve, labelled with both names
  struct Drawn {
    std::string name, whirl;
    double frequency;
    std::vector<double> w, s;
    std::size_t series;
  };
  std::vector<Drawn> drawn;
  const double length = [&] {
    const auto z = columnValues(t, zc, rows);
    return z.empty() ? 0.0 : *std::max_element(z.begin(), z.end()) - *std::min_element(z.begin(), z.end());
  }();
  auto sameShape = [&](const Drawn& d, double freq, const std::vector<double>& w, const std::vector<double>& s) {
    if (d.w.size() != w.size() || !(std::fabs(d.frequency - freq) <= kSameShape * std::fabs(freq))) return false;
    double scale = 0.0, diff = 0.0;
    for (std::size_t i = 0; i < w.size(); ++i) {
      scale = std::max(scale, std::fabs(w[i]));
      diff = std::max({diff, std::fabs(d.w[i] - w[i]), length * std::fabs(d.s[i] - s[i])});
    }
    return diff <= kSameShape * scale;
  };
  int lt = 0;
  for (const auto& [key, g] : groupRows(sub, {wh, mc})) {
    const std::size_t r0 = g.front();
    const std::string whirl = text(sub.rows[r0][std::size_t(wh)]);
    const std::string mode = std::string(whirl == "backward" ? "B" : "F") + text(sub.rows[r0][std::size_t(mc)]);
    const double freq = number(sub.rows[r0][std::size_t(fc)]);
    const auto w = columnValues(sub, wc, g), sl = columnValues(sub, sc, g);
    const auto twin = std::find_if(drawn.begin(), drawn.end(), [&](const Drawn& d) {
      return d.whirl != whirl && d.name.find('=') == std::string::npos && sameShape(d, freq, w, sl);
    });
    if (twin != drawn.end()) {
      twin->name = twin->name + " = " + mode;
      f.series[twin->series].title = twin->name + "  " + shortNumber(twin->frequency, 5) + " Hz (both whirl senses)";
      continue;
    }
    const std::string colour = " lt " + std::to_string(lt++ % 8 + 1);
    drawn.push_back({mode, whirl, freq, w, sl, f.series.size()});
    f.series.push_back(hermite(mode + "  " + shortNumber(freq, 5) + " Hz", columnValues(sub, zc, g), w, sl,
                               "lines lw 2" + colour + (whirl == "backward" ? " dt 2" : "")));
    f.series.push_back(tableSeries("", sub, zc, wc, g, "points pt 7 ps 0.9" + colour));
  }
  addRotorMarkers(f, in);
  f.commands.push_back("set xzeroaxis lt -1 lw 1");
  return f;
}

std::vector<Figure> shapeFigures(const FigureInput& in, const TableSpecPtr& spec, bool per_speed) {
  std::vector<Figure> out;
  for (const Table* t : in.results.tablesOf(spec)) {
    if (t->rows.empty()) continue;
    const int sp = requireColumn(*t, Speed);
    const RowGroups groups = per_speed ? groupRows(*t, {sp}) : RowGroups{{"", allRows(*t)}};
    const std::string base = per_speed ? "mode_shapes" : "critical_speed_shapes";
    for (std::size_t i = 0; i < groups.size(); ++i) {
      const std::string speed = shortNumber(number(t->rows[groups[i].second.front()][std::size_t(sp)]), 6);
      const std::string stem = groups.size() == 1 ? base : base + "_" + std::to_string(i + 1);
      const std::string what = per_speed ? "Mode shapes at " + speed + " rpm" : "Critical-speed mode shapes";
      out.push_back(shapes(in, *t, groups[i].second, figureName(stem, *t), what));
    }
  }
  return out;
}

}  // namespace

void addRotorMarkers(Figure& f, const FigureInput& in) {
  if (!in.rotor) return;
  const RotorModel& m = *in.rotor;
  const auto z = m.stationPositions();
  std::vector<double> bz;
  std::vector<std::string> names;
  for (const auto& b : m.bearings) {
    bz.push_back(in.units.fromSI(Quantity::Length, z[std::size_t(b.station)]));
    names.push_back(b.name);
  }
  for (const auto& k : m.constraints)
    if (k.deflection) {
      bz.push_back(in.units.fromSI(Quantity::Length, z[std::size_t(k.station)]));
      names.push_back(k.slope ? "clamped" : "support");
    }
  addVerticalMarkers(f, bz, names, "#8c564b");
  Series disks{"disks", {}, {}, "points pt 5 ps 1.8 lc rgb '#404040'", {}};
  for (const auto& b : m.bodies) {
    disks.x.push_back(in.units.fromSI(Quantity::Length, z[std::size_t(b.station)]));
    disks.y.push_back(0.0);
  }
  if (!disks.x.empty()) f.series.push_back(disks);
}

std::vector<Figure> naturalFrequencyFigures(const FigureInput& in) { return shapeFigures(in, tables::mode_shapes::spec(), true); }
std::vector<Figure> criticalSpeedFigures(const FigureInput& in) {
  return shapeFigures(in, tables::mode_shapes::criticalSpec(), false);
}

}  // namespace whirl::rotor_figures
