#include "DampedStudy.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include "ImpedanceStudy.hpp"
#include "Progress.hpp"
#include "Sweep.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/rotor/DampedAnalysis.hpp"

namespace whirl::app {

namespace {

constexpr double kDeg = 57.295779513082320876798;
using Steps = std::vector<std::function<void(RunRecord&, std::ostream&)>>;

/// Level I / II and the damped eigen strategies of one analysis.
struct Context {
  const RotorModel* model = nullptr;
  const ElementTransfer* element = nullptr;
  std::vector<BearingPlacement> placements;
  std::unique_ptr<DampedEigenStrategy> strategy, other;
  std::string strategy_key, other_key;
  std::unique_ptr<LevelOne> l1;
  std::unique_ptr<LevelTwo> l2;
  double nu_max = 0.0;
  void ready() {
    if (l1) return;
    l1 = std::make_unique<LevelOne>(*model, *element, nu_max);
    l2 = std::make_unique<LevelTwo>(*l1, placements);
  }
};

std::shared_ptr<Context> makeContext(const std::string& sec, const Registry& reg, const RotorModel& model,
                                     const ElementTransfer& element, const std::vector<const BearingImpedance*>& b,
                                     Settings& s, bool cross_check) {
  auto c = std::make_shared<Context>();
  c->model = &model;
  c->element = &element;
  c->placements = levelTwoPlacements(model, b, s);
  c->strategy_key = s.text("damped_search.method", "seed_newton");
  c->strategy = reg.make<DampedEigenStrategy>(c->strategy_key, s.section("damped_search", {"method"}), model.units,
                                              "study [damped_search]");
  if (cross_check) {
    c->other_key = c->strategy_key == "state_space" ? "seed_newton" : "state_space";
    c->other = reg.make<DampedEigenStrategy>(c->other_key, {}, model.units, "study [" + sec + "] cross_check");
  }
  // Level I is built for the analysis (checks the action stations now)
  LevelOne probe(model, element, 1.0);
  LevelTwo check(probe, c->placements);
  (void)check;
  return c;
}

int station(const RotorModel& m, double v, const std::string& key) {
  if (v != std::floor(v) || v < 1 || v > m.stationCount())
    throw InputError("study: " + key + " entry " + std::to_string(v) + " is not a station number; valid: 1.." +
                     std::to_string(m.stationCount()));
  return int(v) - 1;
}

void warn(const std::vector<std::string>& w, RunRecord& rec, std::ostream& os) {
  for (const auto& x : w) {
    os << "  warning: " << x << "\n";
    rec.warnings.push_back(x);
  }
}

ResultTable modeTable(const std::string& name, const std::string& title, const Units& u) {
  return ResultTable{name, title,
                     {{"strategy", ""}, {"speed", "rpm", 8}, {"window", ""}, {"whirl", ""}, {"frequency", "Hz", 9},
                      {"zeta", "-", 6}, {"log decrement", "-", 6}, {"stability", ""},
                      {"system damping", u.label(Quantity::Damping), 6}, {"D check", "-", 4},
                      {"error estimate", "Hz", 2}},
                     {}};
}

void addModeRows(ResultTable& t, const std::string& key, const DampedModeRun& run, const Units& u) {
  for (const auto& m : run.modes) {
    const double c = std::isfinite(m.mode.system_damping) ? u.fromSI(Quantity::Damping, m.mode.system_damping) : 0.0;
    t.rows.push_back({key, radPerSecToRpm(m.mode.spin), long(m.window + 1), std::string(problemName(m.problem)),
                      radPerSecToHz(m.mode.nu), m.mode.zeta,
                      std::isfinite(m.mode.log_decrement) ? m.mode.log_decrement : 0.0,
                      std::string(m.mode.zeta > 0 ? "stable" : (m.mode.zeta < 0 ? "UNSTABLE" : "neutral")), c,
                      std::isfinite(m.mode.d_check) ? m.mode.d_check : 0.0, radPerSecToHz(m.mode.error_estimate)});
  }
}

void crossCheck(const std::string& sec, const DampedModeRun& a, const DampedModeRun& b, const std::string& ka,
                const std::string& kb, RunRecord& rec, std::ostream& os) {
  ResultTable t{sec + "_cross_check", "Cross-check: " + ka + " against " + kb + " (nu_a vs |s|, zeta_a vs -Re s/|s|)",
                {{"speed", "rpm", 8}, {"frequency " + ka, "Hz", 9}, {"frequency " + kb, "Hz", 9},
                 {"relative difference", "-", 3}, {"zeta " + ka, "-", 6}, {"zeta " + kb, "-", 6}},
                {}};
  for (const auto& m : a.modes) {
    const DampedModeResult* best = nullptr;
    for (const auto& n : b.modes)
      if ((sec == "damped_critical_speeds" || n.mode.spin == m.mode.spin) && n.window == m.window &&
          (!best || std::fabs(n.mode.nu - m.mode.nu) < std::fabs(best->mode.nu - m.mode.nu)))
        best = &n;
    if (!best) continue;
    t.rows.push_back({radPerSecToRpm(m.mode.spin), radPerSecToHz(m.mode.nu), radPerSecToHz(best->mode.nu),
                      best->mode.nu / m.mode.nu - 1.0, m.mode.zeta, best->mode.zeta});
  }
  printTable(t, os);
  os << "\n";
  rec.tables.push_back(std::move(t));
}

void planModes(const std::string& sec, bool synchronous, const Registry& reg, const RotorModel& model,
               const ElementTransfer& element, const std::vector<const BearingImpedance*>& b, const Units& out,
               Settings& s, Steps& steps) {
  DampedModeRequest rq;
  rq.synchronous = synchronous;
  if (!synchronous)
    for (double rpm : s.reals(sec + ".speeds_rpm", {0.0})) {
      if (rpm < 0.0) throw InputError("study: " + sec + ".speeds_rpm must be >= 0");
      rq.speeds.push_back(rpmToRadPerSec(rpm));
    }
  double top = 0.0;
  const SweepAxis axis = synchronous ? SweepAxis::Speed : SweepAxis::Frequency;
  const std::string gkey = sec + (synchronous ? ".speed_groups_rpm" : ".frequency_groups_hz");
  const std::string wkey = synchronous ? "windows_rpm" : "windows_hz";
  if (s.has(gkey)) {  // groups: each window with its own point count
    if (s.has(sec + "." + wkey)) throw InputError("study: " + sec + " gives both " + gkey + " and " + wkey + "; use one");
    const Sweep sweep = readSweep(s, sec, axis, {9, "geometric", -1.0, "points", "spacing"});
    for (const SweepGroup& g : sweep.groups) {
      rq.windows.emplace_back(g.lo, g.hi);
      rq.window_points.push_back(g.points);
      if (g.points < 3) throw InputError("study: " + gkey + ": damped searches need at least 3 points per group");
    }
    top = sweep.upper();
    rq.spacing = sweep.spacing;
  } else {
    const auto w = s.reals(sec + "." + wkey, {});
    if (w.empty() || w.size() % 2)
      throw InputError("study: " + sec + "." + wkey + " needs pairs of bounds (lo, hi, lo, hi, ...); got " +
                       std::to_string(w.size()) + " values (or give " + gkey + " = lower:upper:points, ...)");
    for (std::size_t i = 0; i < w.size(); i += 2) {
      const double f = synchronous ? rpmToRadPerSec(1.0) : hzToRadPerSec(1.0);
      if (!(w[i] > 0.0 && w[i + 1] > w[i]))
        throw InputError("study: " + sec + "." + wkey + ": window " + std::to_string(i / 2 + 1) +
                         " must have 0 < lo < hi");
      rq.windows.emplace_back(f * w[i], f * w[i + 1]);
      top = std::max(top, f * w[i + 1]);
    }
  }
  rq.order = synchronous ? s.real(sec + ".order", 1.0) : 1.0;
  if (!(rq.order > 0.0)) throw InputError("study: " + sec + ".order must be positive");
  if (rq.window_points.empty()) {
    rq.points = int(s.integer(sec + ".points", 9));
    if (rq.points < 3 || rq.points > 1000) throw InputError("study: " + sec + ".points must be 3..1000");
  }
  rq.modes = int(s.integer(sec + ".modes", 1));
  if (rq.modes < 1 || rq.modes > 50) throw InputError("study: " + sec + ".modes must be 1..50");
  const std::string wh = s.text(sec + ".whirl", synchronous ? "forward" : "both");
  rq.forward = wh == "both" || wh == "forward";
  rq.backward = wh == "both" || wh == "backward";
  if (!rq.forward && !rq.backward)
    throw InputError("study: " + sec + ".whirl = '" + wh + "'; valid: both, forward, backward");
  const auto st = s.reals(sec + ".starts", {});
  if (st.size() % 2) throw InputError("study: " + sec + ".starts needs pairs (frequency Hz, system damping)");
  for (std::size_t i = 0; i < st.size(); i += 2)
    rq.starts.push_back({hzToRadPerSec(st[i]), model.units.toSI(Quantity::Damping, st[i + 1])});
  rq.record = s.boolean(sec + ".iteration_record", false);
  const bool cross = s.boolean(sec + ".cross_check", true);
  auto ctx = makeContext(sec, reg, model, element, b, s, cross);
  ctx->nu_max = top * rq.order;
  steps.push_back([ctx, rq, out, sec, synchronous](RunRecord& rec, std::ostream& os) {
    ctx->ready();
    DampedModeRequest request = rq;
    Progress bar(sec, 0);
    request.progress = bar.callback();
    const auto run = dampedModes(*ctx->l2, *ctx->element, *ctx->strategy, request);
    bar.finish();
    ResultTable t = modeTable(sec, synchronous ? "Damped critical speeds (synchronous line; speed = frequency / order)"
                                               : "Damped natural modes and stability (zeta < 0: unstable)",
                              out);
    addModeRows(t, ctx->strategy_key, run, out);
    rec.evaluations[t.name] += run.evaluations;
    printTable(t, os);
    warn(run.warnings, rec, os);
    os << "\n";
    ResultTable shapes{sec + "_shapes", "Damped mode shapes as orbits at the action DOFs (largest deflection = 1)",
                       {{"frequency", "Hz", 9}, {"speed", "rpm", 8}, {"station", ""}, {"dof", ""},
                        {"major", "-", 6}, {"minor", "-", 6}, {"inclination", "deg", 5}, {"phase", "deg", 5},
                        {"ellipticity", "-", 4}},
                       {}};
    for (const auto& m : run.modes)
      for (std::size_t i = 0; i < m.orbits.size(); ++i) {
        const Orbit& o = m.orbits[i];
        shapes.rows.push_back({radPerSecToHz(m.mode.nu), radPerSecToRpm(m.mode.spin), long(m.dofs[i].station + 1),
                               std::string(m.dofs[i].slope ? "slope" : "deflection"), o.major, o.minor,
                               o.inclination * kDeg, o.phase * kDeg, o.ellipticity});
      }
    rec.tables.push_back(std::move(t));
    rec.tables.push_back(std::move(shapes));
    if (rq.record) {
      ResultTable it{sec + "_iterations", "Iteration record (seed_newton)",
                     {{"speed", "rpm", 8}, {"window", ""}, {"root", ""}, {"iteration", ""}, {"frequency", "Hz", 10},
                      {"system damping", out.label(Quantity::Damping), 6}, {"residue", "-", 3},
                      {"modal mass", "-", 5}, {"zeta", "-", 5}, {"D check", "-", 3}, {"event", ""}},
                     {}};
      for (const auto& e : run.record)
        it.rows.push_back({radPerSecToRpm(e.spin), long(e.window + 1), long(e.step.root), long(e.step.iteration),
                           radPerSecToHz(e.step.nu), out.fromSI(Quantity::Damping, e.step.c), e.step.residue,
                           e.step.modal_mass, e.step.zeta, e.step.d_check, e.step.event});
      printTable(it, os);
      os << "\n";
      rec.tables.push_back(std::move(it));
    }
    if (ctx->other) {
      const auto o = dampedModes(*ctx->l2, *ctx->element, *ctx->other, rq);
      warn(o.warnings, rec, os);
      crossCheck(sec, run, o, ctx->strategy_key, ctx->other_key, rec, os);
    }
  });
}

/// Response sweep tables, peaks, damped resonances and the response along the rotor there.
void reportResponse(const std::string& sec, Context& ctx, bool synchronous, const std::vector<double>& t,
                    const std::function<ResponsePoint(double)>& eval, const Units& out, RunRecord& rec,
                    std::ostream& os) {
  std::vector<ResponsePoint> sweep;
  {
    Progress bar(sec, t.size());
    for (double x : t) {
      sweep.push_back(eval(x));
      bar.step();
    }
  }
  const std::string len = out.label(Quantity::Length), frc = out.label(Quantity::Force);
  ResultTable r{sec, "Response orbits at the action stations (deflection DOFs)",
                {{"speed", "rpm", 8}, {"frequency", "Hz", 8}, {"station", ""}, {"major", len, 6}, {"minor", len, 6},
                 {"inclination", "deg", 5}, {"phase", "deg", 5}, {"ellipticity", "-", 4}},
                {}};
  ResultTable f{sec + "_bearing_forces", "Bearing transmitted forces",
                {{"speed", "rpm", 8}, {"frequency", "Hz", 8}, {"bearing", ""}, {"|Fx|", frc, 6}, {"|Fy|", frc, 6},
                 {"major", frc, 6}}, {}};
  auto rows = [&](const ResponsePoint& p, ResultTable& tab) {
    for (std::size_t i = 0; i < p.orbits.size(); ++i) {
      if (p.dofs[i].slope) continue;
      const Orbit& o = p.orbits[i];
      tab.rows.push_back({radPerSecToRpm(p.spin), radPerSecToHz(p.nu), long(p.dofs[i].station + 1),
                          out.fromSI(Quantity::Length, o.major), out.fromSI(Quantity::Length, o.minor),
                          o.inclination * kDeg, o.phase * kDeg, o.ellipticity});
    }
  };
  for (const auto& p : sweep) {
    rows(p, r);
    for (const auto& bf : p.bearing_forces)
      f.rows.push_back({radPerSecToRpm(p.spin), radPerSecToHz(p.nu), bf.name, out.fromSI(Quantity::Force, std::abs(bf.fx)),
                        out.fromSI(Quantity::Force, std::abs(bf.fy)), out.fromSI(Quantity::Force, bf.orbit.major)});
  }
  ResultTable pk{sec + "_peaks", "Response peaks, located exactly (refined between grid points)",
                 {{"station", ""}, {"speed", "rpm", 9}, {"frequency", "Hz", 9}, {"amplitude (major)", len, 7}}, {}};
  ResultTable res{sec + "_resonances", "Damped resonances near the peaks (" + ctx.strategy_key + ") and the response there",
                  {{"station", ""}, {"speed", "rpm", 9}, {"frequency", "Hz", 9}, {"zeta", "-", 5},
                   {"amplitude (major)", len, 7}}, {}};
  ResultTable along{sec + "_along_rotor", "Response along the rotor at each peak and damped resonance",
                    {{"at", ""}, {"speed", "rpm", 8}, {"frequency", "Hz", 8}, {"station", ""}, {"z", len},
                     {"major", len, 6}, {"minor", len, 6}, {"phase", "deg", 5}},
                    {}};
  auto alongRows = [&](const std::string& tag, const ResponsePoint& p) {
    for (const auto& st : responseAlongRotor(*ctx.l2, p))
      along.rows.push_back({tag, radPerSecToRpm(p.spin), radPerSecToHz(p.nu), long(st.station + 1),
                            out.fromSI(Quantity::Length, st.z), out.fromSI(Quantity::Length, st.deflection.major),
                            out.fromSI(Quantity::Length, st.deflection.minor), st.deflection.phase * kDeg});
  };
  std::vector<std::string> warnings;
  std::vector<double> done;
  for (const auto& p : responsePeaks(t, sweep, eval)) {
    if (p.response.dofs[std::size_t(p.dof)].slope) continue;
    const int stn = p.response.dofs[std::size_t(p.dof)].station + 1;
    pk.rows.push_back({long(stn), radPerSecToRpm(p.response.spin), radPerSecToHz(p.response.nu),
                       out.fromSI(Quantity::Length, p.amplitude)});
    alongRows("peak", p.response);
    // the damped mode of this peak: a window of the grid around it
    const std::size_t k = std::size_t(p.grid_index);
    const double lo = t[k > 2 ? k - 3 : 0], hi = t[std::min(t.size() - 1, k + 3)];
    DampedModeRequest rq;
    rq.synchronous = synchronous;
    if (!synchronous) rq.speeds = {sweep.front().spin};
    rq.windows = {{lo, hi}};
    rq.points = 9;
    rq.backward = !synchronous;
    const auto run = dampedModes(*ctx.l2, *ctx.element, *ctx.strategy, rq);
    for (const auto& w : run.warnings) warnings.push_back("station " + std::to_string(stn) + " peak: " + w);
    for (const auto& m : run.modes) {
      const double x = synchronous ? m.mode.spin : m.mode.nu;
      const ResponsePoint at = eval(x);
      res.rows.push_back({long(stn), radPerSecToRpm(at.spin), radPerSecToHz(at.nu), m.mode.zeta,
                          out.fromSI(Quantity::Length, at.orbits[std::size_t(p.dof)].major)});
      if (std::none_of(done.begin(), done.end(), [&](double d) { return std::fabs(d - x) <= 1e-9 * x; })) {
        alongRows("damped resonance", at);
        done.push_back(x);
      }
    }
  }
  printTable(pk, os);
  os << "\n";
  printTable(res, os);
  warn(warnings, rec, os);
  os << "  (" << sweep.size() << " grid points; the full response, the bearing forces and the response along "
     << "the rotor are in the CSV files)\n\n";
  rec.tables.push_back(std::move(r));
  rec.tables.push_back(std::move(f));
  rec.tables.push_back(std::move(pk));
  rec.tables.push_back(std::move(res));
  rec.tables.push_back(std::move(along));
}

void planUnbalance(const Registry& reg, const RotorModel& model, const ElementTransfer& element,
                   const std::vector<const BearingImpedance*>& b, const Units& out, Settings& s, Steps& steps) {
  const std::string sec = "unbalance_response";
  const std::vector<double> speeds = readSweep(s, sec, SweepAxis::Speed, {200, "linear", -1.0, "points", "spacing"}).points();
  const auto stations = s.reals(sec + ".stations", {});
  const auto amounts = s.reals(sec + ".amounts", {});
  const auto phases = s.reals(sec + ".phases_deg", std::vector<double>(stations.size(), 0.0));
  if (stations.empty()) throw InputError("study: " + sec + ".stations is missing (stations of the unbalances)");
  if (amounts.size() != stations.size() || phases.size() != stations.size())
    throw InputError("study: " + sec + ".amounts and .phases_deg need one value per entry of .stations (" +
                     std::to_string(stations.size()) + ")");
  const std::string unit = s.text(sec + ".unit", model.units.system() == UnitSystem::US ? "oz*in" : "g*mm");
  double factor = 0.0;  // -> kg*m
  if (unit == "oz*in") factor = model.units.toSI(Quantity::Mass, 1.0) / 16.0 * 0.0254;  // ounce weight (model g)
  else if (unit == "g*mm") factor = 1e-6;
  else if (unit == "kg*m") factor = 1.0;
  else throw InputError("study: " + sec + ".unit = '" + unit + "'; valid: oz*in, g*mm, kg*m");
  std::vector<Unbalance> ub;
  for (std::size_t i = 0; i < stations.size(); ++i) {
    if (!(amounts[i] >= 0.0)) throw InputError("study: " + sec + ".amounts must be >= 0");
    ub.push_back({station(model, stations[i], sec + ".stations"), factor * amounts[i], phases[i] / kDeg});
  }
  auto ctx = makeContext(sec, reg, model, element, b, s, false);
  {
    LevelOne probe(model, element, 1.0);
    checkLoads(probe, unbalanceLoads(ub, 1.0), "study: " + sec + ".stations");
  }
  ctx->nu_max = speeds.back();
  steps.push_back([ctx, ub, speeds, out, sec](RunRecord& rec, std::ostream& os) {
    ctx->ready();
    os << "Unbalance response (synchronous, " << speeds.size() << " speeds)\n";
    const LevelTwo& l2 = *ctx->l2;
    reportResponse(sec, *ctx, true, speeds,
                   [&l2, &ub](double W) { return forcedResponse(l2, W, W, unbalanceLoads(ub, W)); }, out, rec, os);
  });
}

void planAsynchronous(const Registry& reg, const RotorModel& model, const ElementTransfer& element,
                      const std::vector<const BearingImpedance*>& b, const Units& out, Settings& s, Steps& steps) {
  const std::string sec = "asynchronous_response";
  const double spin = rpmToRadPerSec(s.requiredReal(sec + ".speed_rpm"));
  const std::vector<double> freqs = readSweep(s, sec, SweepAxis::Frequency, {200, "linear", -1.0, "points", "spacing"}).points();
  const std::string kind = s.text(sec + ".excitation", "space_fixed");
  if (kind != "space_fixed" && kind != "rotating")
    throw InputError("study: " + sec + ".excitation = '" + kind + "'; valid: space_fixed, rotating");
  std::vector<LateralLoad> loads;
  for (const bool moment : {false, true}) {
    const std::string what = moment ? "moment" : "force";
    const auto st = s.reals(sec + "." + what + "_stations", {});
    const auto v = s.reals(sec + "." + what + "s", {});
    if (v.size() != 4 * st.size())
      throw InputError("study: " + sec + "." + what + "s needs 4 values (F1, G1, F2, G2) per entry of ." + what +
                       "_stations (" + std::to_string(st.size()) + "); got " + std::to_string(v.size()));
    const Quantity q = moment ? Quantity::Moment : Quantity::Force;
    for (std::size_t i = 0; i < st.size(); ++i) {
      const Complex a1(model.units.toSI(q, v[4 * i]), model.units.toSI(q, v[4 * i + 1]));
      const Complex a2(model.units.toSI(q, v[4 * i + 2]), model.units.toSI(q, v[4 * i + 3]));
      const int stn = station(model, st[i], sec + "." + what + "_stations");
      loads.push_back(kind == "rotating" ? LateralLoad{stn, moment, a1, a2} : spaceFixedLoad(stn, moment, a1, a2));
    }
  }
  if (loads.empty()) throw InputError("study: " + sec + " has no load (.force_stations / .moment_stations)");
  auto ctx = makeContext(sec, reg, model, element, b, s, false);
  {
    LevelOne probe(model, element, 1.0);
    checkLoads(probe, loads, "study: " + sec);
  }
  ctx->nu_max = freqs.back();
  steps.push_back([ctx, loads, freqs, spin, out, sec, kind](RunRecord& rec, std::ostream& os) {
    ctx->ready();
    os << "Asynchronous response at " << radPerSecToRpm(spin) << " rpm (" << kind << " excitation, " << freqs.size()
       << " frequencies)\n";
    const LevelTwo& l2 = *ctx->l2;
    reportResponse(sec, *ctx, false, freqs, [&l2, &loads, spin](double nu) { return forcedResponse(l2, spin, nu, loads); },
                   out, rec, os);
  });
}

}  // namespace

bool isDampedAnalysis(const std::string& name) {
  return name == "unbalance_response" || name == "asynchronous_response" || name == "damped_modes" ||
         name == "damped_critical_speeds";
}

void planDampedAnalysis(const std::string& name, const Registry& registry, const RotorModel& model,
                        const ElementTransfer& element, const std::vector<const BearingImpedance*>& bearings,
                        const Units& out, Settings& s, Steps& steps) {
  if (name == "unbalance_response") planUnbalance(registry, model, element, bearings, out, s, steps);
  else if (name == "asynchronous_response") planAsynchronous(registry, model, element, bearings, out, s, steps);
  else if (name == "damped_modes") planModes(name, false, registry, model, element, bearings, out, s, steps);
  else if (name == "damped_critical_speeds") planModes(name, true, registry, model, element, bearings, out, s, steps);
  else throw InputError("study: '" + name + "' is not a damped analysis");
}

}  // namespace whirl::app
