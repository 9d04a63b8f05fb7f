#include "BearingLoadMargin.hpp"

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "whirl/core/Error.hpp"
#include "whirl/rotor/RotorSystem.hpp"
#include "whirl/rotor/StaticLoads.hpp"

namespace sdk_example {

using namespace whirl;

const TableSpecPtr& bearing_load_margin::spec() {
  // declared once, at registration: the writers, `whirl compare` and the report read it
  static const TableSpecPtr t = declareTable(
      "bearing_load_margin", "Bearing static load margins (utilisation = |static load| / capacity)",
      {keyColumn("bearing"), infoColumn("station"), valueColumn("load", ColumnUnit::of(Quantity::Force), 6, true),
       valueColumn("capacity", ColumnUnit::of(Quantity::Force)), valueColumn("utilisation", ColumnUnit::fixed("-")),
       valueColumn("margin", ColumnUnit::fixed("-"))},
      TableOutput::Report, CompareRows::Rows);
  return t;
}

namespace {

constexpr const char* kKey = "bearing_load_margin";

class BearingLoadMargin final : public Analysis {
 public:
  /// The study section, validated against the schema (capacities already in SI).
  explicit BearingLoadMargin(const ParamSet& p) {
    if (!p.has("capacity"))
      throw InputError(std::string("study: ") + kKey + ".capacity is required (the bearings' static load capacity)");
    capacity_ = p.reals("capacity");
    for (double c : capacity_)
      if (!(c > 0.0)) throw InputError(std::string("study: ") + kKey + ".capacity values must be positive");
  }

  /// Checks the settings against the rotor; computes nothing.
  void prepare(AnalysisSystem& system, const std::string& instance) override {
    const auto& rotor = system.as<RotorSystem>(kKey);
    const std::size_t n = rotor.model().bearings.size();
    if (n == 0) throw InputError("study: " + instance + " needs a model with bearings");
    if (capacity_.size() != 1 && capacity_.size() != n)
      throw InputError("study: " + instance + ".capacity has " + std::to_string(capacity_.size()) +
                       " values; valid: 1 (every bearing) or " + std::to_string(n) + " (one per bearing)");
  }

  /// The table, in the run's output units; prints nothing.
  Results run(const AnalysisSystem& system, Progress&) const override {
    const auto& rotor = system.as<RotorSystem>(kKey);
    const StaticLoadResult loads = staticLoads(rotor.model(), rotor.bearings());
    const Units& out = rotor.outputUnits();
    Table t = makeTable(bearing_load_margin::spec(), out);
    std::vector<std::string> overloaded;
    for (std::size_t i = 0; i < loads.bearings.size(); ++i) {
      const StaticBearingLoad& b = loads.bearings[i];
      const double load = std::hypot(b.load_x, b.load_y);
      const double capacity = capacity_.size() == 1 ? capacity_[0] : capacity_[i];
      const double utilisation = load / capacity;
      t.rows.push_back({b.name, long(b.station + 1), out.fromSI(Quantity::Force, load),
                        out.fromSI(Quantity::Force, capacity), utilisation, 1.0 - utilisation});
      if (utilisation > 1.0) overloaded.push_back(b.name);
    }
    Results r;
    r.add(std::move(t));  // printed in the text report here (TableOutput::Report)
    for (const auto& name : overloaded) r.warn("bearing " + name + " is loaded beyond its static capacity");
    r.line("");
    return r;
  }

 private:
  std::vector<double> capacity_;  ///< [N]
};

}  // namespace

void register_into(Registry& registry) {
  AnalysisInfo a;
  a.key = kKey;
  a.description = "SDK example: static bearing loads against their capacity (utilisation and margin)";
  a.system = "rotor";
  a.schema.reals("capacity", std::nullopt, Quantity::Force,
                 "static load capacity: one value for every bearing, or one per bearing in the model's order (required)",
                 0.0);
  a.tables = {bearing_load_margin::spec()};
  registry.add<Analysis>(std::move(a), [](const ParamSet& p) -> std::unique_ptr<Analysis> {
    return std::make_unique<BearingLoadMargin>(p);
  });
}

}  // namespace sdk_example
