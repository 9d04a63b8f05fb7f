// Over 400 lines, with reduced() and findModes() over 80, on purpose for now: issue 16 replaces
// the dense state space and its modal reduction by a banded shift-and-invert eigensolver.
#include "StateSpace.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include <Eigen/Dense>

#include "whirl/core/Orbit.hpp"
#include "whirl/core/Error.hpp"

namespace whirl::plugins::state_space {

namespace {
const Complex kI(0.0, 1.0);
constexpr double kTwoPi = 6.283185307179586476925286766559;
std::string hz(double nu) {
  std::ostringstream o;
  o.precision(7);
  o << nu / kTwoPi << " Hz";
  return o.str();
}
}  // namespace

struct ReducedRotor {
  int nfree = 0;
  Eigen::MatrixXd T;           // free FE DOFs (one plane) -> reduced coordinates
  Eigen::MatrixXd Mr, Kr, Pr;  // reduced mass, shaft stiffness, polar inertia (gyroscopic block)
  std::vector<Eigen::RowVectorXd> w_row, th_row;  // per station (zero if constrained)
};

namespace {

/// Coefficients of every support at one point.
std::vector<BearingCoefficients> coefficients(const DampedSystem& sys, double spin, double nu) {
  std::vector<BearingCoefficients> out;
  for (const auto& s : sys.supports()) out.push_back(s.bearing->coefficients(spin, nu));
  return out;
}

bool sameCoefficients(const std::vector<BearingCoefficients>& a, const std::vector<BearingCoefficients>& b) {
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].K != b[i].K || a[i].B != b[i].B || a[i].K_angular != b[i].K_angular || a[i].B_angular != b[i].B_angular)
      return false;
  return true;
}

/// Eigenvalues s of (K + s C + s^2 M) x = 0 from the shifted inverse first-order form
/// lambda u = [[-Kt^-1 Ct, -Kt^-1 M], [I, 0]] u, Kt = K + s0 C + s0^2 M, Ct = C + 2 s0 M,
/// s = s0 + 1/lambda: M may be singular (massless DOFs give lambda = 0) and K too.
template <class Mat>
std::vector<Complex> quadraticEigenvalues(const Mat& K, const Mat& C, const Mat& M, double s0) {
  const Eigen::Index n = K.rows();
  const Mat Kt = K + s0 * C + (s0 * s0) * M;
  const Mat Ct = C + (2.0 * s0) * M;
  const Eigen::PartialPivLU<Mat> lu(Kt);
  Mat S = Mat::Zero(2 * n, 2 * n);
  S.topLeftCorner(n, n) = -lu.solve(Ct);
  S.topRightCorner(n, n) = -lu.solve(M);
  S.bottomLeftCorner(n, n).setIdentity();
  Eigen::VectorXcd lam;
  if constexpr (std::is_same_v<typename Mat::Scalar, double>) {
    lam = Eigen::EigenSolver<Mat>(S, false).eigenvalues();
  } else {
    lam = Eigen::ComplexEigenSolver<Mat>(S, false).eigenvalues();
  }
  double big = 0.0;
  for (Eigen::Index i = 0; i < lam.size(); ++i) big = std::max(big, std::abs(lam(i)));
  std::vector<Complex> out;
  for (Eigen::Index i = 0; i < lam.size(); ++i)
    if (std::abs(lam(i)) > 1e-11 * big) out.push_back(s0 + 1.0 / lam(i));
  return out;
}

struct Model {
  Eigen::MatrixXcd K, C, M;  // complex (isotropic, one whirl coordinate) or real-valued Cartesian
  bool complex_form = false;
};

}  // namespace

StateSpace::StateSpace(Options o) : o_(o) {}
StateSpace::~StateSpace() = default;
int StateSpace::reducedSize() const { return last_size_; }

