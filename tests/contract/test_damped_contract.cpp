// DampedEigenStrategy contract (whirl/search/DampedEigenStrategy.hpp) over every registered
// damped_search key, on damped systems with closed-form modes, built as the kernel builds them
// (LevelTwoDampedSystem of a Level-II rotor on linear bearings):
// - one DOF: a point mass m on a bearing (k, c), its slope held: nu = sqrt(k/m) and
//   zeta = c / (2 sqrt(k m)) for light to heavy damping (the header: both definitions agree
//   for one DOF), the eigenvalue, the log decrement, the mode's spin, the shape normalised to
//   1 at its largest deflection;
// - two DOFs: two equal masses, each on a bearing (k, c), joined by a massless guided-guided
//   beam (k_s = 12 EI / L^3): damping proportional to mass, so each mode is a one-DOF system
//   (k and k + 2 k_s over m): both modes, ascending, each once, inside the window;
// - a window between the modes: no mode, and a warning saying so;
// - a synchronous line (spin = nu / order): the same mode, its spin nu / order;
// - the impedance is evaluated only inside the window.
// Case claims: `tolerance` (relative in nu, absolute in zeta; default 1e-8) on window grids of
// `points` (default 9, the seed's 4-11).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "ContractSupport.hpp"
#include "whirl/rotor/DampedAnalysis.hpp"
#include "whirl/rotor/LevelOne.hpp"
#include "whirl/rotor/LevelTwo.hpp"

using namespace whirl;
using whirl::contract::Case;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kE = 2.1e11, kD = 0.03, kL = 0.3;

RotorModel masslessShaft(int segments, double length) {
  RotorModel r;
  r.name = "contract rotor";
  r.materials.push_back(Material{"steel", 7850.0, kE, 8.1e10, 0});
  for (int k = 0; k < segments; ++k) r.segments.push_back(Segment{length / segments, kD, 0.0, 0.0, 0.0});
  return r;
}

std::unique_ptr<BearingImpedance> linearBearing(double k, double c) {
  RawParams p;
  p["k"] = RawParam{std::to_string(k), "contract", ""};
  p["b"] = RawParam{std::to_string(c), "contract", ""};
  return contract::registry().make<BearingImpedance>("linear", p, Units(), "contract bearing");
}

/// A Level-II rotor with its closed-form modes.
struct Reference {
  RotorModel model;
  std::vector<std::unique_ptr<BearingImpedance>> bearings;
  std::unique_ptr<ElementTransfer> element;
  std::unique_ptr<LevelOne> l1;
  std::unique_ptr<LevelTwo> l2;
  std::vector<double> nu, zeta;  ///< closed-form modes, ascending

  void build(const std::vector<int>& stations, double nu_max) {
    element = contract::registry().make<ElementTransfer>("euler_distributed", {}, Units(), "contract");
    l1 = std::make_unique<LevelOne>(model, *element, nu_max);
    std::vector<BearingPlacement> placed;
    for (std::size_t i = 0; i < stations.size(); ++i)
      placed.push_back({"b" + std::to_string(i + 1), stations[i], bearings[i].get()});
    l2 = std::make_unique<LevelTwo>(*l1, placed);
  }
};

/// Point mass m on one bearing (k, c), slope held.
std::unique_ptr<Reference> oneDof(double m, double k, double zeta) {
  auto r = std::make_unique<Reference>();
  r->model = masslessShaft(1, 0.1);
  r->model.bodies.push_back(RigidBody{"mass", 0, m, 0.0, 0.0, 0.0});
  r->model.constraints.push_back(Constraint{0, false, true, false});
  r->model.actions.push_back(ActionStation{0, false, true, false});
  const double c = 2.0 * zeta * std::sqrt(k * m);
  r->bearings.push_back(linearBearing(k, c));
  r->nu = {std::sqrt(k / m)};
  r->zeta = {zeta};
  r->build({0}, 4.0 * r->nu[0]);
  return r;
}

