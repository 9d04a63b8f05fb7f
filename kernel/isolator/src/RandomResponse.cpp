#include "whirl/isolator/RandomResponse.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "whirl/core/Error.hpp"
#include "whirl/core/Units.hpp"

namespace whirl::isolator {

namespace {

// Gauss-Kronrod 7/15 abscissae and weights on [-1, 1] (QUADPACK qk15 constants).
constexpr double kXgk[8] = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                            0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                            0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                            0.207784955007898467600689403773245, 0.0};
constexpr double kWgk[8] = {0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                            0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                            0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                            0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr double kWg[4] = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                           0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

struct Piece {
  double u0, u1;      // ln f
  std::size_t seg;    // PSD table segment
  Eigen::VectorXd value, error;
};

/// Evaluates f |H(2 pi f)|^2 P(f) for all channels (the integrand in u = ln f).
class Integrand {
 public:
  Integrand(const SixDofSystem& s, Axis axis, const BasePsd& psd)
      : modes_(s.dampedModes()), res_(channelResidues(s.dampedModes(), s.channels().rows, axis)), psd_(psd),
        h_(s.channels().size()) {}
  void operator()(double u, std::size_t seg, Eigen::Ref<Eigen::VectorXd> out) {
    const double f = std::exp(u);
    const double p = psd_.values()[seg] * std::pow(f / psd_.frequencies()[seg], psd_.slope(seg));
    frequencyResponse(modes_, res_, hzToRadPerSec(f), h_);
    out = h_.cwiseAbs2() * (p * f);
    ++evaluations;
  }
  int channels() const { return int(h_.size()); }
  long evaluations = 0;

 private:
  const DampedModes& modes_;
  ChannelResidues res_;
  const BasePsd& psd_;
  Eigen::VectorXcd h_;
};

void gaussKronrod(Integrand& F, Piece& p, Eigen::VectorXd& fa, Eigen::VectorXd& fb) {
  const double c = 0.5 * (p.u0 + p.u1), h = 0.5 * (p.u1 - p.u0);
  const int n = F.channels();
  Eigen::VectorXd k = Eigen::VectorXd::Zero(n), g = Eigen::VectorXd::Zero(n);
  F(c, p.seg, fa);
  k += kWgk[7] * fa;
  g += kWg[3] * fa;
  for (int j = 0; j < 7; ++j) {
    F(c - h * kXgk[j], p.seg, fa);
    F(c + h * kXgk[j], p.seg, fb);
    k += kWgk[j] * (fa + fb);
    if (j % 2 == 1) g += kWg[j / 2] * (fa + fb);
  }
  p.value = h * k;
  p.error = (h * (k - g)).cwiseAbs();
}

}  // namespace

RandomResult randomResponse(const SixDofSystem& system, Axis axis, const BasePsd& psd, const RandomOptions& opt) {
  if (!(opt.relative_tolerance > 0.0)) throw InputError("random: the relative tolerance must be positive");
  Integrand F(system, axis, psd);
  const int nc = F.channels();
  const DampedModes& dm = system.dampedModes();

  for (int k = 0; k < dm.count; ++k) {
    if (dm.lambda[k].real() == 0.0 && dm.frequencyHz(k) >= psd.fmin() && dm.frequencyHz(k) <= psd.fmax()) {
      std::ostringstream os;
      os << "random: undamped mode at " << dm.frequencyHz(k) << " Hz inside the PSD band " << psd.fmin() << " .. "
         << psd.fmax() << " Hz: the response is infinite; give damping";
      throw NumericalError(os.str());
    }
  }
  // split points: table breakpoints, natural frequencies and half-power points
  std::vector<double> marks;
  for (int k = 0; k < dm.count; ++k) {
    const double fn = dm.frequencyHz(k), z = dm.dampingRatio(k);
    marks.push_back(fn);
    if (z > 0.0) {
      marks.push_back(fn * (1.0 - z));
      marks.push_back(fn * (1.0 + z));
    }
  }
  std::sort(marks.begin(), marks.end());
  std::vector<Piece> pieces;
  const auto& f = psd.frequencies();
  for (std::size_t s = 0; s + 1 < f.size(); ++s) {
    std::vector<double> u = {std::log(f[s])};
    for (double m : marks)
      if (m > f[s] * (1.0 + 1e-9) && m < f[s + 1] * (1.0 - 1e-9)) u.push_back(std::log(m));
    u.push_back(std::log(f[s + 1]));
    for (std::size_t i = 0; i + 1 < u.size(); ++i) pieces.push_back(Piece{u[i], u[i + 1], s, {}, {}});
  }
  Eigen::VectorXd fa(nc), fb(nc);
  Eigen::VectorXd total = Eigen::VectorXd::Zero(nc), err = Eigen::VectorXd::Zero(nc);
  for (auto& p : pieces) {
    gaussKronrod(F, p, fa, fb);
    total += p.value;
    err += p.error;
  }
  // allowed absolute error per channel: relative to its own mean square, floored relative to the
  // largest channel of the same kind (channels that are zero by symmetry carry only rounding)
  const auto& ch = system.channels().channels;
  auto allowed = [&]() {
    Eigen::VectorXd a(nc);
    for (int c = 0; c < nc; ++c) {
      double kind_max = 0.0;
      for (int d = 0; d < nc; ++d)
        if (ch[std::size_t(d)].quantity == ch[std::size_t(c)].quantity) kind_max = std::max(kind_max, total[d]);
      a[c] = opt.relative_tolerance * std::max(total[c], 1e-12 * kind_max) + 1e-300;
    }
    return a;
  };
  Eigen::VectorXd tol = allowed();
  while (((err.array() - tol.array()) > 0.0).any()) {
    if (!total.allFinite() || !err.allFinite())
      throw NumericalError("random: the response is infinite (an undamped mode inside the PSD band); give damping");
    if (int(pieces.size()) >= opt.max_intervals) {
      std::ostringstream os;
      os << "random: the integration did not reach the relative tolerance " << opt.relative_tolerance << " with "
         << opt.max_intervals << " intervals (largest relative error estimate "
         << (err.array() / tol.array()).maxCoeff() * opt.relative_tolerance << ")";
      throw NumericalError(os.str());
    }
    std::size_t worst = 0;
    double wv = -1.0;
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      const double v = (pieces[i].error.array() / tol.array()).maxCoeff();
      if (v > wv) {
        wv = v;
        worst = i;
      }
    }
    Piece left = pieces[worst];
    Piece right = pieces[worst];
    const double mid = 0.5 * (left.u0 + left.u1);
    left.u1 = mid;
    right.u0 = mid;
    total -= pieces[worst].value;
    err -= pieces[worst].error;
    gaussKronrod(F, left, fa, fb);
    gaussKronrod(F, right, fa, fb);
    total += left.value + right.value;
    err += left.error + right.error;
    pieces[worst] = std::move(left);
    pieces.push_back(std::move(right));
    // recompute sums now and then to avoid drift from the running updates
    if (pieces.size() % 64 == 0) {
      total.setZero();
      err.setZero();
      for (const auto& p : pieces) {
        total += p.value;
        err += p.error;
      }
    }
    tol = allowed();
  }
  RandomResult r;
  r.axis = axis;
  r.input_rms = std::sqrt(psd.meanSquare());
  r.rms = total.cwiseMax(0.0).cwiseSqrt();
  r.intervals = int(pieces.size());
  r.evaluations = F.evaluations;
  double worst_rel = 0.0;
  for (int c = 0; c < nc; ++c)
    if (total[c] > 0.0) worst_rel = std::max(worst_rel, err[c] / std::max(total[c], tol[c] / opt.relative_tolerance));
  r.error_estimate = worst_rel;
  return r;
}

Eigen::MatrixXd responsePsd(const SixDofSystem& system, Axis axis, const BasePsd& psd,
                            const std::vector<double>& frequency_hz) {
  const ChannelResidues res = channelResidues(system.dampedModes(), system.channels().rows, axis);
  Eigen::MatrixXd out(Eigen::Index(frequency_hz.size()), system.channels().size());
  Eigen::VectorXcd h(system.channels().size());
  for (std::size_t i = 0; i < frequency_hz.size(); ++i) {
    frequencyResponse(system.dampedModes(), res, hzToRadPerSec(frequency_hz[i]), h);
    out.row(Eigen::Index(i)) = (h.cwiseAbs2() * psd(frequency_hz[i])).transpose();
  }
  return out;
}

}  // namespace whirl::isolator
