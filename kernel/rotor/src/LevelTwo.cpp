#include "whirl/rotor/LevelTwo.hpp"

#include <cmath>
#include <sstream>

#include <Eigen/Dense>

#include "whirl/rotor/Pedestal.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/core/Units.hpp"

namespace whirl {

namespace {

const Complex kI(0.0, 1.0);

/// 2x2 Cartesian impedance [[Zxx, Zxy], [Zyx, Zyy]] -> whirl form (spec Sec. 2.4).
Matrix2cd toWhirl(const Matrix2cd& Z) {
  const Complex bar = 0.5 * (Z(0, 0) + Z(1, 1)), d = 0.5 * (Z(0, 0) - Z(1, 1));
  const Complex c = 0.5 * (Z(0, 1) - Z(1, 0)), dc = 0.5 * (Z(0, 1) + Z(1, 0));
  Matrix2cd W;
  W << bar - kI * c, d + kI * dc, d - kI * dc, bar + kI * c;
  return W;
}

double sq(double v) { return v * v; }

double blockAnisotropy(const Matrix2d& K, const Matrix2d& B, double nu) {
  const Matrix2d C = nu * B;
  const double num = sq(K(0, 1) + K(1, 0)) + sq(K(0, 0) - K(1, 1)) + sq(C(0, 1) + C(1, 0)) + sq(C(0, 0) - C(1, 1));
  const double den = K.squaredNorm() + C.squaredNorm();
  return den > 0.0 ? num / den : 0.0;
}

}  // namespace

double anisotropy(const BearingCoefficients& c, double nu) {
  return std::max(blockAnisotropy(c.K, c.B, nu), blockAnisotropy(c.K_angular, c.B_angular, nu));
}

void checkLevelTwoInputs(const RotorModel& model, const std::vector<BearingPlacement>& bearings) {
  const auto dofs = lateralActionDofs(model);
  if (dofs.empty())
    throw InputError(model.source + ": Level I needs at least one action station with lateral force "
                     "or moment capability ([[action]] capability = [\"force\"])");
  auto has = [&](int station, bool slope) {
    for (const auto& d : dofs)
      if (d.station == station && d.slope == slope) return true;
    return false;
  };
  for (const auto& b : bearings) {
    if (!has(b.station, false))
      throw InputError("bearing '" + b.name + "' at station " + std::to_string(b.station + 1) +
                       ": Level II bearings must sit at an action station with lateral force capability");
    if (b.bearing->hasAngularCoefficients() && !has(b.station, true))
      throw InputError("bearing '" + b.name + "' at station " + std::to_string(b.station + 1) +
                       " has angular coefficients but the action station has no lateral moment capability");
  }
}

LevelTwo::LevelTwo(const LevelOne& level_one, std::vector<BearingPlacement> bearings)
    : level1_(level_one), bearings_(std::move(bearings)) {
  const auto& dofs = level1_.dofs();
  const int n = int(dofs.size());
  nominal_lin_.assign(std::size_t(n), 0.0);
  nominal_ang_.assign(std::size_t(n), 0.0);
  auto find = [&](int station, bool slope) {
    for (int i = 0; i < n; ++i)
      if (dofs[std::size_t(i)].station == station && dofs[std::size_t(i)].slope == slope) return i;
    return -1;
  };
  for (const auto& k : level1_.model().nominal_springs) {
    const int i = find(k.station, false), j = find(k.station, true);
    if (i >= 0) nominal_lin_[std::size_t(i)] += k.k;
    if (j >= 0) nominal_ang_[std::size_t(j)] += k.k_theta;
  }
  for (const auto& b : bearings_) {
    const int i = find(b.station, false), j = find(b.station, true);
    if (i < 0)
      throw InputError("bearing '" + b.name + "' at station " + std::to_string(b.station + 1) +
                       ": Level II bearings must sit at an action station with lateral force capability");
    // the declared capability, not a probe (a fluid film has no coefficients at standstill)
    if (b.bearing->hasAngularCoefficients() && j < 0)
      throw InputError("bearing '" + b.name + "' at station " + std::to_string(b.station + 1) +
                       " has angular coefficients but the action station has no lateral moment capability");
    lin_dof_.push_back(i);
    ang_dof_.push_back(j);
  }
}

bool LevelTwo::isotropic(double spin, double nu) const {
  for (const auto& b : bearings_)
    if (anisotropy(b.bearing->coefficients(spin, nu), nu) > 1e-8) return false;
  return true;
}

Eigen::MatrixXcd LevelTwo::whirlImpedance(const LevelOnePoint& p, bool conservative) const {
  const int n = int(level1_.dofs().size());
  Eigen::MatrixXcd Z = Eigen::MatrixXcd::Zero(2 * n, 2 * n);
  Z.topLeftCorner(n, n) = p.Z[0].cast<Complex>();
  Z.bottomRightCorner(n, n) = p.Z[1].cast<Complex>();
  auto alter = [&](int i, const Matrix2cd& Zb, double nominal) {
    if (i < 0) return;
    Matrix2cd W = toWhirl(Zb);
    W(0, 0) -= nominal;
    W(1, 1) -= nominal;
    Z(i, i) += W(0, 0);
    Z(i, n + i) += W(0, 1);
    Z(n + i, i) += W(1, 0);
    Z(n + i, n + i) += W(1, 1);
  };
  // remove every nominal spring, then add the bearings
  for (std::size_t b = 0; b < bearings_.size(); ++b) {
    BearingCoefficients c = bearings_[b].bearing->coefficients(p.spin, p.nu);
    if (conservative) {
      c.K = 0.5 * (c.K + c.K.transpose()).eval();
      c.K_angular = 0.5 * (c.K_angular + c.K_angular.transpose()).eval();
      c.B.setZero();
      c.B_angular.setZero();
    }
    const Matrix4cd Zb = impedance(c, p.nu);
    alter(lin_dof_[b], Zb.topLeftCorner<2, 2>(), 0.0);
    alter(ang_dof_[b], Zb.bottomRightCorner<2, 2>(), 0.0);
  }
  for (int i = 0; i < n; ++i) {
    const double k = level1_.dofs()[std::size_t(i)].slope ? nominal_ang_[std::size_t(i)] : nominal_lin_[std::size_t(i)];
    Z(i, i) -= k;
    Z(n + i, n + i) -= k;
  }
  return Z;
}

// ---------------------------------------------------------------------------------------

LevelTwoFrequencyFunction::LevelTwoFrequencyFunction(const LevelTwo& l2, double spin, WhirlProblem problem,
                                                     bool count_exact)
    : l2_(l2), spin_(spin), problem_(problem), exact_(count_exact) {}

Eigen::MatrixXcd LevelTwoFrequencyFunction::block(const LevelOnePoint& p) const {
  const Eigen::MatrixXcd Zw = l2_.whirlImpedance(p, true);
  const Eigen::Index n = Zw.rows() / 2;
  if (problem_ == WhirlProblem::Forward) return Zw.topLeftCorner(n, n);
  if (problem_ == WhirlProblem::Backward) return Zw.bottomRightCorner(n, n);
  return Zw;
}

WideReal LevelTwoFrequencyFunction::value(double nu) const {
  ++evaluations_;
  const LevelOnePoint p = l2_.levelOne().evaluate(spin_, nu);
  const Eigen::MatrixXcd Z = block(p) / (nu * nu);
  WideReal f(Eigen::PartialPivLU<Eigen::MatrixXcd>(Z).determinant().real());  // Hermitian: real
  auto times = [&f](const WideReal& w) {
    f *= w.mantissa;
    f.exponent += w.exponent;
  };
  if (problem_ != WhirlProblem::Backward) times(p.det_clamped[0]);
  if (problem_ != WhirlProblem::Forward) times(p.det_clamped[1]);
  pedestalTerms(nu, &f, nullptr);
  return f;
}

std::optional<RootCount> LevelTwoFrequencyFunction::rootsBelow(double nu) const {
  const LevelOnePoint p = l2_.levelOne().evaluate(spin_, nu);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> es(block(p), Eigen::EigenvaluesOnly);
  long neg = long((es.eigenvalues().array() < 0.0).count());
  if (problem_ != WhirlProblem::Backward) neg += p.neg_clamped[0];
  if (problem_ != WhirlProblem::Forward) neg += p.neg_clamped[1];
  pedestalTerms(nu, nullptr, &neg);
  return RootCount{neg, exact_};
}

void LevelTwoFrequencyFunction::pedestalTerms(double nu, WideReal* f, long* negatives) const {
  // the pedestals as degrees of freedom (pedestalClampedBlocks): one whirl component of each
  // isotropic clamped block per decoupled problem, the whole 2x2 block in the coupled one
  for (const auto& b : l2_.bearings()) {
    for (const Matrix2d& S : pedestalClampedBlocks(*b.bearing, spin_, nu))
      foldClampedBlock(S, problem_ == WhirlProblem::Coupled, f, negatives);
  }
}

LevelTwoOrderLineFunction::LevelTwoOrderLineFunction(const LevelTwo& l2, double order, WhirlProblem problem,
                                                     bool count_exact)
    : l2_(l2), order_(order), problem_(problem), exact_(count_exact) {}

LevelTwoFrequencyFunction LevelTwoOrderLineFunction::at(double spin) const {
  return LevelTwoFrequencyFunction(l2_, spin, problem_, exact_);
}
WideReal LevelTwoOrderLineFunction::value(double spin) const { return at(spin).value(order_ * spin); }
std::optional<RootCount> LevelTwoOrderLineFunction::rootsBelow(double spin) const {
  return at(spin).rootsBelow(order_ * spin);
}

// ---------------------------------------------------------------------------------------

LevelTwoMode levelTwoMode(const LevelTwo& l2, double spin, double nu, WhirlProblem problem) {
  const LevelOnePoint p = l2.levelOne().evaluate(spin, nu);
  const Eigen::MatrixXcd Zw = l2.whirlImpedance(p, true);
  const Eigen::Index n = Zw.rows() / 2;
  Eigen::VectorXcd v = Eigen::VectorXcd::Zero(2 * n);
  auto nullVector = [](const Eigen::MatrixXcd& A) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> es(A);
    Eigen::Index k = 0;
    es.eigenvalues().cwiseAbs().minCoeff(&k);
    return Eigen::VectorXcd(es.eigenvectors().col(k));
  };
  if (problem == WhirlProblem::Forward) v.head(n) = nullVector(Zw.topLeftCorner(n, n));
  else if (problem == WhirlProblem::Backward) v.tail(n) = nullVector(Zw.bottomRightCorner(n, n));
  else v = nullVector(Zw);
  // normalise: the deflection DOF with the largest major radius -> major 1, phase 0
  const auto& dofs = l2.levelOne().dofs();
  Eigen::Index ref = 0;
  double best = -1.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double major = std::abs(v(i)) + std::abs(v(n + i));
    const bool deflection = !dofs[std::size_t(i)].slope;
    if ((deflection && major > best) || (best < 0.0 && i + 1 == n)) {
      best = major;
      ref = i;
    }
  }
  const Complex a = v(ref), b = v(n + ref);
  const Complex unit = std::abs(a + std::conj(b)) > 0.0 ? (a + std::conj(b)) / std::abs(a + std::conj(b)) : Complex(1.0);
  const double scale = std::abs(a) + std::abs(b);
  LevelTwoMode m;
  m.spin = spin;
  m.frequency = nu;
  m.problem = problem;
  for (Eigen::Index i = 0; i < n; ++i) {
    // a common phase factor e^{-i phi} rotates a by e^{-i phi} and b by e^{+i phi}
    const Complex fa = v(i) * std::conj(unit) / scale, fb = v(n + i) * unit / scale;
    m.forward.push_back(fa);
    m.backward.push_back(fb);
    m.orbits.push_back(orbitFromWhirl(fa, fb));
  }
  return m;
}

