#pragma once
/// @file FluidFilmTable.hpp
/// Dimensionless fluid-film coefficients tabulated against the Sommerfeld number.
///
/// Columns (all dimensionless, unit `[-]` or none): `S` (strictly monotone), the lineal
/// kxx kxy kyx kyy bxx bxy byx byy (Kbar = K C/W, Bbar = B C Omega/W) and optionally the
/// angular k_theta_xx .. b_theta_yy (divided by L^2 as well); informational columns `eps`
/// and `attitude` are allowed. Metadata `#! length_over_diameter = ...` states the L/D the
/// table was computed for. Interpolation: natural cubic spline in ln S through every row;
/// an S outside the tabulated range is an InputError.
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "FilmCoefficients.hpp"
#include "whirl/core/CsvReader.hpp"
#include "whirl/linalg/NaturalSpline.hpp"

namespace whirl::plugins::fluid {

class FluidFilmTable {
 public:
  explicit FluidFilmTable(const CsvTable& csv);

  /// Coefficients at Sommerfeld number S (attitude and eps interpolated if tabulated).
  FilmCharacteristics at(double S) const;

  double sommerfeldMin() const { return s_min_; }
  double sommerfeldMax() const { return s_max_; }
  /// L/D from the metadata, NaN if the table does not state it.
  double lengthOverDiameter() const { return ld_; }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  double s_min_ = 0, s_max_ = 0, ld_ = std::numeric_limits<double>::quiet_NaN();
  std::vector<int> slots_;  // 0..15 as in CoefficientTable
  std::vector<NaturalSpline> splines_;
  std::vector<NaturalSpline> eps_, attitude_;  // 0 or 1 entries
};

/// The tables shipped with the plugin (tables/*.csv), by name (file stem).
const std::vector<std::pair<std::string, const char*>>& builtinTables();

}  // namespace whirl::plugins::fluid
