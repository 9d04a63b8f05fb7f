#pragma once
// The figures of the isolated-mass analyses (not installed), registered with them.
#include <vector>

#include "whirl/analysis/Analysis.hpp"

namespace whirl::isolator_figures {

std::vector<Figure> transmissibilityFigures(const FigureInput& in);
std::vector<Figure> randomFigures(const FigureInput& in);
std::vector<Figure> halfSineFigures(const FigureInput& in);
std::vector<Figure> arbitraryFigures(const FigureInput& in);

}  // namespace whirl::isolator_figures
