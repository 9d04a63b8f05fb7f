#pragma once
/// @file SeedWindow.hpp
/// The exact damped characteristic function of one window (scaled impedances at the grid,
/// deflation), its splines, and the damped Newton polish on the exact W: shared by the seed's
/// iteration (SeedNewton.cpp), the completeness scan (RootScan.cpp) and the verification
/// (RootCheck.cpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "whirl/core/NumberText.hpp"
#include "whirl/linalg/NaturalSpline.hpp"
#include "whirl/search/DampedEigenStrategy.hpp"

#include "DeterminantAndCofactors.hpp"

namespace whirl::plugins::seed_newton {

inline const Complex kI(0.0, 1.0);
constexpr double kTwoPi = 6.283185307179586476925286766559;

inline std::string num(double v, int digits = 7) { return significant(v, digits); }
inline std::string hz(double nu) { return num(nu / kTwoPi) + " Hz"; }

struct WPair {
  Complex W = 0.0, Wc = 0.0;
};

/// A converged root, in the scaled units used inside the iteration; h = (dW/dnu)/(dW/dc) of the
/// exact undeflated W there.
struct Found {
  double nu = 0.0, c = 0.0, m = 0.0;
  Complex h = 0.0;
};

/// The scaled impedance A0 = Z(nu) / (nu^2 scale) and the scaled pole factor at one frequency:
/// one impedance evaluation, from which W and dW/dc follow for any system damping c.
struct Sample {
  double nu = 0.0;
  Eigen::MatrixXcd A0;
  double p = 1.0;
};

/// Everything one window needs: scaled impedances at the grid points and the deflation.
class Window {
 public:
  Window(const DampedSystem& sys, const std::vector<double>& grid, double rlax) : sys_(sys), nu_(grid), rlax_(rlax) {
    std::vector<DampedImpedance> z;
    for (double nu : grid) z.push_back(sys.impedance(nu));
    double sum = 0.0;
    long cnt = 0;
    shift_ = std::numeric_limits<long>::min();
    for (std::size_t k = 0; k < grid.size(); ++k) {
      const double nu2 = grid[k] * grid[k];
      for (Eigen::Index i = 0; i < z[k].Z.rows(); ++i, ++cnt) sum += std::abs(z[k].Z(i, i)) / nu2;
      if (!z[k].pole_factor.isZero()) shift_ = std::max(shift_, z[k].pole_factor.exponent);
    }
    if (shift_ == std::numeric_limits<long>::min()) shift_ = 0;
    scale_ = cnt > 0 && sum > 0.0 ? sum / double(cnt) : 1.0;
    for (std::size_t k = 0; k < grid.size(); ++k)
      grid_.push_back(Sample{grid[k], z[k].Z / (grid[k] * grid[k] * scale_), z[k].pole_factor.scaled(shift_)});
    work_.resize(grid_.front().A0.rows(), grid_.front().A0.cols());
    det_.resize(int(work_.rows()));
  }

  double scale() const { return scale_; }
  const std::vector<double>& grid() const { return nu_; }
  /// The exact scaled impedance at grid point k (evaluated once, in the constructor).
  const Sample& gridSample(std::size_t k) const { return grid_[k]; }
  std::vector<Found>& found() { return found_; }

  /// The exact scaled impedance at nu (one impedance evaluation).
  Sample sample(double nu) const {
    const DampedImpedance z = sys_.impedance(nu);
    return Sample{nu, z.Z / (nu * nu * scale_), z.pole_factor.scaled(shift_)};
  }

  /// W and dW/dc of the undeflated function at (s.nu, c).
  WPair raw(const Sample& s, double c) const {
    work_ = s.A0;
    work_.diagonal().array() -= kI * c / s.nu;
    const DetCofactors d = det_(work_);
    return WPair{s.p * d.det, s.p * (-kI / s.nu) * d.cofactor_trace};
  }

  /// Deflated values at grid point k for system damping c (spec Sec. 7.8).
  WPair at(std::size_t k, double c) const {
    bool guard = false;
    WPair w = deflate(raw(grid_[k], c), nu_[k], c, guard);
    if (!guard) return w;
    // truncation uncertainty: the grid point is (nearly) at a found root; use the symmetric
    // difference in c of the deflated function, which is smooth there
    double d = 0.0;
    for (const auto& f : found_) d = std::max(d, 1e-3 * (std::fabs(f.c) + std::abs(f.h) * f.nu));
    bool g1 = false, g2 = false;
    const WPair a = deflate(raw(grid_[k], c + d), nu_[k], c + d, g1);
    const WPair b = deflate(raw(grid_[k], c - d), nu_[k], c - d, g2);
    return WPair{0.5 * (a.W + b.W), (a.W - b.W) / (2.0 * d)};
  }

