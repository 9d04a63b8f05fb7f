#include "whirl/report/Report.hpp"

#include <filesystem>

#include "whirl/report/Figures.hpp"
#include "whirl/report/HtmlReport.hpp"
#include "whirl/report/ResultsReader.hpp"

namespace whirl::report {

int drawResults(const Registry& registry, const Results& r, const ReportRequest& rq, std::ostream& out, std::ostream& err) {
  const FigureRun figures = writeFigures(registry, r, rq.results_dir, rq.gnuplot);
  for (const auto& n : figures.notes) err << "whirl: " << (figures.gnuplot_missing ? "error: " : "note: ") << n << "\n";
  if (!figures.figures.empty()) {
    out << "Figures written to " << (std::filesystem::path(rq.results_dir) / "figures").string() << "/ (";
    for (std::size_t i = 0; i < figures.figures.size(); ++i) out << (i ? ", " : "") << figures.figures[i].figure.name;
    out << "; .svg" << (rq.gnuplot.png ? ", .png" : "") << (rq.gnuplot.pdf ? ", .pdf" : "") << ")\n";
  }
  if (!rq.html_path.empty()) {
    writeHtmlReport(r, figures, rq.html_path);
    out << "Report written to " << rq.html_path << "\n";
  }
  return figures.gnuplot_missing ? 1 : 0;
}

int drawResultsFolder(const Registry& registry, const ReportRequest& rq, std::ostream& out, std::ostream& err) {
  return drawResults(registry, readResults(rq.results_dir, registry), rq, out, err);
}

}  // namespace whirl::report
