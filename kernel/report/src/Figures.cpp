#include "whirl/report/Figures.hpp"

#include <algorithm>
#include <filesystem>

#include "whirl/core/Error.hpp"
#include "whirl/plugin/Guard.hpp"
#include "whirl/plugin/Registry.hpp"
#include "whirl/io/ModelReader.hpp"
#include "whirl/study/compare/Compare.hpp"

namespace whirl::report {

namespace fs = std::filesystem;

std::unique_ptr<RotorModel> readRunModel(const Results& r, std::vector<std::string>& notes) {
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
    notes.push_back("model file '" + file->second + "' could not be read (" + e.what() + "); no rotor drawing or bearing markers");
    return nullptr;
  }
}

Units runUnits(const Results& r, const RotorModel* model) {
  const auto units = r.info.find("output_units");
  const UnitSystem system = units != r.info.end() ? Units::parse(units->second) : UnitSystem::SI;
  if (model) return Units(system, model->units.gravitySI());
  const auto g = r.info.find("gravity");  // an isolated mass records its gravity ("386 in/s^2")
  if (g != r.info.end()) {
    const Units u(system);
    const double v = std::strtod(g->second.c_str(), nullptr);
    if (v > 0.0) return Units(system, u.toSI(Quantity::Acceleration, v));
  }
  return Units(system);
}

std::vector<Figure> allFigures(const Registry& registry, const FigureInput& in) {
  // the analyses whose tables the run holds, in the order of their first table
  std::vector<const AnalysisInfo*> order;
  for (const auto& t : in.results.tables) {
    if (!t.spec) continue;
    for (const auto& key : registry.keys<Analysis>()) {
      const AnalysisInfo& a = registry.info<Analysis>(key);
      if (std::find(a.tables.begin(), a.tables.end(), t.spec) == a.tables.end()) continue;
      if (std::find(order.begin(), order.end(), &a) == order.end()) order.push_back(&a);
    }
  }
  std::vector<Figure> out;
  for (const AnalysisInfo* a : order) {
    if (!a->figures) continue;
    // an analysis from a plugin file: its figure code is guarded like its calls (whirl/plugin/Guard.hpp)
    std::vector<Figure> made =
        a->source == Registry::kBuiltIn
            ? a->figures(in)
            : guard::call([&] { return a->figures(in); },
                          [&] { return "plugin " + a->key + " (" + a->source + ") in the figures of analysis " + a->key; });
    for (auto& f : made) out.push_back(std::move(f));
  }
  for (auto& f : compare::compareFigures(in)) out.push_back(std::move(f));
  return out;
}

FigureRun writeFigures(const Registry& registry, const Results& r, const std::string& results_dir,
                       const GnuplotOptions& options) {
  FigureRun run;
  run.model = readRunModel(r, run.notes);
  const Units out = runUnits(r, run.model.get());
  const FigureInput in{r, out, run.model.get()};
  const std::vector<Figure> figures = allFigures(registry, in);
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

}  // namespace whirl::report
