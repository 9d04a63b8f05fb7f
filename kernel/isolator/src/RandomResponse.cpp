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

/// NumericalError if an undamped mode lies inside the PSD band (its response is infinite).
void rejectUndampedInBand(const DampedModes& dm, const BasePsd& psd) {
  for (int k = 0; k < dm.count; ++k) {
    if (dm.lambda[k].real() == 0.0 && dm.frequencyHz(k) >= psd.fmin() && dm.frequencyHz(k) <= psd.fmax()) {
      std::ostringstream os;
      os << "random: undamped mode at " << dm.frequencyHz(k) << " Hz inside the PSD band " << psd.fmin() << " .. "
         << psd.fmax() << " Hz: the response is infinite; give damping";
      throw NumericalError(os.str());
    }
  }
}

/// The band split into pieces (not yet integrated) at every table breakpoint and at every
/// natural frequency and half-power point inside it.
std::vector<Piece> initialPieces(const DampedModes& dm, const BasePsd& psd) {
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
  return pieces;
}

/// The running sums over the pieces, per channel: mean square and its error estimate.
struct Sums {
  Eigen::VectorXd total, err;
};

/// The sums of the pieces' values and error estimates, added in piece order.
void sumPieces(const std::vector<Piece>& pieces, Sums& s) {
  s.total.setZero();
  s.err.setZero();
  for (const auto& p : pieces) {
    s.total += p.value;
    s.err += p.error;
  }
}

/// Allowed absolute error per channel: relative to its own mean square, floored relative to
/// the largest channel of the same kind (channels that are zero by symmetry carry only rounding).
Eigen::VectorXd allowedError(const std::vector<Channel>& ch, const Eigen::VectorXd& total, double relative) {
  const int nc = int(total.size());
  Eigen::VectorXd a(nc);
  for (int c = 0; c < nc; ++c) {
    double kind_max = 0.0;
    for (int d = 0; d < nc; ++d)
      if (ch[std::size_t(d)].quantity == ch[std::size_t(c)].quantity) kind_max = std::max(kind_max, total[d]);
    a[c] = relative * std::max(total[c], 1e-12 * kind_max) + 1e-300;
  }
  return a;
}

/// The piece with the largest error estimate relative to the allowed error (the first of equals).
std::size_t worstPiece(const std::vector<Piece>& pieces, const Eigen::VectorXd& tol) {
  std::size_t worst = 0;
  double wv = -1.0;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const double v = (pieces[i].error.array() / tol.array()).maxCoeff();
    if (v > wv) {
      wv = v;
      worst = i;
    }
  }
  return worst;
}

/// Bisects piece `worst` (integrating both halves) and updates the running sums.
void bisect(Integrand& F, std::vector<Piece>& pieces, std::size_t worst, Sums& s, Eigen::VectorXd& fa,
            Eigen::VectorXd& fb) {
  Piece left = pieces[worst];
  Piece right = pieces[worst];
  const double mid = 0.5 * (left.u0 + left.u1);
  left.u1 = mid;
  right.u0 = mid;
  s.total -= pieces[worst].value;
  s.err -= pieces[worst].error;
  gaussKronrod(F, left, fa, fb);
  gaussKronrod(F, right, fa, fb);
  s.total += left.value + right.value;
  s.err += left.error + right.error;
  pieces[worst] = std::move(left);
  pieces.push_back(std::move(right));
}

/// NumericalError if the sums are no longer finite or the interval budget is spent.
void checkRefinable(const Sums& s, const Eigen::VectorXd& tol, std::size_t pieces, const RandomOptions& opt) {
  if (!s.total.allFinite() || !s.err.allFinite())
    throw NumericalError("random: the response is infinite (an undamped mode inside the PSD band); give damping");
  if (int(pieces) >= opt.max_intervals) {
    std::ostringstream os;
    os << "random: the integration did not reach the relative tolerance " << opt.relative_tolerance << " with "
       << opt.max_intervals << " intervals (largest relative error estimate "
       << (s.err.array() / tol.array()).maxCoeff() * opt.relative_tolerance << ")";
    throw NumericalError(os.str());
  }
}

}  // namespace

RandomResult randomResponse(const SixDofSystem& system, Axis axis, const BasePsd& psd, const RandomOptions& opt) {
  if (!(opt.relative_tolerance > 0.0)) throw InputError("random: the relative tolerance must be positive");
  Integrand F(system, axis, psd);
  const int nc = F.channels();
  rejectUndampedInBand(system.dampedModes(), psd);
  std::vector<Piece> pieces = initialPieces(system.dampedModes(), psd);
  Eigen::VectorXd fa(nc), fb(nc);
  for (auto& p : pieces) gaussKronrod(F, p, fa, fb);
  Sums s{Eigen::VectorXd(nc), Eigen::VectorXd(nc)};
  sumPieces(pieces, s);
  // globally adaptive: bisect the worst piece until every channel meets its allowed error
  const auto& ch = system.channels().channels;
  Eigen::VectorXd tol = allowedError(ch, s.total, opt.relative_tolerance);
  while (((s.err.array() - tol.array()) > 0.0).any()) {
    checkRefinable(s, tol, pieces.size(), opt);
    bisect(F, pieces, worstPiece(pieces, tol), s, fa, fb);
    if (pieces.size() % 64 == 0) sumPieces(pieces, s);  // now and then: no drift from the running updates
    tol = allowedError(ch, s.total, opt.relative_tolerance);
  }
  RandomResult r;
  r.axis = axis;
  r.input_rms = std::sqrt(psd.meanSquare());
  r.rms = s.total.cwiseMax(0.0).cwiseSqrt();
  r.intervals = int(pieces.size());
  r.evaluations = F.evaluations;
  double worst_rel = 0.0;
  for (int c = 0; c < nc; ++c)
    if (s.total[c] > 0.0)
      worst_rel = std::max(worst_rel, s.err[c] / std::max(s.total[c], tol[c] / opt.relative_tolerance));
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
