// The two root searches: agreement, stated accuracy, and root counting in crowded windows.
#include <gtest/gtest.h>

#include "TestSupport.hpp"
#include "whirl/io/ModelReader.hpp"

using namespace whirl;
using whirl::test::kPi;

namespace {

constexpr double kL = 2.0, kD = 0.05, kE = 2.1e11, kRho = 7850.0;

double pinnedOmega(int n) {
  const double EI = kE * kPi * std::pow(kD, 4) / 64.0, mu = kRho * kPi * kD * kD / 4.0;
  return std::pow(n * kPi / kL, 2) * std::sqrt(EI / mu);
}

RotorModel pinned(int segments) {
  RotorModel m = test::uniformShaft(kL, kD, segments, kE, kRho);
  m.constraints.push_back(Constraint{0, true, false, false});
  m.constraints.push_back(Constraint{segments, true, false, false});
  return m;
}

std::vector<LateralMode> search(const RotorModel& m, const std::string& method, double lo, double hi,
                                int points, ModalSearchStats* stats = nullptr, RawParams p = {}) {
  auto el = test::element("euler_distributed", test::params({{"rotary_correction", "false"}}));
  auto s = test::search(method, p);
  NaturalFrequencyRequest rq;
  rq.speeds = {0.0};
  rq.nu_min = lo;
  rq.nu_max = hi;
  rq.points = points;
  rq.backward = false;
  rq.shapes = false;
  return naturalFrequencies(m, *el, {}, *s, rq, stats);
}

}  // namespace

TEST(NewtonSearch, ReachesAnalyticFrequenciesToTenDigits) {
  const auto modes = search(pinned(5), "newton", 0.5 * pinnedOmega(1), 1.05 * pinnedOmega(6), 30);
  ASSERT_EQ(modes.size(), 6u);
  for (int n = 1; n <= 6; ++n) {
    EXPECT_NEAR(modes[n - 1].frequency / pinnedOmega(n), 1.0, 1e-10) << "mode " << n;
    EXPECT_LT(modes[n - 1].error_estimate / modes[n - 1].frequency, 1e-12);
  }
}

// The seed's grid advice (spec Sec. 3.7): consecutive ratio <= 1.10. The seed method (local
// 4-point natural splines through the grid values) is only about second-order accurate in
// the spacing because of the natural end conditions of each local window. Stated accuracy
// (docs/theory.md): relative error <= 2e-3 at ratio 1.10 and <= 5e-4 at ratio 1.05, and
// every root's error estimate bounds its actual error (tests/plugins/test_spline_estimate.cpp).
TEST(SplineSearch, AgreesWithNewtonWithinItsStatedAccuracy) {
  const RotorModel m = pinned(3);
  const double lo = 0.7 * pinnedOmega(1), hi = 1.2 * pinnedOmega(4);
  for (const auto& [ratio, accuracy] : {std::pair{1.10, 2e-3}, std::pair{1.05, 5e-4}}) {
    const int points = int(std::ceil(std::log(hi / lo) / std::log(ratio))) + 1;
    const auto ref = search(m, "newton", lo, hi, points);
    ModalSearchStats stats;
    const auto spl = search(m, "spline", lo, hi, points, &stats);
    ASSERT_EQ(ref.size(), 4u);
    ASSERT_EQ(spl.size(), ref.size());
    EXPECT_TRUE(stats.warnings.empty());
    for (std::size_t i = 0; i < ref.size(); ++i) {
      const double err = std::fabs(spl[i].frequency - ref[i].frequency);
      EXPECT_LT(err / ref[i].frequency, accuracy) << "ratio " << ratio << " mode " << i + 1;
      EXPECT_LE(err, spl[i].error_estimate) << "ratio " << ratio << " mode " << i + 1;
    }
  }
}

// Twelve modes in one window sampled at only 6 points: the Wittrick-Williams count makes
// `newton` split every interval until each root is bracketed alone.
TEST(NewtonSearch, CrowdedWindowMissesNoRootAndCountsNoneTwice) {
  const double lo = 0.5 * pinnedOmega(1), hi = 0.5 * (pinnedOmega(12) + pinnedOmega(13));
  ModalSearchStats stats;
  const auto modes = search(pinned(4), "newton", lo, hi, 6, &stats);
  ASSERT_EQ(modes.size(), 12u);  // independent count: the analytic spectrum (n pi / L)^2 ...
  for (int n = 1; n <= 12; ++n) EXPECT_NEAR(modes[n - 1].frequency / pinnedOmega(n), 1.0, 1e-10) << n;
  EXPECT_TRUE(stats.warnings.empty());
}

// The spline, which never evaluates off the grid, cannot resolve that window; it must say so.
TEST(SplineSearch, ReportsRootsItCannotResolveOnACoarseGrid) {
  const double lo = 0.5 * pinnedOmega(1), hi = 0.5 * (pinnedOmega(12) + pinnedOmega(13));
  ModalSearchStats stats;
  const auto modes = search(pinned(4), "spline", lo, hi, 6, &stats);
  EXPECT_LT(modes.size(), 12u);
  EXPECT_FALSE(stats.warnings.empty());
  bool mentions = false;
  for (const auto& w : stats.warnings) mentions = mentions || w.find("by count") != std::string::npos;
  EXPECT_TRUE(mentions);
}

TEST(Search, BothMethodsGiveTheSameCriticalSpeedsOnTheSampleRotor) {
  const RotorModel m = readModelFile(std::string(WHIRL_SOURCE_DIR) + "/models/tonnesen_lund/model.toml");
  auto bearings = test::makeBearings(m);
  auto el = test::element("euler_distributed");
  CriticalSpeedRequest rq;
  rq.spin_min = 1000 * 2 * kPi / 60;
  rq.spin_max = 30000 * 2 * kPi / 60;
  rq.points = 40;
  rq.shapes = false;
  const auto a = criticalSpeeds(m, *el, bearings.view, *test::search("newton"), rq);
  const auto b = criticalSpeeds(m, *el, bearings.view, *test::search("spline"), rq);
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(b.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_LT(std::fabs(a[i].spin - b[i].spin) / a[i].spin, 2e-3);  // grid ratio 1.09
    EXPECT_LE(std::fabs(a[i].spin - b[i].spin), b[i].error_estimate);
  }
}
