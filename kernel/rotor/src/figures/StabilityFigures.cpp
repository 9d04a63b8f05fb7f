// Stability of the damped modes (damped_modes): damping ratio and logarithmic decrement versus
// speed per window and whirl; and the damped mode shapes as orbits at the action stations
// (damped_modes_shapes, damped_critical_speeds_shapes).
#include "Figures.hpp"
#include "whirl/rotor/analyses/DampedTables.hpp"

namespace whirl::rotor_figures {

namespace {

Figure versusSpeed(const Table& t, int column, const std::string& name, const std::string& title, const std::string& ylabel) {
  using namespace tables::damped_modes;
  const int sp = requireColumn(t, Speed), y = requireColumn(t, column), w = requireColumn(t, Window),
            wh = requireColumn(t, Whirl);
  Figure f{figureName(name, t), title, "speed [rpm]", ylabel, false, false, false, {}, {"set xzeroaxis lt -1 lw 1.5 lc rgb 'red'"},
           "Per frequency window and whirl; below the red zero line a mode is unstable."};
  for (const auto& [key, g] : groupRows(t, {w, wh})) {
    const auto comma = key.find(',');
    f.series.push_back(tableSeries("window " + key.substr(0, comma) + "," + key.substr(comma + 1), t, sp, y, g,
                                   "linespoints lw 2 pt 7 ps 1.1"));
  }
  return f;
}

Figure orbitShapes(const Table& t, const std::string& name, const std::string& title) {
  using namespace tables::damped_shapes;
  const int fr = requireColumn(t, Frequency), sp = requireColumn(t, Speed), st = requireColumn(t, Station),
            dof = requireColumn(t, Dof), ma = requireColumn(t, Major), mi = requireColumn(t, Minor),
            in = requireColumn(t, Inclination);
  Figure f{figureName(name, t), title, "x (normalised) [-]", "y (normalised) [-]", false, false, true, {}, {},
           "Orbit of each action station's deflection in each damped mode (largest = 1): ellipses for damped or "
           "anisotropic modes, circles for isotropic ones."};
  int lt = 0;
  for (const auto& [key, g] : groupRows(t, {fr, sp})) {
    const std::string mode = shortNumber(number(t.rows[g.front()][std::size_t(fr)]), 5) + " Hz at " +
                             shortNumber(number(t.rows[g.front()][std::size_t(sp)]), 5) + " rpm";
    const std::string colour = " lt " + std::to_string(lt++ % 8 + 1);
    int dash = 1;
    for (std::size_t r : g) {
      if (text(t.rows[r][std::size_t(dof)]) != "deflection") continue;
      f.series.push_back(orbitEllipse(mode + ", station " + text(t.rows[r][std::size_t(st)]), number(t.rows[r][std::size_t(ma)]),
                                      number(t.rows[r][std::size_t(mi)]), number(t.rows[r][std::size_t(in)]),
                                      "lines lw 2" + colour + " dt " + std::to_string(dash++)));
    }
  }
  return f;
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
  }
  for (const Table* t : in.results.tablesOf(tables::damped_shapes::spec()))
    if (!t->rows.empty()) out.push_back(orbitShapes(*t, "damped_modes_orbits", "Damped mode shapes (orbits)"));
  return out;
}

std::vector<Figure> dampedCriticalSpeedFigures(const FigureInput& in) {
  std::vector<Figure> out;
  for (const Table* t : in.results.tablesOf(tables::damped_shapes::criticalSpec()))
    if (!t->rows.empty())
      out.push_back(orbitShapes(*t, "damped_critical_speeds_orbits", "Damped critical-speed mode shapes (orbits)"));
  return out;
}

}  // namespace whirl::rotor_figures
