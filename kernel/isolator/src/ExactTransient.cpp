#include "whirl/isolator/ExactTransient.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "whirl/core/Error.hpp"
#include "whirl/search/RootTools.hpp"

namespace whirl::isolator {

namespace {

constexpr Complex kI(0.0, 1.0);

/// phi1(z) = (e^z - 1)/z and phi2(z) = (e^z - 1 - z)/z^2, given E = e^z.
void phis(Complex z, Complex E, Complex& p1, Complex& p2) {
  if (std::abs(z) < 0.5) {
    // Taylor series: phi1 = sum z^k/(k+1)!, phi2 = sum z^k/(k+2)!  (17 terms: error < 1e-19)
    Complex s1 = 1.0, s2 = 1.0;
    for (int k = 16; k >= 1; --k) {
      s1 = 1.0 + z * s1 / double(k + 1);
      s2 = 1.0 + z * s2 / double(k + 2);
    }
    p1 = s1;         // 1 + z/2 (1 + z/3 (1 + ...))
    p2 = 0.5 * s2;   // (1/2)(1 + z/3 (1 + z/4 (...)))
  } else {
    p1 = (E - 1.0) / z;
    p2 = (E - 1.0 - z) / (z * z);
  }
}

/// J(w) = int_0^tau e^{lambda (tau - u)} e^{i w u} du.
Complex sineKernel(Complex lam, double w, double tau, Complex E) {
  const Complex d = kI * w - lam;
  const Complex zeta = d * tau;
  if (std::abs(zeta) < 0.5) {
    Complex p1, p2;
    phis(zeta, std::exp(zeta), p1, p2);
    return tau * E * p1;
  }
  return (std::exp(kI * (w * tau)) - E) / d;
}

/// Root of f on [a, b] with f(a) f(b) <= 0, by the kernel's Brent-Dekker zero finder
/// (absolute floor 1e-18, 100 iterations at most).
template <class F>
double bracketedRoot(F f, double a, double b, double fa, double fb) {
  return brentRoot(f, a, b, fa, fb, 2e-18, 100).first;
}

}  // namespace

ExactTransient::ExactTransient(const SixDofSystem& system, Axis axis, const BaseInput& input)
    : system_(system), input_(input), axis_(axis), t_begin_(std::min(0.0, input.start())),
      res_(channelResidues(system.dampedModes(), system.channels().rows, axis)) {
  const DampedModes& dm = system_.dampedModes();
  const int n = dm.count;
  const auto& segs = input_.segments();
  starts_.assign(segs.size(), ModalVector::Zero(n));
  ModalVector p = ModalVector::Zero(n);
  // cached coefficients of the last linear step length (uniform records): exact second-order
  // corrections for lengths within 1e-8 of the cached one
  double tau_c = -1.0;
  ModalVector E(n), I1(n), I2(n);
  for (std::size_t i = 0; i < segs.size(); ++i) {
    starts_[i] = p;
    const InputSegment& s = segs[i];
    const double tau = s.t1 - s.t0;
    if (s.sine_amplitude != 0.0) {
      ModalVector q(n);
      propagate(p, tau, s, q);
      p = q;
      continue;
    }
    if (tau_c > 0.0 && std::fabs(tau - tau_c) <= 1e-8 * tau_c) {
      const double dl = tau - tau_c;
      for (int k = 0; k < n; ++k) {
        const Complex lam = dm.lambda[k];
        const Complex Ek = E[k] * (1.0 + lam * dl + 0.5 * lam * lam * dl * dl);
        const Complex I1k = I1[k] + E[k] * dl + 0.5 * lam * E[k] * dl * dl;
        const Complex I2k = I2[k] + I1[k] * dl + 0.5 * E[k] * dl * dl;
        p[k] = Ek * p[k] + s.c0 * I1k + s.c1 * I2k;
      }
    } else {
      tau_c = tau;
      for (int k = 0; k < n; ++k) {
        const Complex z = dm.lambda[k] * tau;
        E[k] = std::exp(z);
        Complex p1, p2;
        phis(z, E[k], p1, p2);
        I1[k] = tau * p1;
        I2[k] = tau * tau * p2;
        p[k] = E[k] * p[k] + s.c0 * I1[k] + s.c1 * I2[k];
      }
    }
  }
  end_state_ = p;
}

void ExactTransient::propagate(const ModalVector& p0, double tau, const InputSegment& s, ModalVector& p) const {
  const DampedModes& dm = system_.dampedModes();
  if (tau == 0.0) {
    p = p0;
    return;
  }
  for (int k = 0; k < dm.count; ++k) {
    const Complex lam = dm.lambda[k];
    const Complex z = lam * tau;
    const Complex E = std::exp(z);
    Complex p1, p2;
    phis(z, E, p1, p2);
    Complex v = E * p0[k] + s.c0 * tau * p1 + s.c1 * tau * tau * p2;
    if (s.sine_amplitude != 0.0) {
      const Complex ep = std::exp(kI * s.sine_phase);
      const Complex jp = sineKernel(lam, s.sine_omega, tau, E);
      const Complex jm = sineKernel(lam, -s.sine_omega, tau, E);
      v += s.sine_amplitude * (ep * jp - std::conj(ep) * jm) / (2.0 * kI);
    }
    p[k] = v;
  }
}

void ExactTransient::modalState(double t, ModalVector& p) const {
  const DampedModes& dm = system_.dampedModes();
  p.resize(dm.count);
  if (t <= input_.start()) {
    p.setZero();
    return;
  }
  if (t >= input_.end()) {
    const double tau = t - input_.end();
    for (int k = 0; k < dm.count; ++k) p[k] = std::exp(dm.lambda[k] * tau) * end_state_[k];
    return;
  }
  const std::size_t i = input_.find(t);
  const InputSegment& s = input_.segments()[i];
  propagate(starts_[i], t - s.t0, s, p);
}

ResponseHistory ExactTransient::history(const std::vector<double>& times) const {
  ResponseHistory h;
  h.time = times;
  const Eigen::Index nc = res_.R.rows();
  h.values.resize(Eigen::Index(times.size()), nc);
  ModalVector p(system_.dampedModes().count);
  Eigen::VectorXcd y(nc);
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (times[i] < t_begin_) throw InputError("exact transient: output time before the start of the analysis");
    modalState(times[i], p);
    y.noalias() = res_.R * p;
    h.values.row(Eigen::Index(i)) = y.real().transpose();
  }
  return h;
}

