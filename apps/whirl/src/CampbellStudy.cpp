#include "CampbellStudy.hpp"

#include <cmath>
#include <iomanip>

#include "Progress.hpp"
#include "Sweep.hpp"
#include "whirl/rotor/Campbell.hpp"
#include "whirl/core/Error.hpp"

namespace whirl::app {

bool isCampbellAnalysis(const std::string& name) { return name == "campbell"; }

void planCampbell(const RotorModel& model, const ElementTransfer& element, const EigenStrategy& search,
                  const std::vector<const BearingImpedance*>& bearings, Settings& s,
                  std::vector<std::function<void(RunRecord&, std::ostream&)>>& analyses) {
  CampbellRequest rq;
  const Sweep speeds = readSweep(s, "campbell", SweepAxis::Speed, {20, "linear", -1.0, "speeds", "speed_spacing"});
  for (const SweepGroup& g : speeds.groups)
    if (g.lo < 0.0) throw InputError("study: campbell speeds must be >= 0 rpm");
  rq.speeds = speeds.points();
  rq.nu_min = hzToRadPerSec(s.real("campbell.f_min_hz", 1.0));
  rq.nu_max = hzToRadPerSec(s.requiredReal("campbell.f_max_hz"));
  rq.points = int(s.integer("campbell.points", 40));
  rq.spacing = parseGridSpacing(s.text("campbell.spacing", "geometric"));
  rq.modes = int(s.integer("campbell.modes", 6));
  rq.orders = s.reals("campbell.orders", {1.0});
  for (double r : rq.orders)
    if (!(r > 0.0)) throw InputError("study: campbell.orders must be positive");
  makeGrid(rq.nu_min, rq.nu_max, rq.points, rq.spacing);
  analyses.push_back([&model, &element, &search, &bearings, rq](RunRecord& rec, std::ostream& os) {
    CampbellRequest request = rq;
    Progress bar("Campbell", 0);
    request.progress = bar.callback();
    const CampbellResult r = campbellDiagram(model, element, bearings, search, request);
    bar.finish();
    ResultTable t{"campbell", "Campbell diagram: whirl frequencies versus speed (modes tracked by shape)",
                  {{"speed", "rpm", 8}}, {}};
    for (const auto& c : r.curves)
      t.columns.push_back({std::string(c.sense == Whirl::Forward ? "F" : "B") + std::to_string(c.mode), "Hz", 8});
    for (std::size_t k = 0; k < r.speeds.size(); ++k) {
      std::vector<Cell> row;
      row.reserve(r.curves.size() + 1);
      row.emplace_back(double(radPerSecToRpm(r.speeds[k])));
      for (const auto& c : r.curves) row.emplace_back(double(radPerSecToHz(c.frequency[k])));
      t.rows.push_back(row);
    }
    ResultTable x{"campbell_crossings", "Order-line crossings (critical speeds, exact)",
                  {{"order", "-"}, {"whirl", ""}, {"speed", "rpm", 10}, {"frequency", "Hz", 10}}, {}};
    for (const auto& c : r.crossings)
      x.rows.push_back({c.order, std::string(name(c.sense)), radPerSecToRpm(c.spin), radPerSecToHz(c.frequency)});
    printTable(t, os);
    printTable(x, os);
    os << "  (" << r.evaluations << " characteristic-function evaluations)\n";
    for (const auto& w : r.warnings) {
      os << "  warning: " << w << "\n";
      rec.warnings.push_back(w);
    }
    os << "\n";
    rec.tables.push_back(std::move(t));
    rec.tables.push_back(std::move(x));
  });
}

}  // namespace whirl::app
