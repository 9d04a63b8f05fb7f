#pragma once
/// @file Sweep.hpp
/// Speed and frequency groups of an analysis' study section (seed spec Sec. 3.7). A window is
/// written either as one group, `<min key>`, `<max key>` and a point count, or as a list of
/// groups, `<groups key> = lower:upper:points, lower:upper:points, ...` (groups may overlap).
/// Every group is a grid of its own (geometric unless the spacing key says linear).
/// declareSweep adds the keys to an analysis' schema; readSweep reads them.
#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>
#include <tuple>
#include <vector>

#include "whirl/core/Export.hpp"
#include "whirl/core/Params.hpp"
#include "whirl/search/Grid.hpp"

namespace whirl {

/// Upper limits of every speed and frequency window (and of a spin speed): physically
/// generous, far below where 2*pi*f or a grid of the window overflows
/// (docs/user-guide.md, "Limits and input errors").
inline constexpr double kMaxWindowHz = 1e7;
inline constexpr double kMaxWindowRpm = 1e7;
/// Most roots (modes, critical speeds) one window of a lateral search may hold: a window whose
/// independent root count (Sturm / Wittrick-Williams) exceeds it is refused before the search,
/// with the count (a window of 504 critical speeds took 160 s). Split the window into groups.
inline constexpr long kMaxRootsPerWindow = 200;

class CharacteristicFunction;

/// InputError before a search if the root count of f (a lower bound where it is not exact)
/// finds more than kMaxRootsPerWindow roots in the window of `grid`; `what` names the search
/// and the window, `keys` what to change. Nothing if f has no count.
WHIRL_API void checkRootCount(const CharacteristicFunction& f, const std::vector<double>& grid, const std::string& what,
                              const std::string& keys);

struct SweepGroup {
  double lo = 0.0, hi = 0.0;  ///< SI (rad/s)
  int points = 0;
};

struct WHIRL_API Sweep {
  std::vector<SweepGroup> groups;
  GridSpacing spacing = GridSpacing::Geometric;

  /// The grid of one group.
  std::vector<double> grid(std::size_t group) const;
  /// Every group's grid merged into one ascending list without repeated points.
  std::vector<double> points() const;
  /// Largest upper bound of all groups.
  double upper() const;
};

/// How a section names its window: `speed_groups_rpm` or `rpm_min`/`rpm_max`, or
/// `frequency_groups_hz` or `f_min_hz`/`f_max_hz`.
enum class SweepAxis { Speed, Frequency };

/// What a section falls back to when a key is not given (bounds in rpm or Hz).
struct SweepDefaults {
  int points;
  const char* spacing;
  double min;             ///< default lower bound; < 0: the lower bound is required
  const char* count_key;  ///< key of the point count of the single-window form
  const char* spacing_key = "spacing";
};

/// Declares the window keys of `axis` in `schema`.
WHIRL_API void declareSweep(ParamSchema& schema, SweepAxis axis, const SweepDefaults& defaults);

/// Reads the window of section `section` from its validated keys. InputError naming the key
/// and the value when it is malformed, when both forms are given, or when a group is empty.
WHIRL_API Sweep readSweep(const ParamSet& p, const std::string& section, SweepAxis axis, const SweepDefaults& defaults);

/// Runs `search(group)` for every group and concatenates the returned lists in group order.
template <class Search>
auto searchEachGroup(const Sweep& sweep, Search search) {
  decltype(search(sweep.groups.front())) all;
  for (const SweepGroup& g : sweep.groups) {
    auto found = search(g);
    all.insert(all.end(), std::make_move_iterator(found.begin()), std::make_move_iterator(found.end()));
  }
  return all;
}

/// A copy of request `rq` searching group `g`: its bounds in fields `lo`, `hi` and its point count.
template <class Request>
Request forGroup(Request rq, double Request::*lo, double Request::*hi, const SweepGroup& g) {
  rq.*lo = g.lo;
  rq.*hi = g.hi;
  rq.points = g.points;
  return rq;
}

/// Roots found group by group: sorts them by (key, value) and drops a root that overlapping
/// groups found twice (values closer than 1e-6 relative or four times the larger error
/// estimate). `key(m)` returns a comparable tuple (e.g. speed and whirl sense), `value(m)` the
/// searched variable.
template <class Mode, class Key, class Value>
void mergeGroupRoots(std::vector<Mode>& modes, Key key, Value value) {
  std::stable_sort(modes.begin(), modes.end(), [&](const Mode& a, const Mode& b) {
    return std::make_tuple(key(a), value(a)) < std::make_tuple(key(b), value(b));
  });
  auto same = [&](const Mode& a, const Mode& b) {
    const double tol = std::max(1e-6 * std::abs(value(a)), 4.0 * std::max(a.error_estimate, b.error_estimate));
    return key(a) == key(b) && std::abs(value(a) - value(b)) <= tol;
  };
  modes.erase(std::unique(modes.begin(), modes.end(), same), modes.end());
}

}  // namespace whirl
