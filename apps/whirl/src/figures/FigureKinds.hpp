#pragma once
/// @file FigureKinds.hpp
/// The figure kinds: each turns the tables of one analysis (if the run has them) into
/// Figures. One kind per source file (CampbellFigure.cpp, ModeShapeFigure.cpp, ...); this
/// list is the only place that knows them all.
#include <string>
#include <vector>

#include "ResultTable.hpp"
#include "figures/Figure.hpp"
#include "whirl/core/Units.hpp"
#include "whirl/rotor/RotorModel.hpp"

namespace whirl::app {

struct FigureContext {
  const RunRecord& results;
  const RotorModel* model = nullptr;  ///< for bearing and disk markers (rotor runs; may be absent)
  Units out;                          ///< the run's output units
};

using FigureMaker = std::vector<Figure> (*)(const FigureContext&);

struct FigureKind {
  const char* name;  ///< e.g. "campbell"
  FigureMaker make;
};

std::vector<Figure> campbellFigures(const FigureContext&);
std::vector<Figure> modeShapeFigures(const FigureContext&);
std::vector<Figure> torsionFigures(const FigureContext&);
std::vector<Figure> responseFigures(const FigureContext&);
std::vector<Figure> stabilityFigures(const FigureContext&);
std::vector<Figure> determinantFigures(const FigureContext&);
std::vector<Figure> isolatorFigures(const FigureContext&);
std::vector<Figure> compareFigures(const FigureContext&);

const std::vector<FigureKind>& figureKinds();

/// Every figure the run's tables allow, in the order of figureKinds().
std::vector<Figure> allFigures(const FigureContext& c);

}  // namespace whirl::app
