// `natural_frequencies` and `critical_speeds`: undamped lateral modes at fixed speeds and on an
// order line (conservative: bearings enter through their isotropic stiffness), with their
// mode shapes at the stations.
#include "whirl/rotor/analyses/ModalTables.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "../figures/Figures.hpp"
#include "Analyses.hpp"
#include "Support.hpp"
#include "whirl/rotor/Sweep.hpp"

namespace whirl {

namespace tables {

const TableSpecPtr& natural_frequencies::spec() {
  static const TableSpecPtr t = declareTable(
      "natural_frequencies", "Undamped natural frequencies (lateral, conservative)",
      {keyColumn("speed", ColumnUnit::fixed("rpm"), 8), keyColumn("whirl"), modeColumn(),
       valueColumn("frequency", ColumnUnit::fixed("Hz"), 10, true), valueColumn("frequency", ColumnUnit::fixed("rpm"), 10),
       infoColumn("error estimate", ColumnUnit::fixed("Hz"), 2)},
      TableOutput::Report, CompareRows::Roots);
  return t;
}

const TableSpecPtr& critical_speeds::spec() {
  static const TableSpecPtr t = declareTable(
      "critical_speeds", "Undamped critical speeds ({whirl} whirl, frequency = {order} x speed)",
      {keyColumn("order", ColumnUnit::fixed("-")), modeColumn(), valueColumn("speed", ColumnUnit::fixed("rpm"), 10, true),
       valueColumn("frequency", ColumnUnit::fixed("Hz"), 10), infoColumn("error estimate", ColumnUnit::fixed("rpm"), 2)},
      TableOutput::Report, CompareRows::Roots);
  return t;
}

namespace {
std::vector<ColumnSpec> shapeColumns() {
  return {infoColumn("analysis"), keyColumn("speed", ColumnUnit::fixed("rpm"), 8), keyColumn("whirl"), modeColumn(),
          valueColumn("frequency", ColumnUnit::fixed("Hz"), 8), keyColumn("station"),
          valueColumn("z", ColumnUnit::of(Quantity::Length)), valueColumn("deflection", ColumnUnit::fixed("-")),
          valueColumn("slope", ColumnUnit::of(Quantity::Slope))};
}
}  // namespace

const TableSpecPtr& mode_shapes::spec() {
  static const TableSpecPtr t = declareTable(
      "mode_shapes", "Mode shapes at the stations (normalised: largest station deflection = 1)", shapeColumns(),
      TableOutput::Files);
  return t;
}

const TableSpecPtr& mode_shapes::criticalSpec() {
  static const TableSpecPtr t = declareTable(
      "critical_speed_shapes", "Critical-speed mode shapes at the stations (largest station deflection = 1)",
      shapeColumns(), TableOutput::Files);
  return t;
}

namespace {
std::vector<ColumnSpec> orbitColumns() {
  return {infoColumn("analysis"), keyColumn("speed", ColumnUnit::fixed("rpm"), 8), modeColumn(),
          valueColumn("frequency", ColumnUnit::fixed("Hz"), 8), infoColumn("whirl"), keyColumn("station"),
          valueColumn("z", ColumnUnit::of(Quantity::Length)), keyColumn("dof"), valueColumn("major", ColumnUnit::fixed("-")),
          valueColumn("minor", ColumnUnit::fixed("-")), valueColumn("inclination", ColumnUnit::fixed("deg"), 5),
          valueColumn("phase", ColumnUnit::fixed("deg"), 5), valueColumn("ellipticity", ColumnUnit::fixed("-"), 4)};
}
}  // namespace

const TableSpecPtr& coupled_orbits::spec() {
  static const TableSpecPtr t = declareTable(
      "coupled_mode_orbits",
      "Coupled mode shapes (anisotropic bearings): orbits at the stations, largest deflection major radius = 1; "
      "minor > 0 forward, < 0 backward whirl",
      orbitColumns(), TableOutput::Files);
  return t;
}

const TableSpecPtr& coupled_orbits::criticalSpec() {
  static const TableSpecPtr t = declareTable(
      "coupled_critical_orbits",
      "Coupled critical-speed mode shapes (anisotropic bearings): orbits at the stations, largest deflection major "
      "radius = 1; minor > 0 forward, < 0 backward whirl",
      orbitColumns(), TableOutput::Files);
  return t;
}

}  // namespace tables

namespace rotor_analyses {

namespace {

void addModeShapeRows(Table& t, const Units& u, const std::string& analysis, const LateralMode& m) {
  for (std::size_t st = 0; st < m.shape.station_node.size(); ++st) {
    const std::size_t node = std::size_t(m.shape.station_node[st]);
    t.rows.push_back({analysis, radPerSecToRpm(m.spin), std::string(name(m.sense)), long(m.number),
                      radPerSecToHz(m.frequency), long(st + 1), u.fromSI(Quantity::Length, m.shape.z[node]),
                      m.shape.deflection[node], u.fromSI(Quantity::Slope, m.shape.slope[node])});
  }
}

/// The whirl column of a mode: the sense searched, or for a coupled mode the direction its
/// stations whirl ("forward", "backward", "planar" or "mixed").
std::string whirlLabel(const LateralMode& m) { return m.coupled ? m.direction : std::string(name(m.sense)); }

/// Orbit rows of a coupled mode: deflection and slope at every station.
void addOrbitRows(Table& t, const Units& u, const std::string& analysis, const LateralMode& m) {
  const std::string slope = "slope [" + u.label(Quantity::Slope) + "]";
  const double to_slope = u.fromSI(Quantity::Slope, 1.0);
  for (std::size_t st = 0; st < m.orbits.z.size(); ++st) {
    for (int c = 0; c < 2; ++c) {
      const Orbit& o = c == 0 ? m.orbits.deflection[st] : m.orbits.slope[st];
      const double scale = c == 0 ? 1.0 : to_slope;
      t.rows.push_back({analysis, radPerSecToRpm(m.spin), long(m.number), radPerSecToHz(m.frequency), whirlLabel(m),
                        long(st + 1), u.fromSI(Quantity::Length, m.orbits.z[st]),
                        std::string(c == 0 ? "deflection" : slope), o.major * scale, o.minor * scale,
                        o.inclination * kDeg, o.phase * kDeg, o.ellipticity});
    }
  }
}

/// The report lines that say where modes were coupled and which of them do not whirl forward.
/// `order_line`: critical speeds (each mode at its own speed; no list of speeds).
void noteCoupled(Results& r, const std::vector<LateralMode>& modes, const std::string& table, bool order_line) {
  std::vector<double> speeds;
  std::string against;  // coupled modes that do not whirl forward
  for (const auto& m : modes) {
    if (!m.coupled) continue;
    if (speeds.empty() || speeds.back() != m.spin) speeds.push_back(m.spin);
    if (m.direction != "forward")
      against += std::string(against.empty() ? "" : ", ") + "mode " + std::to_string(m.number) +
                 (order_line ? "" : " at " + roundTrip(radPerSecToRpm(m.spin)) + " rpm") + " " + m.direction;
  }
  if (speeds.empty()) return;
  std::string where;
  if (!order_line) {
    for (double s : speeds) where += (where.empty() ? "" : ", ") + roundTrip(radPerSecToRpm(s));
    where = " (at " + where + " rpm)";
  }
  r.line("  anisotropic bearings couple forward and backward whirl" + where +
         ": those modes are numbered together by frequency, their whirl is the direction the stations' orbits turn "
         "(planar: straight lines; mixed: not all one way), their orbits are in " + table +
         "; bearings enter with their symmetric stiffness part");
  if (!against.empty()) r.line("  coupled modes not whirling forward: " + against);
}

/// Renumbers modes 1, 2, ... within each (speed, whirl sense) after groups were merged.
void renumber(std::vector<LateralMode>& modes) {
  int number = 0;
  for (std::size_t i = 0; i < modes.size(); ++i) {
    const bool next = i == 0 || modes[i].spin != modes[i - 1].spin ||
                      (!modes[i].coupled && modes[i].sense != modes[i - 1].sense) ||
                      modes[i].coupled != modes[i - 1].coupled;
    number = next ? 1 : number + 1;
    modes[i].number = number;
  }
}

const SweepDefaults kFrequencyWindow{40, "geometric", 1.0, "points", "spacing"};
const SweepDefaults kSpeedWindow{40, "geometric", -1.0, "points", "spacing"};

class NaturalFrequencies final : public Analysis {
 public:
  explicit NaturalFrequencies(const ParamSet& p) {
    for (double rpm : p.reals("speeds_rpm")) rq_.speeds.push_back(rpmToRadPerSec(rpm));
    sweep_ = readSweep(p, "natural_frequencies", SweepAxis::Frequency, kFrequencyWindow);
    senses(p, rq_.forward, rq_.backward);
    rq_.shapes = p.boolean("mode_shapes");
    rq_.spacing = sweep_.spacing;
  }
  void prepare(AnalysisSystem& system, const std::string&) override { system.as<RotorSystem>("natural_frequencies"); }

