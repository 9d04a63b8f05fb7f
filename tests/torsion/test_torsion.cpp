// Torsional vibration (spec Sec. 4): natural frequencies, Holzer listing, mobility and mode
// shapes against closed forms evaluated here, independently of the kernel.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "TestSupport.hpp"
#include "whirl/rotor/TorsionalModes.hpp"
#include "whirl/core/Error.hpp"

using namespace whirl;
using whirl::test::kPi;

namespace {

constexpr double E = 2.1e11, G = 8.1e10, RHO = 7850.0;
const double C = std::sqrt(G / RHO);  // torsional wave speed of a solid (or equal-diameter) shaft

double polar(double d, double di = 0.0) { return kPi / 32.0 * (std::pow(d, 4) - std::pow(di, 4)); }

std::unique_ptr<ElementTransfer> exact() { return test::element("euler_distributed"); }

std::vector<double> frequencies(const RotorModel& m, const ElementTransfer& el, double lo, double hi,
                                int points = 40, const std::string& method = "newton") {
  auto s = test::search(method);
  TorsionalFrequencyRequest rq;
  rq.nu_min = lo;
  rq.nu_max = hi;
  rq.points = points;
  rq.shapes = false;
  std::vector<double> out;
  for (const auto& mode : torsionalFrequencies(m, el, *s, rq)) out.push_back(mode.frequency);
  return out;
}

/// Shaft of segments (length, diameter), massless if requested, with disks of polar inertia.
RotorModel chain(const std::vector<std::pair<double, double>>& segments, const std::vector<double>& disks,
                 bool massless) {
  RotorModel m;
  m.name = "chain";
  m.materials.push_back(Material{"steel", RHO, E, G, 0});
  for (const auto& [len, d] : segments) m.segments.push_back(Segment{len, d, 0.0, massless ? 0.0 : d, 0.0});
  for (std::size_t i = 0; i < disks.size(); ++i)
    if (disks[i] > 0.0) m.bodies.push_back(RigidBody{"disk", int(i), 1.0, disks[i], 0.5 * disks[i], 0.0});
  return m;
}

/// Bisection roots of g on (lo, hi) sampled at n points.
template <class F>
std::vector<double> rootsOf(F g, double lo, double hi, int n = 4000) {
  std::vector<double> out;
  double a = lo, ga = g(lo);
  for (int i = 1; i <= n; ++i) {
    const double b = lo + (hi - lo) * i / n, gb = g(b);
    if ((ga < 0) != (gb < 0)) {
      double x0 = a, x1 = b, g0 = ga;
      for (int it = 0; it < 200; ++it) {
        const double xm = 0.5 * (x0 + x1), gm = g(xm);
        if ((gm < 0) == (g0 < 0)) {
          x0 = xm;
          g0 = gm;
        } else {
          x1 = xm;
        }
      }
      out.push_back(0.5 * (x0 + x1));
    }
    a = b;
    ga = gb;
  }
  return out;
}

/// The seed's Holzer chain (spec Sec. 4.1-4.3) written out here with the closed-form uniform
/// shaft field: start (phi, T) = start at the left end; at every station T += (k - nu^2 I) phi;
/// across each segment the exact rotation by a = nu L / c.
double holzerChain(const std::vector<std::pair<double, double>>& segments, const std::vector<double>& inertia,
                   const std::vector<double>& springs, bool massless, double nu, Vector2d start) {
  Vector2d t = start;
  for (std::size_t st = 0; st <= segments.size(); ++st) {
    t(1) += (springs[st] - nu * nu * inertia[st]) * t(0);
    if (st == segments.size()) break;
    const double L = segments[st].first, GJ = G * polar(segments[st].second);
    Matrix2d F;
    if (massless) {
      F << 1.0, L / GJ, 0.0, 1.0;
    } else {
      const double k = nu / C, a = k * L;
      F << std::cos(a), std::sin(a) / (GJ * k), -GJ * k * std::sin(a), std::cos(a);
    }
    t = F * t;
  }
  return t(1);
}

}  // namespace

