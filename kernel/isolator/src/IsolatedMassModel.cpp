#include "whirl/isolator/IsolatedMassModel.hpp"

#include <cmath>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "whirl/core/Error.hpp"
#include "whirl/core/NumberText.hpp"

namespace whirl::isolator {

namespace {

std::string show(double v) { return significant(v, 10); }

void checkTriple(const Vector3d& v, const std::string& what, const Isolator& iso, const std::string& src) {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(v[i]) || v[i] < 0.0) {
      throw InputError((iso.origin.empty() ? src : iso.origin) + ": isolator '" + iso.name + "' " + what +
                       " component " + "xyz"[i] + " = " + show(v[i]) + " (SI) must be finite and >= 0");
    }
  }
}

}  // namespace

double ModalDampingSpec::ratio(int index) const {
  if (ratios.empty()) return 0.0;
  if (ratios.size() == 1) return ratios.front();
  return ratios.at(std::size_t(index));
}

std::vector<Isolator> fourCornerIsolators(const FourCornerLayout& L) {
  const double xs[2] = {-L.a1, L.a2};
  const double zs[2] = {-L.c1, L.c2};
  std::vector<Isolator> out;
  int n = 0;
  for (double x : xs) {
    for (double z : zs) {
      Isolator iso;
      iso.name = std::to_string(++n);
      iso.position = Vector3d(x, -L.b, z);
      iso.stiffness = L.stiffness;
      iso.rotational_stiffness = L.rotational_stiffness;
      iso.damping = L.damping;
      iso.rotational_damping = L.rotational_damping;
      out.push_back(iso);
    }
  }
  return out;
}

bool IsolatedMassModel::hasIsolatorDamping() const {
  for (const auto& iso : isolators)
    if (iso.damping.any() || iso.rotational_damping.any()) return true;
  return false;
}

void IsolatedMassModel::validate() const {
  const std::string src = source.empty() ? std::string("model '") + name + "'" : source;
  if (!std::isfinite(mass) || !(mass > 0.0))
    throw InputError(src + ": the mass = " + show(mass) + " kg must be positive and finite");
  if (!inertia.allFinite()) throw InputError(src + ": the inertia tensor has non-finite entries");
  if ((inertia - inertia.transpose()).cwiseAbs().maxCoeff() > 1e-12 * inertia.cwiseAbs().maxCoeff())
    throw InputError(src + ": the inertia tensor must be symmetric");
  Eigen::SelfAdjointEigenSolver<Matrix3d> es(inertia);
  const Vector3d J = es.eigenvalues();
  if (!(J.minCoeff() > 0.0)) {
    throw InputError(src + ": the inertia tensor is not positive definite (principal moments " + show(J[0]) +
                     ", " + show(J[1]) + ", " + show(J[2]) + " kg*m^2); every moment of inertia must be positive");
  }
  if (!cg.allFinite()) throw InputError(src + ": the CG position is not finite");
  if (isolators.empty()) throw InputError(src + ": the model has no isolators");
  for (const auto& iso : isolators) {
    if (!iso.position.allFinite())
      throw InputError((iso.origin.empty() ? src : iso.origin) + ": isolator '" + iso.name + "' position is not finite");
    checkTriple(iso.stiffness, "stiffness", iso, src);
    checkTriple(iso.rotational_stiffness, "rotational_stiffness", iso, src);
    checkTriple(iso.damping, "damping", iso, src);
    checkTriple(iso.rotational_damping, "rotational_damping", iso, src);
  }
  const std::string dsrc = modal_damping.origin.empty() ? src : modal_damping.origin;
  if (modal_damping.ratios.size() != 0 && modal_damping.ratios.size() != 1 && modal_damping.ratios.size() != 6)
    throw InputError(dsrc + ": " + std::to_string(modal_damping.ratios.size()) +
                     " modal damping ratios given; valid: one for all modes or six (one per mode)");
  for (std::size_t i = 0; i < modal_damping.ratios.size(); ++i) {
    const double z = modal_damping.ratios[i];
    if (!std::isfinite(z) || z < 0.0 || z >= 1.0)
      throw InputError(dsrc + ": modal damping ratio " + std::to_string(i + 1) + " = " + show(z) +
                       " is invalid; valid: 0 <= ratio < 1 (Q = 1/(2 ratio) > 0.5)");
  }
}

}  // namespace whirl::isolator