  Results run(const AnalysisSystem& system, Progress&) const override {
    const auto& rotor = system.as<RotorSystem>("natural_frequencies");
    ModalSearchStats stats;
    auto modes = searchEachGroup(sweep_, [&](const SweepGroup& g) {
      const auto one = forGroup(rq_, &NaturalFrequencyRequest::nu_min, &NaturalFrequencyRequest::nu_max, g);
      return naturalFrequencies(rotor.model(), rotor.element(), rotor.bearings(), rotor.search(), one, &stats);
    });
    if (sweep_.groups.size() > 1) {
      mergeGroupRoots(modes,
                      [](const LateralMode& m) {
                        return std::make_tuple(m.spin, m.coupled ? 2 : (m.sense == Whirl::Forward ? 0 : 1));
                      },
                      [](const LateralMode& m) { return m.frequency; });
      renumber(modes);
    }
    const Units& out = rotor.outputUnits();
    Table t = makeTable(tables::natural_frequencies::spec(), out);
    Table shapes = makeTable(tables::mode_shapes::spec(), out);
    Table orbits = makeTable(tables::coupled_orbits::spec(), out);
    for (const auto& m : modes) {
      t.rows.push_back({radPerSecToRpm(m.spin), whirlLabel(m), long(m.number), radPerSecToHz(m.frequency),
                        radPerSecToRpm(m.frequency), radPerSecToHz(m.error_estimate)});
      if (rq_.shapes && m.coupled) addOrbitRows(orbits, out, "natural_frequencies", m);
      else if (rq_.shapes) addModeShapeRows(shapes, out, "natural_frequencies", m);
    }
    Results r;
    const std::string name = t.name;
    r.add(std::move(t));
    noteCoupled(r, modes, orbits.name, false);
    reportSearch(r, stats, name);
    // a run whose modes are all coupled has orbits instead of plane shapes
    if (rq_.shapes && (!shapes.rows.empty() || orbits.rows.empty())) r.add(std::move(shapes));
    if (rq_.shapes && !orbits.rows.empty()) r.add(std::move(orbits));
    return r;
  }

