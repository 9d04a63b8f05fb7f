// EigenStrategy contract (whirl/search/EigenStrategy.hpp) over every registered search key, on
// characteristic functions with known roots: products of (x - r_i) carried as WideReal far
// beyond the range of a double, with and without an exact root count (offset by a constant,
// as a Wittrick-Williams count is), and sin x. For every strategy and function:
// - roots ascending, inside the window [grid.front(), grid.back()], and f evaluated only there;
// - every root found is a true root, found once, within its stated error (`error_factor`
//   times the estimate, default 10, of the case), and the estimate is no wider than its
//   grid interval;
// - every true root in the window is found, or the strategy warns (a grid too coarse for
//   close roots, a root on a grid point, a two-point grid): never a silent miss where the
//   function offers a count; without a count, on a grid that resolves every root, all are
//   found without a warning.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "ContractSupport.hpp"
#include "whirl/search/Grid.hpp"

using namespace whirl;
using whirl::contract::Case;

namespace {

constexpr double kPi = 3.14159265358979323846;

/// A function with known roots; records every evaluation outside the window.
class KnownRoots : public CharacteristicFunction {
 public:
  KnownRoots(std::vector<double> roots, bool counted, long offset = 0)
      : roots_(std::move(roots)), counted_(counted), offset_(offset) {}
  void window(double lo, double hi) const {
    lo_ = lo;
    hi_ = hi;
  }
  WideReal value(double x) const override {
    note(x);
    WideReal w(1.0);
    for (double r : roots_) w *= (x - r) * 1e150;  // |f| ~ 1e1000 and beyond
    return w;
  }
  std::optional<RootCount> rootsBelow(double x) const override {
    note(x);
    if (!counted_) return std::nullopt;
    long n = offset_;
    for (double r : roots_) n += r < x ? 1 : 0;
    return RootCount{n, true};
  }
  std::vector<double> rootsIn(double lo, double hi) const {
    std::vector<double> out;
    for (double r : roots_)
      if (r >= lo && r <= hi) out.push_back(r);
    std::sort(out.begin(), out.end());
    return out;
  }
  bool counted() const { return counted_; }
  const std::vector<double>& outside() const { return outside_; }

 protected:
  void note(double x) const {
    if (x < lo_ || x > hi_) outside_.push_back(x);
  }
  std::vector<double> roots_;
  bool counted_;
  long offset_;
  mutable double lo_ = -INFINITY, hi_ = INFINITY;
  mutable std::vector<double> outside_;
};

/// sin x, with the count floor(x / pi).
class Sine final : public KnownRoots {
 public:
  Sine(double hi, bool counted) : KnownRoots({}, counted) {
    for (int k = 1; k * kPi <= hi + 1.0; ++k) roots_.push_back(k * kPi);
  }
  WideReal value(double x) const override {
    note(x);
    return WideReal(std::sin(x));
  }
  std::optional<RootCount> rootsBelow(double x) const override {
    note(x);
    if (!counted_) return std::nullopt;
    return RootCount{long(std::floor(x / kPi)), true};
  }
};

struct Problem {
  std::string name;
  std::shared_ptr<KnownRoots> f;
  std::vector<double> grid;
  bool resolvable = true;  ///< every root alone in a grid interval with a sign change: no miss, no warning
};

std::vector<double> linear(double lo, double hi, int n) { return makeGrid(lo, hi, n, GridSpacing::Linear); }

std::vector<Problem> problems() {
  const std::vector<double> simple = {0.4, 1.3, 2.2, 3.7, 5.1, 6.05, 8.4, 9.9, 10.7};  // 0.4, 10.7 outside
  std::vector<Problem> p;
  p.push_back({"simple roots, counted", std::make_shared<KnownRoots>(simple, true, 5), linear(1, 10, 61)});
  p.push_back({"simple roots, no count", std::make_shared<KnownRoots>(simple, false), linear(1, 10, 61)});
  p.push_back({"simple roots, negative count offset", std::make_shared<KnownRoots>(simple, true, -1000),
               makeGrid(1, 10, 80, GridSpacing::Geometric)});
  p.push_back({"sin x, counted", std::make_shared<Sine>(20.0, true), linear(0.5, 20, 120)});
  p.push_back({"sin x, no count", std::make_shared<Sine>(20.0, false), linear(0.5, 20, 120)});
  p.push_back({"no root in the window", std::make_shared<KnownRoots>(std::vector<double>{0.5, 12.0}, true), linear(1, 10, 20)});
  // harder grids: the strategy finds every root or says what it could not resolve
  p.push_back({"close pair inside one interval, counted",
               std::make_shared<KnownRoots>(std::vector<double>{2.0, 4.5, 4.5004, 7.3}, true), linear(1, 10, 10), false});
  p.push_back({"twelve roots on six points, counted",
               std::make_shared<KnownRoots>(std::vector<double>{1.5, 2.1, 2.8, 3.3, 4.0, 4.6, 5.5, 6.1, 6.9, 7.7, 8.2, 9.6}, true),
               linear(1, 10, 6), false});
  p.push_back({"root on a grid point, counted",
               std::make_shared<KnownRoots>(std::vector<double>{3.0, 6.55}, true), linear(1, 10, 19), false});
  p.push_back({"two-point grid, counted",
               std::make_shared<KnownRoots>(std::vector<double>{2.5, 5.0, 8.0}, true), std::vector<double>{1.0, 10.0}, false});
  return p;
}

std::string listed(const std::vector<std::string>& w) {
  std::string s;
  for (const auto& x : w) s += "\n  warning: " + x;
  return s;
}

class SearchContract : public ::testing::TestWithParam<Case> {};

}  // namespace