// Free-free uniform shaft: f_n = n c / (2L), omega_n = n pi c / L; solid and hollow (equal
// stiffness and mass diameters), one and seven segments.
TEST(Torsion, FreeFreeUniformShaftExact) {
  const double L = 1.5;
  for (double inner : {0.0, 0.05}) {
    for (int n : {1, 7}) {
      RotorModel m = test::uniformShaft(L, 0.08, n, E, RHO, G);
      for (auto& s : m.segments) s.inner_diameter = s.mass_inner_diameter = inner;
      const auto f = frequencies(m, *exact(), 1.0, 5.2 * kPi * C / L);
      ASSERT_EQ(f.size(), 5u) << n;
      for (int k = 1; k <= 5; ++k)
        EXPECT_NEAR(f[std::size_t(k - 1)] / (k * kPi * C / L), 1.0, 1e-10) << "segments " << n << " mode " << k;
    }
  }
}

// The seed's spline search on the same shaft, grid ratio about 1.03: within its accuracy.
TEST(Torsion, SplineSearchAgreesWithinItsAccuracy) {
  const double L = 1.5, w1 = kPi * C / L;
  const RotorModel m = test::uniformShaft(L, 0.08, 3, E, RHO, G);
  const auto f = frequencies(m, *exact(), 0.5 * w1, 4.2 * w1, 70, "spline");
  ASSERT_EQ(f.size(), 4u);
  for (int k = 1; k <= 4; ++k) EXPECT_NEAR(f[std::size_t(k - 1)] / (k * w1), 1.0, 1e-3) << k;
}

// Two disks on a massless shaft: omega^2 = k (I1 + I2) / (I1 I2), k = G J / L, with both
// elements (the lumped one is exact without shaft inertia).
TEST(Torsion, TwoDiskMasslessShaftClosedForm) {
  const double L = 0.6, d = 0.03, I1 = 0.8, I2 = 0.3;
  const RotorModel m = chain({{L, d}}, {I1, I2}, true);
  const double k = G * polar(d) / L, w = std::sqrt(k * (I1 + I2) / (I1 * I2));
  for (const std::string key : {"euler_distributed", "myklestad_lumped"}) {
    const auto f = frequencies(m, *test::element(key), 1.0, 3.0 * w);
    ASSERT_EQ(f.size(), 1u) << key;
    EXPECT_NEAR(f[0] / w, 1.0, 1e-10) << key;
  }
}

// Two disks at the ends of a massive shaft: the exact 2x2 dynamic stiffness
// [[Z cot a - w^2 I1, -Z / sin a], [-Z / sin a, Z cot a - w^2 I2]], Z = GJ w / c, a = w L / c,
// has the determinant h / sin a with h = sin a (w^4 I1 I2 - Z^2) - Z w^2 (I1 + I2) cos a
// (no poles); its zeros are found here by bisection.
TEST(Torsion, TwoDiskMassiveShaftTranscendental) {
  const double L = 0.9, d = 0.05, I1 = 0.05, I2 = 0.02;
  const RotorModel m = chain({{L / 3, d}, {L / 3, d}, {L / 3, d}}, {I1, 0, 0, I2}, false);
  const double GJ = G * polar(d);
  auto g = [&](double w) {
    const double Z = GJ * w / C, a = w * L / C;
    return std::sin(a) * (w * w * w * w * I1 * I2 - Z * Z) - Z * w * w * (I1 + I2) * std::cos(a);
  };
  const double top = 3.0 * kPi * C / L;
  const auto ref = rootsOf(g, 1.0, top, 20000);
  ASSERT_GE(ref.size(), 3u);
  const auto f = frequencies(m, *exact(), 1.0, top);
  ASSERT_EQ(f.size(), ref.size());
  for (std::size_t i = 0; i < ref.size(); ++i) EXPECT_NEAR(f[i] / ref[i], 1.0, 1e-10) << "mode " << i + 1;
}

