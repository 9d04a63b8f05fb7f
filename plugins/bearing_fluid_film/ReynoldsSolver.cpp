#include "ReynoldsSolver.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "whirl/core/Error.hpp"
#include "whirl/search/RootTools.hpp"

namespace whirl::plugins::fluid {

namespace {
constexpr double kPi = 3.14159265358979323846;
using SpMat = Eigen::SparseMatrix<double>;
using Factor = Eigen::SimplicialLDLT<SpMat>;

/// Journal state: eccentricity (x, y) and dimensionless tilt tau = slope * R / C (x, y).
struct State {
  double ex = 0, ey = 0, tx = 0, ty = 0;
  double h(double th, double z) const {
    return 1.0 - (ex + tx * z) * std::cos(th) - (ey + ty * z) * std::sin(th);
  }
};

/// d H / d parameter: 0 ex, 1 ey, 2 tx, 3 ty
double dh(int p, double th, double z) {
  switch (p) {
    case 0: return -std::cos(th);
    case 1: return -std::sin(th);
    case 2: return -z * std::cos(th);
    default: return -z * std::sin(th);
  }
}
}  // namespace

Cavitation parseCavitation(const std::string& text) {
  if (text == "reynolds") return Cavitation::Reynolds;
  if (text == "half_sommerfeld") return Cavitation::HalfSommerfeld;
  if (text == "none") return Cavitation::None;
  throw InputError("cavitation = '" + text + "' is not valid; valid: reynolds, half_sommerfeld, none");
}

const char* name(Cavitation c) {
  switch (c) {
    case Cavitation::Reynolds: return "reynolds";
    case Cavitation::HalfSommerfeld: return "half_sommerfeld";
    case Cavitation::None: return "none";
  }
  return "?";
}

ReynoldsGrid automaticGrid(double length_over_diameter, int n_theta) {
  if (!(length_over_diameter > 0.0) || !std::isfinite(length_over_diameter))
    throw InputError("Reynolds solver: L/D must be positive");
  auto roundUp = [](double cells, int lo, int hi) {
    const double capped = std::min(cells, double(hi));
    return std::clamp(8 * int(std::ceil(capped / 8.0 - 1e-9)), lo, hi);
  };
  ReynoldsGrid g;
  g.n_theta = n_theta > 0 ? n_theta : roundUp(std::max(240.0, 14.0 * kPi / length_over_diameter), 240, 2000);
  const double dtheta = 2.0 * kPi / g.n_theta;
  g.n_axial = roundUp(std::max(24.0, 2.0 * length_over_diameter / (3.0 * dtheta)), 24, 1000);
  return g;
}

struct ReynoldsSolver::Solution {
  State state;
  Eigen::VectorXd P;       // by unknown (full-film values for half_sommerfeld)
  std::vector<char> free;  // by unknown: in the solved (pressurised) system
  std::vector<int> local;  // unknown -> row of the factored system, -1 if not in it
  std::unique_ptr<Factor> factor;
  int iterations = 0;
};

ReynoldsSolver::ReynoldsSolver(ReynoldsOptions o) : o_(o) {
  if (!(o_.length_over_diameter > 0.0))
    throw InputError("Reynolds solver: L/D must be positive");
  if (o_.n_theta < 12 || o_.n_axial < 4)
    throw InputError("Reynolds solver: grid needs >= 12 circumferential and >= 4 axial cells");
  if (!(o_.groove_width >= 0.0 && o_.groove_width < 0.5 * kPi))
    throw InputError("Reynolds solver: groove width must be in [0, 90) deg");
  nt_ = o_.n_theta;
  nz_ = o_.n_axial;
  lambda_ = o_.length_over_diameter;
  dt_ = 2.0 * kPi / nt_;
  dz_ = 2.0 * lambda_ / nz_;
  // Dirichlet nodes: both ends and the groove nodes
  std::vector<char> groove(std::size_t(nt_), 0);
  if (o_.groove_width > 0.0) {
    for (double centre : {0.5 * kPi, 1.5 * kPi}) {
      int nearest = 0;
      double best = 1e9;
      bool any = false;
      for (int i = 0; i < nt_; ++i) {
        const double d = std::fabs(std::remainder(i * dt_ - centre, 2.0 * kPi));
        if (d <= 0.5 * o_.groove_width + 1e-12) groove[std::size_t(i)] = any = true;
        if (d < best) best = d, nearest = i;
      }
      if (!any) groove[std::size_t(nearest)] = 1;
    }
  }
  unknown_.assign(std::size_t(nt_ * (nz_ + 1)), -1);
  for (int j = 1; j < nz_; ++j)
    for (int i = 0; i < nt_; ++i) {
      if (groove[std::size_t(i)]) continue;
      unknown_[std::size_t(i + nt_ * j)] = int(node_of_.size());
      node_of_.push_back(i + nt_ * j);
    }
}

/// Face coefficients (H^3 at the faces over the squared cell width) of every unknown: E, W,
/// N, S; and the right-hand side f.
struct ReynoldsSolver::Faces {
  std::vector<double> aE, aW, aN, aS;
  Eigen::VectorXd f;
};

ReynoldsSolver::Faces ReynoldsSolver::faces(const Solution& s, const Eigen::Vector2d& deps) const {
  const int n = int(node_of_.size());
  const double it2 = 1.0 / (dt_ * dt_), iz2 = 1.0 / (dz_ * dz_);
  const std::size_t nn = static_cast<std::size_t>(n);
  Faces fc{std::vector<double>(nn), std::vector<double>(nn), std::vector<double>(nn), std::vector<double>(nn),
           Eigen::VectorXd(n)};
  for (int u = 0; u < n; ++u) {
    const int node = node_of_[std::size_t(u)];
    const int i = node % nt_, j = node / nt_;
    const double th = i * dt_, z = -lambda_ + j * dz_;
    const double hE = s.state.h(th + 0.5 * dt_, z), hW = s.state.h(th - 0.5 * dt_, z);
    const double hN = s.state.h(th, z + 0.5 * dz_), hS = s.state.h(th, z - 0.5 * dz_);
    fc.aE[std::size_t(u)] = hE * hE * hE * it2;
    fc.aW[std::size_t(u)] = hW * hW * hW * it2;
    fc.aN[std::size_t(u)] = hN * hN * hN * iz2;
    fc.aS[std::size_t(u)] = hS * hS * hS * iz2;
    const double hdot = -(deps.x() * std::cos(th) + deps.y() * std::sin(th));
    fc.f(u) = -6.0 * (hE - hW) / dt_ - 12.0 * hdot;
  }
  return fc;
}

void ReynoldsSolver::neighbours(int u, int out[4]) const {
  const int node = node_of_[std::size_t(u)];
  const int i = node % nt_, j = node / nt_;
  out[0] = unknown_[std::size_t((i + 1) % nt_ + nt_ * j)];
  out[1] = unknown_[std::size_t((i + nt_ - 1) % nt_ + nt_ * j)];
  out[2] = unknown_[std::size_t(i + nt_ * (j + 1))];
  out[3] = unknown_[std::size_t(i + nt_ * (j - 1))];
}

double ReynoldsSolver::applyM(const Faces& fc, const Eigen::VectorXd& P, int u) const {
  int nb[4];
  neighbours(u, nb);
  const double a[4] = {fc.aE[std::size_t(u)], fc.aW[std::size_t(u)], fc.aN[std::size_t(u)], fc.aS[std::size_t(u)]};
  double y = 0.0;
  for (int k = 0; k < 4; ++k) y += a[k] * (P(u) - (nb[k] >= 0 ? P(nb[k]) : 0.0));
  return y;
}

void ReynoldsSolver::solveOnFreeSet(const Faces& fc, Solution& s) const {
  const int n = int(node_of_.size());
  s.local.assign(std::size_t(n), -1);
  int m = 0;
  for (int u = 0; u < n; ++u)
    if (s.free[std::size_t(u)]) s.local[std::size_t(u)] = m++;
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(std::size_t(5 * m));
  Eigen::VectorXd rhs(m);
  for (int u = 0; u < n; ++u) {
    const int r = s.local[std::size_t(u)];
    if (r < 0) continue;
    int nb[4];
    neighbours(u, nb);
    const double a[4] = {fc.aE[std::size_t(u)], fc.aW[std::size_t(u)], fc.aN[std::size_t(u)], fc.aS[std::size_t(u)]};
    trip.emplace_back(r, r, a[0] + a[1] + a[2] + a[3]);
    for (int k = 0; k < 4; ++k)
      if (nb[k] >= 0 && s.local[std::size_t(nb[k])] >= 0) trip.emplace_back(r, s.local[std::size_t(nb[k])], -a[k]);
    rhs(r) = fc.f(u);
  }
  SpMat M(m, m);
  M.setFromTriplets(trip.begin(), trip.end());
  s.factor = std::make_unique<Factor>(M);
  if (s.factor->info() != Eigen::Success) throw NumericalError("Reynolds solver: factorisation failed");
  const Eigen::VectorXd x = s.factor->solve(rhs);
  s.P.setZero();
  for (int u = 0; u < n; ++u)
    if (s.local[std::size_t(u)] >= 0) s.P(u) = x(s.local[std::size_t(u)]);
}

bool ReynoldsSolver::updateActiveSet(const Faces& fc, Solution& s) const {
  const int n = int(node_of_.size());
  const double tol = 1e-13 * (s.P.cwiseAbs().maxCoeff() + 1e-300);
  const double ftol = 1e-12 * (fc.f.cwiseAbs().maxCoeff() + 1e-300);
  bool changed = false;
  for (int u = 0; u < n; ++u) {
    if (s.free[std::size_t(u)]) {
      if (s.P(u) < -tol) s.free[std::size_t(u)] = 0, changed = true;
    } else if (applyM(fc, s.P, u) - fc.f(u) < -ftol) {
      s.free[std::size_t(u)] = 1, changed = true;
    }
  }
  return changed;
}

ReynoldsSolver::Solution ReynoldsSolver::solve(const Eigen::Vector2d& eps, const Eigen::Vector2d& deps,
                                               const std::vector<char>* start) const {
  Solution s;
  s.state.ex = eps.x();
  s.state.ey = eps.y();
  if (!(eps.norm() < 1.0)) {
    std::ostringstream os;
    os << "Reynolds solver: eccentricity ratio " << eps.norm() << " >= 1 (journal touches the bearing)";
    throw NumericalError(os.str());
  }
  const int n = int(node_of_.size());
  const Faces fc = faces(s, deps);
  s.free.assign(std::size_t(n), 1);
  if (o_.cavitation == Cavitation::Reynolds) {
    if (start && start->size() == std::size_t(n))
      s.free = *start;  // a nearby state's pressurised region: the same solution in fewer iterations
    else
      for (int u = 0; u < n; ++u) s.free[std::size_t(u)] = fc.f(u) >= 0.0;
  }
  s.P = Eigen::VectorXd::Zero(n);
  for (int iter = 0; iter < 100; ++iter) {
    s.iterations = iter + 1;
    solveOnFreeSet(fc, s);
    if (o_.cavitation != Cavitation::Reynolds) return s;
    if (!updateActiveSet(fc, s)) return s;
  }
  throw NumericalError("Reynolds solver: the cavitation active set did not converge in 100 iterations");
}

FilmLoad ReynoldsSolver::integrate(const Eigen::VectorXd& P) const {
  FilmLoad l;
  const double w = dt_ * dz_;
  for (int u = 0; u < int(node_of_.size()); ++u) {
    const int node = node_of_[std::size_t(u)];
    const double th = (node % nt_) * dt_, z = -lambda_ + (node / nt_) * dz_;
    const double c = std::cos(th) * P(u) * w, sn = std::sin(th) * P(u) * w;
    l.force -= Eigen::Vector2d(c, sn);
    l.moment -= z * Eigen::Vector2d(c, sn);
  }
  return l;
}

FilmLoad ReynoldsSolver::load(const Eigen::Vector2d& eps, const Eigen::Vector2d& deps) const {
  Solution s = solve(eps, deps);
  Eigen::VectorXd P = s.P;
  if (o_.cavitation == Cavitation::HalfSommerfeld) P = P.cwiseMax(0.0);
  FilmLoad l = integrate(P);
  l.active_set_iterations = s.iterations;
  return l;
}

double ReynoldsSolver::equilibriumAttitude(double eps, Solution& s, FilmLoad& l) const {
  // the misalignment d(psi) of the force is exactly linear for a 360 deg film on a continuous
  // model; on the grid, d(psi) is bracketed and its root found by Brent's method
  auto misalignment = [&](double psi) {
    s = solve(Eigen::Vector2d(eps * std::cos(psi), eps * std::sin(psi)), Eigen::Vector2d::Zero(),
              s.free.empty() ? nullptr : &s.free);
    Eigen::VectorXd P = s.P;
    if (o_.cavitation == Cavitation::HalfSommerfeld) P = P.cwiseMax(0.0);
    l = integrate(P);
    return std::atan2(l.force.y(), -l.force.x());
  };
  double a = 0.5 * kPi, ma = misalignment(a);
  double b = a + ma, mb = misalignment(b);
  for (int it = 0; it < 40 && (ma > 0.0) == (mb > 0.0) && mb != 0.0; ++it) {
    const double step = (mb - ma) != 0.0 ? -mb * (b - a) / (mb - ma) : mb;
    a = b;
    ma = mb;
    b = a + std::clamp(step, -0.5, 0.5);
    mb = misalignment(b);
  }
  if ((ma > 0.0) == (mb > 0.0) && mb != 0.0)
    throw NumericalError("Reynolds solver: static equilibrium (attitude angle) not bracketed");
  const double psi = ma == 0.0 ? a : brentRoot(misalignment, a, b, ma, mb, 1e-13).first;
  if (std::fabs(misalignment(psi)) > 1e-7)
    throw NumericalError("Reynolds solver: static equilibrium (attitude angle) did not converge");
  return psi;
}

FilmLoad ReynoldsSolver::perturbationLoad(const Solution& s, const Eigen::VectorXd& rhs_full) const {
  const int n = int(node_of_.size());
  const bool clip = o_.cavitation == Cavitation::HalfSommerfeld;
  Eigen::VectorXd rhs(s.factor->rows());
  for (int u = 0; u < n; ++u)
    if (s.local[std::size_t(u)] >= 0) rhs(s.local[std::size_t(u)]) = rhs_full(u);
  const Eigen::VectorXd x = s.factor->solve(rhs);
  Eigen::VectorXd dP = Eigen::VectorXd::Zero(n);
  for (int u = 0; u < n; ++u) {
    if (s.local[std::size_t(u)] < 0) continue;
    if (clip && !(s.P(u) > 0.0)) continue;
    dP(u) = x(s.local[std::size_t(u)]);
  }
  return integrate(dP);
}

void ReynoldsSolver::perturbationRhs(const Solution& s, int p, Eigen::VectorXd& rk, Eigen::VectorXd& rb) const {
  const int n = int(node_of_.size());
  const double it2 = 1.0 / (dt_ * dt_), iz2 = 1.0 / (dz_ * dz_);
  for (int u = 0; u < n; ++u) {
    const int node = node_of_[std::size_t(u)];
    const int i = node % nt_, j = node / nt_;
    const double th = i * dt_, z = -lambda_ + j * dz_;
    int nb[4];
    neighbours(u, nb);
    const double fth[4] = {th + 0.5 * dt_, th - 0.5 * dt_, th, th};
    const double fz[4] = {z, z, z + 0.5 * dz_, z - 0.5 * dz_};
    const double scale[4] = {it2, it2, iz2, iz2};
    double mp = 0.0;  // (dM/dp) P
    for (int k = 0; k < 4; ++k) {
      const double hf = s.state.h(fth[k], fz[k]);
      const double da = 3.0 * hf * hf * dh(p, fth[k], fz[k]) * scale[k];
      mp += da * (s.P(u) - (nb[k] >= 0 ? s.P(nb[k]) : 0.0));
    }
    const double df = -6.0 * (dh(p, th + 0.5 * dt_, z) - dh(p, th - 0.5 * dt_, z)) / dt_;
    rk(u) = df - mp;
    rb(u) = 12.0 * (-dh(p, th, z));  // f = -12 dH/dtau, dH/dtau = sum dh(p) * rate_p
  }
}

FilmCharacteristics ReynoldsSolver::atEccentricity(double eps) const {
  if (!(eps > 0.0 && eps < 1.0)) {
    std::ostringstream os;
    os << "Reynolds solver: eccentricity ratio " << eps << " is outside (0, 1)";
    throw InputError(os.str());
  }
  // static equilibrium: rotate the journal until the film force points along -x
  Solution s;
  FilmLoad l;
  const double psi = equilibriumAttitude(eps, s, l);
  const double W = l.force.norm();
  FilmCharacteristics out;
  out.eps = eps;
  out.attitude = std::remainder(psi, 2.0 * kPi);
  out.sommerfeld = 2.0 * lambda_ / (kPi * W);

  // perturbations on the equilibrium's pressurised region
  const int n = int(node_of_.size());
  Eigen::Matrix<double, 4, 4> dK, dB;  // rows: Fx, Fy, Mx, My; cols: ex, ey, tx, ty
  for (int p = 0; p < 4; ++p) {
    Eigen::VectorXd rk(n), rb(n);
    perturbationRhs(s, p, rk, rb);
    const FilmLoad lk = perturbationLoad(s, rk), lb = perturbationLoad(s, rb);
    dK.col(p) << lk.force, lk.moment;
    dB.col(p) << lb.force, lb.moment;
  }
  const double tilt = 1.0 / (4.0 * lambda_ * lambda_);  // (R/L)^2
  out.K = -dK.topLeftCorner<2, 2>() / W;
  out.B = -dB.topLeftCorner<2, 2>() / W;
  out.K_tilt = -dK.bottomRightCorner<2, 2>() / W * tilt;
  out.B_tilt = -dB.bottomRightCorner<2, 2>() / W * tilt;
  return out;
}

FilmCharacteristics ReynoldsSolver::atSommerfeld(double S) const {
  if (!(S > 0.0) || !std::isfinite(S)) {
    std::ostringstream os;
    os << "Reynolds solver: Sommerfeld number " << S << " must be positive and finite";
    throw InputError(os.str());
  }
  std::vector<char> last;  // pressurised region of the previous eps
  auto lnS = [&](double eps) {
    if (o_.groove_width == 0.0) {  // 360 deg film: |F| does not depend on the attitude
      Solution s = solve(Eigen::Vector2d(eps, 0.0), Eigen::Vector2d::Zero(), last.empty() ? nullptr : &last);
      Eigen::VectorXd P = s.P;
      if (o_.cavitation == Cavitation::HalfSommerfeld) P = P.cwiseMax(0.0);
      last = s.free;
      return std::log(2.0 * lambda_ / (kPi * integrate(P).force.norm()));
    }
    return std::log(atEccentricity(eps).sommerfeld);
  };
  const double lo = 0.005, hi = 0.98;
  const double glo = lnS(lo) - std::log(S), ghi = lnS(hi) - std::log(S);
  if (!(glo >= 0.0 && ghi <= 0.0)) {
    std::ostringstream os;
    os << "Reynolds solver: Sommerfeld number " << S << " is outside the solver's range ["
       << std::exp(ghi + std::log(S)) << ", " << std::exp(glo + std::log(S))
       << "] (eccentricity ratio " << lo << " to " << hi << ")";
    throw InputError(os.str());
  }
  const double eps = brentRoot([&](double e) { return lnS(e) - std::log(S); }, lo, hi, glo, ghi, 1e-11).first;
  return atEccentricity(eps);
}

}  // namespace whirl::plugins::fluid
