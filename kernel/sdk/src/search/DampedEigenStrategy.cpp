// Out-of-line destructors ("key functions") of the damped-eigen interfaces (typeinfo and
// vtables emitted once, in the kernel), and the small shared helpers of the contract.
#include <cmath>

#include "whirl/search/DampedEigenStrategy.hpp"

namespace whirl {

DampedSystem::~DampedSystem() = default;
DampedEigenStrategy::~DampedEigenStrategy() = default;

double logDecrement(double zeta) {
  if (!(std::fabs(zeta) < 1.0)) return std::numeric_limits<double>::quiet_NaN();
  return 2.0 * 3.14159265358979323846 * zeta / std::sqrt(1.0 - zeta * zeta);
}

Eigen::Index referenceRow(const std::vector<DampedDof>& dofs, const Eigen::VectorXcd& v) {
  Eigen::Index best = -1, any = 0;
  double best_abs = -1.0, any_abs = -1.0;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    const double a = std::abs(v(i));
    if (a > any_abs) {
      any_abs = a;
      any = i;
    }
    if (!dofs[std::size_t(i)].slope && a > best_abs) {
      best_abs = a;
      best = i;
    }
  }
  return best >= 0 && best_abs > 0.0 ? best : any;
}

}  // namespace whirl
