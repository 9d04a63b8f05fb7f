// Isolated-mass figures: transmissibility (log-log), response PSDs, shock time histories and
// shock response spectra. Only the translational CG acceleration channels are drawn; channels
// that are zero throughout are left out (they cannot be shown on log axes).
#include "IsolatorFigures.hpp"

#include "whirl/analysis/FigureTools.hpp"
#include "whirl/isolator/analyses/IsolatorTables.hpp"

namespace whirl::isolator_figures {

namespace {

/// x = the table's first column; y = the declared columns `columns`, where not zero throughout.
Figure columnsFigure(const Table& t, const std::vector<int>& columns, Figure f) {
  const auto rows = allRows(t);
  f.xlabel = axisLabel(t.columns[0]);
  for (int sc : columns) {
    const int c = t.column(sc);
    if (c < 0) continue;
    Series s = tableSeries(t.columns[std::size_t(c)].name, t, 0, c, rows);
    if (anyPositive(s.y)) f.series.push_back(std::move(s));
  }
  return f;
}

/// The declared indices of the CG accelerations x, y, z when the CG columns start at `first`.
std::vector<int> accelerations(int first) { return {first, first + 1, first + 2}; }

}  // namespace

std::vector<Figure> transmissibilityFigures(const FigureInput& in) {
  std::vector<Figure> out;
  for (const Table* t : in.results.tablesOf(tables::transmissibility::curve())) {
    if (t->rows.empty()) continue;
    const std::string axis = t->name.substr(17, t->name.find('@') == std::string::npos ? std::string::npos : t->name.find('@') - 17);
    Figure f{t->name, "Transmissibility, base input along " + axis, "", "acceleration transmissibility [G/G]", true, true,
             false, {}, {}, "CG absolute acceleration per unit base acceleration along " + axis + "."};
    out.push_back(columnsFigure(*t, accelerations(1), f));
  }
  return out;
}

std::vector<Figure> randomFigures(const FigureInput& in) {
  std::vector<Figure> out;
  for (const Table* t : in.results.tablesOf(tables::random::psd())) {
    if (t->rows.empty()) continue;
    Figure f{t->name, "Random vibration: acceleration PSDs", "", "PSD [G^2/Hz]", true, true, false, {}, {},
             "Base input PSD and the CG acceleration response PSDs."};
    out.push_back(columnsFigure(*t, {1, 2, 3, 4}, f));
  }
  return out;
}

std::vector<Figure> shockFigures(const FigureInput& in, const tables::shock::Specs& specs, const std::string& shock) {
  std::vector<Figure> out;
  for (const Table* t : in.results.tablesOf(specs.history)) {
    if (t->rows.empty()) continue;
    Figure f{t->name, "Shock '" + shock + "': acceleration time histories", "", "acceleration [G]", false, false, false,
             {}, {"set xzeroaxis lt -1 lw 1"}, "Base input and CG absolute accelerations (exact modal solution)."};
    out.push_back(columnsFigure(*t, {1, 2, 3, 4}, f));
  }
  for (const Table* t : in.results.tablesOf(specs.srs)) {
    if (t->rows.empty()) continue;
    Figure f{t->name, "Shock '" + shock + "': shock response spectra", "", "peak acceleration [G]", true, true, false, {},
             {}, "Maximax shock response spectra of the input and of the CG response (and the input's positive and "
                 "negative spectra)."};
    out.push_back(columnsFigure(*t, {1, 2, 3, 4, 5, 6}, f));
  }
  return out;
}

std::vector<Figure> halfSineFigures(const FigureInput& in) { return shockFigures(in, tables::shock::halfSine(), "half_sine"); }
std::vector<Figure> arbitraryFigures(const FigureInput& in) { return shockFigures(in, tables::shock::arbitrary(), "arbitrary"); }

}  // namespace whirl::isolator_figures
