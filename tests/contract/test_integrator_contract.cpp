// TimeIntegrator contract (whirl/time/TimeIntegrator.hpp) over every registered integrator key,
// on systems with closed-form solutions:
// - exponential decay, a harmonic oscillator (with and without an exact Jacobian) and a decay
//   driven by a rectangular pulse whose two ends are breakpoints: the state at every output
//   time within the case's `accuracy` (relative to the solution's scale; default 1e-6);
// - `observe` is called once per output time, in order, with exactly the requested time (the
//   same double), and y holds the last observed state on return;
// - no internal step crosses a breakpoint: the right-hand side is never evaluated past a
//   breakpoint before it has been reached, nor before it afterwards;
// - a right-hand side that throws stops the integration with a NumericalError carrying its
//   message; a solution that cannot be continued (finite-time blow-up) is a NumericalError;
// - nothing printed.
#include <gtest/gtest.h>

#include <cmath>

#include "ContractSupport.hpp"
#include "whirl/core/Error.hpp"

using namespace whirl;
using whirl::contract::Case;

namespace {

constexpr double kPi = 3.14159265358979323846;

/// y' = -lambda y + U on (t1, t2] (else 0); breakpoints t1, t2 when U != 0.
class Decay final : public OdeSystem {
 public:
  Decay(double lambda, double U = 0.0, double t1 = 0.0, double t2 = 0.0) : l_(lambda), U_(U), t1_(t1), t2_(t2) {}
  int size() const override { return 1; }
  void rhs(double t, const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> d) const override {
    calls.push_back(t);
    d(0) = -l_ * y(0) + (t > t1_ && t <= t2_ ? U_ : 0.0);
  }
  std::vector<double> breakpoints() const override {
    if (U_ == 0.0) return {};
    return {t2_, t1_, 50.0};  // unsorted, and one past the last output time
  }
  bool jacobian(double, const Eigen::Ref<const Eigen::VectorXd>&, Eigen::Ref<Eigen::MatrixXd> J) const override {
    J(0, 0) = -l_;
    return true;
  }
  /// Exact solution from y(t0) = y0.
  double exact(double t, double t0, double y0) const {
    double y = y0 * std::exp(-l_ * (t - t0));
    const double a = std::max(t0, t1_), b = std::min(t, t2_);  // forcing active over (a, b]
    if (U_ != 0.0 && b > a) y += U_ / l_ * (std::exp(-l_ * (t - b)) - std::exp(-l_ * (t - a)));
    return y;
  }
  mutable std::vector<double> calls;

 private:
  double l_, U_, t1_, t2_;
};

/// x'' + w^2 x = 0 as (x, v).
class Oscillator final : public OdeSystem {
 public:
  Oscillator(double w, bool jacobian) : w_(w), jac_(jacobian) {}
  int size() const override { return 2; }
  void rhs(double, const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> d) const override {
    d(0) = y(1);
    d(1) = -w_ * w_ * y(0);
  }
  bool jacobian(double, const Eigen::Ref<const Eigen::VectorXd>&, Eigen::Ref<Eigen::MatrixXd> J) const override {
    if (!jac_) return false;
    J << 0.0, 1.0, -w_ * w_, 0.0;
    return true;
  }

 private:
  double w_;
  bool jac_;
};

/// Throws from its right-hand side after t = 0.5.
class Throwing final : public OdeSystem {
 public:
  int size() const override { return 1; }
  void rhs(double t, const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> d) const override {
    if (t > 0.5) throw NumericalError("contract rhs refuses t > 0.5");
    d(0) = -y(0);
  }
};

/// y' = y^2, y(0) = 1: y = 1 / (1 - t), no solution past t = 1.
class BlowUp final : public OdeSystem {
 public:
  int size() const override { return 1; }
  void rhs(double, const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> d) const override {
    d(0) = y(0) * y(0);
  }
};

struct Observed {
  std::vector<double> t;
  std::vector<Eigen::VectorXd> y;
  std::function<void(double, const Eigen::VectorXd&)> fn() {
    return [this](double at, const Eigen::VectorXd& v) {
      t.push_back(at);
      y.push_back(v);
    };
  }
};

class IntegratorContract : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    const Case& c = GetParam();
    ASSERT_TRUE(c.registered) << c.file << ": integrator case for '" << c.key << "', which is not registered";
    integrator_ = contract::make<TimeIntegrator>(c);
    accuracy_ = c.real("accuracy", 1e-6);
  }
  /// Integrates, checking the output times and the returned state; returns the observations.
  Observed run(const OdeSystem& s, double t0, const std::vector<double>& times, Eigen::VectorXd& y) const {
    Observed o;
    std::string printed = contract::captureOutput([&] { integrator_->integrate(s, t0, times, y, o.fn()); });
    EXPECT_EQ(printed, "") << "the integrator printed";
    EXPECT_EQ(o.t, times) << "observe() not called exactly once at every requested time, in order";
    if (!o.y.empty()) {
      EXPECT_TRUE(y == o.y.back()) << "y on return is not the state at the last output time";
    }
    return o;
  }
  std::unique_ptr<TimeIntegrator> integrator_;
  double accuracy_ = 1e-6;
};

