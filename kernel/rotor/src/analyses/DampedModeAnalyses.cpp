// `damped_modes` (damped natural modes and stability in frequency windows at fixed speeds) and
// `damped_critical_speeds` (on the synchronous line), on the Level-II rotor with its actual
// bearings (spec Sec. 7.4-7.10); `cross_check = true` repeats every search with the other
// damped strategy.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "../figures/Figures.hpp"
#include "Analyses.hpp"
#include "DampedContext.hpp"
#include "DampedCrossCheck.hpp"
#include "whirl/rotor/Sweep.hpp"
#include "whirl/rotor/analyses/DampedTables.hpp"

namespace whirl {

namespace tables {

namespace {

/// The mode tables: the eigenvalue s in three forms (|s| / 2pi, Im s / 2pi, Re s), zeta and the
/// log decrement, then the seed's own quantities (blank for another strategy).
TableSpecPtr modeSpec(const std::string& name, const std::string& title, bool synchronous) {
  const ColumnUnit hz = ColumnUnit::fixed("Hz"), none = ColumnUnit::fixed("-");
  ColumnSpec speed = synchronous ? valueColumn("speed", ColumnUnit::fixed("rpm"), 8, true)
                                 : keyColumn("speed", ColumnUnit::fixed("rpm"), 8);
  return declareTable(name, title,
                      {methodColumn("strategy"), speed, keyColumn("window"), keyColumn("whirl"), infoColumn("orbit"),
                       valueColumn("|s| / 2pi", hz, 9, true), valueColumn("Im s / 2pi", hz, 9, true),
                       valueColumn("Re s", ColumnUnit::fixed("1/s"), 6), valueColumn("zeta", none, 6, true),
                       valueColumn("log decrement", none, 6), infoColumn("stability"), valueColumn("seed nu_a", hz, 9),
                       valueColumn("seed c_a", ColumnUnit::of(Quantity::Damping), 6), infoColumn("D check", none, 4),
                       infoColumn("error estimate", hz, 2)},
                      TableOutput::Report, CompareRows::Roots);
}

TableSpecPtr shapeSpec(const std::string& name) {
  return declareTable(name, "Damped mode shapes as orbits at the action DOFs (largest deflection = 1)",
                      {valueColumn("|s| / 2pi", ColumnUnit::fixed("Hz"), 9), keyColumn("speed", ColumnUnit::fixed("rpm"), 8),
                       keyColumn("station"), keyColumn("dof"), valueColumn("major", ColumnUnit::fixed("-"), 6),
                       valueColumn("minor", ColumnUnit::fixed("-"), 6), valueColumn("inclination", ColumnUnit::fixed("deg"), 5),
                       valueColumn("phase", ColumnUnit::fixed("deg"), 5), valueColumn("ellipticity", ColumnUnit::fixed("-"), 4)},
                      TableOutput::Files);
}

TableSpecPtr iterationSpec(const std::string& name) {
  return declareTable(name, "Iteration record (seed_newton)",
                      {keyColumn("speed", ColumnUnit::fixed("rpm"), 8), keyColumn("window"), keyColumn("root"),
                       keyColumn("iteration"), valueColumn("frequency", ColumnUnit::fixed("Hz"), 10),
                       valueColumn("system damping", ColumnUnit::of(Quantity::Damping), 6),
                       valueColumn("residue", ColumnUnit::fixed("-"), 3), valueColumn("modal mass", ColumnUnit::fixed("-"), 5),
                       valueColumn("zeta", ColumnUnit::fixed("-"), 5), valueColumn("D check", ColumnUnit::fixed("-"), 3),
                       infoColumn("event")});
}

/// The cross-check tables: the pair's speed (damped_modes: the speed of both; damped critical
/// speeds: each one's critical speed), window and whirl, then a's and b's values side by side.
TableSpecPtr crossCheckSpec(const std::string& name, bool synchronous) {
  const ColumnUnit hz = ColumnUnit::fixed("Hz"), none = ColumnUnit::fixed("-"), rpm = ColumnUnit::fixed("rpm");
  std::vector<ColumnSpec> c;
  if (synchronous) c = {valueColumn("speed {a}", rpm, 8), valueColumn("speed {b}", rpm, 8)};
  else c = {keyColumn("speed", rpm, 8)};
  for (ColumnSpec k : {keyColumn("window"), keyColumn("whirl"), valueColumn("|s| / 2pi {a}", hz, 9),
                       valueColumn("|s| / 2pi {b}", hz, 9), valueColumn("relative difference", none, 3),
                       valueColumn("Im s / 2pi {a}", hz, 9), valueColumn("Im s / 2pi {b}", hz, 9),
                       valueColumn("zeta {a}", none, 6), valueColumn("zeta {b}", none, 6), valueColumn("MAC", none, 4)})
    c.push_back(std::move(k));
  return declareTable(name,
                      "Cross-check: {a} against {b}, paired by mode shape (MAC) and eigenvalue (nu_a vs |s|, zeta_a "
                      "vs -Re s/|s|; the seed's |s| is its nu_a)",
                      std::move(c));
}

}  // namespace

const TableSpecPtr& damped_modes::spec() {
  static const TableSpecPtr t = modeSpec("damped_modes", "Damped natural modes and stability (zeta < 0: unstable)", false);
  return t;
}
const TableSpecPtr& damped_modes::criticalSpec() {
  static const TableSpecPtr t =
      modeSpec("damped_critical_speeds", "Damped critical speeds (synchronous line; speed = |s| / order)", true);
  return t;
}
const TableSpecPtr& damped_shapes::spec() {
  static const TableSpecPtr t = shapeSpec("damped_modes_shapes");
  return t;
}
const TableSpecPtr& damped_shapes::criticalSpec() {
  static const TableSpecPtr t = shapeSpec("damped_critical_speeds_shapes");
  return t;
}
const TableSpecPtr& damped_iterations::spec() {
  static const TableSpecPtr t = iterationSpec("damped_modes_iterations");
  return t;
}
const TableSpecPtr& damped_iterations::criticalSpec() {
  static const TableSpecPtr t = iterationSpec("damped_critical_speeds_iterations");
  return t;
}
const TableSpecPtr& damped_cross_check::spec() {
  static const TableSpecPtr t = crossCheckSpec("damped_modes_cross_check", false);
  return t;
}
const TableSpecPtr& damped_cross_check::criticalSpec() {
  static const TableSpecPtr t = crossCheckSpec("damped_critical_speeds_cross_check", true);
  return t;
}

}  // namespace tables

namespace rotor_analyses {

namespace {

/// The stability of a damping ratio: |zeta| <= `neutral` is "neutral" (within round-off and the
/// search's accuracy: undamped bearings give |zeta| ~ 1e-12), not stable or UNSTABLE.
const char* stability(double zeta, double neutral) {
  return zeta > neutral ? "stable" : (zeta < -neutral ? "UNSTABLE" : "neutral");
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// One row per mode; a NaN cell is a blank (CSV), null (JSON).
/// The direction of whirl of a mode from its deflection orbits at the action stations.
std::string orbitDirection(const DampedModeResult& m) {
  std::vector<Orbit> deflections;
  for (std::size_t i = 0; i < m.orbits.size(); ++i)
    if (!m.dofs[i].slope) deflections.push_back(m.orbits[i]);
  return whirl::orbitDirection(deflections);
}

void addModeRows(Table& t, const std::string& key, const DampedModeRun& run, const Units& u, double neutral) {
  for (const auto& m : run.modes) {
    const DampedMode& d = m.mode;
    // the seed's own quantities: a strategy without a system damping c_a (state space) has none
    const bool seed = std::isfinite(d.system_damping);
    const double c = seed ? u.fromSI(Quantity::Damping, d.system_damping) : kNaN;
    t.rows.push_back({key, radPerSecToRpm(d.spin), long(m.window + 1), std::string(problemName(m.problem)),
                      orbitDirection(m), radPerSecToHz(std::abs(d.eigenvalue)), radPerSecToHz(d.eigenvalue.imag()), d.eigenvalue.real(),
                      d.zeta, d.log_decrement, std::string(stability(d.zeta, neutral)), seed ? radPerSecToHz(d.nu) : kNaN,
                      c, seed ? d.d_check : kNaN, radPerSecToHz(d.error_estimate)});
  }
}

class DampedModes final : public Analysis {
 public:
  DampedModes(const ParamSet& p, bool synchronous)
      : sec_(synchronous ? "damped_critical_speeds" : "damped_modes"), synchronous_(synchronous), revisions_(revisions(p)) {
    rq_.synchronous = synchronous;
    if (!synchronous)
      for (double rpm : p.reals("speeds_rpm")) rq_.speeds.push_back(rpmToRadPerSec(rpm));
    readWindows(p);
    rq_.order = synchronous ? p.real("order") : 1.0;
    if (!(rq_.order > 0.0)) throw InputError(placeOf(p, sec_, "order") + ": " + sec_ + ".order must be positive");
    if (rq_.window_points.empty()) {
      rq_.points = int(p.integer("points"));
      if (rq_.points < 3 || rq_.points > 1000)
        throw InputError(placeOf(p, sec_, "points") + ": " + sec_ + ".points must be 3..1000");
    }
    rq_.modes = int(p.integer("modes"));
    senses(p, rq_.forward, rq_.backward);
    const auto& st = p.reals("starts");
    if (st.size() % 2)
      throw InputError(placeOf(p, sec_, "starts") + ": " + sec_ + ".starts needs pairs (frequency Hz, system damping)");
    starts_ = st;
    rq_.record = p.boolean("iteration_record");
    cross_ = p.boolean("cross_check");
    neutral_ = p.real("neutral_zeta");
  }

  void prepare(AnalysisSystem& system, const std::string& instance) override {
    auto& rotor = system.as<RotorSystem>(sec_);
    ctx_.prepare(rotor, revisions_, instance, sec_, cross_, top_ * rq_.order);
    rq_.starts.clear();
    for (std::size_t i = 0; i < starts_.size(); i += 2)
      rq_.starts.push_back({hzToRadPerSec(starts_[i]), rotor.model().units.toSI(Quantity::Damping, starts_[i + 1])});
  }

  Results run(const AnalysisSystem& system, Progress& progress) const override {
    const auto& rotor = system.as<RotorSystem>(sec_);
    const LevelTwo& l2 = ctx_.levelTwo(rotor);
    const Units& out = rotor.outputUnits();
    DampedModeRun run;
    {
      ProgressTask task(progress, sec_, 0);
      DampedModeRequest request = rq_;
      request.progress = task.callback();
      run = dampedModes(l2, rotor.element(), ctx_.strategy(), request);
    }
    Results r;
    Table t = makeTable(synchronous_ ? tables::damped_modes::criticalSpec() : tables::damped_modes::spec(), out);
    addModeRows(t, ctx_.strategyKey(), run, out, neutral_);
    r.evaluations[t.name] += run.evaluations;
    r.add(std::move(t));
    for (const auto& w : run.warnings) r.warn(w);
    r.line("");
    Table shapes = makeTable(synchronous_ ? tables::damped_shapes::criticalSpec() : tables::damped_shapes::spec(), out);
    for (const auto& m : run.modes)
      for (std::size_t i = 0; i < m.orbits.size(); ++i) {
        const Orbit& o = m.orbits[i];
        shapes.rows.push_back({radPerSecToHz(std::abs(m.mode.eigenvalue)), radPerSecToRpm(m.mode.spin), long(m.dofs[i].station + 1),
                               std::string(m.dofs[i].slope ? "slope" : "deflection"), o.major, o.minor,
                               o.inclination * kDeg, o.phase * kDeg, o.ellipticity});
      }
    r.add(std::move(shapes));
    if (rq_.record) {
      Table it = makeTable(synchronous_ ? tables::damped_iterations::criticalSpec() : tables::damped_iterations::spec(), out);
      for (const auto& e : run.record)
        it.rows.push_back({radPerSecToRpm(e.spin), long(e.window + 1), long(e.step.root), long(e.step.iteration),
                           radPerSecToHz(e.step.nu), out.fromSI(Quantity::Damping, e.step.c), e.step.residue,
                           e.step.modal_mass, e.step.zeta, e.step.d_check, e.step.event});
      r.add(std::move(it));
      r.line("");
    }
    if (ctx_.other()) {
      const auto o = dampedModes(l2, rotor.element(), *ctx_.other(), rq_);
      for (const auto& w : o.warnings) r.warn("cross-check (" + ctx_.otherKey() + "): " + w);
      std::vector<std::string> disagree;
      r.add(crossCheck(run, o, out, disagree));
      for (const auto& w : disagree) r.warn(w);
      r.line("");
    }
    return r;
  }

 private:
  /// frequency (speed) windows: pairs of bounds, or groups each with its own point count
  void readWindows(const ParamSet& p) {
    const SweepAxis axis = synchronous_ ? SweepAxis::Speed : SweepAxis::Frequency;
    for (const char* k : synchronous_ ? std::vector<const char*>{"rpm_min", "rpm_max"} : std::vector<const char*>{"f_min_hz", "f_max_hz"})
      if (p.given(k))
        throw InputError(p.origin(k) + ": " + sec_ + " has no single window " + k + "; give " +
                         (synchronous_ ? "windows_rpm = lo, hi, ... or speed_groups_rpm" : "windows_hz = lo, hi, ... or frequency_groups_hz") +
                         " = lower:upper:points, ...");
    const std::string gkey = sec_ + (synchronous_ ? ".speed_groups_rpm" : ".frequency_groups_hz");
    const std::string wkey = synchronous_ ? "windows_rpm" : "windows_hz";
    if (p.has(synchronous_ ? "speed_groups_rpm" : "frequency_groups_hz")) {
      if (p.has(wkey)) throw InputError(placeOf(p, sec_, wkey) + ": " + sec_ + " gives both " + gkey + " and " + wkey + "; use one");
      const Sweep sweep = readSweep(p, sec_, axis, kGroups);
      for (const SweepGroup& g : sweep.groups) {
        rq_.windows.emplace_back(g.lo, g.hi);
        rq_.window_points.push_back(g.points);
        if (g.points < 3)
          throw InputError(placeOf(p, sec_, gkey.substr(sec_.size() + 1)) + ": " + gkey +
                           ": damped searches need at least 3 points per group");
      }
      top_ = sweep.upper();
      rq_.spacing = sweep.spacing;
      return;
    }
    const std::vector<double> w = p.has(wkey) ? p.reals(wkey) : std::vector<double>{};
    if (w.empty() || w.size() % 2)
      throw InputError(placeOf(p, sec_, wkey) + ": " + sec_ + "." + wkey + " needs pairs of bounds (lo, hi, lo, hi, ...); got " +
                       std::to_string(w.size()) + " values (or give " + gkey + " = lower:upper:points, ...)");
    for (std::size_t i = 0; i < w.size(); i += 2) {
      const double f = synchronous_ ? rpmToRadPerSec(1.0) : hzToRadPerSec(1.0);
      if (!(w[i] > 0.0 && w[i + 1] > w[i]))
        throw InputError(placeOf(p, sec_, wkey) + ": " + sec_ + "." + wkey + ": window " + std::to_string(i / 2 + 1) +
                         " must have 0 < lo < hi");
      rq_.windows.emplace_back(f * w[i], f * w[i + 1]);
      top_ = std::max(top_, f * w[i + 1]);
    }
  }

  /// The cross-check table (DampedCrossCheck.hpp): one warning in `disagree` per disagreement.
  Table crossCheck(const DampedModeRun& a, const DampedModeRun& b, const Units& out,
                   std::vector<std::string>& disagree) const {
    return dampedCrossCheck(a, b, out, synchronous_, ctx_.strategyKey(), ctx_.otherKey(), disagree);
  }

  static constexpr SweepDefaults kGroups{9, "geometric", -1.0, "points", "spacing"};

  std::string sec_;
  bool synchronous_;
  std::map<std::string, RawParam> revisions_;
  DampedModeRequest rq_;
  std::vector<double> starts_;
  bool cross_ = true;
  double neutral_ = 1e-6;
  double top_ = 0.0;
  DampedContext ctx_;
};

AnalysisInfo dampedInfo(bool synchronous) {
  AnalysisInfo a;
  a.system = "rotor";
  ParamSchema& s = a.schema;
  if (synchronous) {
    a.key = "damped_critical_speeds";
    a.description = "damped critical speeds on the synchronous line (Level II, damped bearings)";
    s.reals("windows_rpm", std::nullopt, Quantity::Speed, "speed windows: lo, hi, lo, hi, ... (or speed_groups_rpm)", 0.0,
            kMaxWindowRpm);
    declareSweep(s, SweepAxis::Speed, {9, "geometric", -1.0, "points", "spacing"});
    s.real("order", 1.0, Quantity::Dimensionless, "order line: frequency = order x speed; > 0", 0.0);
    declareWhirl(s, "forward", "whirl senses searched when the bearings are isotropic");
    a.tables = {tables::damped_modes::criticalSpec(), tables::damped_shapes::criticalSpec(),
                tables::damped_iterations::criticalSpec(), tables::damped_cross_check::criticalSpec()};
    a.figures = rotor_figures::dampedCriticalSpeedFigures;
  } else {
    a.key = "damped_modes";
    a.description = "damped natural modes and stability in frequency windows at fixed speeds (Level II, damped bearings)";
    s.reals("speeds_rpm", std::vector<double>{0.0}, Quantity::Speed, "spin speeds", 0.0, kMaxWindowRpm);
    s.reals("windows_hz", std::nullopt, Quantity::Frequency, "frequency windows: lo, hi, lo, hi, ... (or frequency_groups_hz)",
            0.0, kMaxWindowHz);
    declareSweep(s, SweepAxis::Frequency, {9, "geometric", -1.0, "points", "spacing"});
    declareWhirl(s, "both", "whirl senses searched when the bearings are isotropic");
    a.tables = {tables::damped_modes::spec(), tables::damped_shapes::spec(), tables::damped_iterations::spec(),
                tables::damped_cross_check::spec()};
    a.figures = rotor_figures::dampedModeFigures;
  }
  // the sweep declared "points" for groups; in the windows form it is the points per window
  s.integer("modes", 1, "modes sought per window (the seed's IGEN)", 1, 50);
  s.reals("starts", std::vector<double>{}, Quantity::Dimensionless,
          "user starts in every window: frequency [Hz], system damping [model damping unit], ... (the seed's card 17)");
  s.boolean("iteration_record", false, "keep the seed_newton iteration record (<analysis>_iterations.csv)");
  s.boolean("cross_check", true, "repeat every search with the other damped strategy and tabulate both");
  s.real("neutral_zeta", 1e-6, Quantity::Dimensionless,
         "a mode with |zeta| at or below this is labelled neutral (round-off, the search's accuracy), not stable or UNSTABLE",
         0.0, 0.01);
  declareRevisions(s);
  a.reads = {"damped_search", "level2"};
  return a;
}

}  // namespace

AnalysisInfo dampedModesInfo() { return dampedInfo(false); }
AnalysisInfo dampedCriticalSpeedsInfo() { return dampedInfo(true); }
std::unique_ptr<Analysis> makeDampedModes(const ParamSet& p) { return std::make_unique<DampedModes>(p, false); }
std::unique_ptr<Analysis> makeDampedCriticalSpeeds(const ParamSet& p) { return std::make_unique<DampedModes>(p, true); }

}  // namespace rotor_analyses

}  // namespace whirl
