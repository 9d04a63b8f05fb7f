#include "TableBearing.hpp"

namespace whirl::plugins::table {

TableBearing::TableBearing(const std::string& file, tables::Outside outside)
    : table_(std::make_unique<tables::CoefficientTable>(CsvTable::read(file), outside)) {}

void register_into(Registry& registry) {
  ParamSchema s;
  s.path("file", "CSV table: 'speed [rpm]', optional 'frequency [Hz]', coefficient columns with units "
                 "(kxx..b_theta_yy or shorthands k, b, k_theta, b_theta); see docs/bearings.md");
  s.text("outside", "error", {"error", "clamp"},
         "outside the tabulated speed/frequency range: error, or clamp to the edge with a warning");
  registry.add<BearingImpedance>(
      "table", "16 coefficients tabulated against speed (and frequency), natural cubic spline",
      std::move(s), [](const ParamSet& p) -> std::unique_ptr<BearingImpedance> {
        if (!p.has("file")) throw InputError("bearing 'table' needs the parameter 'file' (a CSV table)");
        return std::make_unique<TableBearing>(p.text("file"), tables::parseOutside(p.text("outside")));
      });
}

}  // namespace whirl::plugins::table
