#pragma once
// Helpers shared by the isolated-mass analyses (not installed): the 12 CG response columns,
// output conversion, isolator deflection tables, axis settings.
#include <string>
#include <vector>

#include "whirl/analysis/Analysis.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/core/NumberText.hpp"
#include "whirl/isolator/IsolatedMassSystem.hpp"

namespace whirl::isolator::analyses {

/// Output value of an SI value (+ 0.0: no "-0").
inline double toOut(const Units& u, Quantity q, double si) { return u.fromSI(q, si) + 0.0; }

/// Channel of the j-th CG column (0..11): the six accelerations, then the six relative
/// displacements and rotations.
inline int cgChannel(int j) { return j < 6 ? ChannelSet::kAcceleration + j : j - 6; }

/// The quantity and name of CG channel `ch` (0..11) of every model (ResponseChannels.cpp).
inline Quantity cgQuantity(int ch) {
  if (ch < 6) return ch < 3 ? Quantity::Length : Quantity::Angle;
  return ch < 9 ? Quantity::AccelerationG : Quantity::AngularAcceleration;
}
inline std::string cgName(int ch) {
  const auto& dof = dofNames();
  return ch < 6 ? std::string("rel disp ") + dof[std::size_t(ch)] : std::string("accel ") + dof[std::size_t(ch - 6)];
}

/// The 12 CG columns, named with `suffix` (" rms"), each unit made by `unit(quantity)`.
template <class UnitOf>
std::vector<ColumnSpec> cgColumns(const std::string& suffix, UnitOf unit, int precision = 6) {
  std::vector<ColumnSpec> c;
  for (int j = 0; j < 12; ++j) c.push_back(valueColumn(cgName(cgChannel(j)) + suffix, unit(cgQuantity(cgChannel(j))), precision));
  return c;
}

inline void appendCg(const Units& u, const Eigen::VectorXd& v, std::vector<Cell>& row) {
  for (int j = 0; j < 12; ++j) {
    const int ch = cgChannel(j);
    row.emplace_back(toOut(u, cgQuantity(ch), v[ch]));
  }
}

/// A declared table of isolator deflections x, y, z (one row per isolator).
inline TableSpecPtr isolatorValueSpec(const std::string& name, const std::string& title, const std::string& what,
                                      TableOutput output = TableOutput::Report) {
  const ColumnUnit L = ColumnUnit::of(Quantity::Length);
  return declareTable(name, title,
                      {keyColumn("isolator"), valueColumn(what + " x", L), valueColumn(what + " y", L), valueColumn(what + " z", L)},
                      output);
}

inline Table isolatorValues(const IsolatedMassSystem& sys, const TableSpecPtr& spec, const Eigen::VectorXd& v,
                            const std::map<std::string, std::string>& fields = {}) {
  const Units& u = sys.outputUnits();
  Table t = makeTable(spec, u, fields);
  const auto& m = sys.model();
  for (std::size_t i = 0; i < m.isolators.size(); ++i) {
    std::vector<Cell> row{m.isolators[i].name};
    for (int a = 0; a < 3; ++a) row.emplace_back(toOut(u, Quantity::Length, v[ChannelSet::kIsolators + 3 * int(i) + a]));
    t.rows.push_back(std::move(row));
  }
  return t;
}

/// The axis of a section's `key` (x, y or z); InputError naming the key when missing.
inline Axis requiredAxis(const ParamSet& p, const std::string& sec, const std::string& key = "axis") {
  const std::string& v = p.text(key);
  if (v.empty()) throw InputError("study: key '" + sec + "." + key + "' is required (x, y or z)");
  return parseAxis(v, p.given(key) ? p.origin(key) : "study: key '" + sec + "." + key + "'");
}

}  // namespace whirl::isolator::analyses
