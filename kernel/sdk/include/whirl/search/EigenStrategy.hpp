#pragma once
/// @file EigenStrategy.hpp
/// Interface: find the roots of a real characteristic function in a window.
///
/// Contract
/// - The caller supplies a CharacteristicFunction f(x) and an increasing grid
///   x_0 < x_1 < ... < x_{n-1} (n >= 2) that spans the window [x_0, x_{n-1}].
/// - `findRoots` returns every root it finds in [x_0, x_{n-1}], ascending, each once, with
///   an estimate of its absolute error. Roots it suspects but cannot resolve, or a grid it
///   judges too coarse, are reported as warnings, never silently dropped.
/// - If f offers a root count (`rootsBelow`, a Sturm / Wittrick-Williams count) an
///   implementation should use it to guarantee that no root is missed or duplicated.
///   Where it wants both at one point it should ask the count first: a function may then
///   reuse the work of the count (e.g. the assembled matrix) for the value.
/// - f is evaluated only inside the window; no extrapolation.
#include <optional>
#include <string>
#include <vector>

#include "whirl/core/Export.hpp"
#include "whirl/core/WideReal.hpp"
#include "whirl/plugin/PluginInfo.hpp"

namespace whirl {

/// Number of roots of f in (x_ref, x) counted independently of f's sign.
struct RootCount {
  long below = 0;      ///< number of roots below x (up to a constant offset)
  bool exact = false;  ///< true: count differences are exact; false: only a lower bound
};

class WHIRL_API CharacteristicFunction {
 public:
  virtual ~CharacteristicFunction();
  /// f(x), smooth (no poles) inside the window.
  virtual WideReal value(double x) const = 0;
  /// Optional independent root count below x.
  virtual std::optional<RootCount> rootsBelow(double x) const;
};

struct Root {
  double x = 0.0;               ///< root location
  double error_estimate = 0.0;  ///< estimated absolute error of x
};

struct SearchResult {
  std::vector<Root> roots;            ///< ascending
  std::vector<std::string> warnings;  ///< suspected misses, coarse grid, ...
};

class WHIRL_API EigenStrategy {
 public:
  virtual ~EigenStrategy();
  virtual SearchResult findRoots(const CharacteristicFunction& f,
                                 const std::vector<double>& grid) const = 0;
};

template <> struct InterfaceKind<EigenStrategy> {
  static constexpr const char* name = "search";
  static constexpr int rank = 2;
};

}  // namespace whirl
