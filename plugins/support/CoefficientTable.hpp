#pragma once
/// @file CoefficientTable.hpp
/// Bearing coefficients tabulated against spin speed, optionally also against vibration
/// frequency, interpolated by natural cubic splines through the points (no smoothing fit).
///
/// Columns: `speed` (rpm or rad/s), optionally `frequency` (Hz or rad/s), and any of the 16
/// coefficients named as in the `linear` bearing (kxx kxy kyx kyy, bxx ... byy,
/// k_theta_xx ... b_theta_yy) or the isotropic shorthands k, b, k_theta, b_theta (which set
/// the xx and yy entries; a shorthand and a full name of the same block are an error).
/// Absent coefficients are zero. Every coefficient column carries its unit.
///
/// Grid: speed-only tables need >= 2 rows with strictly increasing speed. Speed-frequency
/// tables are a full rectangular grid, rows ordered by speed then frequency, the same
/// strictly increasing frequencies (>= 2) at every speed. Interpolation: a natural spline in
/// frequency at every tabulated speed, then a natural spline in speed through those values
/// (tensor-product natural spline).
///
/// Shared by the bearing plugins table, ball_bearing and the fluid-film tables through the
/// static library whirl_bearing_tables (plugins/support/CMakeLists.txt).
#include <array>
#include <atomic>
#include <string>
#include <vector>

#include "whirl/bearing/BearingImpedance.hpp"
#include "whirl/core/CsvReader.hpp"
#include "whirl/linalg/NaturalSpline.hpp"

namespace whirl::plugins::tables {

/// What to do at a point outside the tabulated range.
enum class Outside { Error, Clamp };
Outside parseOutside(const std::string& text);

class CoefficientTable {
 public:
  /// @param allowed coefficient names that may appear (empty = all 16 + shorthands)
  CoefficientTable(const CsvTable& csv, Outside outside, const std::vector<std::string>& allowed = {});

  /// Coefficients at (spin, nu) [rad/s]. Outside the range: InputError (Outside::Error) or the
  /// nearest table edge with a one-time warning on stderr (Outside::Clamp).
  BearingCoefficients at(double spin, double nu) const;

  bool frequencyDependent() const { return !nu_.empty(); }
  /// True if any angular coefficient (slots 8..15) is tabulated.
  bool hasAngularColumns() const {
    for (int s : slots_)
      if (s >= 8) return true;
    return false;
  }
  double speedMin() const { return spin_.front(); }
  double speedMax() const { return spin_.back(); }
  const std::vector<double>& speeds() const { return spin_; }
  const std::vector<double>& frequencies() const { return nu_; }

 private:
  double clamp(double v, const std::vector<double>& grid, const char* what, const char* unit,
               double to_unit) const;
  // construction steps, in this order
  /// Reads the speeds (spin_), checks their order; returns the row where each speed starts.
  std::vector<std::size_t> readSpeeds(const CsvTable& csv, int speed_col, int freq_col);
  /// Reads the frequency grid (nu_) and checks that every speed has the same one.
  void readFrequencies(const CsvTable& csv, int freq_col, const std::vector<std::size_t>& first_of_speed);
  /// Reads the coefficient columns into slots_ and splines_, checking their names.
  void readCoefficients(const CsvTable& csv, int speed_col, int freq_col, const std::vector<std::string>& allowed);
  /// The splines of one slot's column v: against speed, or per speed against frequency.
  std::vector<NaturalSpline> slotSplines(const std::vector<double>& v) const;

  std::string file_;
  Outside outside_;
  std::vector<double> spin_;  // rad/s
  std::vector<double> nu_;    // rad/s (empty: speed only)
  std::vector<int> slots_;    // which of the 16 slots are tabulated (0..15)
  // speed-only: one spline per slot; speed-frequency: per slot, one spline per speed (in nu)
  std::vector<std::vector<NaturalSpline>> splines_;
  mutable std::atomic<bool> warned_{false};
};

/// Coefficient slot of a name (0..15: K xx xy yx yy, B ..., K_angular ..., B_angular ...),
/// its quantity, and the list of slots a shorthand sets. Returns false for unknown names.
bool coefficientSlots(const std::string& name, std::vector<int>& slots, Quantity& q);

/// Store `value` into slot s of c.
void setSlot(BearingCoefficients& c, int s, double value);

}  // namespace whirl::plugins::tables
