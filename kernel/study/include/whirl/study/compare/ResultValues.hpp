#pragma once
/// @file ResultValues.hpp
/// The result quantities a comparison tracks, taken from the tables of one run: natural
/// frequencies, critical speeds, torsional frequencies, damped modes (frequency, damping
/// ratio), response peaks and shock extremes. Each carries its identity: the table, the
/// group it belongs to (speed, whirl sense, window, station, axis ...) and the mode number
/// where the analysis numbers its modes by an independent root count. Rows without a mode
/// number (damped modes, peaks) are identified later by matching their values to the
/// reference's (see Comparison.hpp).
#include <string>
#include <vector>

#include "whirl/analysis/Results.hpp"
#include "whirl/core/Export.hpp"

namespace whirl::compare {

struct WHIRL_API ResultValue {
  std::string table;  ///< e.g. "natural_frequencies"
  std::string group;  ///< e.g. "speed 0 rpm; whirl forward" ("" if none)
  std::string mode;   ///< e.g. "mode 2"; "" until matched for rows without a mode number
  std::string name;   ///< e.g. "frequency"
  std::string unit;   ///< e.g. "Hz"
  double value = 0.0;
  int row = 0;          ///< row within its table and group (values of one row move together)
  bool match_key = false;  ///< the value that identifies a row without a mode number (among
                           ///< several in its group; rows unique in their group need none)

  /// "natural_frequencies; speed 0 rpm; whirl forward; mode 2; frequency [Hz]" (no commas).
  std::string id() const;
};

/// Every tracked quantity of a run. Tables the comparison does not know are ignored.
WHIRL_API std::vector<ResultValue> resultValues(const Results& record);

}  // namespace whirl::compare
