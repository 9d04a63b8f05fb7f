#include "LinearBearing.hpp"

#include <array>

namespace whirl::plugins::linear {

namespace {
const std::array<const char*, 4> kSuffix = {"xx", "xy", "yx", "yy"};

void fill(Matrix2d& m, const ParamSet& p, const std::string& prefix, const std::string& iso) {
  const double d = p.real(iso);
  m << d, 0.0, 0.0, d;
  for (int e = 0; e < 4; ++e) {
    const std::string key = prefix + kSuffix[std::size_t(e)];
    if (p.has(key)) m(e / 2, e % 2) = p.real(key);
  }
}

// Ranges (SI): those of the model's own stiffness and damping keys (docs/user-guide.md,
// "Limits and input errors"): isotropic values >= 0, single coefficients of either sign.
constexpr double kMaxStiffness = 1e20, kMaxDamping = 1e15;

void declare(ParamSchema& s, const std::string& prefix, Quantity q, const std::string& what, double limit) {
  for (const char* suffix : kSuffix)
    s.real(prefix + suffix, std::nullopt, q, what + " " + suffix + " (overrides the isotropic value)", -limit, limit);
}
}  // namespace

void register_into(Registry& registry) {
  ParamSchema s;
  s.real("k", 0.0, Quantity::Stiffness, "isotropic lineal stiffness (Kxx = Kyy)", 0.0, kMaxStiffness);
  s.real("b", 0.0, Quantity::Damping, "isotropic lineal damping (Bxx = Byy)", 0.0, kMaxDamping);
  s.real("k_theta", 0.0, Quantity::AngularStiffness, "isotropic angular stiffness", 0.0, kMaxStiffness);
  s.real("b_theta", 0.0, Quantity::AngularDamping, "isotropic angular damping", 0.0, kMaxDamping);
  declare(s, "k", Quantity::Stiffness, "lineal stiffness", kMaxStiffness);
  declare(s, "b", Quantity::Damping, "lineal damping", kMaxDamping);
  declare(s, "k_theta_", Quantity::AngularStiffness, "angular stiffness", kMaxStiffness);
  declare(s, "b_theta_", Quantity::AngularDamping, "angular damping", kMaxDamping);
  registry.add<BearingImpedance>(
      "linear", "constant stiffness and damping coefficients (16, or isotropic shorthands)",
      std::move(s), [](const ParamSet& p) {
        BearingCoefficients c;
        fill(c.K, p, "k", "k");
        fill(c.B, p, "b", "b");
        fill(c.K_angular, p, "k_theta_", "k_theta");
        fill(c.B_angular, p, "b_theta_", "b_theta");
        return std::make_unique<LinearBearing>(c);
      });
}

}  // namespace whirl::plugins::linear
