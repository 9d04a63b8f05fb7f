// Torsional mode shapes (torsional_mode_shapes), torsional receptance versus frequency
// (torsional_response; magnitude on a log axis) and the Holzer residual torque with its sign
// changes (holzer_listing).
#include <cmath>

#include "Figures.hpp"
#include "whirl/rotor/analyses/TorsionTables.hpp"

namespace whirl::rotor_figures {

std::vector<Figure> torsionalFrequencyFigures(const FigureInput& in) {
  using namespace tables::torsional_mode_shapes;
  std::vector<Figure> out;
  for (const Table* t : in.results.tablesOf(spec())) {
    if (t->rows.empty()) continue;
    Figure f;
    f.name = figureName("torsional_mode_shapes", *t);
    f.title = "Torsional mode shapes";
    const int zc = requireColumn(*t, Z), tw = requireColumn(*t, Twist), mc = requireColumn(*t, Mode),
              fc = requireColumn(*t, Frequency);
    f.xlabel = axisLabel(t->columns[std::size_t(zc)]);
    f.ylabel = "twist (normalised) [-]";
    f.caption = "Twist of each station for each torsional mode (straight lines between stations).";
    for (const auto& [key, g] : groupRows(*t, {mc}))
      f.series.push_back(tableSeries("mode " + key + "  " + shortNumber(number(t->rows[g.front()][std::size_t(fc)]), 5) + " Hz",
                                     *t, zc, tw, g, "linespoints lw 2 pt 7 ps 1.1"));
    f.commands.push_back("set xzeroaxis lt -1 lw 1");
    out.push_back(f);
  }
  return out;
}

std::vector<Figure> torsionalResponseFigures(const FigureInput& in) {
  using namespace tables::torsional_response;
  std::vector<Figure> out;
  for (const Table* t : in.results.tablesOf(spec())) {
    if (t->rows.empty()) continue;
    Figure f;
    f.name = figureName("torsional_response", *t);
    f.title = "Torsional response to a unit torque";
    const int fc = requireColumn(*t, Frequency), lc = requireColumn(*t, LoadStation), sc = requireColumn(*t, Station),
              vc = requireColumn(*t, TwistPerTorque);
    f.xlabel = axisLabel(t->columns[std::size_t(fc)]);
    f.ylabel = "|" + axisLabel(t->columns[std::size_t(vc)]) + "|";
    f.logy = true;
    f.caption = "Magnitude of the twist per unit torque at each station (undamped: infinite at the natural frequencies).";
    for (const auto& [key, g] : groupRows(*t, {lc, sc})) {
      Series s = tableSeries("", *t, fc, vc, g, "linespoints lw 2 pt 7 ps 0.6");
      for (double& y : s.y) y = std::fabs(y);
      const auto comma = key.find(',');
      s.title = "torque at " + key.substr(0, comma) + ", station" + key.substr(comma + 1);
      if (anyPositive(s.y)) f.series.push_back(std::move(s));
    }
    out.push_back(f);
  }
  return out;
}

std::vector<Figure> holzerFigures(const FigureInput& in) {
  using namespace tables::holzer_listing;
  std::vector<Figure> out;
  for (const Table* t : in.results.tablesOf(spec())) {
    if (t->rows.empty()) continue;
    const int x = requireColumn(*t, Frequency), y = requireColumn(*t, EndTorque), sc = requireColumn(*t, SignChange);
    Figure f{figureName("holzer_listing", *t), "Holzer listing: residual end torque", axisLabel(t->columns[std::size_t(x)]),
             axisLabel(t->columns[std::size_t(y)]), false, false, false, {}, {"set xzeroaxis lt -1 lw 1"},
             "Residual torque at the free end versus frequency; triangles: sign changes (a torsional natural frequency "
             "below each)."};
    f.series.push_back(tableSeries("end torque", *t, x, y, allRows(*t), "linespoints lw 2 pt 7 ps 0.6"));
    std::vector<std::size_t> ch;
    for (std::size_t r = 0; r < t->rows.size(); ++r)
      if (!text(t->rows[r][std::size_t(sc)]).empty()) ch.push_back(r);
    if (!ch.empty()) f.series.push_back(tableSeries("sign change", *t, x, y, ch, "points pt 9 ps 2 lc rgb 'red'"));
    out.push_back(f);
  }
  return out;
}

}  // namespace whirl::rotor_figures