// Longer than 80 lines, as is findModes below, kept whole for now: issue 16 replaces the dense
// state space and its silent modal reduction by an exact banded shift-and-invert eigensolver;
// both functions are rewritten (and split) then.
const ReducedRotor& StateSpace::reduced(const DampedSystem& sys, double spin, double nu) const {
  const AssembledRotor& m = sys.rotor();
  std::ostringstream key;
  key.precision(17);
  key << &sys.element() << '|' << o_.elements_per_segment << '|' << o_.modes << '|' << o_.reduction << '|';
  for (const SegmentSection& s : m.segments) {
    key << s.length << ',' << s.EI << ',' << s.mu << ',' << s.rhoI << ',' << s.rhoJ << ';';
  }
  for (const auto& b : m.bodies) key << b.station << ',' << b.mass << ',' << b.polar << ',' << b.transverse << ',' << b.cg_offset << ';';
  for (const auto& c : m.constraints) key << c.station << c.deflection << c.slope << ';';
  for (const auto& s : sys.supports()) key << 'b' << s.station << ';';
  auto it = cache_.find(key.str());
  if (it != cache_.end()) return *it->second;

  const int ne = o_.elements_per_segment;
  const int nseg = int(m.segments.size());
  const int nodes = nseg * ne + 1;
  const int nd = 2 * nodes;
  auto node = [&](int station) { return station * ne; };
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(nd, nd), K = Eigen::MatrixXd::Zero(nd, nd), P = Eigen::MatrixXd::Zero(nd, nd);
  for (int k = 0; k < nseg; ++k) {
    const SegmentSection& s = m.segments[std::size_t(k)];
    const double l = s.length / ne;
    Eigen::Matrix4d ke, me;
    ke << 12, 6 * l, -12, 6 * l, 6 * l, 4 * l * l, -6 * l, 2 * l * l, -12, -6 * l, 12, -6 * l, 6 * l, 2 * l * l, -6 * l,
        4 * l * l;
    ke *= s.EI / (l * l * l);
    me << 156, 22 * l, 54, -13 * l, 22 * l, 4 * l * l, 13 * l, -3 * l * l, 54, 13 * l, 156, -22 * l, -13 * l, -3 * l * l,
        -22 * l, 4 * l * l;
    me *= s.mu * l / 420.0;
    for (int e = 0; e < ne; ++e) {
      const int d0 = 2 * (k * ne + e);
      K.block<4, 4>(d0, d0) += ke;
      M.block<4, 4>(d0, d0) += me;
    }
    const EndInertia ei = sys.element().endInertia(s);
    for (int st : {k, k + 1}) {
      const int d = 2 * node(st);
      M(d, d) += ei.mass;
      M(d + 1, d + 1) += ei.transverse;
      P(d + 1, d + 1) += ei.polar;
    }
  }
  for (const auto& b : m.bodies) {
    const int d = 2 * node(b.station);
    M(d, d) += b.mass;
    M(d, d + 1) += b.mass * b.cg_offset;
    M(d + 1, d) += b.mass * b.cg_offset;
    M(d + 1, d + 1) += b.transverse + b.mass * b.cg_offset * b.cg_offset;
    P(d + 1, d + 1) += b.polar;
  }
  std::vector<int> fixed(std::size_t(nd), 0);
  for (const auto& c : m.constraints) {
    if (c.deflection) fixed[std::size_t(2 * node(c.station))] = 1;
    if (c.slope) fixed[std::size_t(2 * node(c.station) + 1)] = 1;
  }
  std::vector<int> free_of(std::size_t(nd), -1), dof_of;
  for (int d = 0; d < nd; ++d)
    if (!fixed[std::size_t(d)]) {
      free_of[std::size_t(d)] = int(dof_of.size());
      dof_of.push_back(d);
    }
  const int nf = int(dof_of.size());
  Eigen::MatrixXd Mf(nf, nf), Kf(nf, nf), Pf(nf, nf);
  for (int i = 0; i < nf; ++i)
    for (int j = 0; j < nf; ++j) {
      Mf(i, j) = M(dof_of[std::size_t(i)], dof_of[std::size_t(j)]);
      Kf(i, j) = K(dof_of[std::size_t(i)], dof_of[std::size_t(j)]);
      Pf(i, j) = P(dof_of[std::size_t(i)], dof_of[std::size_t(j)]);
    }

  auto r = std::make_shared<ReducedRotor>();
  r->nfree = nf;
  if (!o_.reduction || o_.modes <= 0 || o_.modes >= nf || nf <= 48) {  // small models: solved in full
    r->T = Eigen::MatrixXd::Identity(nf, nf);
  } else {
    // reference springs: the bearings' mean direct stiffness (only shapes the basis)
    Eigen::MatrixXd K0 = Kf;
    std::vector<int> attach;
    const auto coef = coefficients(sys, spin, nu);
    for (std::size_t b = 0; b < coef.size(); ++b) {
      const int st = sys.supports()[b].station;
      const int fw = free_of[std::size_t(2 * node(st))], ft = free_of[std::size_t(2 * node(st) + 1)];
      const double kl = 0.5 * (coef[b].K(0, 0) + coef[b].K(1, 1)), ka = 0.5 * (coef[b].K_angular(0, 0) + coef[b].K_angular(1, 1));
      if (fw >= 0) {
        K0(fw, fw) += std::max(kl, 0.0);
        attach.push_back(fw);
      }
      const bool angular = coef[b].K_angular.cwiseAbs().maxCoeff() > 0.0 || coef[b].B_angular.cwiseAbs().maxCoeff() > 0.0;
      if (ft >= 0 && angular) {
        K0(ft, ft) += std::max(ka, 0.0);
        attach.push_back(ft);
      }
    }
    const double sigma = nu > 0.0 ? nu * nu : 1.0;
    const Eigen::MatrixXd Ks = K0 + sigma * Mf;
    const Eigen::LLT<Eigen::MatrixXd> llt(Ks);
    if (llt.info() != Eigen::Success)
      throw NumericalError("state_space: the finite-element rotor has a degree of freedom with neither mass nor "
                           "stiffness; it cannot be reduced");
    const Eigen::MatrixXd L = llt.matrixL();
    const Eigen::MatrixXd X = L.triangularView<Eigen::Lower>().solve(Mf);
    const Eigen::MatrixXd Y = L.triangularView<Eigen::Lower>().solve(X.transpose());  // L^-1 M L^-T
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (Y + Y.transpose()));
    const Eigen::VectorXd mu = es.eigenvalues();  // ascending; mu = 1/(lambda + sigma)
    std::vector<Eigen::VectorXd> basis;
    const double top = mu(nf - 1);
    for (int i = nf - 1; i >= 0 && int(basis.size()) < o_.modes; --i) {
      if (!(mu(i) > 1e-13 * top)) break;
      basis.push_back(L.transpose().triangularView<Eigen::Upper>().solve(es.eigenvectors().col(i)));
    }
    for (int d : attach) {
      Eigen::VectorXd e = Eigen::VectorXd::Zero(nf);
      e(d) = 1.0;
      basis.push_back(llt.solve(e));
    }
    // Ks-orthonormal basis (Gram-Schmidt, twice), dependent vectors dropped
    std::vector<Eigen::VectorXd> q;
    for (auto v : basis) {
      const double n0 = std::sqrt(v.dot(Ks * v));
      for (int pass = 0; pass < 2; ++pass)
        for (const auto& u : q) v -= u.dot(Ks * v) * u;
      const double n1 = std::sqrt(std::max(v.dot(Ks * v), 0.0));
      if (n1 > 1e-9 * n0) q.push_back(v / n1);
    }
    r->T.resize(nf, Eigen::Index(q.size()));
    for (std::size_t j = 0; j < q.size(); ++j) r->T.col(Eigen::Index(j)) = q[j];
  }
  r->Mr = r->T.transpose() * Mf * r->T;
  r->Kr = r->T.transpose() * Kf * r->T;
  r->Pr = r->T.transpose() * Pf * r->T;
  const Eigen::Index nr = r->T.cols();
  for (int st = 0; st < m.stationCount(); ++st) {
    const int fw = free_of[std::size_t(2 * node(st))], ft = free_of[std::size_t(2 * node(st) + 1)];
    r->w_row.push_back(fw >= 0 ? Eigen::RowVectorXd(r->T.row(fw)) : Eigen::RowVectorXd::Zero(nr));
    r->th_row.push_back(ft >= 0 ? Eigen::RowVectorXd(r->T.row(ft)) : Eigen::RowVectorXd::Zero(nr));
  }
  cache_[key.str()] = r;
  return *r;
}