 private:
  NaturalFrequencyRequest rq_;
  Sweep sweep_;
};

class CriticalSpeeds final : public Analysis {
 public:
  explicit CriticalSpeeds(const ParamSet& p) {
    sweep_ = readSweep(p, "critical_speeds", SweepAxis::Speed, kSpeedWindow);
    rq_.spacing = sweep_.spacing;
    // order < 0: the backward whirl line, whirl frequency |order| x speed against the spin
    const double order = p.real("order");
    if (!(order != 0.0) || !std::isfinite(order))
      throw InputError(p.origin("order") + ": critical_speeds.order = " + roundTrip(order) +
                       ": give a finite order other than 0 (1: synchronous forward whirl, -1: backward)");
    rq_.order = std::fabs(order);
    rq_.sense = order > 0.0 ? Whirl::Forward : Whirl::Backward;
    signed_order_ = order;
    rq_.shapes = p.boolean("mode_shapes");
  }
  void prepare(AnalysisSystem& system, const std::string&) override { system.as<RotorSystem>("critical_speeds"); }

  Results run(const AnalysisSystem& system, Progress&) const override {
    const auto& rotor = system.as<RotorSystem>("critical_speeds");
    ModalSearchStats stats;
    auto modes = searchEachGroup(sweep_, [&](const SweepGroup& g) {
      const auto one = forGroup(rq_, &CriticalSpeedRequest::spin_min, &CriticalSpeedRequest::spin_max, g);
      return criticalSpeeds(rotor.model(), rotor.element(), rotor.bearings(), rotor.search(), one, &stats);
    });
    if (sweep_.groups.size() > 1) {
      mergeGroupRoots(modes, [](const LateralMode& m) { return std::make_tuple(int(m.sense)); },
                      [](const LateralMode& m) { return m.spin; });
      for (std::size_t i = 0; i < modes.size(); ++i) modes[i].number = int(i + 1);
    }
    const Units& out = rotor.outputUnits();
    const bool coupled = std::any_of(modes.begin(), modes.end(), [](const LateralMode& m) { return m.coupled; });
    Table t = makeTable(tables::critical_speeds::spec(), out,
                        {{"order", significant(rq_.order)},
                         {"whirl", coupled ? "coupled forward and backward"
                                           : (rq_.sense == Whirl::Forward ? "forward" : "backward")}});
    Table shapes = makeTable(tables::mode_shapes::criticalSpec(), out);
    Table orbits = makeTable(tables::coupled_orbits::criticalSpec(), out);
    for (const auto& m : modes) {
      t.rows.push_back({signed_order_, long(m.number), radPerSecToRpm(m.spin), radPerSecToHz(m.frequency),
                        radPerSecToRpm(m.error_estimate)});
      if (rq_.shapes && m.coupled) addOrbitRows(orbits, out, "critical_speeds", m);
      else if (rq_.shapes) addModeShapeRows(shapes, out, "critical_speeds", m);
    }
    Results r;
    const std::string name = t.name;
    r.add(std::move(t));
    noteCoupled(r, modes, orbits.name, true);
    reportSearch(r, stats, name);
    // a run whose modes are all coupled has orbits instead of plane shapes
    if (rq_.shapes && (!shapes.rows.empty() || orbits.rows.empty())) r.add(std::move(shapes));
    if (rq_.shapes && !orbits.rows.empty()) r.add(std::move(orbits));
    return r;
  }