  /// dW/dnu of the exact undeflated W at (s.nu, c) by a central difference of relative step
  /// 1e-6 (two impedance evaluations). The exact W carries rounding noise (Level I), so this
  /// slope is good to ~1e-5 relative (measured): enough for Newton steps, not for m_a.
  Complex Wnu(const Sample& s, double c) const {
    const double h = 1e-6 * s.nu;
    return (raw(sample(s.nu + h), c).W - raw(sample(s.nu - h), c).W) / (2.0 * h);
  }

  /// dW/dnu for the reported modal mass and damping ratio: the fourth-order central difference
  /// [8 (W(+d) - W(-d)) - (W(+2d) - W(-2d))] / 12 d with d = 1e-4 nu (four evaluations):
  /// rounding and truncation ~1e-7 relative on the benchmark rotor's close mode pair (1 %
  /// apart), where the two-point slope above is 6e-6 off (docs/performance.md).
  Complex WnuAccurate(const Sample& s, double c) const {
    const double d = 1e-4 * s.nu;
    auto W = [&](double x) { return raw(sample(x), c).W; };
    return (8.0 * (W(s.nu + d) - W(s.nu - d)) - (W(s.nu + 2 * d) - W(s.nu - 2 * d))) / (12.0 * d);
  }

 private:
  /// Division by the exact local linear factor of each found root a (spec Sec. 7.8, the optional
  /// form): g_a = h_a (nu - nu_a) + (c - c_a). It vanishes exactly at (nu_a, c_a) and its zero set
  /// matches W's to first order, so W / g_a stays smooth near the found root. The seed's factor
  /// f_a = [k_a - m_a nu^2 + i (nu_a c_a - nu c)] / nu^2 has the Jacobian ratio c_a / nu_a - 2 i m_a
  /// instead of h_a: when D_a != 0 (non-uniform damping) its zero in complex nu does not cancel W's,
  /// W / f_a gets a near pole/zero pair the grid spline cannot resolve, and the iteration converges
  /// to a spurious root.
  WPair deflate(WPair w, double nu, double c, bool& guard) const {
    for (const auto& f : found_) {
      const Complex ga = f.h * (nu - f.nu) + (c - f.c);
      // truncation uncertainty: the same relative threshold as the seed's |f_a|^2 < 2.5e-8 RLAX |k_a/nu^2|^2
      // (g_a ~ i nu f_a, k_a / nu_a ~ |h_a| nu_a / 2)
      if (std::norm(ga) < 2.5e-8 * rlax_ * std::pow(0.5 * std::abs(f.h) * f.nu, 2)) guard = true;
      w.W /= ga;                      // W / g_a
      w.Wc = (w.Wc - w.W) / ga;       // d(W/g_a)/dc = (W_c - W/g_a) / g_a   (dg_a/dc = 1)
    }
    return w;
  }

  const DampedSystem& sys_;
  std::vector<double> nu_;
  double rlax_;
  double scale_ = 1.0;
  long shift_ = 0;
  std::vector<Sample> grid_;
  std::vector<Found> found_;
  mutable Eigen::MatrixXcd work_;  // A0 - i c / nu I, reused (no allocation per evaluation)
  mutable DeterminantAndCofactors det_;
};

/// Natural splines of Re/Im W and W_c over the grid for the current c.
struct Splines {
  Splines(const Window& w, double c) {
    const auto& g = w.grid();
    std::vector<double> wr, wi, cr, ci;
    for (std::size_t k = 0; k < g.size(); ++k) {
      const WPair p = w.at(k, c);
      wr.push_back(p.W.real());
      wi.push_back(p.W.imag());
      cr.push_back(p.Wc.real());
      ci.push_back(p.Wc.imag());
    }
    Wr = std::make_unique<NaturalSpline>(g, wr);
    Wi = std::make_unique<NaturalSpline>(g, wi);
    Cr = std::make_unique<NaturalSpline>(g, cr);
    Ci = std::make_unique<NaturalSpline>(g, ci);
  }
  Complex W(double x) const { return {(*Wr)(x), (*Wi)(x)}; }
  Complex Wnu(double x) const { return {Wr->derivative(x), Wi->derivative(x)}; }
  Complex Wc(double x) const { return {(*Cr)(x), (*Ci)(x)}; }
  std::unique_ptr<NaturalSpline> Wr, Wi, Cr, Ci;
};


/// Damped Newton steps on the exact undeflated W from (nu, c) with the initial slope
/// h = W_nu / W_c (exact when h_exact, else the spline's), trial points inside [lo, hi]; on
/// success nu, c and `at` (the exact impedance there) are the root (SeedPolish.cpp).
bool polishExact(const Window& w, double lo, double hi, double& nu, double& c, Complex h, bool h_exact, Sample& at);

}  // namespace whirl::plugins::seed_newton
