#pragma once
// Helpers shared by the rotor analyses (not installed): column units, whirl senses, station
// numbers, bearing revisions from a study section, the search statistics line.
#include <map>
#include <string>
#include <vector>

#include "whirl/analysis/Analysis.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/core/NumberText.hpp"
#include "whirl/rotor/LateralModes.hpp"
#include "whirl/rotor/RotorSystem.hpp"

namespace whirl::rotor_analyses {

constexpr double kDeg = 57.295779513082320876798;

inline ColumnUnit fixedUnit(const char* label) { return ColumnUnit::fixed(label); }
inline ColumnUnit unitOf(Quantity q) { return ColumnUnit::of(q); }

/// The `whirl` key of a section: both | forward | backward.
inline void declareWhirl(ParamSchema& s, const char* def, const char* what = "whirl senses searched") {
  s.text("whirl", def, {"both", "forward", "backward"}, what);
}
inline void senses(const ParamSet& p, bool& forward, bool& backward) {
  const std::string& w = p.text("whirl");
  forward = w == "both" || w == "forward";
  backward = w == "both" || w == "backward";
}

/// Where the value of `key` of section `sec` comes from, to begin a message: its origin
/// ("study.ini:7: key 'sec.key'", "--set sec.key=v"), or "study: key 'sec.key'" for a default.
inline std::string placeOf(const ParamSet& p, const std::string& sec, const std::string& key) {
  return p.given(key) ? p.origin(key) : "study: key '" + sec + "." + key + "'";
}

/// 0-based station of a 1-based station number given at `place` (placeOf); InputError with
/// the valid range.
inline int station(const RotorModel& m, double v, const std::string& place) {
  if (v != std::floor(v) || v < 1 || v > m.stationCount())
    throw InputError(place + ": entry " + roundTrip(v) + " is not a station number; valid: 1.." +
                     std::to_string(m.stationCount()));
  return int(v) - 1;
}

/// The Level-II bearing revisions of a section (its bearing.NAME keys): name -> raw text.
inline void declareRevisions(ParamSchema& s) {
  s.text("bearing.*", "", {},
         "Level-II revision of model bearing NAME for this analysis: '[model=PLUGIN] key=value ...' "
         "(the seed's Level II bearing cards)");
}
inline std::map<std::string, RawParam> revisions(const ParamSet& p) {
  std::map<std::string, RawParam> out;
  for (const auto& key : p.family("bearing.*")) out[key.substr(8)] = *p.raw(key);
  return out;
}

/// "  (N characteristic-function evaluations, X ms)", its warnings and a blank line.
inline void reportSearch(Results& r, const ModalSearchStats& stats, const std::string& table) {
  r.evaluations[table] += stats.evaluations;
  r.line("  (" + std::to_string(stats.evaluations) + " characteristic-function evaluations, " +
         fixed(stats.seconds * 1e3, 2) + " ms)");
  for (const auto& w : stats.warnings) r.warn(w);
  r.line("");
}

}  // namespace whirl::rotor_analyses