/// Two masses m on bearings (k, c) joined by a massless guided-guided beam.
std::unique_ptr<Reference> twoDof(double m, double k, double c) {
  auto r = std::make_unique<Reference>();
  r->model = masslessShaft(1, kL);
  for (int s : {0, 1}) {
    r->model.bodies.push_back(RigidBody{"mass", s, m, 0.0, 0.0, 0.0});
    r->model.constraints.push_back(Constraint{s, false, true, false});
    r->model.actions.push_back(ActionStation{s, false, true, false});
    r->bearings.push_back(linearBearing(k, c));
  }
  const double ks = 12.0 * kE * kPi * std::pow(kD, 4) / 64.0 / std::pow(kL, 3);
  for (double kk : {k, k + 2.0 * ks}) {
    r->nu.push_back(std::sqrt(kk / m));
    r->zeta.push_back(c / (2.0 * std::sqrt(kk * m)));
  }
  r->build({0, 1}, 4.0 * r->nu[1]);
  return r;
}

/// The system a strategy sees, recording every frequency evaluated outside [lo, hi].
class Watched final : public DampedSystem {
 public:
  Watched(const DampedSystem& s, double lo, double hi) : s_(s), lo_(lo), hi_(hi) {}
  const std::vector<DampedDof>& dofs() const override { return s_.dofs(); }
  DampedImpedance impedance(double nu) const override {
    if (nu < lo_ * (1 - 1e-12) || nu > hi_ * (1 + 1e-12)) outside.push_back(nu);
    return s_.impedance(nu);
  }
  double spin(double nu) const override { return s_.spin(nu); }
  bool synchronous() const override { return s_.synchronous(); }
  const AssembledRotor& rotor() const override { return s_.rotor(); }
  const ElementTransfer& element() const override { return s_.element(); }
  const std::vector<DampedSupport>& supports() const override { return s_.supports(); }
  mutable std::vector<double> outside;

 private:
  const DampedSystem& s_;
  double lo_, hi_;
};

std::string listed(const std::vector<std::string>& w) {
  std::string s;
  for (const auto& x : w) s += "\n  warning: " + x;
  return s;
}

class DampedContract : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    const Case& c = GetParam();
    ASSERT_TRUE(c.registered) << c.file << ": damped_search case for '" << c.key << "', which is not registered";
    tol_ = c.real("tolerance", 1e-8);
  }
  /// findModes on `system` over [lo, hi] (`points` of the case, default 9, geometric), through the watcher.
  DampedSearchResult find(const DampedSystem& system, double lo, double hi, int modes) const {
    const auto strategy = contract::make<DampedEigenStrategy>(GetParam());
    Watched watched(system, lo, hi);
    DampedWindow w;
    w.grid = makeGrid(lo, hi, int(GetParam().real("points", 9)), GridSpacing::Geometric);
    w.modes = modes;
    DampedSearchResult r = strategy->findModes(watched, w);
    EXPECT_TRUE(watched.outside.empty()) << "impedance evaluated outside the window [" << lo << ", " << hi
                                         << "] at " << watched.outside.front() << " rad/s";
    for (std::size_t i = 0; i < r.modes.size(); ++i) {
      EXPECT_TRUE(r.modes[i].nu >= lo && r.modes[i].nu <= hi) << "mode at " << r.modes[i].nu << " outside the window";
      if (i > 0) {
        EXPECT_LT(r.modes[i - 1].nu, r.modes[i].nu) << "modes not ascending (or one twice)";
      }
    }
    return r;
  }
  void expectMode(const DampedMode& md, const DampedSystem& system, double nu, double zeta) const {
    EXPECT_NEAR(md.nu / nu, 1.0, tol_) << "natural frequency";
    EXPECT_NEAR(md.zeta, zeta, tol_) << "damping ratio";
    EXPECT_NEAR(md.log_decrement, 2 * kPi * zeta / std::sqrt(1 - zeta * zeta), 10 * tol_) << "log decrement";
    EXPECT_NEAR(md.eigenvalue.real() / nu, -zeta, tol_) << "eigenvalue";
    EXPECT_NEAR(md.eigenvalue.imag() / nu, std::sqrt(1 - zeta * zeta), tol_) << "eigenvalue";
    EXPECT_NEAR(md.spin, system.spin(md.nu), 1e-9 * std::max(1.0, md.spin)) << "the mode's spin";
    EXPECT_TRUE(std::isfinite(md.error_estimate) && md.error_estimate >= 0.0);
    ASSERT_EQ(md.shape.size(), Eigen::Index(system.dofs().size())) << "one shape entry per DOF";
    const Eigen::Index ref = referenceRow(system.dofs(), md.shape);
    EXPECT_NEAR(std::abs(md.shape(ref) - Complex(1.0, 0.0)), 0.0, 1e-9) << "shape not normalised to 1 at its largest deflection";
  }
  double tol_ = 1e-8;
};

}  // namespace