 private:
  CriticalSpeedRequest rq_;
  double signed_order_ = 1.0;  ///< as given: negative for backward whirl
  Sweep sweep_;
};

}  // namespace

AnalysisInfo naturalFrequenciesInfo() {
  AnalysisInfo a;
  a.key = "natural_frequencies";
  a.description = "undamped lateral natural frequencies and mode shapes at fixed speeds (forward and backward whirl)";
  a.system = "rotor";
  a.schema.reals("speeds_rpm", std::vector<double>{0.0}, Quantity::Speed, "spin speeds of the searches", 0.0, kMaxWindowRpm);
  declareSweep(a.schema, SweepAxis::Frequency, kFrequencyWindow);
  declareWhirl(a.schema, "both");
  a.schema.boolean("mode_shapes", true, "write the mode shapes at the stations (mode_shapes.csv)");
  a.tables = {tables::natural_frequencies::spec(), tables::mode_shapes::spec(), tables::coupled_orbits::spec()};
  a.figures = rotor_figures::naturalFrequencyFigures;
  return a;
}

AnalysisInfo criticalSpeedsInfo() {
  AnalysisInfo a;
  a.key = "critical_speeds";
  a.description = "undamped critical speeds on an order line (frequency = |order| x speed; order < 0: backward whirl)";
  a.system = "rotor";
  declareSweep(a.schema, SweepAxis::Speed, kSpeedWindow);
  a.schema.real("order", 1.0, Quantity::Dimensionless,
                "order of the line: whirl frequency = |order| x speed; 1: synchronous forward whirl, -1: synchronous "
                "backward whirl; not 0");
  a.schema.boolean("mode_shapes", true, "write the critical-speed mode shapes (critical_speed_shapes.csv)");
  a.tables = {tables::critical_speeds::spec(), tables::mode_shapes::criticalSpec(),
              tables::coupled_orbits::criticalSpec()};
  a.figures = rotor_figures::criticalSpeedFigures;
  return a;
}

std::unique_ptr<Analysis> makeNaturalFrequencies(const ParamSet& p) { return std::make_unique<NaturalFrequencies>(p); }
std::unique_ptr<Analysis> makeCriticalSpeeds(const ParamSet& p) { return std::make_unique<CriticalSpeeds>(p); }

}  // namespace rotor_analyses

}  // namespace whirl
