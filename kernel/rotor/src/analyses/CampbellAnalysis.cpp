// `campbell`: the Campbell diagram (whirl frequencies versus speed, modes followed by their
// shape) and the exact crossings with the order lines (critical speeds).
#include "../figures/Figures.hpp"
#include "Analyses.hpp"
#include "Support.hpp"
#include "whirl/rotor/Campbell.hpp"
#include "whirl/rotor/Sweep.hpp"
#include "whirl/rotor/analyses/CampbellTables.hpp"

namespace whirl {

const TableSpecPtr& tables::campbell::spec() {
  static const TableSpecPtr t = [] {
    ColumnSpec curve = valueColumn("curve", ColumnUnit::fixed("Hz"), 8);
    curve.repeated = true;
    return declareTable("campbell", "Campbell diagram: whirl frequencies versus speed (modes tracked by shape)",
                        {keyColumn("speed", ColumnUnit::fixed("rpm"), 8), curve});
  }();
  return t;
}

const TableSpecPtr& tables::campbell_crossings::spec() {
  static const TableSpecPtr t =
      declareTable("campbell_crossings", "Order-line crossings (critical speeds, exact)",
                   {keyColumn("order", ColumnUnit::fixed("-")), keyColumn("whirl"),
                    valueColumn("speed", ColumnUnit::fixed("rpm"), 10, true), valueColumn("frequency", ColumnUnit::fixed("Hz"), 10)},
                   TableOutput::Report, CompareRows::Roots);
  return t;
}

namespace rotor_analyses {

namespace {

const SweepDefaults kSpeeds{20, "linear", -1.0, "speeds", "speed_spacing"};

class CampbellAnalysis final : public Analysis {
 public:
  explicit CampbellAnalysis(const ParamSet& p) {
    const Sweep speeds = readSweep(p, "campbell", SweepAxis::Speed, kSpeeds);
    for (const SweepGroup& g : speeds.groups)
      if (g.lo < 0.0) throw InputError("study: campbell speeds must be >= 0 rpm");
    rq_.speeds = speeds.points();
    if (!p.has("f_max_hz")) throw InputError("study: missing key 'campbell.f_max_hz'");
    rq_.nu_min = hzToRadPerSec(p.real("f_min_hz"));
    rq_.nu_max = hzToRadPerSec(p.real("f_max_hz"));
    rq_.points = int(p.integer("points"));
    rq_.spacing = parseGridSpacing(p.text("spacing"));
    rq_.modes = int(p.integer("modes"));
    rq_.orders = p.reals("orders");
    for (double r : rq_.orders)
      if (!(r > 0.0)) throw InputError(placeOf(p, "campbell", "orders") + ": campbell.orders must be positive");
    makeGrid(rq_.nu_min, rq_.nu_max, rq_.points, rq_.spacing);
  }
  void prepare(AnalysisSystem& system, const std::string&) override { system.as<RotorSystem>("campbell"); }

  Results run(const AnalysisSystem& system, Progress& progress) const override {
    const auto& rotor = system.as<RotorSystem>("campbell");
    CampbellRequest request = rq_;
    CampbellResult r;
    {
      ProgressTask task(progress, "Campbell", 0);
      request.progress = task.callback();
      r = campbellDiagram(rotor.model(), rotor.element(), rotor.bearings(), rotor.search(), request);
    }
    const Units& out = rotor.outputUnits();
    Table t = makeTable(tables::campbell::spec(), out);
    for (const auto& c : r.curves)
      addColumn(t, out, tables::campbell::Curve, std::string(c.sense == Whirl::Forward ? "F" : "B") + std::to_string(c.mode));
    for (std::size_t k = 0; k < r.speeds.size(); ++k) {
      std::vector<Cell> row;
      row.reserve(r.curves.size() + 1);
      row.emplace_back(double(radPerSecToRpm(r.speeds[k])));
      for (const auto& c : r.curves) row.emplace_back(double(radPerSecToHz(c.frequency[k])));
      t.rows.push_back(row);
    }
    Table x = makeTable(tables::campbell_crossings::spec(), out);
    for (const auto& c : r.crossings)
      x.rows.push_back({c.order, std::string(name(c.sense)), radPerSecToRpm(c.spin), radPerSecToHz(c.frequency)});
    Results res;
    res.add(std::move(t));
    res.add(std::move(x));
    res.line("  (" + std::to_string(r.evaluations) + " characteristic-function evaluations)");
    for (const auto& w : r.warnings) res.warn(w);
    res.line("");
    return res;
  }

 private:
  CampbellRequest rq_;
};

}  // namespace

AnalysisInfo campbellInfo() {
  AnalysisInfo a;
  a.key = "campbell";
  a.description = "Campbell diagram: whirl frequencies versus speed, modes tracked by shape, exact order-line crossings";
  a.system = "rotor";
  declareSweep(a.schema, SweepAxis::Speed, kSpeeds);
  a.schema.real("f_min_hz", 1.0, Quantity::Frequency, "lower bound of the frequency window", 0.0, kMaxWindowHz);
  a.schema.real("f_max_hz", std::nullopt, Quantity::Frequency, "upper bound of the frequency window (required)", 0.0,
                  kMaxWindowHz);
  a.schema.integer("points", 40, "frequency grid points per speed", 2, 100000);
  a.schema.text("spacing", "geometric", {"geometric", "linear"}, "frequency grid spacing");
  a.schema.integer("modes", 6, "curves per whirl sense", 1, 1000);
  a.schema.reals("orders", std::vector<double>{1.0}, Quantity::Dimensionless, "order lines (frequency = order x speed)");
  a.tables = {tables::campbell::spec(), tables::campbell_crossings::spec()};
  a.figures = rotor_figures::campbellFigures;
  return a;
}

std::unique_ptr<Analysis> makeCampbell(const ParamSet& p) { return std::make_unique<CampbellAnalysis>(p); }

}  // namespace rotor_analyses

}  // namespace whirl
