// The default grid of `reynolds_journal` (issue 15 item 11) against fine grids over the range
// of L/D: the lineal stiffness and damping at the Sommerfeld number of the fine solution, through
// the plugin with no grid given. The fine solution is the mean of two grids of about three times
// the default's resolution (two grids: the coefficients carry a noise of the discrete
// film-rupture line that changes sign from grid to grid). About a minute: CTest label "slow".
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "FluidFilmBearing.hpp"
#include "ReynoldsSolver.hpp"
#include "TestSupport.hpp"

using namespace whirl;
using namespace whirl::plugins::fluid;

namespace {

double relMax(const Matrix2d& a, const Matrix2d& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

}  // namespace

TEST(ReynoldsJournalDefaultGrid, WithinHalfAPercentOfAFineGridFromShortToLongBearings) {
  struct Case {
    double ld;
    int nt1, nt2, nz;  // the two fine grids: nt1 x nz and nt2 x nz
  };
  const Case cases[] = {{1.0 / 16.0, 1760, 1840, 40}, {0.25, 720, 760, 48}, {0.5, 480, 504, 72},
                        {1.0, 400, 416, 96},          {2.0, 300, 312, 120}};
  const double D = 0.1, C = 1e-4, mu = 0.02, W = 5000.0;  // SI
  for (const Case& c : cases) {
    const JournalData j{D, c.ld * D, C, mu, W};
    RawParams p = test::params({{"diameter", "0.1"}, {"length", std::to_string(c.ld * D)}, {"clearance", "1e-4"},
                                {"viscosity", "0.02"}, {"static_load", "5000"}});
    auto bearing = test::registry().make<BearingImpedance>("reynolds_journal", p, Units(UnitSystem::SI), "t");
    const ReynoldsGrid grid = automaticGrid(c.ld);
    for (double eps : {0.3, 0.7}) {
      FilmCharacteristics fine;
      for (int nt : {c.nt1, c.nt2}) {
        ReynoldsOptions o;
        o.length_over_diameter = c.ld;
        o.n_theta = nt;
        o.n_axial = c.nz;
        const FilmCharacteristics f = ReynoldsSolver(o).atEccentricity(eps);
        fine.sommerfeld += 0.5 * f.sommerfeld;
        fine.K += 0.5 * f.K;
        fine.B += 0.5 * f.B;
      }
      // the speed of the fine solution's S; the plugin's dimensional coefficients made
      // dimensionless again
      const double spin = fine.sommerfeld / sommerfeldNumber(j, 1.0);
      const auto t0 = std::chrono::steady_clock::now();
      const BearingCoefficients b = bearing->coefficients(spin, spin);
      const double ms = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const Matrix2d K = b.K * (C / W), B = b.B * (C * spin / W);
      const double eK = relMax(K, fine.K), eB = relMax(B, fine.B);
      std::printf("L/D %.4g eps %.1f: default grid %d x %d vs fine: K %.2f %%, B %.2f %% (%.0f ms)\n", c.ld, eps,
                  grid.n_theta, grid.n_axial, 100.0 * eK, 100.0 * eB, ms);
      EXPECT_LT(eK, 0.005) << "L/D " << c.ld << " eps " << eps << "\n" << K << "\n" << fine.K;
      EXPECT_LT(eB, 0.005) << "L/D " << c.ld << " eps " << eps << "\n" << B << "\n" << fine.B;
    }
  }
}