std::vector<LevelTwoMode> asynchronousResonances(const LevelTwo& l2, const EigenStrategy& search,
                                                 const ResonanceRequest& rq, std::vector<std::string>* warnings,
                                                 long* evaluations) {
  const auto grid = makeGrid(rq.nu_min, rq.nu_max, rq.points, rq.spacing);
  std::vector<LevelTwoMode> out;
  for (double spin : rq.speeds) {
    bool iso = true;
    for (double nu : grid) iso = iso && l2.isotropic(spin, nu);
    std::vector<WhirlProblem> problems;
    if (iso) {
      if (rq.forward) problems.push_back(WhirlProblem::Forward);
      if (rq.backward) problems.push_back(WhirlProblem::Backward);
    } else {
      problems.push_back(WhirlProblem::Coupled);
    }
    for (WhirlProblem pr : problems) {
      // the count is exact only for supports that do not change across the window
      bool constant = true;
      for (const auto& b : l2.bearings()) {
        // an undamped pedestal is a degree of freedom here (pedestalTerms): its bearing decides
        const BearingImpedance& src = countedStiffnessSource(*b.bearing, spin, grid.front(), spin, grid.back());
        const BearingCoefficients lo = src.coefficients(spin, grid.front());
        const BearingCoefficients hi = src.coefficients(spin, grid.back());
        constant = constant && lo.K == hi.K && lo.K_angular == hi.K_angular;
      }
      const bool exact = (spin == 0.0 || pr == WhirlProblem::Backward) && constant;
      LevelTwoFrequencyFunction f(l2, spin, pr, exact && iso);
      const SearchResult r = search.findRoots(f, grid);
      if (evaluations) *evaluations += f.evaluations();
      if (warnings) {
        std::ostringstream prefix;
        prefix << radPerSecToRpm(spin) << " rpm: ";
        for (const auto& w : r.warnings) warnings->push_back(prefix.str() + w);
      }
      for (const Root& root : r.roots) {
        LevelTwoMode m = levelTwoMode(l2, spin, root.x, pr);
        m.error_estimate = root.error_estimate;
        out.push_back(std::move(m));
      }
    }
  }
  return out;
}

}  // namespace whirl