TEST_P(SearchContract, EveryRootOnceWithinItsErrorInsideTheWindow) {
  const Case& c = GetParam();
  ASSERT_TRUE(c.registered) << c.file << ": search case for '" << c.key << "', which is not registered";
  const auto strategy = contract::make<EigenStrategy>(c);
  const double factor = c.real("error_factor", 10.0);
  for (const Problem& p : problems()) {
    SCOPED_TRACE(p.name);
    const double lo = p.grid.front(), hi = p.grid.back();
    p.f->window(lo, hi);
    const SearchResult r = strategy->findRoots(*p.f, p.grid);
    EXPECT_TRUE(p.f->outside().empty()) << "evaluated outside the window [" << lo << ", " << hi << "] at "
                                        << p.f->outside().front();
    const std::vector<double> truth = p.f->rootsIn(lo, hi);
    std::vector<int> found(truth.size(), 0);
    for (std::size_t i = 0; i < r.roots.size(); ++i) {
      const Root& root = r.roots[i];
      if (i > 0) {
        EXPECT_LE(r.roots[i - 1].x, root.x) << "roots not ascending";
      }
      EXPECT_TRUE(root.x >= lo && root.x <= hi) << "root " << root.x << " outside the window";
      EXPECT_TRUE(std::isfinite(root.error_estimate) && root.error_estimate >= 0.0) << "root " << root.x;
      // the nearest true root
      std::size_t k = 0;
      for (std::size_t j = 1; j < truth.size(); ++j)
        if (std::fabs(truth[j] - root.x) < std::fabs(truth[k] - root.x)) k = j;
      ASSERT_FALSE(truth.empty()) << "reported root " << root.x << " in a window without one";
      const double err = std::fabs(root.x - truth[k]);
      EXPECT_LE(err, std::max(factor * root.error_estimate, 1e-12 * std::fabs(truth[k])))
          << "root " << truth[k] << " found at " << root.x << " with error estimate " << root.error_estimate;
      // the estimate is no wider than the grid interval holding the root
      const auto up = std::upper_bound(p.grid.begin(), p.grid.end(), truth[k]);
      const double width = up == p.grid.end() || up == p.grid.begin() ? hi - lo : *up - *(up - 1);
      EXPECT_LE(root.error_estimate, width) << "root " << root.x;
      ++found[k];
    }
    long missed = 0;
    for (std::size_t j = 0; j < truth.size(); ++j) {
      EXPECT_LE(found[j], 1) << "root " << truth[j] << " reported " << found[j] << " times" << listed(r.warnings);
      missed += found[j] == 0 ? 1 : 0;
    }
    if (p.resolvable) {
      EXPECT_EQ(missed, 0) << listed(r.warnings);
      EXPECT_TRUE(r.warnings.empty()) << listed(r.warnings);
    } else if (p.f->counted() && missed > 0) {
      EXPECT_FALSE(r.warnings.empty()) << missed << " of " << truth.size() << " roots missed without a warning";
    }
  }
}

TEST_P(SearchContract, TheSameRootsEveryTime) {
  const Case& c = GetParam();
  if (!c.registered) GTEST_SKIP();
  const auto strategy = contract::make<EigenStrategy>(c);
  for (const Problem& p : problems()) {
    const SearchResult a = strategy->findRoots(*p.f, p.grid), b = strategy->findRoots(*p.f, p.grid);
    ASSERT_EQ(a.roots.size(), b.roots.size()) << p.name;
    for (std::size_t i = 0; i < a.roots.size(); ++i) EXPECT_EQ(a.roots[i].x, b.roots[i].x) << p.name;
  }
}

INSTANTIATE_TEST_SUITE_P(Searches, SearchContract, ::testing::ValuesIn(contract::casesFor<EigenStrategy>("search")),
                         [](const ::testing::TestParamInfo<Case>& i) { return i.param.label; });
