// The `spline` search's error estimates against exact roots (issue 16 item 4). Uniform Euler-
// Bernoulli shafts (pinned-pinned, free-free, clamped-free; the distributed element is exact
// for them, so the roots of the characteristic function are the analytic frequencies) are
// searched on many grids: 12-200 points, geometric and linear, 1 Hz to 500-5000 Hz. For every
// root the search reports, the estimate must be at least the actual error, and for most it
// must be within a factor 10 of it. The statistics are printed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "TestSupport.hpp"
#include "whirl/io/ModelReader.hpp"
#include "whirl/search/Grid.hpp"

using namespace whirl;
using whirl::test::kPi;

namespace {

constexpr double kE = 2.1e11, kRho = 7850.0, kD = 0.05;

enum class Ends { PinnedPinned, FreeFree, ClampedFree };

struct Shaft {
  const char* name;
  Ends ends;
  int segments;
  double length = 2.0;
};

/// Roots of cos(x) cosh(x) = -1 (clamped-free beam), x > 0.
double clampedFreeBetaL(int n) {
  long double x = (2.0L * n - 1.0L) * 3.14159265358979323846264338L / 2.0L;
  for (int it = 0; it < 50; ++it) x -= (cosl(x) * coshl(x) + 1.0L) / (-sinl(x) * coshl(x) + cosl(x) * sinhl(x));
  return double(x);
}

/// The analytic natural frequencies [rad/s] below hi.
std::vector<double> exactRoots(const Shaft& s, double hi) {
  const double EI = kE * kPi * std::pow(kD, 4) / 64.0, mu = kRho * kPi * kD * kD / 4.0;
  std::vector<double> out;
  for (int n = 1;; ++n) {
    const double bl = s.ends == Ends::PinnedPinned ? n * kPi
                      : s.ends == Ends::FreeFree   ? test::freeFreeBetaL(n)
                                                   : clampedFreeBetaL(n);
    const double w = bl * bl / (s.length * s.length) * std::sqrt(EI / mu);
    if (w > hi) return out;
    out.push_back(w);
  }
}

RotorModel model(const Shaft& s) {
  RotorModel m = test::uniformShaft(s.length, kD, s.segments, kE, kRho);
  if (s.ends == Ends::PinnedPinned) {
    m.constraints.push_back(Constraint{0, true, false, false});
    m.constraints.push_back(Constraint{s.segments, true, false, false});
  } else if (s.ends == Ends::ClampedFree) {
    m.constraints.push_back(Constraint{0, true, true, false});
  }
  return m;
}

struct Search {
  std::vector<double> grid;
  std::vector<LateralMode> modes;
};

Search search(const Shaft& s, double f_max_hz, int points, GridSpacing spacing, RawParams p = {}) {
  auto el = test::element("euler_distributed", test::params({{"rotary_correction", "false"}}));
  NaturalFrequencyRequest rq;
  rq.speeds = {0.0};
  rq.nu_min = 2 * kPi;
  rq.nu_max = 2 * kPi * f_max_hz;
  rq.points = points;
  rq.spacing = spacing;
  rq.backward = false;
  rq.shapes = false;
  Search out;
  out.grid = makeGrid(rq.nu_min, rq.nu_max, points, spacing);
  out.modes = naturalFrequencies(model(s), *el, {}, *test::search("spline", p), rq);
  return out;
}

/// estimate / actual error of every root, split by the kind of estimate: the reference spread
/// (the grid resolves the root) or the interval bound.
struct Tally {
  std::vector<double> ratio, spread_ratio, bound_ratio;
  int failures = 0;
  void print(const char* what) const {
    auto show = [](const char* name, std::vector<double> r) {
      if (r.empty()) return;
      std::sort(r.begin(), r.end());
      std::printf("  %-17s %6zu roots: estimate/error min %.3g, median %.3g, max %.3g, within 10x %.1f %%\n", name,
                  r.size(), r.front(), r[r.size() / 2], r.back(), 100.0 * within10(r));
    };
    std::printf("%s\n", what);
    show("all", ratio);
    show("reference spread", spread_ratio);
    show("interval bound", bound_ratio);
  }
  static double within10(const std::vector<double>& r) {
    return double(std::count_if(r.begin(), r.end(), [](double q) { return q <= 10.0; })) / double(r.size());
  }
};

/// The distance from r to the far end of its grid interval: the plugin's bound.
double intervalBound(const std::vector<double>& grid, double r) {
  const auto hi = std::upper_bound(grid.begin(), grid.end(), r);
  const std::ptrdiff_t i = std::clamp<std::ptrdiff_t>(hi - grid.begin() - 1, 0, std::ptrdiff_t(grid.size()) - 2);
  return std::max(r - grid[std::size_t(i)], grid[std::size_t(i + 1)] - r);
}

/// Adds the roots of one search to the tally; every estimate must bound the actual error.
void tally(const std::vector<double>& exact, const Search& r, const std::string& label, Tally& t) {
  for (const LateralMode& m : r.modes) {
    ASSERT_FALSE(exact.empty());
    double nearest = exact.front();
    for (double x : exact)
      if (std::fabs(x - m.frequency) < std::fabs(nearest - m.frequency)) nearest = x;
    const double error = std::fabs(m.frequency - nearest);
    if (error <= 1e-11 * nearest) continue;  // at round-off no ratio is meaningful
    const double q = m.error_estimate / error;
    t.ratio.push_back(q);
    (m.error_estimate < intervalBound(r.grid, m.frequency) * (1.0 - 1e-12) ? t.spread_ratio : t.bound_ratio).push_back(q);
    if (m.error_estimate < error) {
      ++t.failures;
      ADD_FAILURE() << label << ": root " << m.frequency / (2 * kPi) << " Hz, exact " << nearest / (2 * kPi)
                    << " Hz, error " << error / (2 * kPi) << " Hz > estimate " << m.error_estimate / (2 * kPi)
                    << " Hz";
    }
  }
}

std::vector<int> pointCounts() {
  std::vector<int> out;
  for (int p = 12; p < 40; p += 2) out.push_back(p);
  for (int p = 40; p < 100; p += 5) out.push_back(p);
  for (int p = 100; p <= 200; p += 20) out.push_back(p);
  return out;
}

const std::vector<Shaft> kShafts = {{"pinned-pinned, 1 segment", Ends::PinnedPinned, 1},
                                    {"pinned-pinned, 3 segments", Ends::PinnedPinned, 3},
                                    {"free-free, 1 segment", Ends::FreeFree, 1},
                                    {"free-free, 5 segments", Ends::FreeFree, 5},
                                    {"clamped-free, 1 segment", Ends::ClampedFree, 1},
                                    {"clamped-free, 4 segments", Ends::ClampedFree, 4}};

Tally survey(const RawParams& p, const std::vector<int>& points) {
  Tally t;
  for (const Shaft& s : kShafts)
    for (double f_max : {500.0, 1000.0, 1500.0, 2000.0, 3000.0, 5000.0})
      for (GridSpacing spacing : {GridSpacing::Geometric, GridSpacing::Linear})
        for (int n : points) {
          const std::string label = std::string(s.name) + ", 1-" + std::to_string(int(f_max)) + " Hz, " +
                                    std::to_string(n) + (spacing == GridSpacing::Linear ? " linear" : " geometric");
          tally(exactRoots(s, 2 * kPi * f_max), search(s, f_max, n, spacing, p), label, t);
        }
  return t;
}

}  // namespace

