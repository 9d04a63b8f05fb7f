#pragma once
/// @file IsolatorOde.hpp
/// The base-excited isolated mass as a first-order ODE system, x' = A x + b a(t), for any
/// TimeIntegrator plugin (e.g. `cvode`), and the driver that records channel histories.
/// The right-hand side is linear, so the exact Jacobian A is offered; the end of a pulse or
/// record is declared as a breakpoint.
#include <vector>

#include "whirl/core/Export.hpp"
#include "whirl/core/ProgressCallback.hpp"
#include "whirl/isolator/BaseInput.hpp"
#include "whirl/isolator/ResponseHistory.hpp"
#include "whirl/isolator/SixDofSystem.hpp"
#include "whirl/time/TimeIntegrator.hpp"

namespace whirl::isolator {

class WHIRL_API IsolatorOde final : public OdeSystem {
 public:
  /// Copies the state matrix; `input` is referenced and must outlive this object.
  IsolatorOde(const SixDofSystem& system, Axis axis, const BaseInput& input);
  int size() const override { return kStates; }
  void rhs(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
           Eigen::Ref<Eigen::VectorXd> dydt) const override;
  std::vector<double> breakpoints() const override;
  bool jacobian(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                Eigen::Ref<Eigen::MatrixXd> J) const override;

 private:
  Matrix12d A_;
  Vector12d b_;
  const BaseInput& input_;
};

/// Integrates from rest at t_begin = min(0, input start) and evaluates every channel of
/// `system` at `times` (ascending, > t_begin except that a first time equal to t_begin is
/// the rest state).
WHIRL_API ResponseHistory integrateTransient(const SixDofSystem& system, Axis axis,
                                             const BaseInput& input, const TimeIntegrator& integrator,
                                             const std::vector<double>& times,
                                             IntegrationReport* report = nullptr,
                                             const ProgressCallback& progress = {});

}  // namespace whirl::isolator
