#include "whirl/rotor/Sweep.hpp"

#include <cerrno>
#include <cstdlib>

#include "whirl/core/Error.hpp"
#include "whirl/core/NumberText.hpp"
#include "whirl/core/Units.hpp"
#include "whirl/search/EigenStrategy.hpp"

namespace whirl {

std::vector<double> Sweep::grid(std::size_t group) const {
  const SweepGroup& g = groups.at(group);
  return makeGrid(g.lo, g.hi, g.points, spacing);
}

std::vector<double> Sweep::points() const {
  std::vector<double> all;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const auto g = grid(i);
    all.insert(all.end(), g.begin(), g.end());
  }
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  return all;
}

double Sweep::upper() const {
  double top = 0.0;
  for (const auto& g : groups) top = std::max(top, g.hi);
  return top;
}

namespace {

struct AxisKeys {
  const char* groups;
  const char* min;
  const char* max;
  const char* unit;
  double to_si;
  Quantity quantity;
  double limit;  ///< largest bound, in `unit`
};

AxisKeys keysOf(SweepAxis axis) {
  if (axis == SweepAxis::Speed)
    return {"speed_groups_rpm", "rpm_min", "rpm_max", "rpm", rpmToRadPerSec(1.0), Quantity::Speed, kMaxWindowRpm};
  return {"frequency_groups_hz", "f_min_hz", "f_max_hz", "Hz", hzToRadPerSec(1.0), Quantity::Frequency, kMaxWindowHz};
}

bool parseNumber(const std::string& text, double& v) {
  errno = 0;
  char* end = nullptr;
  v = std::strtod(text.c_str(), &end);
  return !text.empty() && end && *end == '\0' && errno != ERANGE && std::isfinite(v);
}

/// A group `entry` of the list given at `key` (its origin, or "study: key 'sec.key'").
SweepGroup parseGroup(const std::string& entry, const std::string& key, const AxisKeys& k) {
  const auto a = entry.find(':');
  const auto b = a == std::string::npos ? a : entry.find(':', a + 1);
  double lo = 0.0, hi = 0.0, n = 0.0;
  const bool ok = b != std::string::npos && entry.find(':', b + 1) == std::string::npos &&
                  parseNumber(entry.substr(0, a), lo) && parseNumber(entry.substr(a + 1, b - a - 1), hi) &&
                  parseNumber(entry.substr(b + 1), n);
  if (!ok)
    throw InputError(key + ": entry '" + entry + "' is not lower:upper:points (e.g. 4000:5000:11, in " +
                     k.unit + ")");
  if (n != std::floor(n) || n < 2 || n > 100000)
    throw InputError(key + ": entry '" + entry + "': points must be a whole number 2..100000");
  for (double bound : {lo, hi})
    if (bound < 0.0 || bound > k.limit)
      throw InputError(key + ": entry '" + entry + "': bound " + significant(bound, 10) +
                       " is out of range; valid: [0, " + significant(k.limit, 10) + "] " + k.unit);
  return SweepGroup{lo * k.to_si, hi * k.to_si, int(n)};
}

}  // namespace

void checkRootCount(const CharacteristicFunction& f, const std::vector<double>& grid, const std::string& what,
                    const std::string& keys) {
  const auto lo = f.rootsBelow(grid.front()), hi = f.rootsBelow(grid.back());
  if (!lo || !hi) return;
  const long n = hi->below - lo->below;
  if (n <= kMaxRootsPerWindow) return;
  throw InputError(what + " holds " + std::string(hi->exact ? "" : "at least ") + std::to_string(n) +
                   " roots by the root count, more than " + std::to_string(kMaxRootsPerWindow) +
                   ", the most one window is searched for (docs/user-guide.md, \"Limits and input errors\"): " + keys);
}

void declareSweep(ParamSchema& s, SweepAxis axis, const SweepDefaults& d) {
  const AxisKeys k = keysOf(axis);
  const std::string what = axis == SweepAxis::Speed ? "speed" : "frequency";
  if (s.find(k.groups)) return;  // both axes declared in one section (level1_listing): once
  s.words(k.groups, std::nullopt, {},
          std::string("groups of the ") + what + " window, lower:upper:points in " + k.unit +
              " (each a grid of its own; instead of " + k.min + ", " + k.max + ", " + d.count_key + ")");
  s.real(k.min, d.min >= 0.0 ? std::optional<double>(d.min) : std::nullopt, k.quantity,
         std::string("lower bound of the ") + what + " window" + (d.min >= 0.0 ? "" : " (required)"), 0.0, k.limit);
  s.real(k.max, std::nullopt, k.quantity, std::string("upper bound of the ") + what + " window (required)", 0.0,
         k.limit);
  if (!s.find(d.count_key)) s.integer(d.count_key, d.points, "grid points of the window", 2, 100000);
  if (!s.find(d.spacing_key)) s.text(d.spacing_key, d.spacing, {"geometric", "linear"}, "grid spacing");
}

Sweep readSweep(const ParamSet& p, const std::string& sec, SweepAxis axis, const SweepDefaults& d) {
  const AxisKeys k = keysOf(axis);
  const std::string gkey = sec + "." + k.groups;
  Sweep sw;
  sw.spacing = parseGridSpacing(p.text(d.spacing_key));
  const bool grouped = p.has(k.groups);
  if (grouped) {
    for (const std::string single : {k.min, k.max, d.count_key}) {
      if (p.given(single))
        throw InputError(p.origin(single) + ": " + sec + " gives both " + k.groups + " and " + single +
                         "; a group list carries its own bounds and point counts: use one form");
    }
    const auto& entries = p.words(k.groups);
    if (entries.empty()) throw InputError("study: " + gkey + " is empty; expected lower:upper:points, ...");
    const std::string at = p.given(k.groups) ? p.origin(k.groups) : "study: key '" + gkey + "'";
    for (const auto& e : entries) sw.groups.push_back(parseGroup(e, at, k));
  } else {
    const long n = p.integer(d.count_key);
    if (!p.has(k.min)) throw InputError("study: missing key '" + sec + "." + k.min + "'");
    if (!p.has(k.max)) throw InputError("study: missing key '" + sec + "." + k.max + "'");
    sw.groups.push_back(SweepGroup{p.real(k.min) * k.to_si, p.real(k.max) * k.to_si, int(n)});
  }
  for (std::size_t i = 0; i < sw.groups.size(); ++i) {
    try {
      sw.grid(i);  // validate now, before any analysis runs
    } catch (const InputError& e) {
      throw InputError("study: [" + sec + "] " + (grouped ? gkey + " group " + std::to_string(i + 1) : std::string("window")) +
                       ": " + e.what());
    }
  }
  return sw;
}

}  // namespace whirl
