// Fluid-film journal bearings: short-bearing closed form against an independent quadrature
// of the Ocvirk pressure; the stability threshold of a rigid rotor; the Reynolds solver
// against the short- and long-bearing limits, its grid convergence, its default grid (chosen
// from L/D) and its linearisation;
// published finite-bearing data; the shipped tables and their interpolation.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "FluidFilmBearing.hpp"
#include "FluidFilmTable.hpp"
#include "ReynoldsSolver.hpp"
#include "ShortBearing.hpp"
#include "TestSupport.hpp"
#include "whirl/core/CsvReader.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/search/RootTools.hpp"

using namespace whirl;
using namespace whirl::plugins::fluid;
namespace fs = std::filesystem;

namespace {

constexpr double kPi = 3.14159265358979323846;

double relMax(const Matrix2d& a, const Matrix2d& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

/// Ocvirk film force per lambda^3 by midpoint quadrature of the pi-film pressure integral,
/// journal at (ex, ey) moving at (vx, vy) (per omega t), load frame.
Eigen::Vector2d ocvirkForce(double ex, double ey, double vx, double vy) {
  const int n = 200000;
  Eigen::Vector2d F = Eigen::Vector2d::Zero();
  for (int k = 0; k < n; ++k) {
    const double th = (k + 0.5) * 2.0 * kPi / n;
    const double c = std::cos(th), s = std::sin(th);
    const double H = 1.0 - ex * c - ey * s;
    const double G = 6.0 * (ex * s - ey * c) + 12.0 * (-vx * c - vy * s);
    if (G < 0.0) F += (2.0 / 3.0) * G / (H * H * H) * Eigen::Vector2d(c, s) * (2.0 * kPi / n);
  }
  return F;
}

std::string message(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

RawParams journal(const std::string& clearance = "0.00181") {
  // the seed's sample bearing (AFAPL-TR-78-6 Sec. 3.2): C, D, L in inch, 3.349 cP in reyn
  return test::params({{"diameter", "2.468"}, {"length", "0.74"}, {"clearance", clearance},
                       {"viscosity", "4.857e-7"}, {"static_load", "206.66"}});
}

}  // namespace

TEST(ShortBearing, ClosedFormMatchesQuadratureOfOcvirkPressure) {
  for (double eps : {0.1, 0.3, 0.5, 0.7, 0.9}) {
    const FilmCharacteristics f = shortBearing(eps, 0.5);
    // equilibrium: at the closed-form attitude the quadrature force points along -x
    const double ex = eps * std::cos(f.attitude), ey = eps * std::sin(f.attitude);
    const Eigen::Vector2d F = ocvirkForce(ex, ey, 0, 0);
    EXPECT_LT(std::fabs(F.y()) / F.norm(), 1e-8) << eps;
    EXPECT_LT(F.x(), 0.0);
    // S from the quadrature load: S = 2 lambda / (pi |F|), |F| = lambda^3 |F per lambda^3|
    const double lambda = 0.5;
    EXPECT_NEAR(2.0 * lambda / (kPi * lambda * lambda * lambda * F.norm()), f.sommerfeld, 1e-8 * f.sommerfeld);
    // coefficients by central differences of the quadrature force
    const double h = 1e-6;
    Matrix2d K, B;
    for (int j = 0; j < 2; ++j) {
      const double dx = j == 0 ? h : 0, dy = j == 1 ? h : 0;
      const Eigen::Vector2d dk = (ocvirkForce(ex + dx, ey + dy, 0, 0) - ocvirkForce(ex - dx, ey - dy, 0, 0)) / (2 * h);
      const Eigen::Vector2d db = (ocvirkForce(ex, ey, dx, dy) - ocvirkForce(ex, ey, -dx, -dy)) / (2 * h);
      K.col(j) = -dk / F.norm();
      B.col(j) = -db / F.norm();
    }
    // the quadrature differentiates across the moving film boundary: ~1e-5 accuracy
    EXPECT_LT(relMax(f.K, K), 5e-5) << "eps " << eps << "\n" << f.K << "\n" << K;
    EXPECT_LT(relMax(f.B, B), 5e-5) << "eps " << eps << "\n" << f.B << "\n" << B;
    EXPECT_NEAR(f.B(0, 1), f.B(1, 0), 1e-12 * f.B.norm());  // self-adjoint squeeze film
  }
  // inversion of S(eps)
  for (double eps : {0.05, 0.4, 0.95}) EXPECT_NEAR(shortBearingEccentricity(shortBearingSommerfeld(eps, 0.3), 0.3), eps, 1e-10);
}

namespace {
/// Stability threshold of a rigid symmetric rotor (mass m per bearing, W = m g) by Lund's
/// formulas: returns (omega_bar^2 = C omega^2/g, whirl ratio^2) at threshold.
std::pair<double, double> lundThreshold(const FilmCharacteristics& f) {
  const Matrix2d& K = f.K;
  const Matrix2d& B = f.B;
  const double keq = (K(0, 0) * B(1, 1) + K(1, 1) * B(0, 0) - K(0, 1) * B(1, 0) - K(1, 0) * B(0, 1)) /
                     (B(0, 0) + B(1, 1));
  const double g2 = ((K(0, 0) - keq) * (K(1, 1) - keq) - K(0, 1) * K(1, 0)) / (B(0, 0) * B(1, 1) - B(0, 1) * B(1, 0));
  return {keq / g2, g2};
}
/// Largest real part of the eigenvalues of omega_bar^2 x'' + B x' + K x = 0.
double growth(const FilmCharacteristics& f, double wbar2) {
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  A.topRightCorner<2, 2>().setIdentity();
  A.bottomLeftCorner<2, 2>() = -f.K / wbar2;
  A.bottomRightCorner<2, 2>() = -f.B / wbar2;
  return Eigen::EigenSolver<Eigen::Matrix4d>(A).eigenvalues().real().maxCoeff();
}
}  // namespace

TEST(ShortBearing, RigidRotorStabilityThreshold) {
  // 1. at fixed eccentricity: Lund's analytic threshold vs the eigenvalues' sign change
  for (double eps : {0.2, 0.4, 0.6, 0.7}) {
    const FilmCharacteristics f = shortBearing(eps, 0.5);
    const auto [wbar2, ratio2] = lundThreshold(f);
    ASSERT_GT(wbar2, 0.0);
    EXPECT_LT(growth(f, 0.999 * wbar2), 0.0) << eps;
    EXPECT_GT(growth(f, 1.001 * wbar2), 0.0) << eps;
    EXPECT_GT(ratio2, 0.0);
  }
  // light load: the onset whirl frequency tends to half the running speed ("half-frequency whirl")
  EXPECT_NEAR(std::sqrt(lundThreshold(shortBearing(0.01, 0.5)).second), 0.5, 0.01);
  // 2. the short bearing is stable at every speed above eps* where the whirl ratio vanishes;
  // published value eps* = 0.756 (e.g. Childs, Turbomachinery Rotordynamics, 1993, Sec. 3)
  auto ratio2 = [](double e) { return lundThreshold(shortBearing(e, 0.5)).second; };
  const double eps_star = brentRoot(ratio2, 0.6, 0.9, ratio2(0.6), ratio2(0.9), 1e-12).first;
  EXPECT_NEAR(eps_star, 0.756, 0.001) << eps_star;
  // 3. a physical rotor through the plugin: the speed where the rotor's eigenvalues cross
  // matches the analytic threshold (eps follows the speed through S)
  auto bearing = test::registry().make<BearingImpedance>("short_bearing", journal(), Units(UnitSystem::US), "t");
  const double m = 206.66 * 4.4482216152605 / 9.80665;  // kg per bearing
  auto rotorGrowth = [&](double spin) {
    const BearingCoefficients c = bearing->coefficients(spin, spin);
    Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
    A.topRightCorner<2, 2>().setIdentity();
    A.bottomLeftCorner<2, 2>() = -c.K / m;
    A.bottomRightCorner<2, 2>() = -c.B / m;
    return Eigen::EigenSolver<Eigen::Matrix4d>(A).eigenvalues().real().maxCoeff();
  };
  const double lo = rpmToRadPerSec(1000), hi = rpmToRadPerSec(200000);
  ASSERT_LT(rotorGrowth(lo), 0.0);
  ASSERT_GT(rotorGrowth(hi), 0.0);
  const double spin_eig = brentRoot(rotorGrowth, lo, hi, rotorGrowth(lo), rotorGrowth(hi), 1e-9).first;
  const double C = 0.00181 * 0.0254, D = 2.468 * 0.0254, L = 0.74 * 0.0254, mu = 4.857e-7 * 4.4482216152605 / (0.0254 * 0.0254);
  auto lundResidual = [&](double spin) {
    const double S = mu * spin / kTwoPi * L * D / (m * 9.80665) * std::pow(0.5 * D / C, 2);
    const auto th = lundThreshold(shortBearing(shortBearingEccentricity(S, L / D), L / D));
    return C * spin * spin / 9.80665 - th.first;
  };
  const double spin_lund = brentRoot(lundResidual, lo, hi, lundResidual(lo), lundResidual(hi), 1e-9).first;
  EXPECT_NEAR(spin_eig, spin_lund, 1e-6 * spin_lund);
  std::printf("short-bearing rigid rotor threshold: %.1f rpm (eigenvalues) vs %.1f rpm (Lund); eps* = %.5f\n",
              radPerSecToRpm(spin_eig), radPerSecToRpm(spin_lund), eps_star);
}

TEST(ReynoldsSolver, ApproachesShortBearingAsLengthVanishes) {
  // Both film conditions converge to the closed form (observed: about first order in L/D at
  // this grid, 2.4-2.8 % at L/D = 0.05).
  for (const auto cav : {Cavitation::HalfSommerfeld, Cavitation::Reynolds}) {
    double previous = 1.0, ratio = 0.0;
    for (double ld : {0.2, 0.1, 0.05}) {
      ReynoldsOptions o;
      o.length_over_diameter = ld;
      o.cavitation = cav;
      o.n_theta = 360;
      o.n_axial = 8;  // the short-bearing pressure is parabolic in z: the axial scheme is exact for it
      const ReynoldsSolver solver(o);
      double worst = 0.0;
      for (double eps : {0.3, 0.6, 0.8}) {
        const FilmCharacteristics r = solver.atEccentricity(eps), s = shortBearing(eps, ld);
        worst = std::max({worst, relMax(r.K, s.K), relMax(r.B, s.B), std::fabs(r.sommerfeld / s.sommerfeld - 1.0),
                          std::fabs(r.attitude - s.attitude)});
      }
      std::printf("%s L/D = %.2f: max relative difference to the short bearing %.2e\n", name(cav), ld, worst);
      ratio = previous / worst;
      EXPECT_LT(worst, previous);
      previous = worst;
    }
    EXPECT_GT(ratio, 2.0);  // at least first order in L/D
    EXPECT_LT(previous, 0.03);
  }
}

TEST(ReynoldsSolver, AutomaticGridFromLengthOverDiameter) {
  // dtheta <= min(2 pi/240, (L/D)/7), dzeta <= 3 dtheta, >= 24 axial cells, multiples of 8
  struct Case { double ld; int nt, nz; };
  for (const Case c : {Case{1.0 / 16.0, 704, 24}, Case{0.125, 352, 24}, Case{0.25, 240, 24}, Case{0.5, 240, 24},
                       Case{1.0, 240, 32}, Case{2.0, 240, 56}, Case{4.0, 240, 104}, Case{0.01, 2000, 24},
                       Case{100.0, 240, 1000}}) {
    const ReynoldsGrid g = automaticGrid(c.ld);
    EXPECT_EQ(g.n_theta, c.nt) << "L/D " << c.ld;
    EXPECT_EQ(g.n_axial, c.nz) << "L/D " << c.ld;
    const double dtheta = 2.0 * kPi / g.n_theta, dzeta = 2.0 * c.ld / g.n_axial;
    if (g.n_theta < 2000) {
      EXPECT_LE(dtheta, std::min(2.0 * kPi / 240.0, c.ld / 7.0) * (1.0 + 1e-12)) << c.ld;
    }
    if (g.n_axial < 1000) {
      EXPECT_LE(dzeta, 3.0 * dtheta * (1.0 + 1e-12)) << c.ld;
    }
  }
  // a given circumferential count: the axial one follows from it
  EXPECT_EQ(automaticGrid(2.0, 120).n_theta, 120);
  EXPECT_EQ(automaticGrid(2.0, 120).n_axial, 32);  // 2 (L/D) / (3 * 2 pi / 120) = 25.5
  EXPECT_EQ(automaticGrid(0.5, 120).n_axial, 24);  // 6.4: the minimum
}

TEST(ReynoldsSolver, DefaultGridMatchesShortBearingAtSmallLengthOverDiameter) {
  // Issue 15 item 11: at L/D = 1/16 the former default grid (120 x 30) was 1.5-3.5 % off the
  // short-bearing limit (rupture-line noise: the boundary layer at the film rupture is ~L/D
  // wide, 1.2 cells of that grid). Through the plugin, no grid given, at the speeds of
  // eps = 0.3, 0.5, 0.7 of the short bearing; the finite-length difference itself is
  // 0.1-0.4 % there (fine grid, docs/bearings.md).
  auto params = [](const std::string& length) {
    return test::params({{"diameter", "2.468"}, {"length", length}, {"clearance", "0.00181"},
                         {"viscosity", "4.857e-7"}, {"static_load", "206.66"}});
  };
  const std::string length = "0.15425";  // 2.468 / 16
  auto rey = test::registry().make<BearingImpedance>("reynolds_journal", params(length), Units(UnitSystem::US), "t");
  auto sb = test::registry().make<BearingImpedance>("short_bearing", params(length), Units(UnitSystem::US), "t");
  const JournalData j{2.468 * 0.0254, 0.15425 * 0.0254, 0.00181 * 0.0254,
                      4.857e-7 * 4.4482216152605 / (0.0254 * 0.0254), 206.66 * 4.4482216152605};
  double worst = 0.0;
  for (double eps : {0.3, 0.5, 0.7}) {
    // the speed at which the short bearing runs at eps
    const double spin = shortBearingSommerfeld(eps, 1.0 / 16.0) / sommerfeldNumber(j, 1.0);
    const BearingCoefficients r = rey->coefficients(spin, spin), s = sb->coefficients(spin, spin);
    const double eK = relMax(r.K, s.K), eB = relMax(r.B, s.B);
    std::printf("L/D 1/16, eps %.1f (S %.4g): default grid vs short bearing K %.2f %%, B %.2f %%\n", eps,
                sommerfeldNumber(j, spin), 100.0 * eK, 100.0 * eB);
    worst = std::max({worst, eK, eB});
  }
  EXPECT_LT(worst, 0.006);
  // the grid chosen is named in the bearing's messages
  const std::string out = message([&] { rey->coefficients(rpmToRadPerSec(1.0), 0.0); });
  EXPECT_NE(out.find("reynolds_journal (grid 704 x 24) at 1 rpm"), std::string::npos) << out;
}

TEST(ReynoldsSolver, LongBearingLimitsOfTheLoad) {
  // Sommerfeld (full film) and Guembel (half film) long-bearing loads per unit length, against
  // the 2-D solver at L/D = 4 and 8, extrapolated linearly in D/L (end leakage ~ D/L).
  for (const auto cav : {Cavitation::None, Cavitation::HalfSommerfeld}) {
    for (double eps : {0.3, 0.6}) {
      const double e2 = eps * eps;
      const double exact = cav == Cavitation::None
                               ? 12.0 * kPi * eps / ((2.0 + e2) * std::sqrt(1.0 - e2))
                               : 6.0 * eps * std::sqrt(kPi * kPi - e2 * (kPi * kPi - 4.0)) / ((2.0 + e2) * (1.0 - e2));
      double w[2];
      int k = 0;
      for (double ld : {4.0, 8.0}) {
        ReynoldsOptions o;
        o.length_over_diameter = ld;
        o.cavitation = cav;
        o.n_theta = 120;
        o.n_axial = int(24 * ld);
        const ReynoldsSolver solver(o);
        w[k++] = solver.load(Eigen::Vector2d(eps, 0.0)).force.norm() / (2.0 * ld);
      }
      const double extrapolated = 2.0 * w[1] - w[0];
      std::printf("%s eps %.1f: L/D 4 %.4f, 8 %.4f, extrapolated %.4f, long bearing %.4f\n", name(cav), eps,
                  w[0] / exact, w[1] / exact, extrapolated / exact, 1.0);
      EXPECT_LT(w[0], w[1]);
      EXPECT_LT(w[1], exact * 1.001);
      EXPECT_NEAR(extrapolated / exact, 1.0, 0.01);
    }
  }
}

TEST(ReynoldsSolver, GridConvergence) {
  double S[3], K[3];
  int k = 0;
  for (int n : {60, 120, 240}) {
    ReynoldsOptions o;
    o.length_over_diameter = 0.5;
    o.n_theta = n;
    o.n_axial = n / 4;
    const FilmCharacteristics f = ReynoldsSolver(o).atEccentricity(0.6);
    S[k] = f.sommerfeld;
    K[k++] = f.K(0, 0);
  }
  const double pS = std::log2(std::fabs(S[0] - S[1]) / std::fabs(S[1] - S[2]));
  const double pK = std::log2(std::fabs(K[0] - K[1]) / std::fabs(K[1] - K[2]));
  std::printf("grid convergence: S %.6f %.6f %.6f (order %.2f), Kxx %.5f %.5f %.5f (order %.2f)\n", S[0], S[1], S[2],
              pS, K[0], K[1], K[2], pK);
  // S converges at second order; the coefficients carry the discrete rupture line's noise
  EXPECT_GT(pS, 1.8);
  EXPECT_LT(std::fabs(S[1] - S[2]) / S[2], 2e-3);
  EXPECT_LT(std::fabs(K[1] - K[2]) / K[2], 1e-2);
  (void)pK;
}

TEST(ReynoldsSolver, LinearisationMatchesFiniteDifferences) {
  for (double groove : {0.0, 18.0}) {
    ReynoldsOptions o;
    o.length_over_diameter = 0.5;
    o.groove_width = groove * kPi / 180.0;
    const ReynoldsSolver solver(o);
    const FilmCharacteristics f = solver.atEccentricity(0.5);
    const Eigen::Vector2d e(0.5 * std::cos(f.attitude), 0.5 * std::sin(f.attitude));
    const double W = solver.load(e).force.norm(), h = 1e-5;
    Matrix2d K, B;
    for (int j = 0; j < 2; ++j) {
      const Eigen::Vector2d d = h * Eigen::Vector2d::Unit(j);
      K.col(j) = -(solver.load(e + d).force - solver.load(e - d).force) / (2 * h * W);
      B.col(j) = -(solver.load(e, d).force - solver.load(e, -d).force) / (2 * h * W);
    }
    EXPECT_LT(relMax(f.K, K), 5e-3) << groove << "\n" << f.K << "\n" << K;
    EXPECT_LT(relMax(f.B, B), 5e-3) << groove << "\n" << f.B << "\n" << B;
  }
}

TEST(ReynoldsSolver, PublishedFullBearingData) {
  // Raimondi & Boyd (ASLE Trans. 1, 1958), full 360 deg bearing, Swift-Stieber condition:
  // Sommerfeld number and attitude angle [deg] at eps = 0.1, 0.2, 0.4, 0.6, 0.8, 0.9.
  struct Row { double ld, eps, S, phi; };
  const Row rb[] = {{1.0, 0.1, 1.33, 79.5},    {1.0, 0.2, 0.631, 74.02},  {1.0, 0.4, 0.264, 63.10},
                    {1.0, 0.6, 0.121, 50.58},  {1.0, 0.8, 0.0446, 36.24}, {1.0, 0.9, 0.0188, 26.45},
                    {0.5, 0.1, 4.31, 81.62},   {0.5, 0.2, 2.03, 74.94},   {0.5, 0.4, 0.779, 61.45},
                    {0.5, 0.6, 0.319, 48.14},  {0.5, 0.8, 0.0923, 33.31}, {0.5, 0.9, 0.0313, 23.66},
                    {0.25, 0.1, 16.2, 82.31},  {0.25, 0.2, 7.57, 75.18},  {0.25, 0.4, 2.83, 60.86},
                    {0.25, 0.6, 1.07, 46.72},  {0.25, 0.8, 0.261, 31.04}, {0.25, 0.9, 0.0736, 21.85}};
  for (const Row& r : rb) {
    ReynoldsOptions o;
    o.length_over_diameter = r.ld;
    o.n_theta = 180;
    o.n_axial = 40;
    const FilmCharacteristics f = ReynoldsSolver(o).atEccentricity(r.eps);
    const double phi = f.attitude * 180.0 / kPi;
    std::printf("RB L/D %.2f eps %.1f: S %.5g vs %.5g (%+.2f %%), phi %.2f vs %.2f deg\n", r.ld, r.eps, f.sommerfeld,
                r.S, 100.0 * (f.sommerfeld / r.S - 1.0), phi, r.phi);
    EXPECT_NEAR(f.sommerfeld / r.S, 1.0, 0.025);
    // the film-start condition differs (Raimondi-Boyd: p = 0 at the maximum film; here the
    // complementarity condition everywhere), which moves the attitude at light load
    EXPECT_NEAR(phi, r.phi, r.eps < 0.4 ? 5.0 : 2.5);
  }
}

TEST(ReynoldsSolver, PublishedTwoAxialGrooveData) {
  // Someya (ed.), Journal-Bearing Databook, Springer 1989: two-axial-groove bearing,
  // L/D = 0.5 (as transcribed in VictorLier/Tribology, Assignment2/Someya.py). The data book's
  // groove width is not available to us; 18 deg grooves at +-90 deg from the load are used.
  struct Row { double eps, S, phi, kxx, kxy, kyy, bxx, byy; };
  const Row sy[] = {{0.3, 1.24, 64.1, 2.07, 4.27, 2.34, 8.50, 4.73},  {0.5, 0.517, 51.1, 2.89, 3.57, 2.03, 6.81, 2.60},
                    {0.7, 0.187, 38.2, 4.92, 3.88, 1.83, 7.32, 1.70}, {0.8, 0.0926, 31.2, 7.35, 4.46, 1.78, 8.17, 1.24},
                    {0.9, 0.0315, 22.7, 13.8, 5.76, 1.72, 10.6, 0.846}};
  ReynoldsOptions o;
  o.length_over_diameter = 0.5;
  o.groove_width = 18.0 * kPi / 180.0;
  o.n_theta = 180;
  o.n_axial = 40;
  const ReynoldsSolver solver(o);
  for (const Row& r : sy) {
    const FilmCharacteristics f = solver.atEccentricity(r.eps);
    const double got[] = {f.sommerfeld, f.K(0, 0), f.K(0, 1), f.K(1, 1), f.B(0, 0), f.B(1, 1)};
    const double ref[] = {r.S, r.kxx, r.kxy, r.kyy, r.bxx, r.byy};
    const char* names[] = {"S", "Kxx", "Kxy", "Kyy", "Bxx", "Byy"};
    for (int k = 0; k < 6; ++k) {
      std::printf("Someya eps %.1f %s: %.4g vs %.4g (%+.1f %%)\n", r.eps, names[k], got[k], ref[k],
                  100.0 * (got[k] / ref[k] - 1.0));
      // S 3 %; x-direction coefficients 15 %; y-direction (groove-sensitive) 20 %
      EXPECT_NEAR(got[k] / ref[k], 1.0, k == 0 ? 0.03 : (k == 3 || k == 5) ? 0.20 : 0.15)
          << names[k] << " eps " << r.eps;
    }
    EXPECT_NEAR(f.attitude * 180.0 / kPi, r.phi, 2.0);
  }
}

TEST(FluidFilmTable, ShippedTablesAreTheSolversOutput) {
  // regenerate three rows of a shipped table with the tool and compare with the file
  const fs::path out = fs::temp_directory_path() / "whirl_regen_LD0.50.csv";
  const std::string cmd = std::string(WHIRL_BEARING_TABLE_TOOL) + " --ld 0.50 --eps 0.1,0.5,0.9 -o " + out.string();
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const auto regen = CsvTable::read(out.string());
  const auto shipped = CsvTable::read(std::string(WHIRL_FLUID_TABLE_DIR) + "/plain360_LD0.50.csv");
  const auto& eps = shipped.values(shipped.find("eps"));
  for (std::size_t r = 0; r < regen.rowCount(); ++r) {
    const double e = regen.values(0)[r];
    std::size_t row = 0;
    while (row < eps.size() && std::fabs(eps[row] - e) > 1e-12) ++row;
    ASSERT_LT(row, eps.size());
    for (std::size_t c = 0; c < regen.columns().size(); ++c) {
      const int sc = shipped.find(regen.columns()[c].name);
      ASSERT_GE(sc, 0);
      EXPECT_NEAR(shipped.values(sc)[row], regen.values(int(c))[r], 1e-6 * (1.0 + std::fabs(regen.values(int(c))[r])));
    }
  }
}

TEST(FluidFilmTable, ExactAtNodesSmoothBetween) {
  const auto csv = CsvTable::read(std::string(WHIRL_FLUID_TABLE_DIR) + "/plain360_LD0.50.csv");
  const FluidFilmTable table(csv);
  const auto& S = csv.values(csv.find("S"));
  for (std::size_t r = 0; r < S.size(); ++r) {
    const FilmCharacteristics f = table.at(S[r]);
    EXPECT_DOUBLE_EQ(f.K(0, 1), csv.values(csv.find("kxy"))[r]);
    EXPECT_DOUBLE_EQ(f.B(1, 1), csv.values(csv.find("byy"))[r]);
    EXPECT_DOUBLE_EQ(f.K_tilt(0, 0), csv.values(csv.find("k_theta_xx"))[r]);
  }
  // between the nodes: interpolated values against the solver at the same S
  ReynoldsOptions o;
  o.length_over_diameter = 0.5;
  o.n_theta = 180;
  o.n_axial = 40;
  const ReynoldsSolver solver(o);
  double worst = 0.0;
  for (double eps : {0.125, 0.425, 0.775, 0.9375}) {
    const FilmCharacteristics exact = solver.atEccentricity(eps);
    const FilmCharacteristics f = table.at(exact.sommerfeld);
    std::printf("eps %.4f: K %.2e B %.2e\n", eps, relMax(f.K, exact.K), relMax(f.B, exact.B));
    worst = std::max({worst, relMax(f.K, exact.K), relMax(f.B, exact.B)});
  }
  std::printf("fluid_film_table interpolation error between nodes: %.2e\n", worst);
  EXPECT_LT(worst, 1.5e-2);  // of the order of the solver's own grid noise (GridConvergence)
}

TEST(FluidFilmBearings, DimensionalCoefficientsAndBadInput) {
  auto tab = test::registry().make<BearingImpedance>(
      "fluid_film_table", [] { auto p = journal(); p["builtin"] = {"plain360_LD0.30", "test", ""}; return p; }(),
      Units(UnitSystem::US), "t");
  // K = Kbar W/C, B = Bbar W/(C Omega) at the table's S
  const JournalData j{2.468 * 0.0254, 0.74 * 0.0254, 0.00181 * 0.0254, 4.857e-7 * 4.4482216152605 / (0.0254 * 0.0254),
                      206.66 * 4.4482216152605};
  const double spin = rpmToRadPerSec(6000.0);
  const auto csv = CsvTable::parse(
      [] { for (const auto& t : builtinTables()) if (t.first == "plain360_LD0.30") return std::string(t.second); return std::string(); }(),
      "b");
  const FluidFilmTable table(csv);
  const FilmCharacteristics f = table.at(sommerfeldNumber(j, spin));
  const BearingCoefficients c = tab->coefficients(spin, 0.0);
  EXPECT_NEAR(c.K(0, 0), f.K(0, 0) * j.static_load / j.clearance, 1e-9 * std::fabs(c.K(0, 0)));
  EXPECT_NEAR(c.B(1, 0), f.B(1, 0) * j.static_load / (j.clearance * spin), 1e-9 * std::fabs(c.B(1, 0)));
  // the table against the Reynolds plugin at the same speed (the table's own grid)
  auto rey = test::registry().make<BearingImpedance>(
      "reynolds_journal", [] { auto p = journal(); p["grid_theta"] = {"180", "t", ""}; p["grid_axial"] = {"40", "t", ""}; return p; }(),
      Units(UnitSystem::US), "t");
  const BearingCoefficients r = rey->coefficients(spin, 0.0);
  EXPECT_LT(relMax(c.K, r.K), 5e-3);
  EXPECT_LT(relMax(c.B, r.B), 5e-3);
  // bad input
  EXPECT_NE(message([] { test::registry().make<BearingImpedance>("short_bearing", journal("-0.001"), Units(UnitSystem::US), "t"); })
                .find("parameter 'clearance' = '-0.001' is out of range; valid: [3.937007874e-07, 3.937007874] in"),
            std::string::npos);
  EXPECT_NE(message([] {
              auto p = journal();
              p["visocity"] = {"1", "test key visocity", ""};
              test::registry().make<BearingImpedance>("short_bearing", p, Units(UnitSystem::US), "t");
            }).find("unknown parameter 'visocity'"),
            std::string::npos);
  const std::string out = message([&] { tab->coefficients(rpmToRadPerSec(1.0), 0.0); });
  EXPECT_NE(out.find("is outside the table"), std::string::npos) << out;
  EXPECT_NE(out.find("at 1 rpm"), std::string::npos) << out;
  EXPECT_NE(message([&] { tab->coefficients(0.0, 0.0); }).find("needs a positive speed"), std::string::npos);
  EXPECT_NE(message([] {
              auto p = journal();
              p["builtin"] = {"plain360_LD0.50", "t", ""};
              test::registry().make<BearingImpedance>("fluid_film_table", p, Units(UnitSystem::US), "t");
            }).find("is for L/D = 0.5, the bearing has L/D = 0.2998"),
            std::string::npos);
  EXPECT_NE(message([] {
              CsvTable bad = CsvTable::parse(
                  "S, kxx, kxy, kyx, kyy, bxx, bxy, byx, byy\n1,1,1,1,1,1,1,1,1\n0.5,1,1,1,1,1,1,1,1\n0.7,1,1,1,1,1,1,1,1\n", "s.csv");
              FluidFilmTable t(bad);
            }).find("s.csv:4: Sommerfeld numbers must be strictly monotone"),
            std::string::npos);
}