// The three-inertia Holzer textbook system (massless shafts k1, k2; inertias I1, I2, I3):
// omega^2 are the roots of I1 I2 I3 x^2 - (k1 I3 (I1 + I2) + k2 I1 (I2 + I3)) x
// + k1 k2 (I1 + I2 + I3) = 0; the listing is the hand Holzer table phi1 = 1, T1 = -w^2 I1,
// phi2 = phi1 + T1/k1, T2 = T1 - w^2 I2 phi2, phi3 = phi2 + T2/k2, H = T2 - w^2 I3 phi3.
TEST(Torsion, ThreeInertiaHolzerTextbookCase) {
  const double I1 = 1.2, I2 = 0.5, I3 = 0.9;
  const std::vector<std::pair<double, double>> segs = {{0.4, 0.04}, {0.5, 0.03}};
  const RotorModel m = chain(segs, {I1, I2, I3}, true);
  const double k1 = G * polar(0.04) / 0.4, k2 = G * polar(0.03) / 0.5;
  const double a = I1 * I2 * I3, b = -(k1 * I3 * (I1 + I2) + k2 * I1 * (I2 + I3)), c = k1 * k2 * (I1 + I2 + I3);
  const double disc = std::sqrt(b * b - 4 * a * c);
  const double w1 = std::sqrt((-b - disc) / (2 * a)), w2 = std::sqrt((-b + disc) / (2 * a));
  const auto f = frequencies(m, *exact(), 1.0, 2.0 * w2);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_NEAR(f[0] / w1, 1.0, 1e-10);
  EXPECT_NEAR(f[1] / w2, 1.0, 1e-10);

  const auto grid = makeGrid(0.2 * w1, 2.0 * w2, 37, GridSpacing::Geometric);
  const auto listing = holzerListing(m, *exact(), grid);
  ASSERT_EQ(listing.size(), grid.size());
  int changes = 0;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const double w = grid[i], w2s = w * w;
    const double T1 = -w2s * I1, phi2 = 1.0 + T1 / k1, T2 = T1 - w2s * I2 * phi2, phi3 = phi2 + T2 / k2;
    const double H = T2 - w2s * I3 * phi3;
    const double scale = w2s * (I1 + I2 + I3);
    EXPECT_NEAR(listing[i].end_torque, H, 1e-11 * scale) << "at " << w;
    if (listing[i].sign_change) {
      ++changes;
      const bool brackets = (grid[i - 1] < w1 && w1 < w) || (grid[i - 1] < w2 && w2 < w);
      EXPECT_TRUE(brackets) << "sign change in [" << grid[i - 1] << ", " << w << "]";
    }
  }
  EXPECT_EQ(changes, 2);
  EXPECT_LT(listing.front().end_torque, 0.0);  // mass-like below the first mode
}

// Ground: a twist constraint (fixed-free: (2n-1) pi c / 2L; fixed-fixed: n pi c / L), and a
// torsional spring k_g at the free left end of a uniform shaft: kL tan(kL) = k_g L / GJ.
TEST(Torsion, SpringsAndTwistConstraints) {
  const double L = 1.1, d = 0.06, GJ = G * polar(d);
  RotorModel ff = test::uniformShaft(L, d, 4, E, RHO, G);
  ff.constraints.push_back(Constraint{0, false, false, true});
  auto f = frequencies(ff, *exact(), 1.0, 7.2 * kPi * C / (2 * L));
  ASSERT_EQ(f.size(), 4u);
  for (int n = 1; n <= 4; ++n) EXPECT_NEAR(f[std::size_t(n - 1)] / ((2 * n - 1) * kPi * C / (2 * L)), 1.0, 1e-10);

  RotorModel cc = ff;
  cc.constraints.push_back(Constraint{4, true, false, true});
  f = frequencies(cc, *exact(), 1.0, 3.2 * kPi * C / L);
  ASSERT_EQ(f.size(), 3u);
  for (int n = 1; n <= 3; ++n) EXPECT_NEAR(f[std::size_t(n - 1)] / (n * kPi * C / L), 1.0, 1e-10);

  const double kg = 3.0 * GJ / L;
  RotorModel sp = test::uniformShaft(L, d, 4, E, RHO, G);
  sp.torsional_springs.push_back(TorsionalSpring{0, kg});
  const double top = 3.0 * kPi * C / L;
  const auto ref = rootsOf([&](double w) {
    const double x = w * L / C;
    return x * std::sin(x) - kg * L / GJ * std::cos(x);
  }, 1.0, top);
  f = frequencies(sp, *exact(), 1.0, top);
  ASSERT_EQ(f.size(), ref.size());
  ASSERT_GE(f.size(), 3u);
  for (std::size_t i = 0; i < ref.size(); ++i) EXPECT_NEAR(f[i] / ref[i], 1.0, 1e-10) << i;

  // two disks on a massless shaft, spring k_g at disk 1: det([[k + kg - x I1, -k], [-k, k - x I2]]) = 0
  const double I1 = 0.8, I2 = 0.3, Ls = 0.6, ds = 0.03, k = G * polar(ds) / Ls, kg2 = 0.7 * k;
  RotorModel two = chain({{Ls, ds}}, {I1, I2}, true);
  two.torsional_springs.push_back(TorsionalSpring{0, kg2});
  const double qa = I1 * I2, qb = -((k + kg2) * I2 + k * I1), qc = kg2 * k;
  const double qd = std::sqrt(qb * qb - 4 * qa * qc);
  const double x1 = std::sqrt((-qb - qd) / (2 * qa)), x2 = std::sqrt((-qb + qd) / (2 * qa));
  f = frequencies(two, *exact(), 0.1 * x1, 2.0 * x2);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_NEAR(f[0] / x1, 1.0, 1e-10);
  EXPECT_NEAR(f[1] / x2, 1.0, 1e-10);
}

