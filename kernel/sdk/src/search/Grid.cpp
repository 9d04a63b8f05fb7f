#include "whirl/search/Grid.hpp"

#include <cmath>

#include "whirl/core/Error.hpp"

namespace whirl {

GridSpacing parseGridSpacing(const std::string& text) {
  if (text == "geometric") return GridSpacing::Geometric;
  if (text == "linear") return GridSpacing::Linear;
  throw InputError("unknown grid spacing '" + text + "'; valid: geometric, linear");
}

std::vector<double> makeGrid(double lo, double hi, int n, GridSpacing spacing) {
  if (n < 2) throw InputError("a search grid needs at least 2 points, got " + std::to_string(n));
  if (!(hi > lo)) throw InputError("empty window: the upper bound must exceed the lower bound");
  if (spacing == GridSpacing::Geometric && !(lo > 0.0))
    throw InputError("a geometric grid needs a positive lower bound");
  std::vector<double> g(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double t = double(i) / double(n - 1);
    g[std::size_t(i)] = spacing == GridSpacing::Geometric ? lo * std::pow(hi / lo, t) : lo + (hi - lo) * t;
  }
  g.front() = lo;
  g.back() = hi;
  return g;
}

}  // namespace whirl