TEST_P(DampedContract, OneDegreeOfFreedomClosedForm) {
  for (double zeta : {0.02, 0.3, 0.7}) {
    const auto ref = oneDof(12.0, 3.0e6, zeta);
    for (double spin : {0.0, 300.0}) {
      SCOPED_TRACE("zeta " + std::to_string(zeta) + ", spin " + std::to_string(spin));
      const auto sys = LevelTwoDampedSystem::atSpeed(*ref->l2, *ref->element, spin, WhirlProblem::Forward);
      const auto r = find(sys, 0.7 * ref->nu[0], 1.4 * ref->nu[0], 1);
      ASSERT_EQ(r.modes.size(), 1u) << listed(r.warnings);
      expectMode(r.modes[0], sys, ref->nu[0], zeta);
    }
  }
}

TEST_P(DampedContract, TwoModesAscendingEachOnce) {
  const auto ref = twoDof(10.0, 2.0e6, 800.0);
  for (WhirlProblem pr : {WhirlProblem::Forward, WhirlProblem::Backward}) {
    SCOPED_TRACE(problemName(pr));
    const auto sys = LevelTwoDampedSystem::atSpeed(*ref->l2, *ref->element, 100.0, pr);
    const auto r = find(sys, 0.8 * ref->nu[0], 1.25 * ref->nu[1], 2);
    ASSERT_EQ(r.modes.size(), 2u) << listed(r.warnings);
    for (int i = 0; i < 2; ++i) {
      SCOPED_TRACE("mode " + std::to_string(i + 1));
      expectMode(r.modes[std::size_t(i)], sys, ref->nu[std::size_t(i)], ref->zeta[std::size_t(i)]);
    }
  }
}

TEST_P(DampedContract, WindowWithoutAModeSaysSo) {
  const auto ref = twoDof(10.0, 2.0e6, 800.0);
  const auto sys = LevelTwoDampedSystem::atSpeed(*ref->l2, *ref->element, 0.0, WhirlProblem::Forward);
  const auto r = find(sys, 1.3 * ref->nu[0], 0.75 * ref->nu[1], 1);
  EXPECT_TRUE(r.modes.empty()) << "a mode at " << r.modes.front().nu << " rad/s in a window without one";
  EXPECT_FALSE(r.warnings.empty()) << "no warning for a window that holds no mode";
}

TEST_P(DampedContract, SynchronousLine) {
  const auto ref = oneDof(12.0, 3.0e6, 0.1);
  for (double order : {1.0, 2.0}) {
    SCOPED_TRACE("order " + std::to_string(order));
    const auto sys = LevelTwoDampedSystem::onOrderLine(*ref->l2, *ref->element, order, WhirlProblem::Forward);
    const auto r = find(sys, 0.7 * ref->nu[0], 1.4 * ref->nu[0], 1);
    ASSERT_EQ(r.modes.size(), 1u) << listed(r.warnings);
    expectMode(r.modes[0], sys, ref->nu[0], 0.1);
    EXPECT_NEAR(r.modes[0].spin, r.modes[0].nu / order, 1e-9 * r.modes[0].nu);
  }
}

INSTANTIATE_TEST_SUITE_P(DampedStrategies, DampedContract,
                         ::testing::ValuesIn(contract::casesFor<DampedEigenStrategy>("damped_search")),
                         [](const ::testing::TestParamInfo<Case>& i) { return i.param.label; });