// The seed's window of 4 points. Every estimate bounds its error. Where the grid resolves the
// root (the estimate is the reference spread) at least 95 % are within 10x of the error
// (observed 97.2 %, smallest ratio 1.8); over all roots, including those of grids too coarse
// for the references (the estimate is then the interval bound), at least 75 % (observed 79.0 %).
TEST(SplineEstimate, BoundsTheErrorOnEveryGridAndIsWithinTenTimesForMost) {
  const Tally t = survey({}, pointCounts());
  t.print("spline window 4, 6 shafts x 6 ranges x 2 spacings x 32 grids (12-200 points):");
  EXPECT_EQ(t.failures, 0);
  ASSERT_GT(t.spread_ratio.size(), 5000u);
  EXPECT_GE(Tally::within10(t.ratio), 0.75);
  EXPECT_GE(Tally::within10(t.spread_ratio), 0.95);
}

// A wider spline window changes the roots, not the references: still a bound on every grid
// (within 10x: observed 82.4 % of all roots, 95.3 % where the grid resolves the root).
TEST(SplineEstimate, BoundsTheErrorWithAWiderWindow) {
  const Tally t = survey(test::params({{"window", "6"}}), {12, 16, 20, 30, 40, 60, 80, 120, 160, 200});
  t.print("spline window 6, 6 shafts x 6 ranges x 2 spacings x 10 grids (12-200 points):");
  EXPECT_EQ(t.failures, 0);
  EXPECT_GE(Tally::within10(t.ratio), 0.75);
}

