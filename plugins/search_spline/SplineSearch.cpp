#include "SplineSearch.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "whirl/core/Error.hpp"
#include "whirl/linalg/NaturalSpline.hpp"
#include "whirl/search/RootTools.hpp"

namespace whirl::plugins::spline {

namespace {

/// Error estimate of a resolved root = kSafety x the largest distance from the spline root to
/// the reference roots (docs/theory.md Sec. 5). The references (interpolating polynomials of
/// degree 3-5) converge at fourth to sixth order in the spacing, the spline with its natural
/// end conditions at second, so where the grid resolves the root they are much closer to it
/// than the spline root and that distance is nearly the spline's error: the factor 2 allows a
/// reference to err towards the spline root by up to half the spline's error. In
/// tests/plugins/test_spline_estimate.cpp the distance is at least 0.9 times the actual error.
constexpr double kSafety = 2.0;

/// Values of grid points [first, first + n) as doubles scaled by one power of 2 (the values
/// span hundreds of decades).
std::vector<double> scaledValues(const std::vector<WideReal>& v, int first, int n) {
  long shift = std::numeric_limits<long>::min();
  for (int k = first; k < first + n; ++k)
    if (!v[std::size_t(k)].isZero()) shift = std::max(shift, v[std::size_t(k)].exponent);
  if (shift == std::numeric_limits<long>::min()) shift = 0;
  std::vector<double> ys;
  for (int k = first; k < first + n; ++k) ys.push_back(clampedScale(v[std::size_t(k)], shift));
  return ys;
}

/// Roots inside grid interval i of the spline through points [first, first + n).
std::vector<double> windowRoots(const std::vector<double>& x, const std::vector<WideReal>& v,
                                int first, int n, int i) {
  const std::vector<double> xs(x.begin() + first, x.begin() + first + n);
  return NaturalSpline(xs, scaledValues(v, first, n)).roots(i - first);
}

/// The root nearest `near` inside grid interval i of the polynomial of degree n - 1 through
/// grid points [first, first + n) (Newton form in t = (x - x_i) / h); none if it has no root
/// there. The interval is scanned in 64 steps, each sign change refined by Brent's method.
std::optional<double> polynomialRoot(const std::vector<double>& x, const std::vector<WideReal>& v,
                                     int first, int n, int i, double near) {
  const double x0 = x[std::size_t(i)], h = x[std::size_t(i + 1)] - x0;
  std::vector<double> t, c = scaledValues(v, first, n);
  for (int k = first; k < first + n; ++k) t.push_back((x[std::size_t(k)] - x0) / h);
  for (std::size_t j = 1; j < c.size(); ++j)  // divided differences
    for (std::size_t k = c.size() - 1; k >= j; --k) c[k] = (c[k] - c[k - 1]) / (t[k] - t[k - j]);
  auto p = [&](double s) {
    double value = c.back();
    for (int k = n - 2; k >= 0; --k) value = value * (s - t[std::size_t(k)]) + c[std::size_t(k)];
    return value;
  };
  std::optional<double> best;
  constexpr int steps = 64;
  double sa = 0.0, pa = p(0.0);
  for (int k = 1; k <= steps; ++k) {
    const double sb = double(k) / steps, pb = p(sb);
    if (pa == 0.0 || (pa < 0.0) != (pb < 0.0)) {
      const double r = x0 + h * (pa == 0.0 ? sa : brentRoot(p, sa, sb, pa, pb, 1e-14).first);
      if (!best || std::fabs(r - near) < std::fabs(*best - near)) best = r;
    }
    sa = sb;
    pa = pb;
  }
  return best;
}

/// Error estimate of spline root r in grid interval i. `alone` says that i holds one root
/// with a sign change and the two intervals on either side none. Where the grid resolves the
/// root (alone, and the 6 points i-2 .. i+3 inside the grid) the estimate is kSafety times the
/// largest distance from r to the roots of the cubic, quartic and quintic through the grid
/// points i-1 .. i+2, i-2 .. i+2 and i-2 .. i+3; otherwise, or if one of these has no root in
/// the interval, it is the distance from r to the far end of the interval, which bounds the
/// error of the root of a sign-change interval. Never more than that distance.
double errorEstimate(const std::vector<double>& x, const std::vector<WideReal>& v, int i, double r,
                     bool alone) {
  const int n = int(x.size());
  const double bound = std::max(r - x[std::size_t(i)], x[std::size_t(i + 1)] - r);
  if (!alone || i < 2 || i + 4 > n) return bound;
  double spread = 0.0;
  for (const auto& [first, points] : {std::pair{i - 1, 4}, std::pair{i - 2, 5}, std::pair{i - 2, 6}}) {
    const std::optional<double> ref = polynomialRoot(x, v, first, points, i, r);
    if (!ref) return bound;
    spread = std::max(spread, std::fabs(r - *ref));
  }
  return std::min(bound, std::max(kSafety * spread, 4e-16 * std::fabs(r)));
}

/// Grid intervals where a root may be: a sign change (or a zero), and both intervals next to
/// every local minimum of |f| (the spline may dip through zero there: a close pair of roots).
std::vector<int> candidateIntervals(const std::vector<WideReal>& v) {
  const int n = int(v.size());
  auto sign = [&](int k) { return v[std::size_t(k)].sign(); };
  auto mag = [&](int k) { return v[std::size_t(k)].log2Abs(); };
  std::vector<int> out;
  for (int i = 0; i + 1 < n; ++i)
    if (sign(i) * sign(i + 1) < 0 || sign(i) == 0 || (i + 2 == n && sign(i + 1) == 0)) out.push_back(i);
  for (int k = 1; k + 1 < n; ++k) {
    if (sign(k - 1) == sign(k) && sign(k) == sign(k + 1) && sign(k) != 0 && mag(k) <= mag(k - 1) &&
        mag(k) <= mag(k + 1)) {
      out.push_back(k - 1);
      out.push_back(k);
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

/// Roots in every grid interval of the local spline (window of w points) containing it.
std::vector<std::vector<double>> splineRoots(const std::vector<double>& grid, const std::vector<WideReal>& v,
                                             int window) {
  const int n = int(grid.size()), w = std::min(window, n);
  std::vector<std::vector<double>> found(std::size_t(n - 1));
  for (int i : candidateIntervals(v)) {
    const int first = std::clamp(i - (w / 2 - 1), 0, n - w);  // window of w points containing [i, i+1]
    found[std::size_t(i)] = windowRoots(grid, v, first, w, i);
  }
  return found;
}

/// Whether grid interval i holds exactly `roots` roots by every sign the search has: the sign
/// change, the spline's roots and, where it is exact, the independent count.
bool holds(int i, std::size_t roots, const std::vector<WideReal>& v,
           const std::vector<std::vector<double>>& found, const std::vector<std::optional<RootCount>>& counts) {
  if (i < 0 || i + 1 >= int(v.size())) return roots == 0;
  const bool change = v[std::size_t(i)].sign() * v[std::size_t(i + 1)].sign() < 0;
  if (change != (roots % 2 == 1) || found[std::size_t(i)].size() != roots) return false;
  if (counts.empty()) return true;
  const auto& a = counts[std::size_t(i)];
  const auto& b = counts[std::size_t(i + 1)];
  return !a || !b || !a->exact || !b->exact || b->below - a->below == long(roots);
}

/// Warnings for the grid intervals whose independent count differs from the roots found.
std::vector<std::string> countWarnings(const std::vector<double>& grid,
                                       const std::vector<std::optional<RootCount>>& c, const std::vector<Root>& roots) {
  std::vector<std::string> out;
  const int n = int(grid.size());
  for (int i = 0; i + 1 < n; ++i) {
    const auto& a = c[std::size_t(i)];
    const auto& b = c[std::size_t(i + 1)];
    if (!a || !b || !a->exact || !b->exact) continue;
    long found = 0;
    for (const Root& r : roots)
      if (r.x >= grid[std::size_t(i)] && (r.x < grid[std::size_t(i + 1)] || (i + 2 == n && r.x == grid.back())))
        ++found;
    const long counted = b->below - a->below;
    if (found != counted) {
      std::ostringstream os;
      os.precision(10);
      os << "grid interval [" << grid[std::size_t(i)] << ", " << grid[std::size_t(i + 1)] << "] holds "
         << counted << " root(s) by count but the spline found " << found << "; refine the grid";
      out.push_back(os.str());
    }
  }
  return out;
}

}  // namespace

SearchResult SplineSearch::findRoots(const CharacteristicFunction& f,
                                     const std::vector<double>& grid) const {
  const int n = int(grid.size());
  if (n < 2) throw InputError("spline search: the grid needs at least 2 points");
  std::vector<WideReal> v(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) v[std::size_t(k)] = f.value(grid[std::size_t(k)]);
  std::vector<std::optional<RootCount>> counts;
  if (check_count_)
    for (int k = 0; k < n; ++k) counts.push_back(f.rootsBelow(grid[std::size_t(k)]));

  const std::vector<std::vector<double>> found = splineRoots(grid, v, window_);
  SearchResult result;
  for (int i = 0; i + 1 < n; ++i) {
    // resolved: the only root between grid points i-2 and i+3 (the references' span) is in i
    bool alone = holds(i, 1, v, found, counts);
    for (int k = i - 2; k <= i + 2; ++k)
      if (k != i) alone = alone && holds(k, 0, v, found, counts);
    for (double r : found[std::size_t(i)])
      result.roots.push_back(Root{r, errorEstimate(grid, v, i, r, alone)});
  }
  std::sort(result.roots.begin(), result.roots.end(), [](const Root& a, const Root& b) { return a.x < b.x; });
  // a root on a knot is found by both neighbouring intervals
  std::vector<Root> unique;
  for (const Root& r : result.roots) {
    if (!unique.empty() && std::fabs(r.x - unique.back().x) <= 1e-12 * std::fabs(r.x)) continue;
    unique.push_back(r);
  }
  result.roots = unique;
  if (check_count_) result.warnings = countWarnings(grid, counts, result.roots);
  return result;
}

void register_into(Registry& registry) {
  ParamSchema s;
  s.integer("window", 4, "grid points in each local spline (the seed uses 4)", 3, 11);
  s.boolean("check_count", true,
            "also sample the independent root count on the grid and warn where the spline "
            "missed or invented roots");
  registry.add<EigenStrategy>(
      "spline", "the seed's method: roots of local natural cubic splines through the grid values",
      std::move(s), [](const ParamSet& p) {
        return std::make_unique<SplineSearch>(int(p.integer("window")), p.boolean("check_count"));
      });
}

}  // namespace whirl::plugins::spline
