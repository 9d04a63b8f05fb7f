// `static`: the isolated mass under a steady rigid-body acceleration (load-factor convention):
// CG displacement and rotation, isolator deflections and forces.
#include "Analyses.hpp"
#include "Support.hpp"
#include "whirl/isolator/StaticAcceleration.hpp"
#include "whirl/isolator/analyses/IsolatorTables.hpp"

namespace whirl {

using namespace isolator::analyses;

const TableSpecPtr& tables::static_acceleration::response() {
  static const TableSpecPtr t = declareTable(
      "static", "Rigid-body acceleration ({acceleration}) G: CG displacement and rotation",
      {keyColumn("axis"), valueColumn("displacement", ColumnUnit::of(Quantity::Length), 6, true),
       valueColumn("rotation", ColumnUnit::fixed("rad"), 6, true)},
      TableOutput::Report, CompareRows::Rows);
  return t;
}
const TableSpecPtr& tables::static_acceleration::isolators() {
  static const TableSpecPtr t = [] {
    const ColumnUnit L = ColumnUnit::of(Quantity::Length), F = ColumnUnit::of(Quantity::Force);
    return declareTable("static_isolators", "Isolator deflection and force on the body",
                        {keyColumn("isolator"), valueColumn("deflection x", L, 6), valueColumn("deflection y", L, 6),
                         valueColumn("deflection z", L, 6), valueColumn("force x", F, 6), valueColumn("force y", F, 6),
                         valueColumn("force z", F, 6)});
  }();
  return t;
}

namespace isolator::analyses {

namespace {

class Static final : public Analysis {
 public:
  explicit Static(const ParamSet& p) {
    if (!p.has("acceleration_g")) throw InputError("study: key 'static.acceleration_g' is required (three numbers: x, y, z in G)");
    ag_ = p.reals("acceleration_g");
    if (ag_.size() != 3)
      throw InputError(p.origin("acceleration_g") + ": expected three numbers (x, y, z in G); " + std::to_string(ag_.size()) +
                       " given");
  }
  void prepare(AnalysisSystem& system, const std::string&) override { system.as<IsolatedMassSystem>("static"); }

  Results run(const AnalysisSystem& system, Progress&) const override {
    const auto& iso = system.as<IsolatedMassSystem>("static");
    const Units& u = iso.outputUnits();
    const double g = iso.model().units.gravitySI();
    const Vector3d acc = Vector3d(ag_[0], ag_[1], ag_[2]) * g;
    const StaticResult r = staticAcceleration(iso.system(), acc);
    Results rec;
    Table t = makeTable(tables::static_acceleration::response(), u,
                        {{"acceleration", significant(acc[0] / g) + ", " + significant(acc[1] / g) + ", " + significant(acc[2] / g)}});
    for (int j = 0; j < 3; ++j)
      t.rows.push_back({std::string(1, "xyz"[j]), toOut(u, Quantity::Length, r.displacement[j]), r.displacement[3 + j]});
    rec.add(std::move(t));
    rec.line("");
    Table it = makeTable(tables::static_acceleration::isolators(), u);
    const auto& m = iso.model();
    for (std::size_t i = 0; i < m.isolators.size(); ++i) {
      std::vector<Cell> row{m.isolators[i].name};
      for (int a = 0; a < 3; ++a) row.emplace_back(toOut(u, Quantity::Length, r.isolator_deflection[i][a]));
      for (int a = 0; a < 3; ++a) row.emplace_back(toOut(u, Quantity::Force, r.isolator_force[i][a]));
      it.rows.push_back(std::move(row));
    }
    rec.add(std::move(it));
    rec.line("");
    return rec;
  }

 private:
  std::vector<double> ag_;
};

}  // namespace

AnalysisInfo staticInfo() {
  AnalysisInfo a;
  a.key = "static";
  a.description = "steady rigid-body acceleration (load factors): CG displacement, isolator deflections and forces";
  a.system = "isolated_mass";
  a.schema.reals("acceleration_g", std::nullopt, Quantity::Dimensionless, "steady acceleration x, y, z [G] (load-factor convention)");
  a.tables = {tables::static_acceleration::response(), tables::static_acceleration::isolators()};
  return a;
}

std::unique_ptr<Analysis> makeStatic(const ParamSet& p) { return std::make_unique<Static>(p); }

}  // namespace isolator::analyses

}  // namespace whirl
