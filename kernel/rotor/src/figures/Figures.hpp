#pragma once
// The figures of the rotor analyses (not installed): one maker per analysis, registered with
// it (AnalysisInfo::figures), each drawing the tables of that analysis (all its instances).
#include <vector>

#include "whirl/analysis/Analysis.hpp"
#include "whirl/analysis/FigureTools.hpp"

namespace whirl::rotor_figures {

std::vector<Figure> naturalFrequencyFigures(const FigureInput& in);
std::vector<Figure> criticalSpeedFigures(const FigureInput& in);
std::vector<Figure> campbellFigures(const FigureInput& in);
std::vector<Figure> torsionalFrequencyFigures(const FigureInput& in);
std::vector<Figure> torsionalResponseFigures(const FigureInput& in);
std::vector<Figure> holzerFigures(const FigureInput& in);
std::vector<Figure> levelOneFigures(const FigureInput& in);
std::vector<Figure> unbalanceFigures(const FigureInput& in);
std::vector<Figure> asynchronousResponseFigures(const FigureInput& in);
std::vector<Figure> dampedModeFigures(const FigureInput& in);
std::vector<Figure> dampedCriticalSpeedFigures(const FigureInput& in);

/// Bearings and supports as labelled vertical lines, disks as squares on the axis.
void addRotorMarkers(Figure& f, const FigureInput& in);

}  // namespace whirl::rotor_figures