// The listing equals the seed's Holzer chain written out above, on a massive shaft with
// three disks and a spring; with a twist constraint at the left end it equals the chain
// started from (phi, T) = (0, 1). Near 0 a free rotor gives H -> -nu^2 I_total.
TEST(Torsion, HolzerListingEqualsTheTransferChain) {
  const std::vector<std::pair<double, double>> segs = {{0.3, 0.05}, {0.5, 0.04}, {0.4, 0.06}};
  const std::vector<double> I = {0.04, 0.0, 0.09, 0.02};
  std::vector<double> k = {0.0, 0.0, 0.0, 0.0};
  RotorModel m = chain(segs, I, false);
  m.torsional_springs.push_back(TorsionalSpring{2, 4.0e4});
  k[2] = 4.0e4;
  const auto grid = makeGrid(5.0, 3.0e4, 50, GridSpacing::Geometric);
  for (bool fixed : {false, true}) {
    RotorModel mm = m;
    if (fixed) mm.constraints.push_back(Constraint{0, false, false, true});
    const auto listing = holzerListing(mm, *exact(), grid);
    for (std::size_t i = 0; i < grid.size(); ++i) {
      const double H = holzerChain(segs, I, k, false, grid[i], fixed ? Vector2d(0, 1) : Vector2d(1, 0));
      EXPECT_NEAR(listing[i].end_torque / H, 1.0, 1e-9) << "fixed " << fixed << " at " << grid[i];
    }
  }
  // rigid-body limit of the free rotor (no spring)
  const RotorModel free = chain(segs, I, false);
  double total = 0.0;
  for (double x : I) total += x;
  for (const auto& [len, d] : segs) total += RHO * polar(d) * len;
  const double nu = 0.05;
  EXPECT_NEAR(holzerListing(free, *exact(), {nu}).at(0).end_torque / (-nu * nu * total), 1.0, 1e-6);
}

// Sign changes of the listing bracket exactly the natural frequencies found by the search.
TEST(Torsion, HolzerSignChangesAtTheNaturalFrequencies) {
  const RotorModel m = chain({{0.3, 0.05}, {0.5, 0.04}, {0.4, 0.06}}, {0.04, 0.0, 0.09, 0.02}, false);
  const auto grid = makeGrid(20.0, 4.0e4, 60, GridSpacing::Geometric);
  const auto f = frequencies(m, *exact(), grid.front(), grid.back());
  ASSERT_GE(f.size(), 3u);
  const auto listing = holzerListing(m, *exact(), grid);
  for (std::size_t i = 1; i < grid.size(); ++i) {
    int inside = 0;
    for (double w : f) inside += (w > grid[i - 1] && w <= grid[i]) ? 1 : 0;
    EXPECT_EQ(listing[i].sign_change, inside % 2 == 1) << "interval " << i;
  }
}

// Wittrick-Williams: the negative-eigenvalue count is the exact number of modes below nu
// (free-free shaft: the rigid-body root at 0 plus n pi c / L < nu).
TEST(Torsion, RootCountIsExact) {
  const double L = 1.5;
  const RotorModel m = test::uniformShaft(L, 0.08, 5, E, RHO, G);
  const auto el = exact();
  const TorsionalSystem sys(m, *el, 10.0 * kPi * C / L);
  for (double x : {0.3, 0.99, 1.01, 2.5, 4.999, 5.001, 9.7}) {
    TorsionalWorkspace ws;
    EXPECT_EQ(sys.negativeEigenvalues(x * kPi * C / L, ws), 1 + long(std::floor(x))) << x;
  }
}

