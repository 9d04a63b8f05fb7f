#pragma once
/// @file Figures.hpp
/// All figures of a run, drawn into RESULTS_DIR/figures/ (SVG, PNG, optionally PDF, plus the
/// .dat/.gp files gnuplot read): the figure makers registered with the analyses whose tables
/// the run holds (AnalysisInfo::figures), and those of a comparison.
#include <memory>
#include <string>
#include <vector>

#include "whirl/analysis/Analysis.hpp"
#include "whirl/plugin/Registry.hpp"
#include "whirl/report/Gnuplot.hpp"
#include "whirl/rotor/RotorModel.hpp"
#include "whirl/core/Export.hpp"

namespace whirl::report {

struct RenderedFigure {
  Figure figure;
  std::vector<std::string> files;  ///< .svg first
};

struct FigureRun {
  std::vector<RenderedFigure> figures;
  std::unique_ptr<RotorModel> model;  ///< read back for markers and the rotor drawing (rotor runs)
  std::vector<std::string> notes;     ///< why something is missing (no gnuplot, model file unreadable)
  bool gnuplot_missing = false;
};

/// Reads the rotor model named in the run's info (model_file), if it is a rotor model and
/// can be read; otherwise a note says why not.
WHIRL_API std::unique_ptr<RotorModel> readRunModel(const Results& r, std::vector<std::string>& notes);

/// The run's output units, with the model's gravity (the rotor model's when it is known, else
/// the gravity the run recorded).
WHIRL_API Units runUnits(const Results& r, const RotorModel* model);

/// Every figure the run's tables allow, by analysis in the order their tables appear.
WHIRL_API std::vector<Figure> allFigures(const Registry& registry, const FigureInput& in);

/// Builds every figure and draws it with gnuplot. If gnuplot is missing, no figure is drawn,
/// `gnuplot_missing` is set and a note says how to fix it.
WHIRL_API FigureRun writeFigures(const Registry& registry, const Results& r, const std::string& results_dir,
                       const GnuplotOptions& options);

}  // namespace whirl::report
