#pragma once
/// @file Comparison.hpp
/// Tabulates the result quantities of every combination against a reference: the value,
/// its difference from the reference, the observed convergence order along every refined
/// (numeric) axis, run time and evaluations. Quantities are matched by identity: table,
/// group (speed, whirl sense, window, station, axis ...) and mode number; rows without a
/// mode number (damped modes, response peaks) are matched one-to-one to the nearest
/// reference root of their group, within half the distance to its neighbours. A quantity the
/// reference has and a combination lacks is "missing"; one it has and the reference lacks
/// is "extra" (against an exact-values file: "no exact value").
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "whirl/analysis/Results.hpp"
#include "whirl/study/compare/ResultValues.hpp"
#include "whirl/study/compare/Variation.hpp"
#include "whirl/core/Export.hpp"

namespace whirl::compare {

/// What one combination produced.
struct RunOutcome {
  std::vector<ResultValue> values;
  std::map<std::string, long> evaluations;  ///< per table
  double seconds = 0.0;                     ///< wall time of the analyses
  std::vector<std::string> warnings;
  std::string failure;  ///< numerical failure message ("" = ran)
};

/// The reference: one of the combinations, or exact values by quantity id.
struct Reference {
  int combination = -1;                  ///< index into the combinations; -1: `exact`
  std::map<std::string, double> exact;   ///< id -> value
  std::string description;               ///< for the report
};

/// The values of an exact-values file: lines "quantity id,value" (the ids of the
/// `quantity` column of a comparison), '#' comments, an optional header "quantity,value";
/// or a compare.csv (its `quantity` and `value` columns; e.g. of a run of an exact solver).
/// InputError on a malformed line, naming the file and line.
WHIRL_API std::map<std::string, double> readExactValues(const std::string& path);

/// The combination named by --reference key=value pairs (the first that has all of them);
/// InputError listing the combinations if none does.
WHIRL_API int namedReference(const std::vector<Combination>& combos, const std::vector<std::string>& pairs);

struct ComparisonTables {
  Table comparison;    ///< one row per quantity and combination
  Table combinations;  ///< one row per combination: cost, warnings, failure
  std::vector<std::string> unused_exact;  ///< exact ids no combination produced
};

/// Matches rows without a mode number (in place) and builds the tables.
WHIRL_API ComparisonTables compareRuns(const std::vector<Axis>& axes, const std::vector<Combination>& combos,
                             std::vector<RunOutcome>& runs, const Reference& reference);

}  // namespace whirl::compare
