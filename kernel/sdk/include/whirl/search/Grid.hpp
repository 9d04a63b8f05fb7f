#pragma once
/// @file Grid.hpp
/// Speed and frequency grids (seed spec Sec. 3.7): n points between lo and hi in geometric
/// progression (the seed's default) or equally spaced.
#include <string>
#include <vector>

#include "whirl/core/Export.hpp"

namespace whirl {

enum class GridSpacing { Geometric, Linear };

WHIRL_API GridSpacing parseGridSpacing(const std::string& text);

/// n >= 2 points, lo < hi (lo > 0 for geometric). InputError otherwise.
WHIRL_API std::vector<double> makeGrid(double lo, double hi, int n, GridSpacing spacing);

}  // namespace whirl