std::vector<double> irregularTimes(double end, int n) {
  std::vector<double> t;
  for (int i = 1; i <= n; ++i) t.push_back(end * std::pow(double(i) / n, 1.3));
  return t;
}

}  // namespace

TEST_P(IntegratorContract, ExponentialDecay) {
  const Decay s(3.0);
  Eigen::VectorXd y(1);
  y << 2.0;
  const auto times = irregularTimes(2.0, 17);
  const Observed o = run(s, 0.0, times, y);
  for (std::size_t i = 0; i < o.t.size(); ++i)
    EXPECT_NEAR(o.y[i](0), s.exact(o.t[i], 0.0, 2.0), accuracy_ * 2.0) << "t = " << o.t[i];
}

TEST_P(IntegratorContract, HarmonicOscillatorWithAndWithoutJacobian) {
  const double w = 2 * kPi * 5.0;  // five periods
  for (bool jac : {true, false}) {
    SCOPED_TRACE(jac ? "exact Jacobian" : "no Jacobian");
    const Oscillator s(w, jac);
    Eigen::VectorXd y(2);
    y << 1.0, 0.0;
    const auto times = irregularTimes(1.0, 40);
    const Observed o = run(s, 0.0, times, y);
    for (std::size_t i = 0; i < o.t.size(); ++i) {
      EXPECT_NEAR(o.y[i](0), std::cos(w * o.t[i]), accuracy_) << "t = " << o.t[i];
      EXPECT_NEAR(o.y[i](1) / w, -std::sin(w * o.t[i]), accuracy_) << "t = " << o.t[i];
    }
  }
}

TEST_P(IntegratorContract, BreakpointsAreHonoured) {
  // pulse on (0.37, 0.8]: 0.37 falls between output times, 0.8 is one; from t0 = 0.1
  const double t1 = 0.37, t2 = 0.8, U = 40.0;
  const Decay s(3.0, U, t1, t2);
  Eigen::VectorXd y(1);
  y << 0.5;
  const std::vector<double> times = {0.2, 0.3, 0.5, 0.7, 0.8, 0.95, 1.3, 2.0};
  const Observed o = run(s, 0.1, times, y);
  for (std::size_t i = 0; i < o.t.size(); ++i)
    EXPECT_NEAR(o.y[i](0), s.exact(o.t[i], 0.1, 0.5), accuracy_ * U / 3.0) << "t = " << o.t[i];
  for (double bp : {t1, t2}) {
    // the calls split at bp: everything up to the first call past it is at or before it
    std::size_t first_after = s.calls.size();
    for (std::size_t k = 0; k < s.calls.size(); ++k)
      if (s.calls[k] > bp) {
        first_after = k;
        break;
      }
    for (std::size_t k = first_after; k < s.calls.size(); ++k)
      EXPECT_GE(s.calls[k], bp) << "right-hand side at t = " << s.calls[k] << " after a step past the breakpoint " << bp;
    EXPECT_LT(first_after, s.calls.size());
  }
  for (double t : s.calls) EXPECT_LE(t, times.back() * (1 + 1e-12)) << "right-hand side past the last output time";
}

TEST_P(IntegratorContract, ThrowingRightHandSideIsANumericalErrorWithItsMessage) {
  const Throwing s;
  Eigen::VectorXd y(1);
  y << 1.0;
  try {
    integrator_->integrate(s, 0.0, {0.25, 1.0}, y, [](double, const Eigen::VectorXd&) {});
    ADD_FAILURE() << "no error";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("contract rhs refuses t > 0.5"), std::string::npos) << e.what();
  }
}

TEST_P(IntegratorContract, UnreachableTimeIsANumericalError) {
  const BlowUp s;
  Eigen::VectorXd y(1);
  y << 1.0;
  Observed o;
  std::string printed;
  EXPECT_THROW(printed = contract::captureOutput([&] { integrator_->integrate(s, 0.0, {0.5, 2.0}, y, o.fn()); }),
               NumericalError);
  ASSERT_EQ(o.t.size(), 1u) << "the time before the blow-up is observed";
  EXPECT_NEAR(o.y[0](0), 2.0, accuracy_ * 2.0);
}

INSTANTIATE_TEST_SUITE_P(Integrators, IntegratorContract,
                         ::testing::ValuesIn(contract::casesFor<TimeIntegrator>("integrator")),
                         [](const ::testing::TestParamInfo<Case>& i) { return i.param.label; });
