#pragma once
/// @file TimeIntegrator.hpp
/// Interface: integrate a first-order ODE system y' = f(t, y).
///
/// Contract
/// - The integrator sees only the OdeSystem, never a structural model.
/// - `integrate` advances y from t0 through the ascending `output_times` (all > t0),
///   calling `observe(t, y)` at each; it stops exactly at every breakpoint the system
///   declares (discontinuities of the forcing or of its slope, e.g. the end of a shock
///   pulse) and restarts there. Failure to reach a time is a NumericalError naming the
///   time and the reason. On return y holds the state at the last output time.
/// - `rhs` and `jacobian` must not throw for states the integrator may try; if they do, the
///   integrator stops with a NumericalError carrying the message.
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "whirl/core/Export.hpp"
#include "whirl/plugin/PluginInfo.hpp"

namespace whirl {

class WHIRL_API OdeSystem {
 public:
  virtual ~OdeSystem();
  virtual int size() const = 0;
  virtual void rhs(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                   Eigen::Ref<Eigen::VectorXd> dydt) const = 0;
  /// Times at which the right-hand side is discontinuous.
  virtual std::vector<double> breakpoints() const;
  /// Optional exact Jacobian J = df/dy (size x size, already sized by the caller). Returns
  /// false when the system does not provide one; the integrator then approximates it.
  virtual bool jacobian(double /*t*/, const Eigen::Ref<const Eigen::VectorXd>& /*y*/,
                        Eigen::Ref<Eigen::MatrixXd> /*J*/) const {
    return false;
  }
};

struct IntegrationReport {
  long steps = 0;                 ///< accepted internal steps
  long rhs_evaluations = 0;
  long jacobian_evaluations = 0;  ///< exact or approximated Jacobians formed
  long error_test_failures = 0;   ///< rejected steps
  long restarts = 0;              ///< restarts at breakpoints
};

class WHIRL_API TimeIntegrator {
 public:
  virtual ~TimeIntegrator();
  virtual IntegrationReport integrate(
      const OdeSystem& system, double t0, const std::vector<double>& output_times,
      Eigen::Ref<Eigen::VectorXd> y,
      const std::function<void(double, const Eigen::VectorXd&)>& observe) const = 0;
};

template <> struct InterfaceKind<TimeIntegrator> {
  static constexpr const char* name = "integrator";
  static constexpr int rank = 3;
};

}  // namespace whirl
