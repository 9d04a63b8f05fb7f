#include "NewtonSearch.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "whirl/core/Error.hpp"
#include "whirl/search/RootTools.hpp"

namespace whirl::plugins::newton {

namespace {

struct Sample {
  double x;
  WideReal f;
  std::optional<RootCount> count;
};

bool opposite(const WideReal& a, const WideReal& b) { return a.sign() * b.sign() < 0; }

/// The value at x and the root count below it. The count is asked first: the function may then
/// reuse its assembly for the value (CharacteristicFunction contract).
Sample sampleAt(const CharacteristicFunction& f, double x) {
  const auto count = f.rootsBelow(x);
  return Sample{x, f.value(x), count};
}

/// The grid's samples. Counts at the two ends first. Exact counts: values on the grid, and
/// interior counts only if the count over the window differs from the number of sign changes
/// (otherwise every sign change holds exactly one root and no interval hides a pair, and the
/// counts are dropped). Counts that are only lower bounds are taken at every grid point.
std::vector<Sample> sampleGrid(const CharacteristicFunction& f, const std::vector<double>& grid) {
  std::vector<Sample> s(grid.size());
  s.front() = sampleAt(f, grid.front());
  s.back() = sampleAt(f, grid.back());
  const bool counted = s.front().count.has_value() && s.back().count.has_value();
  const bool exact_ends = counted && s.front().count->exact && s.back().count->exact;
  for (std::size_t i = 1; i + 1 < grid.size(); ++i)
    s[i] = counted && !exact_ends ? sampleAt(f, grid[i]) : Sample{grid[i], f.value(grid[i]), std::nullopt};
  if (exact_ends) {
    long changes = 0;
    for (std::size_t i = 0; i + 1 < s.size(); ++i) changes += opposite(s[i].f, s[i + 1].f) ? 1 : 0;
    for (const auto& p : s) changes += p.f.isZero() ? 1 : 0;
    if (changes != s.back().count->below - s.front().count->below)
      for (std::size_t i = 1; i + 1 < s.size(); ++i) s[i].count = f.rootsBelow(grid[i]);
    else
      for (auto& p : s) p.count.reset();  // consistent: sign changes alone decide
  }
  return s;
}

struct Interval {
  Sample a, b;
  int depth;
};

/// The roots still to be found in the interval: the count difference if both counts are exact
/// (ignored with a warning if it decreases), else at least one for a sign change; less one for
/// a root on the left end (already reported). <= 0: nothing to look for.
long expectedRoots(const Interval& iv, std::vector<std::string>& warnings) {
  const bool sign_change = opposite(iv.a.f, iv.b.f);
  long expected = sign_change ? 1 : 0;
  if (iv.a.count && iv.b.count) {
    const long d = iv.b.count->below - iv.a.count->below;
    const bool exact = iv.a.count->exact && iv.b.count->exact;
    expected = exact ? d : std::max<long>(std::labs(d), expected);
    if (exact && d < 0) {
      warnings.push_back("root count decreases across an interval; count ignored");
      expected = sign_change ? 1 : 0;
    }
  }
  // a root sits on an end point (already reported): look for more only if counted
  if (iv.a.f.isZero()) --expected;
  return expected;
}

/// The one root of an interval with a sign change: Brent on the values scaled to a common
/// exponent, to the relative tolerance rtol; its uncertainty is half the final bracket (at
/// least the rounding level).
Root refineBracket(const CharacteristicFunction& f, const Interval& iv, double rtol) {
  const long shift = std::max(iv.a.f.exponent, iv.b.f.exponent);
  auto g = [&](double x) { return clampedScale(f.value(x), shift); };
  const double xtol = rtol * std::max(std::fabs(iv.a.x), std::fabs(iv.b.x));
  const auto [x, w] = brentRoot(g, iv.a.x, iv.b.x, clampedScale(iv.a.f, shift), clampedScale(iv.b.f, shift), xtol);
  return Root{x, std::max(0.5 * w, 4e-16 * std::fabs(x))};
}

}  // namespace

SearchResult NewtonSearch::findRoots(const CharacteristicFunction& f,
                                     const std::vector<double>& grid) const {
  if (grid.size() < 2) throw InputError("newton search: the grid needs at least 2 points");
  SearchResult result;
  const std::vector<Sample> s = sampleGrid(f, grid);
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s[i].f.isZero()) result.roots.push_back(Root{s[i].x, 0.0});

  std::vector<Interval> work;
  for (std::size_t i = s.size() - 1; i > 0; --i) work.push_back(Interval{s[i - 1], s[i], 0});
  while (!work.empty()) {
    Interval iv = work.back();
    work.pop_back();
    const long expected = expectedRoots(iv, result.warnings);
    if (expected <= 0) continue;
    const double width = iv.b.x - iv.a.x;
    if (expected == 1 && opposite(iv.a.f, iv.b.f)) {
      result.roots.push_back(refineBracket(f, iv, rtol_));
      continue;
    }
    if (expected == 1 && width <= 1e-14 * std::fabs(iv.b.x)) {  // located to the interval itself
      result.roots.push_back(Root{0.5 * (iv.a.x + iv.b.x), std::max(0.5 * width, 4e-16 * std::fabs(iv.b.x))});
      continue;
    }
    if (iv.depth >= max_splits_ || width <= 1e-14 * std::fabs(iv.b.x)) {
      std::ostringstream os;
      os.precision(12);
      os << expected << " roots counted in [" << iv.a.x << ", " << iv.b.x
         << "] could not be separated (a multiple root); reported " << expected
         << " times at the interval's midpoint";
      result.warnings.push_back(os.str());
      for (long k = 0; k < expected; ++k) result.roots.push_back(Root{0.5 * (iv.a.x + iv.b.x), 0.5 * width});
      continue;
    }
    const Sample mid = sampleAt(f, 0.5 * (iv.a.x + iv.b.x));
    if (mid.f.isZero()) result.roots.push_back(Root{mid.x, 0.0});
    work.push_back(Interval{mid, iv.b, iv.depth + 1});
    work.push_back(Interval{iv.a, mid, iv.depth + 1});
  }
  std::sort(result.roots.begin(), result.roots.end(),
            [](const Root& a, const Root& b) { return a.x < b.x; });
  return result;
}

void register_into(Registry& registry) {
  ParamSchema s;
  s.real("relative_tolerance", 1e-12, Quantity::Dimensionless,
         "bracket width at convergence relative to the root", 1e-16, 1e-2);
  s.integer("max_splits", 60, "bisections allowed to separate counted roots in one interval", 0, 200);
  registry.add<EigenStrategy>(
      "newton",
      "bracketed Newton/secant (Brent) on the characteristic function, with root counting",
      std::move(s), [](const ParamSet& p) {
        return std::make_unique<NewtonSearch>(p.real("relative_tolerance"), int(p.integer("max_splits")));
      });
}

}  // namespace whirl::plugins::newton