double ExactTransient::value(int c, double t) const {
  ModalVector p;
  modalState(t, p);
  return (res_.R.row(c).transpose().cwiseProduct(p)).sum().real();
}

double ExactTransient::derivative(int c, double t) const {
  ModalVector p;
  modalState(t, p);
  const DampedModes& dm = system_.dampedModes();
  Complex s = 0.0;
  for (int k = 0; k < dm.count; ++k) s += res_.R(c, k) * dm.lambda[k] * p[k];
  return s.real() + res_.direct[c] * input_(t);
}

Vector12d ExactTransient::state(double t) const {
  ModalVector p;
  modalState(t, p);
  const DampedModes& dm = system_.dampedModes();
  Eigen::Matrix<Complex, kStates, 1> x = Eigen::Matrix<Complex, kStates, 1>::Zero();
  for (int k = 0; k < dm.count; ++k)
    x += (dm.paired[std::size_t(k)] ? 2.0 : 1.0) * dm.gain(k, int(axis_)) * p[k] * dm.vectors.col(k);
  return x.real();
}

double ExactTransient::refine(int c, double ta, double tb, double tc, bool maximum, double& t_best) const {
  // extremum of channel c near tb, with ta < tb < tc (ta == tb or tb == tc at the ends)
  const double sgn = maximum ? 1.0 : -1.0;
  auto d = [&](double t) { return sgn * derivative(c, t); };
  double best = sgn * value(c, tb);
  t_best = tb;
  const double da = ta < tb ? d(ta) : 0.0, db = d(tb), dc = tc > tb ? d(tc) : 0.0;
  auto tryBracket = [&](double a, double b, double fa, double fb) {
    if (!(fa > 0.0 && fb < 0.0)) return;
    const double t = bracketedRoot(d, a, b, fa, fb);
    const double v = sgn * value(c, t);
    if (v > best) {
      best = v;
      t_best = t;
    }
  };
  if (ta < tb) tryBracket(ta, tb, da, db);
  if (tc > tb) tryBracket(tb, tc, db, dc);
  return sgn * best;
}

std::vector<ChannelExtreme> ExactTransient::extremes(const ResponseHistory& h) const {
  std::vector<ChannelExtreme> out = sampledExtremes(h);
  const Eigen::Index n = h.values.rows();
  if (n < 2) return out;
  for (Eigen::Index c = 0; c < h.values.cols(); ++c) {
    const auto col = h.values.col(c);
    if (col.cwiseAbs().maxCoeff() == 0.0) continue;
    for (int pass = 0; pass < 2; ++pass) {
      const bool maximum = pass == 0;
      const double sgn = maximum ? 1.0 : -1.0;
      // candidate local extremes of the samples with their possible gain between samples
      struct Cand {
        Eigen::Index k;
        double bound;
      };
      std::vector<Cand> cands;
      for (Eigen::Index k = 0; k < n; ++k) {
        const double y = sgn * col[k];
        const double yl = k > 0 ? sgn * col[k - 1] : -std::numeric_limits<double>::infinity();
        const double yr = k + 1 < n ? sgn * col[k + 1] : -std::numeric_limits<double>::infinity();
        if (y < yl || y < yr) continue;
        const double curv = (k > 0 && k + 1 < n) ? std::fabs(yl - 2.0 * y + yr)
                                                 : std::fabs(k > 0 ? y - yl : y - yr);
        cands.push_back(Cand{k, y + curv});
      }
      std::sort(cands.begin(), cands.end(), [](const Cand& a, const Cand& b) { return a.bound > b.bound; });
      double best = maximum ? out[std::size_t(c)].max : -out[std::size_t(c)].min;
      double t_best = maximum ? out[std::size_t(c)].t_max : out[std::size_t(c)].t_min;
      int refined = 0;
      for (const auto& cd : cands) {
        if (cd.bound < best || refined >= 32) break;
        ++refined;
        const Eigen::Index k = cd.k;
        double t = 0.0;
        const double v = sgn * refine(int(c), h.time[std::size_t(k > 0 ? k - 1 : k)], h.time[std::size_t(k)],
                                      h.time[std::size_t(k + 1 < n ? k + 1 : k)], maximum, t);
        if (v > best) {
          best = v;
          t_best = t;
        }
      }
      if (maximum) {
        out[std::size_t(c)].max = best;
        out[std::size_t(c)].t_max = t_best;
      } else {
        out[std::size_t(c)].min = -best;
        out[std::size_t(c)].t_min = t_best;
      }
    }
  }
  return out;
}

}  // namespace whirl::isolator