DampedSearchResult StateSpace::findModes(const DampedSystem& sys, const DampedWindow& win) const {
  DampedSearchResult out;
  const auto& g = win.grid;
  if (g.size() < 2 || !(g.front() > 0.0) || !(g.back() > g.front()))
    throw InputError("state_space: the window grid must be positive and increasing");
  const double lo = g.front(), hi = g.back(), mid = std::sqrt(lo * hi);
  const auto& rows = sys.dofs();
  bool fwd = false, bwd = false;
  for (const auto& d : rows) (d.sense == Whirl::Forward ? fwd : bwd) = true;
  const bool complex_form = fwd != bwd;  // a decoupled (isotropic) problem: one whirl coordinate
  const ReducedRotor& rr = reduced(sys, sys.spin(mid), mid);
  last_size_ = int(rr.T.cols());
  const Eigen::Index n = rr.T.cols();

  auto build = [&](double spin, double nu_coef) {
    const auto coef = coefficients(sys, spin, nu_coef);
    Model md;
    md.complex_form = complex_form;
    if (complex_form) {
      md.K = rr.Kr.cast<Complex>();
      md.M = rr.Mr.cast<Complex>();
      md.C = (-kI * spin) * rr.Pr.cast<Complex>();
      for (std::size_t b = 0; b < coef.size(); ++b) {
        const int st = sys.supports()[b].station;
        auto add = [&](const Eigen::RowVectorXd& t, const Matrix2d& Kb, const Matrix2d& Bb) {
          const Complex k = 0.5 * (Kb(0, 0) + Kb(1, 1)) - kI * 0.5 * (Kb(0, 1) - Kb(1, 0));
          const Complex c = 0.5 * (Bb(0, 0) + Bb(1, 1)) - kI * 0.5 * (Bb(0, 1) - Bb(1, 0));
          const Eigen::MatrixXcd tt = (t.transpose() * t).cast<Complex>();
          md.K += k * tt;
          md.C += c * tt;
        };
        add(rr.w_row[std::size_t(st)], coef[b].K, coef[b].B);
        add(rr.th_row[std::size_t(st)], coef[b].K_angular, coef[b].B_angular);
      }
    } else {
      Eigen::MatrixXd K = Eigen::MatrixXd::Zero(2 * n, 2 * n), C = K, M = K;
      K.topLeftCorner(n, n) = K.bottomRightCorner(n, n) = rr.Kr;
      M.topLeftCorner(n, n) = M.bottomRightCorner(n, n) = rr.Mr;
      C.topRightCorner(n, n) = spin * rr.Pr;
      C.bottomLeftCorner(n, n) = -spin * rr.Pr;
      for (std::size_t b = 0; b < coef.size(); ++b) {
        const int st = sys.supports()[b].station;
        auto add = [&](const Eigen::RowVectorXd& t, const Matrix2d& Kb, const Matrix2d& Bb) {
          const Eigen::MatrixXd tt = t.transpose() * t;
          for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 2; ++j) {
              K.block(i * n, j * n, n, n) += Kb(i, j) * tt;
              C.block(i * n, j * n, n, n) += Bb(i, j) * tt;
            }
        };
        add(rr.w_row[std::size_t(st)], coef[b].K, coef[b].B);
        add(rr.th_row[std::size_t(st)], coef[b].K_angular, coef[b].B_angular);
      }
      md.K = K.cast<Complex>();
      md.C = C.cast<Complex>();
      md.M = M.cast<Complex>();
    }
    return md;
  };
  // eigenvalues in the positive-frequency representation of this problem
  const double s0 = -0.3819660112501051 * mid;
  std::set<double> overdamped;
  auto solve = [&](const Model& md) {
    std::vector<Complex> s;
    if (md.complex_form) {
      s = quadraticEigenvalues<Eigen::MatrixXcd>(md.K, md.C, md.M, s0);
    } else {
      s = quadraticEigenvalues<Eigen::MatrixXd>(md.K.real(), md.C.real(), md.M.real(), s0);
    }
    std::vector<Complex> keep;
    for (Complex v : s)
      if (std::fabs(v.imag()) <= 1e-9 * std::abs(v) && std::abs(v) >= lo && std::abs(v) <= hi) overdamped.insert(v.real());
    for (Complex v : s) {
      if (md.complex_form) {
        if (fwd && v.imag() > 0.0) keep.push_back(v);
        if (bwd && v.imag() < 0.0) keep.push_back(std::conj(v));
      } else if (v.imag() > 0.0) {
        keep.push_back(v);
      }
    }
    return keep;
  };
  std::vector<std::pair<Complex, Model>> found;
  auto nearest = [](const std::vector<Complex>& list, Complex target) {
    Complex best = list.empty() ? Complex(0.0) : list.front();
    for (Complex v : list)
      if (std::abs(v - target) < std::abs(best - target)) best = v;
    return best;
  };
  auto addFound = [&](Complex s, Model md) {
    if (!(std::abs(s) >= lo * (1 - 1e-12) && std::abs(s) <= hi * (1 + 1e-12))) return;
    for (const auto& f : found)
      if (std::abs(f.first - s) <= 1e-7 * std::abs(s)) return;
    found.emplace_back(s, std::move(md));
  };

  const auto c_lo = coefficients(sys, sys.spin(lo), lo), c_mid = coefficients(sys, sys.spin(mid), mid),
             c_hi = coefficients(sys, sys.spin(hi), hi);
  const bool constant = !sys.synchronous() && sameCoefficients(c_lo, c_mid) && sameCoefficients(c_mid, c_hi);
  if (constant) {
    Model md = build(sys.spin(mid), mid);
    for (Complex s : solve(md)) addFound(s, md);
  } else {
    // candidates, then the self-consistent frequency nu = |s(nu)| (coefficients and, on a
    // synchronous line, the spin evaluated at the mode's own frequency) by secant steps
    std::vector<Complex> cands;
    const std::vector<double> starts = sys.synchronous() ? g : std::vector<double>{mid};
    for (std::size_t k = 0; k < starts.size(); ++k) {
      const Model md = build(sys.spin(starts[k]), starts[k]);
      const double a = sys.synchronous() ? (k > 0 ? starts[k - 1] : lo) : 0.5 * lo;
      const double b = sys.synchronous() ? (k + 1 < starts.size() ? starts[k + 1] : hi) : 2.0 * hi;
      for (Complex s : solve(md))
        if (std::abs(s) >= a && std::abs(s) <= b) cands.push_back(s);
    }
    for (Complex c : cands) {
      Complex s = c;
      double x0 = std::abs(c), g0 = 0.0, xprev = 0.0;
      bool ok = false;
      Model md;
      for (int it = 0; it < 40; ++it) {
        md = build(sys.spin(x0), x0);
        const auto list = solve(md);
        if (list.empty()) break;
        s = nearest(list, s);
        const double g1 = std::abs(s) - x0;
        if (std::fabs(g1) <= 1e-12 * x0) {
          ok = true;
          break;
        }
        const double x1 = (it == 0 || g1 == g0) ? x0 + g1 : x0 - g1 * (x0 - xprev) / (g1 - g0);
        xprev = x0;
        g0 = g1;
        x0 = x1;
        if (!(x0 > 0.0)) break;
      }
      if (ok) addFound(s, md);
      else
        out.warnings.push_back("the mode near " + hz(std::abs(c)) +
                               ": frequency-dependent coefficients (or the synchronous spin) did not settle at the "
                               "mode's own frequency in 40 secant steps; not reported");
    }
  }
  for (double re : overdamped) {
    std::ostringstream o;
    o << "a real (overdamped, non-oscillating) eigenvalue s = " << re << " 1/s lies in the window; not reported as a mode";
    out.warnings.push_back(o.str());
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return std::abs(a.first) < std::abs(b.first); });
  for (const auto& [s, md] : found) {
    DampedMode mode;
    mode.nu = std::abs(s);
    mode.spin = sys.spin(mode.nu);
    mode.zeta = -s.real() / std::abs(s);
    mode.eigenvalue = s;
    mode.log_decrement = logDecrement(mode.zeta);
    // mode vector: null vector of K + s C + s^2 M (s in the solver's own representation)
    const Complex sr = md.complex_form && bwd ? std::conj(s) : s;
    const Eigen::MatrixXcd Q = md.K + sr * md.C + (sr * sr) * md.M;
    const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(Q, Eigen::ComputeFullV);
    const Eigen::VectorXcd v = svd.matrixV().col(Q.cols() - 1);
    Eigen::VectorXcd shape(Eigen::Index(rows.size()));
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const auto& t = rows[i].slope ? rr.th_row[std::size_t(rows[i].station)] : rr.w_row[std::size_t(rows[i].station)];
      Complex a, b;
      if (md.complex_form) {
        const Complex z = (t.cast<Complex>() * v)(0);
        a = z;
        b = std::conj(z);
      } else {
        const Complex ux = (t.cast<Complex>() * v.head(n))(0), uy = (t.cast<Complex>() * v.tail(n))(0);
        whirlFromCartesian(ux, uy, a, b);
      }
      shape(Eigen::Index(i)) = rows[i].sense == Whirl::Forward ? a : b;
    }
    const Eigen::Index ref = referenceRow(rows, shape);
    if (std::abs(shape(ref)) > 0.0) shape /= shape(ref);
    mode.shape = shape;
    out.modes.push_back(mode);
  }
  if (int(out.modes.size()) < win.modes)
    out.warnings.push_back("found " + std::to_string(out.modes.size()) + " of the " + std::to_string(win.modes) +
                           " modes sought in [" + hz(lo) + ", " + hz(hi) + "]");
  return out;
}

void register_into(Registry& registry) {
  ParamSchema s;
  s.integer("elements_per_segment", 2, "consistent-mass Euler-Bernoulli elements per segment", 1, 200);
  s.integer("modes", 8, "free-interface modes kept per plane in the reduced model (plus bearing attachment modes)", 1,
            100000);
  s.boolean("reduction", true, "reduce the finite-element model (false: solve the full model)");
  registry.add<DampedEigenStrategy>(
      "state_space",
      "complex eigenvalues of an assembled finite-element model of the same rotor and bearings (all modes at once)",
      std::move(s), [](const ParamSet& p) {
        Options o;
        o.elements_per_segment = int(p.integer("elements_per_segment"));
        o.modes = int(p.integer("modes"));
        o.reduction = p.boolean("reduction");
        return std::make_unique<StateSpace>(o);
      });
}

}  // namespace whirl::plugins::state_space
