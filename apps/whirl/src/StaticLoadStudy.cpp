#include "StaticLoadStudy.hpp"

#include <iomanip>

#include "whirl/rotor/StaticLoads.hpp"

namespace whirl::app {

void planStaticLoads(const RotorModel& model, const std::vector<const BearingImpedance*>& bearings, const Units& out,
                     std::vector<std::function<void(RunRecord&, std::ostream&)>>& analyses) {
  analyses.push_back([&model, &bearings, out](RunRecord& rec, std::ostream& os) {
    const StaticLoadResult r = staticLoads(model, bearings);
    const std::string F = out.label(Quantity::Force), M = out.label(Quantity::Moment), L = out.label(Quantity::Length);
    ResultTable t{"static_loads", "Static bearing loads (gravity along +x; + = rotor pushes the bearing along +x)",
                  {{"bearing", ""}, {"station", ""}, {"load x", F}, {"load y", F}, {"moment x", M}, {"moment y", M},
                   {"deflection x", L}, {"deflection y", L}},
                  {}};
    for (const auto& b : r.bearings)
      t.rows.push_back({b.name, long(b.station + 1), out.fromSI(Quantity::Force, b.load_x),
                        out.fromSI(Quantity::Force, b.load_y), out.fromSI(Quantity::Moment, b.moment_x),
                        out.fromSI(Quantity::Moment, b.moment_y), out.fromSI(Quantity::Length, b.deflection_x),
                        out.fromSI(Quantity::Length, b.deflection_y)});
    printTable(t, os);
    os << "  rotor weight " << out.fromSI(Quantity::Force, r.weight) << " " << F << ", CG at z = "
       << out.fromSI(Quantity::Length, r.cg) << " " << L << "\n\n";
    rec.info["rotor_weight_" + F] = std::to_string(out.fromSI(Quantity::Force, r.weight));
    rec.info["rotor_cg_" + L] = std::to_string(out.fromSI(Quantity::Length, r.cg));
    rec.tables.push_back(std::move(t));
  });
}

}  // namespace whirl::app