// Mobility of the two-disk massless shaft: A = (K - w^2 M)^-1 with K = k [[1, -1], [-1, 1]],
// M = diag(I1, I2), by the 2x2 inverse; symmetric.
TEST(Torsion, MobilityTwoDiskMatchesHandCalculation) {
  const double L = 0.6, d = 0.03, I1 = 0.8, I2 = 0.3;
  RotorModel m = chain({{L, d}}, {I1, I2}, true);
  m.actions.push_back(ActionStation{0, true, false, false});
  m.actions.push_back(ActionStation{1, true, true, false});
  const double k = G * polar(d) / L;
  const std::vector<double> grid = {30.0, 150.0, 700.0, 2500.0};
  const auto resp = torsionalResponse(m, *exact(), grid);
  ASSERT_EQ(resp.size(), grid.size());
  for (std::size_t g = 0; g < grid.size(); ++g) {
    const double w2 = grid[g] * grid[g];
    const double a = k - w2 * I1, b = -k, c = k - w2 * I2, det = a * c - b * b;
    Eigen::Matrix2d A;
    A << c / det, -b / det, -b / det, a / det;
    const Eigen::MatrixXd& got = resp[g].mobility;
    ASSERT_EQ(got.rows(), 2);
    ASSERT_EQ(got.cols(), 2);
    const double scale = A.cwiseAbs().maxCoeff();
    EXPECT_LT((got - A).cwiseAbs().maxCoeff(), 1e-10 * scale) << grid[g];
    EXPECT_LT(std::fabs(got(0, 1) - got(1, 0)), 1e-13 * scale) << grid[g];
  }
}

// Twist along a free-free uniform shaft under a unit torque at an end: phi(z) =
// -cos(k (L - z)) / (GJ k sin kL) for the torque at z = 0 and -cos(k z) / (GJ k sin kL) at
// z = L; the 3x3 mobility (ends and middle) is symmetric. Fixed-free with the torque at the
// free tip: phi(z) = sin(kz) / (GJ k cos kL); a torque at the fixed station gives no twist.
TEST(Torsion, ResponseAlongTheRotorMatchesClosedForm) {
  const double L = 1.2, d = 0.05, GJ = G * polar(d);
  RotorModel m = test::uniformShaft(L, d, 6, E, RHO, G);
  for (int st : {0, 3, 6}) m.actions.push_back(ActionStation{st, true, false, false});
  const std::vector<double> grid = {100.0, 2300.0, 9000.0};
  const auto resp = torsionalResponse(m, *exact(), grid);
  const auto z = m.stationPositions();
  for (std::size_t g = 0; g < grid.size(); ++g) {
    const double k = grid[g] / C, den = GJ * k * std::sin(k * L);
    const auto& r = resp[g];
    ASSERT_EQ(r.load_stations, (std::vector<int>{0, 3, 6}));
    double scale = r.station_twist.cwiseAbs().maxCoeff();
    for (int st = 0; st < 7; ++st) {
      const double zz = z[std::size_t(st)];
      EXPECT_NEAR(r.station_twist(st, 0), -std::cos(k * (L - zz)) / den, 1e-10 * scale) << st;
      EXPECT_NEAR(r.station_twist(st, 2), -std::cos(k * zz) / den, 1e-10 * scale) << st;
    }
    EXPECT_LT((r.mobility - r.mobility.transpose()).cwiseAbs().maxCoeff(), 1e-12 * r.mobility.cwiseAbs().maxCoeff());
  }
  RotorModel fx = test::uniformShaft(L, d, 6, E, RHO, G);
  fx.constraints.push_back(Constraint{0, false, false, true});
  fx.actions.push_back(ActionStation{0, true, false, false});
  fx.actions.push_back(ActionStation{6, true, false, false});
  const auto r2 = torsionalResponse(fx, *exact(), {1500.0});
  const double k = 1500.0 / C;
  for (int st = 0; st < 7; ++st) {
    const double ref = std::sin(k * z[std::size_t(st)]) / (GJ * k * std::cos(k * L));
    EXPECT_NEAR(r2[0].station_twist(st, 1), ref, 1e-10 * std::fabs(1.0 / (GJ * k * std::cos(k * L)))) << st;
    EXPECT_EQ(r2[0].station_twist(st, 0), 0.0) << st;
  }
}

