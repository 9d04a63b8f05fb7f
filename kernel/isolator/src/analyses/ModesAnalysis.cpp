// `modes`: natural frequencies, modal damping, effective masses, mass-normalised mode shapes
// and participation factors of the isolated mass; its complex modes when the isolator
// dampers make the damping non-classical.
#include <algorithm>
#include <cmath>

#include "Analyses.hpp"
#include "Support.hpp"
#include "whirl/isolator/analyses/IsolatorTables.hpp"

namespace whirl {

namespace {

std::vector<ColumnSpec> perDof(ColumnSpec first, Quantity translation, Quantity rotation) {
  std::vector<ColumnSpec> c{std::move(first)};
  const auto& dof = isolator::dofNames();
  for (int j = 0; j < 6; ++j) c.push_back(valueColumn(dof[std::size_t(j)], ColumnUnit::of(j < 3 ? translation : rotation), 5));
  return c;
}

}  // namespace

const TableSpecPtr& tables::isolator_modes::frequencies() {
  static const TableSpecPtr t = [] {
    std::vector<ColumnSpec> c{modeColumn(), valueColumn("frequency", ColumnUnit::fixed("Hz"), 7, true),
                              valueColumn("damping ratio", ColumnUnit::fixed("-"), 4, true)};
    const auto& dof = isolator::dofNames();
    for (int j = 0; j < 6; ++j) c.push_back(valueColumn(std::string("m_eff ") + dof[std::size_t(j)], ColumnUnit::fixed("%"), 4));
    return declareTable("natural_frequencies", "Natural frequencies, modal damping and effective-mass fractions", std::move(c),
                        TableOutput::Report, CompareRows::Roots);
  }();
  return t;
}
const TableSpecPtr& tables::isolator_modes::shapes() {
  static const TableSpecPtr t = declareTable(
      "mode_shapes", "Mode shapes, mass-normalised (phi^T M phi = 1)",
      perDof(modeColumn(), Quantity::ModeShapeTranslation, Quantity::ModeShapeRotation));
  return t;
}
const TableSpecPtr& tables::isolator_modes::participation() {
  static const TableSpecPtr t = declareTable(
      "participation_factors", "Participation factors Gamma = phi^T M e (rigid-body directions about the CG)",
      perDof(modeColumn(), Quantity::ParticipationTranslation, Quantity::ParticipationRotation));
  return t;
}
const TableSpecPtr& tables::isolator_modes::effectiveMass() {
  static const TableSpecPtr t = declareTable(
      "effective_mass", "Effective modal mass Gamma^2 (totals: the mass and the inertias about the CG)",
      perDof(keyColumn("mode"), Quantity::Mass, Quantity::Inertia));
  return t;
}
const TableSpecPtr& tables::isolator_modes::damped() {
  static const TableSpecPtr t = declareTable(
      "damped_modes", "Damped (complex) modes of the non-classically damped system",
      {modeColumn(), valueColumn("frequency |lambda|/2pi", ColumnUnit::fixed("Hz"), 7, true),
       valueColumn("damped frequency", ColumnUnit::fixed("Hz"), 7, true), valueColumn("damping ratio", ColumnUnit::fixed("-"), 4, true)},
      TableOutput::Report, CompareRows::Roots);
  return t;
}

namespace isolator::analyses {

namespace {

class Modes final : public Analysis {
 public:
  explicit Modes(const ParamSet&) {}
  void prepare(AnalysisSystem& system, const std::string&) override { system.as<IsolatedMassSystem>("modes"); }

  Results run(const AnalysisSystem& system, Progress&) const override {
    const auto& iso = system.as<IsolatedMassSystem>("modes");
    const SixDofSystem& s = iso.system();
    const Units& u = iso.outputUnits();
    const ModalResult& m = s.modes();
    using namespace tables::isolator_modes;
    Results rec;
    Table f = makeTable(frequencies(), u);
    for (int r = 0; r < 6; ++r) {
      std::vector<Cell> row{long(r + 1), m.frequencyHz(r), s.modalDampingRatios()[r]};
      for (int j = 0; j < 6; ++j) row.emplace_back(100.0 * m.effective_mass(r, j) / s.M()(j, j));
      f.rows.push_back(std::move(row));
    }
    rec.add(std::move(f));
    rec.line("");
    Table sh = makeTable(shapes(), u), pf = makeTable(participation(), u), em = makeTable(effectiveMass(), u);
    for (int r = 0; r < 6; ++r) {
      std::vector<Cell> a{long(r + 1)}, b{long(r + 1)}, c{std::to_string(r + 1)};
      for (int j = 0; j < 6; ++j) {
        a.emplace_back(toOut(u, j < 3 ? Quantity::ModeShapeTranslation : Quantity::ModeShapeRotation, m.shapes(j, r)));
        b.emplace_back(toOut(u, j < 3 ? Quantity::ParticipationTranslation : Quantity::ParticipationRotation, m.participation(r, j)));
        c.emplace_back(toOut(u, j < 3 ? Quantity::Mass : Quantity::Inertia, m.effective_mass(r, j)));
      }
      sh.rows.push_back(std::move(a));
      pf.rows.push_back(std::move(b));
      em.rows.push_back(std::move(c));
    }
    std::vector<Cell> total{std::string("total")};
    const Vector6d t = m.totals();
    for (int j = 0; j < 6; ++j) total.emplace_back(toOut(u, j < 3 ? Quantity::Mass : Quantity::Inertia, t[j]));
    em.rows.push_back(std::move(total));
    double worst = 0.0;
    for (int j = 0; j < 6; ++j) worst = std::max(worst, std::fabs(t[j] - s.M()(j, j)) / s.M()(j, j));
    rec.add(std::move(sh));
    rec.line("");
    rec.add(std::move(pf));
    rec.line("");
    rec.add(std::move(em));
    rec.line("  check: effective-mass totals equal m, Jxx, Jyy, Jzz within a relative " + significant(worst, 2));
    rec.line("");
    const DampedModes& dm = s.dampedModes();
    if (!dm.classical) {
      Table d = makeTable(damped(), u);
      for (int k = 0; k < dm.count; ++k)
        d.rows.push_back({long(k + 1), dm.frequencyHz(k), std::fabs(dm.lambda[k].imag()) / kTwoPi, dm.dampingRatio(k)});
      rec.add(std::move(d));
      rec.line("");
    }
    return rec;
  }
};

}  // namespace

AnalysisInfo modesInfo() {
  AnalysisInfo a;
  a.key = "modes";
  a.description = "natural frequencies, modal damping, effective masses, mode shapes and participation factors";
  a.system = "isolated_mass";
  using namespace tables::isolator_modes;
  a.tables = {frequencies(), shapes(), participation(), effectiveMass(), damped()};
  return a;
}

std::unique_ptr<Analysis> makeModes(const ParamSet& p) { return std::make_unique<Modes>(p); }

}  // namespace isolator::analyses

}  // namespace whirl