// The cases of the issue: the old estimate (the spread between the roots of two overlapping
// 4-point windows) was 2x too small for mode 5 of a pinned-pinned shaft on the default 40-point
// grid over 1-2000 Hz and 30x too small for mode 4 on 40 points over 1-1500 Hz. The shaft
// lengths are chosen so that the old estimate failed so (9.95 Hz error, 5.10 Hz estimate; 0.45 %
// error, estimate 29x too small; the test shaft of test_search.cpp: 6.71 Hz, 3.37 Hz). On these
// grids (ratio 1.2, a neighbouring mode less than three intervals away) the references are not
// trusted and the estimate is the interval bound; on a grid 4 times finer it is the reference
// spread, within 10x of the error.
TEST(SplineEstimate, IssueCasesAreBounded) {
  struct Case {
    double length, f_max_hz;
    int points, mode;
    double error_hz;  // the spline's actual error, as observed (tolerance 1 %)
    bool resolved;
  };
  for (const Case& c : {Case{2.3275, 2000.0, 40, 5, 9.954, false}, Case{1.6435, 1500.0, 40, 4, 2.714, false},
                        Case{2.0, 2000.0, 40, 5, 6.712, false}, Case{2.3275, 2000.0, 160, 5, 0.0, true},
                        Case{1.6435, 1500.0, 160, 4, 0.0, true}}) {
    const Shaft s{"pinned-pinned", Ends::PinnedPinned, 1, c.length};
    const Search r = search(s, c.f_max_hz, c.points, GridSpacing::Geometric);
    const std::vector<double> exact = exactRoots(s, r.grid.back());
    ASSERT_GE(r.modes.size(), std::size_t(c.mode));
    const LateralMode& m = r.modes[std::size_t(c.mode - 1)];
    const double error = std::fabs(m.frequency - exact[std::size_t(c.mode - 1)]);
    const double bound = intervalBound(r.grid, m.frequency), estimate = m.error_estimate;
    std::printf("L = %g m, %d points 1-%g Hz: mode %d at %.3f Hz, error %.4g Hz, estimate %.4g Hz"
                " (interval bound %.4g Hz)\n", c.length, c.points, c.f_max_hz, c.mode,
                exact[std::size_t(c.mode - 1)] / (2 * kPi), error / (2 * kPi), estimate / (2 * kPi), bound / (2 * kPi));
    if (!c.resolved) {
      EXPECT_NEAR(error / (2 * kPi), c.error_hz, 0.01 * c.error_hz);
    }
    EXPECT_GE(estimate, error);
    if (c.resolved) {
      EXPECT_LE(estimate, 10.0 * error);
    } else {
      EXPECT_NEAR(estimate / bound, 1.0, 1e-12);
    }
  }
}

/// Natural frequencies from 5 to 3000 Hz at one speed, both senses.
NaturalFrequencyRequest request(double rpm, int points, GridSpacing spacing) {
  NaturalFrequencyRequest rq;
  rq.speeds = std::vector<double>(1, rpm * 2 * kPi / 60);
  rq.nu_min = 2 * kPi * 5;
  rq.nu_max = 2 * kPi * 3000;
  rq.points = points;
  rq.spacing = spacing;
  rq.shapes = false;
  return rq;
}

// Rotors with disks, bearings and gyroscopic coupling (forward whirl at speed: the root count is
// only a lower bound there), against `newton` on a 400-point grid (roots to 1e-12): every
// estimate bounds the error. (With a margin of one root-free interval on either side instead
// of two, five estimates fail here, e.g. Tonnesen-Lund's 1608 Hz mode at 10000 rpm on 40
// points: 27 Hz error, 13 Hz estimate; and the analytic survey fails.)
TEST(SplineEstimate, BoundsTheErrorOnTheBundledRotors) {
  Tally t;
  for (const char* name : {"tonnesen_lund", "overhung_disk", "jeffcott", "uniform_shaft_flexible"}) {
    const RotorModel m = readModelFile(std::string(WHIRL_SOURCE_DIR) + "/models/" + name + "/model.toml");
    auto bearings = test::makeBearings(m);
    auto el = test::element("euler_distributed");
    for (double rpm : {0.0, 10000.0, 30000.0})
      for (GridSpacing spacing : {GridSpacing::Geometric, GridSpacing::Linear})
        for (int n : {12, 20, 30, 40, 60, 80, 120, 200}) {
          const auto exact = naturalFrequencies(m, *el, bearings.view, *test::search("newton"),
                                                request(rpm, 400, spacing));
          Search r;
          r.grid = makeGrid(2 * kPi * 5, 2 * kPi * 3000, n, spacing);
          r.modes = naturalFrequencies(m, *el, bearings.view, *test::search("spline"), request(rpm, n, spacing));
          for (Whirl sense : {Whirl::Forward, Whirl::Backward}) {
            std::vector<double> roots;
            for (const auto& e : exact)
              if (e.sense == sense) roots.push_back(e.frequency);
            Search one = r;
            one.modes.erase(std::remove_if(one.modes.begin(), one.modes.end(),
                                           [&](const LateralMode& x) { return x.sense != sense; }),
                            one.modes.end());
            const std::string label = std::string(name) + ", " + std::to_string(int(rpm)) + " rpm " +
                                      (sense == Whirl::Forward ? "forward" : "backward") + ", " + std::to_string(n) +
                                      (spacing == GridSpacing::Linear ? " linear" : " geometric");
            tally(roots, one, label, t);
          }
        }
  }
  t.print("bundled rotors, 5-3000 Hz, 0/10000/30000 rpm, forward and backward, 2 spacings x 8 grids:");
  EXPECT_EQ(t.failures, 0);
  ASSERT_GT(t.spread_ratio.size(), 1000u);
}
