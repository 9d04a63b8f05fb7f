// The Level I end determinants log10|D+|, log10|D-| versus frequency (or speed, synchronous)
// with their sign changes (level1_listing).
#include "Figures.hpp"
#include "whirl/rotor/analyses/ImpedanceTables.hpp"

namespace whirl::rotor_figures {

namespace {

/// Rows whose sign column differs from the previous row's of the same group.
std::vector<std::size_t> signChanges(const Table& t, int sign, const std::vector<std::size_t>& rows) {
  std::vector<std::size_t> out;
  for (std::size_t i = 1; i < rows.size(); ++i)
    if (number(t.rows[rows[i]][std::size_t(sign)]) * number(t.rows[rows[i - 1]][std::size_t(sign)]) < 0) out.push_back(rows[i]);
  return out;
}

}  // namespace

std::vector<Figure> levelOneFigures(const FigureInput& in) {
  using namespace tables::level1_listing;
  std::vector<Figure> out;
  for (const Table* tp : in.results.tablesOf(spec())) {
    const Table& t = *tp;
    if (t.rows.empty()) continue;
    const auto spacing = in.results.settings.find("level1_listing.spacing");
    const bool geometric = spacing == in.results.settings.end() || spacing->second != "linear";
    const bool sync = t.title.find("synchronous") != std::string::npos && t.title.find("asynchronous") == std::string::npos;
    const int x = requireColumn(t, sync ? Speed : Frequency), sp = requireColumn(t, Speed);
    Figure f{figureName("level1_listing", t), std::string("Level I end determinants") + (sync ? " (synchronous)" : ""),
             axisLabel(t.columns[std::size_t(x)]), "log10 |D| [-]", false, false, false, {}, {},
             "Magnitude of the end determinants of the rotor on its nominal springs; triangles: sign changes "
             "(a root lies between the marked point and the one before it)."};
    f.logx = geometric;
    const auto groups = sync ? RowGroups{{"", allRows(t)}} : groupRows(t, {sp});
    int lt = 0;
    for (const auto& [key, g] : groups) {
      const std::string at = sync ? "" : " at " + key + " rpm";
      for (const bool plus : {true, false}) {
        const std::string d = plus ? "D+" : "D-";
        const int lg = requireColumn(t, plus ? DPlusLog : DMinusLog), sg = requireColumn(t, plus ? DPlusSign : DMinusSign);
        const std::string colour = " lt " + std::to_string(lt++ % 8 + 1);
        f.series.push_back(tableSeries(d + at, t, x, lg, g, "linespoints lw 2 pt 7 ps 0.5" + colour));
        const auto ch = signChanges(t, sg, g);
        if (!ch.empty()) f.series.push_back(tableSeries(d + " sign change" + at, t, x, lg, ch, "points pt 9 ps 2" + colour));
      }
    }
    out.push_back(f);
  }
  return out;
}

}  // namespace whirl::rotor_figures
