// `static_loads`: the static load distribution over the bearings (gravity along +x).
#include "Analyses.hpp"
#include "Support.hpp"
#include "whirl/rotor/StaticLoads.hpp"
#include "whirl/rotor/analyses/ModalTables.hpp"

namespace whirl {

const TableSpecPtr& tables::static_loads::spec() {
  static const TableSpecPtr t = [] {
    const ColumnUnit F = ColumnUnit::of(Quantity::Force), M = ColumnUnit::of(Quantity::Moment),
                     L = ColumnUnit::of(Quantity::Length);
    return declareTable("static_loads", "Static bearing loads (gravity along +x; + = rotor pushes the bearing along +x)",
                        {keyColumn("bearing"), infoColumn("station"), valueColumn("load x", F, 6, true),
                         valueColumn("load y", F, 6, true), valueColumn("moment x", M, 6, true),
                         valueColumn("moment y", M, 6, true), valueColumn("deflection x", L), valueColumn("deflection y", L)},
                        TableOutput::Report, CompareRows::Rows);
  }();
  return t;
}

namespace rotor_analyses {

namespace {

class StaticLoadsAnalysis final : public Analysis {
 public:
  explicit StaticLoadsAnalysis(const ParamSet&) {}
  void prepare(AnalysisSystem& system, const std::string&) override { system.as<RotorSystem>("static_loads"); }

  Results run(const AnalysisSystem& system, Progress&) const override {
    const auto& rotor = system.as<RotorSystem>("static_loads");
    const StaticLoadResult r = staticLoads(rotor.model(), rotor.bearings());
    const Units& out = rotor.outputUnits();
    const std::string F = out.label(Quantity::Force), L = out.label(Quantity::Length);
    Table t = makeTable(tables::static_loads::spec(), out);
    for (const auto& b : r.bearings)
      t.rows.push_back({b.name, long(b.station + 1), out.fromSI(Quantity::Force, b.load_x),
                        out.fromSI(Quantity::Force, b.load_y), out.fromSI(Quantity::Moment, b.moment_x),
                        out.fromSI(Quantity::Moment, b.moment_y), out.fromSI(Quantity::Length, b.deflection_x),
                        out.fromSI(Quantity::Length, b.deflection_y)});
    Results res;
    res.add(std::move(t));
    res.line("  rotor weight " + significant(out.fromSI(Quantity::Force, r.weight)) + " " + F + ", CG at z = " +
             significant(out.fromSI(Quantity::Length, r.cg)) + " " + L);
    res.line("");
    res.info["rotor_weight_" + F] = std::to_string(out.fromSI(Quantity::Force, r.weight));
    res.info["rotor_cg_" + L] = std::to_string(out.fromSI(Quantity::Length, r.cg));
    return res;
  }
};

}  // namespace

AnalysisInfo staticLoadsInfo() {
  AnalysisInfo a;
  a.key = "static_loads";
  a.description = "static load distribution over the bearings (gravity along +x; indeterminate rotors included)";
  a.system = "rotor";
  a.tables = {tables::static_loads::spec()};
  return a;
}

std::unique_ptr<Analysis> makeStaticLoads(const ParamSet& p) { return std::make_unique<StaticLoadsAnalysis>(p); }

}  // namespace rotor_analyses

}  // namespace whirl
