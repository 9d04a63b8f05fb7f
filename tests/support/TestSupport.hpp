#pragma once
// Shared helpers for the test suite: a registry loaded from the build's plugin folder and
// small builders for analytic reference rotors.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "whirl/rotor/LateralModes.hpp"
#include "whirl/rotor/RotorModel.hpp"
#include "whirl/plugin/Registry.hpp"
#include "whirl/study/Study.hpp"

namespace whirl::test {

/// The registry with the built-in analyses and every plugin of the build loaded.
inline Registry& registry() {
  static Registry* r = [] {
    auto* reg = new Registry();  // intentionally never destroyed: plugins stay loaded
    registerBuiltInAnalyses(*reg);
    reg->loadDirectory(WHIRL_TEST_PLUGIN_DIR);
    return reg;
  }();
  return *r;
}

inline std::unique_ptr<ElementTransfer> element(const std::string& key, RawParams p = {}) {
  return registry().make<ElementTransfer>(key, p, Units(), "test");
}
inline std::unique_ptr<EigenStrategy> search(const std::string& key, RawParams p = {}) {
  return registry().make<EigenStrategy>(key, p, Units(), "test");
}
inline RawParams params(std::initializer_list<std::pair<const char*, std::string>> list) {
  RawParams out;
  for (const auto& [k, v] : list) out[k] = RawParam{v, std::string("test key ") + k, ""};
  return out;
}

/// Solid uniform steel-like shaft of length L [m], diameter d [m], split into n equal segments.
inline RotorModel uniformShaft(double L, double d, int n, double E = 2.1e11, double rho = 7850.0,
                               double G = 8.1e10) {
  RotorModel m;
  m.name = "uniform shaft";
  m.materials.push_back(Material{"steel", rho, E, G, 0});
  for (int k = 0; k < n; ++k) m.segments.push_back(Segment{L / n, d, 0.0, d, 0.0});
  return m;
}

/// Bearings of a model created through the registry.
struct Bearings {
  std::vector<std::unique_ptr<BearingImpedance>> owned;
  std::vector<const BearingImpedance*> view;
};
inline Bearings makeBearings(const RotorModel& m) {
  Bearings b;
  for (const auto& spec : m.bearings) {
    b.owned.push_back(registry().make<BearingImpedance>(spec.model, spec.params, m.units, spec.name));
    b.view.push_back(b.owned.back().get());
  }
  return b;
}

/// Roots of cos(x) cosh(x) = 1 (free-free and clamped-clamped beams), x > 0.
inline double freeFreeBetaL(int n) {
  long double x = (2.0L * n + 1.0L) * 3.14159265358979323846264338L / 2.0L;
  for (int it = 0; it < 50; ++it) {
    const long double f = cosl(x) * coshl(x) - 1.0L;
    const long double df = -sinl(x) * coshl(x) + cosl(x) * sinhl(x);
    x -= f / df;
  }
  return double(x);
}

constexpr double kPi = 3.14159265358979323846;

/// A 2-m steel shaft (4 segments, SI) on two bearings: `left` at station 1 with the lines
/// `left_lines` (its model and parameters), `right` at station 5 linear, k = 1e7 N/m.
inline std::string shaftOnBearings(const std::string& left_lines) {
  return R"([model]
units = "si"
[[material]]
density = 7850
elastic_modulus = 2e11
shear_modulus = 8e10
[[segment]]
length = 0.5
outer_diameter = 0.05
count = 4
[[bearing]]
name = "left"
station = 1
)" + left_lines + R"([[bearing]]
name = "right"
station = 5
model = "linear"
k = 1e7
)";
}

}  // namespace whirl::test
