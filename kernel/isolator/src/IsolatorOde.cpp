#include "whirl/isolator/IsolatorOde.hpp"

#include <algorithm>
#include <sstream>

#include "whirl/core/Error.hpp"

namespace whirl::isolator {

IsolatorOde::IsolatorOde(const SixDofSystem& system, Axis axis, const BaseInput& input)
    : A_(system.stateMatrix()), b_(system.inputVector(axis)), input_(input) {}

void IsolatorOde::rhs(double t, const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> dydt) const {
  const Eigen::Map<const Vector12d> x(y.data());
  Eigen::Map<Vector12d> dx(dydt.data());
  dx.noalias() = A_ * x;
  dx += b_ * input_(t);
}

std::vector<double> IsolatorOde::breakpoints() const { return input_.breakpoints(); }

bool IsolatorOde::jacobian(double, const Eigen::Ref<const Eigen::VectorXd>&, Eigen::Ref<Eigen::MatrixXd> J) const {
  J = A_;
  return true;
}

ResponseHistory integrateTransient(const SixDofSystem& system, Axis axis, const BaseInput& input,
                                   const TimeIntegrator& integrator, const std::vector<double>& times,
                                   IntegrationReport* report, const ProgressCallback& progress) {
  const double t0 = std::min(0.0, input.start());
  if (times.empty()) throw InputError("transient: no output times");
  if (times.front() < t0) throw InputError("transient: output times start before the analysis start");
  const IsolatorOde ode(system, axis, input);
  const ChannelSet& ch = system.channels();
  ResponseHistory h;
  h.time = times;
  h.values.setZero(Eigen::Index(times.size()), ch.size());
  std::vector<double> outs(times.begin(), times.end());
  std::size_t row = 0;
  if (outs.front() == t0) {  // the rest state
    outs.erase(outs.begin());
    row = 1;
  }
  Eigen::VectorXd y = Eigen::VectorXd::Zero(kStates);
  Eigen::VectorXd out(ch.size());
  const IntegrationReport rep = integrator.integrate(ode, t0, outs, y, [&](double t, const Eigen::VectorXd& x) {
    if (row >= h.time.size() || t != h.time[row]) {
      std::ostringstream os;
      os << "transient: the integrator reported t = " << t << " s where output " << row + 1 << " was expected";
      throw NumericalError(os.str());
    }
    out.noalias() = ch.rows * x;
    h.values.row(Eigen::Index(row)) = out.transpose();
    ++row;
    if (progress) progress(row, h.time.size());
  });
  if (row != h.time.size()) throw NumericalError("transient: the integrator stopped before the last output time");
  if (report) *report = rep;
  return h;
}

}  // namespace whirl::isolator