// Mode shapes: free-free cos(n pi z / L) and fixed-free sin((2n-1) pi z / 2L) at every point
// (stations and internal piece ends), normalised to the largest station twist.
TEST(Torsion, ModeShapesMatchClosedForm) {
  const double L = 1.5;
  RotorModel m = test::uniformShaft(L, 0.08, 3, E, RHO, G);
  auto s = test::search("newton");
  const auto el = exact();
  TorsionalFrequencyRequest rq;
  rq.nu_min = 1.0;
  rq.nu_max = 4.2 * kPi * C / L;
  const auto modes = torsionalFrequencies(m, *el, *s, rq);
  ASSERT_EQ(modes.size(), 4u);
  for (const auto& mode : modes) {
    const auto& sh = mode.shape;
    ASSERT_GT(sh.z.size(), 4u);
    double dot = 0.0;
    for (std::size_t p = 0; p < sh.z.size(); ++p) dot += sh.twist[p] * std::cos(mode.number * kPi * sh.z[p] / L);
    const double sign = dot > 0 ? 1.0 : -1.0;
    for (std::size_t p = 0; p < sh.z.size(); ++p)
      EXPECT_NEAR(sign * sh.twist[p], std::cos(mode.number * kPi * sh.z[p] / L), 1e-8) << mode.number << " " << p;
  }
  m.constraints.push_back(Constraint{0, false, false, true});
  rq.nu_max = 5.2 * kPi * C / (2 * L);
  const auto fixed = torsionalFrequencies(m, *el, *s, rq);
  ASSERT_EQ(fixed.size(), 3u);
  for (const auto& mode : fixed) {
    const auto& sh = mode.shape;
    double dot = 0.0;
    for (std::size_t p = 0; p < sh.z.size(); ++p)
      dot += sh.twist[p] * std::sin((2 * mode.number - 1) * kPi * sh.z[p] / (2 * L));
    const double sign = dot > 0 ? 1.0 : -1.0;
    for (std::size_t p = 0; p < sh.z.size(); ++p)
      EXPECT_NEAR(sign * sh.twist[p], std::sin((2 * mode.number - 1) * kPi * sh.z[p] / (2 * L)), 1e-8)
          << mode.number << " " << p;
  }
}

// Bad input: a unit torque at a station without torsional capability, a model without any
// torsional action station, 0 Hz on a free rotor, and element pieces too long for the window.
TEST(Torsion, BadInputGivesClearErrors) {
  RotorModel m = test::uniformShaft(1.2, 0.05, 6, E, RHO, G);
  m.actions.push_back(ActionStation{0, true, false, false});
  m.actions.push_back(ActionStation{3, false, true, true});  // lateral only
  m.actions.push_back(ActionStation{6, true, false, false});
  try {
    torsionalResponse(m, *exact(), {100.0}, {3});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("station 4"), std::string::npos) << w;
    EXPECT_NE(w.find("no torsional capability"), std::string::npos) << w;
    EXPECT_NE(w.find("valid load stations: 1, 7"), std::string::npos) << w;
  }
  RotorModel none = test::uniformShaft(1.2, 0.05, 2, E, RHO, G);
  none.actions.push_back(ActionStation{1, false, true, false});
  EXPECT_THROW(torsionalResponse(none, *exact(), {100.0}), InputError);
  try {
    torsionalResponse(m, *exact(), {0.0, 100.0});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("0 Hz"), std::string::npos) << e.what();
  }
  // grounded, 0 Hz is fine: static twist of a fixed-free shaft under a tip torque = L / GJ
  RotorModel fx = m;
  fx.constraints.push_back(Constraint{0, false, false, true});
  const auto r = torsionalResponse(fx, *exact(), {0.0});
  EXPECT_NEAR(r[0].mobility(1, 1) / (1.2 / (G * polar(0.05))), 1.0, 1e-12);
  // a single piece beyond its clamped-clamped frequency (phase > pi) is refused
  const RotorModel stubby = test::uniformShaft(0.5, 0.3, 1, E, RHO, G);
  const auto coarse = test::element("euler_distributed", test::params({{"max_piece_phase", "4.0"}}));
  EXPECT_THROW(TorsionalSystem(stubby, *coarse, 3.6 * C / 0.5), NumericalError);
}
