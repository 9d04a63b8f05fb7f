#include "figures/FigureWriter.hpp"

#include <filesystem>

#include "whirl/core/Error.hpp"
#include "whirl/io/ModelReader.hpp"

namespace whirl::app {

namespace fs = std::filesystem;

std::unique_ptr<RotorModel> readRunModel(const RunRecord& r, std::vector<std::string>& notes) {
  const auto kind = r.info.find("model_kind");
  if (kind != r.info.end() && kind->second != "rotor") return nullptr;
  const auto file = r.info.find("model_file");
  if (file == r.info.end() || file->second.empty()) {
    notes.push_back("the run names no model file; no rotor drawing or bearing markers");
    return nullptr;
  }
  try {
    return std::make_unique<RotorModel>(readModelFile(file->second));
  } catch (const std::exception& e) {
    notes.push_back("model file '" + file->second + "' could not be read (" + e.what() +
                    "); no rotor drawing or bearing markers");
    return nullptr;
  }
}

FigureRun writeFigures(const RunRecord& r, const std::string& results_dir, const GnuplotOptions& options) {
  FigureRun run;
  run.model = readRunModel(r, run.notes);
  const auto units = r.info.find("output_units");
  const Units out = units != r.info.end() ? Units(Units::parse(units->second)) : Units(UnitSystem::SI);
  const FigureContext context{r, run.model.get(), out};
  const std::vector<Figure> figures = allFigures(context);
  if (figures.empty()) return run;
  try {
    findGnuplot(options);
  } catch (const GnuplotMissing& e) {
    run.gnuplot_missing = true;
    run.notes.push_back(std::string("no figures drawn: ") + e.what());
    return run;
  }
  const std::string dir = (fs::path(results_dir) / "figures").string();
  for (const auto& f : figures) run.figures.push_back({f, renderFigure(f, dir, options)});
  return run;
}

}  // namespace whirl::app
