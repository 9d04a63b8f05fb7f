// Forced response (unbalance_response, asynchronous_response): Bode amplitude and phase per
// station, polar plot, orbits at the response peaks, bearing forces.
#include <algorithm>
#include <cmath>

#include "Figures.hpp"
#include "whirl/rotor/analyses/DampedTables.hpp"

namespace whirl::rotor_figures {

namespace {

using namespace tables::response;
constexpr double kDeg = M_PI / 180.0;

void peakOrbits(const Table& t, const Table& pk, int xc, int px, const RowGroups& stations, Figure& orbits) {
  std::vector<std::size_t> done;  // grid rows (of the first station) already drawn
  const auto& first = stations.front().second;
  const int ma = requireColumn(t, Major), mi = requireColumn(t, Minor), in = requireColumn(t, Inclination);
  for (std::size_t r = 0; r < pk.rows.size() && done.size() < 4; ++r) {
    const double x = number(pk.rows[r][std::size_t(px)]);
    const std::size_t k = std::size_t(std::min_element(first.begin(), first.end(), [&](std::size_t a, std::size_t b) {
                                        return std::fabs(number(t.rows[a][std::size_t(xc)]) - x) <
                                               std::fabs(number(t.rows[b][std::size_t(xc)]) - x);
                                      }) - first.begin());  // index along the sweep
    if (std::find(done.begin(), done.end(), k) != done.end()) continue;
    done.push_back(k);
    for (const auto& [key, g] : stations) {
      if (k >= g.size()) continue;
      const auto& row = t.rows[g[k]];
      orbits.series.push_back(orbitEllipse("station " + key + " at " + shortNumber(number(row[std::size_t(xc)]), 5) + " " +
                                               t.columns[std::size_t(xc)].unit,
                                           number(row[std::size_t(ma)]), number(row[std::size_t(mi)]),
                                           number(row[std::size_t(in)])));
    }
  }
}

std::vector<Figure> sweepFigures(const FigureInput& in, const tables::ResponseSpecs& specs, const Table& t, bool sync) {
  const std::string sec = t.name.substr(0, t.name.find('@'));
  const std::string what = sync ? "Unbalance response" : "Asynchronous response";
  const int xc = requireColumn(t, sync ? Speed : Frequency), st = requireColumn(t, Station), ma = requireColumn(t, Major),
            ph = requireColumn(t, Phase);
  const auto stations = groupRows(t, {st});
  const std::string xlabel = axisLabel(t.columns[std::size_t(xc)]);
  const std::string unit = t.columns[std::size_t(ma)].unit;
  Figure amp{figureName(sec + "_bode_amplitude", t), what + ": amplitude (Bode)", xlabel,
             "orbit major semi-axis [" + unit + "]", false, true, false, {}, {},
             "Major semi-axis of the response orbit at each action station; circles: peaks located exactly."};
  Figure phase{figureName(sec + "_bode_phase", t), what + ": phase (Bode)", xlabel, "phase [deg]", false, false, false, {}, {},
               "Phase of the response (major-axis timing) at each action station."};
  Figure polar{figureName(sec + "_polar", t), what + ": polar plot", "in-phase component [" + unit + "]",
               "quadrature component [" + unit + "]", false, false, true, {}, {},
               "Amplitude and phase as a vector (major semi-axis at the phase angle) along the sweep; the "
               "square marks the start of the sweep."};
  int lt = 0;
  for (const auto& [key, g] : stations) {
    const std::string style = "lines lw 2 lt " + std::to_string(lt++ % 8 + 1);
    amp.series.push_back(tableSeries("station " + key, t, xc, ma, g, style));
    phase.series.push_back(tableSeries("station " + key, t, xc, ph, g, style));
    Series p{"station " + key, {}, {}, style, {}};
    for (std::size_t r : g) {
      const double a = number(t.rows[r][std::size_t(ma)]), q = number(t.rows[r][std::size_t(ph)]) * kDeg;
      p.x.push_back(a * std::cos(q));
      p.y.push_back(a * std::sin(q));
    }
    polar.series.push_back(Series{"", {p.x.front()}, {p.y.front()}, "points pt 5 ps 1.2 lc rgb 'black'", {}});
    polar.series.push_back(std::move(p));
  }
  polar.commands = {"set xzeroaxis lt -1", "set yzeroaxis lt -1", "set xtics rotate by -30"};
  Figure orbits{figureName(sec + "_orbits", t), what + ": orbits at the peaks", "x [" + unit + "]", "y [" + unit + "]",
                false, false, true, {}, {},
                "Response orbits (ellipses from major, minor semi-axis and inclination) at each station, at the "
                "sweep point nearest each peak."};
  orbits.commands = {"set xtics rotate by -30"};
  if (const Table* pk = sameInstance(in.results, specs.peaks, t); pk && !pk->rows.empty()) {
    const int px = requireColumn(*pk, sync ? PeakSpeed : PeakFrequency), pa = requireColumn(*pk, PeakAmplitude);
    amp.series.push_back(tableSeries("peaks", *pk, px, pa, allRows(*pk), "points pt 6 ps 1.6 lw 2 lc rgb 'black'"));
    peakOrbits(t, *pk, xc, px, stations, orbits);
  }
  std::vector<Figure> out{std::move(amp), std::move(phase), std::move(polar)};
  if (!orbits.series.empty()) out.push_back(std::move(orbits));
  if (const Table* bf = sameInstance(in.results, specs.bearing_forces, t); bf && !bf->rows.empty()) {
    const int bx = requireColumn(*bf, sync ? ForceSpeed : ForceFrequency), bm = requireColumn(*bf, ForceMajor),
              bn = requireColumn(*bf, Bearing);
    Figure f{figureName(sec + "_bearing_forces", t), what + ": bearing transmitted forces", xlabel,
             "force (orbit major semi-axis) [" + bf->columns[std::size_t(bm)].unit + "]", false, true, false, {}, {},
             "Amplitude of the force each bearing transmits."};
    for (const auto& [key, g] : groupRows(*bf, {bn})) f.series.push_back(tableSeries("bearing " + key, *bf, bx, bm, g));
    out.push_back(std::move(f));
  }
  return out;
}

std::vector<Figure> responseFigures(const FigureInput& in, const tables::ResponseSpecs& specs, bool sync) {
  std::vector<Figure> out;
  for (const Table* t : in.results.tablesOf(specs.orbits))
    if (!t->rows.empty())
      for (auto& f : sweepFigures(in, specs, *t, sync)) out.push_back(std::move(f));
  return out;
}

}  // namespace

std::vector<Figure> unbalanceFigures(const FigureInput& in) { return responseFigures(in, unbalance(), true); }
std::vector<Figure> asynchronousResponseFigures(const FigureInput& in) { return responseFigures(in, asynchronous(), false); }

}  // namespace whirl::rotor_figures
