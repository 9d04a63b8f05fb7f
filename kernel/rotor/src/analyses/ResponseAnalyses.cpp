// `unbalance_response` (synchronous) and `asynchronous_response` (fixed speed, rotating or
// space-fixed excitation) on the damped Level-II rotor (spec Sec. 8): the response orbits at
// the action stations and the bearing forces over the sweep, the response peaks located
// exactly, the damped mode of each peak, and the response along the rotor at each.
#include <algorithm>
#include <cmath>
#include <functional>

#include "../figures/Figures.hpp"
#include "Analyses.hpp"
#include "DampedContext.hpp"
#include "whirl/rotor/Sweep.hpp"
#include "whirl/rotor/analyses/DampedTables.hpp"

namespace whirl {

namespace tables::response {

namespace {

ResponseSpecs makeSpecs(const std::string& sec) {
  const ColumnUnit L = ColumnUnit::of(Quantity::Length), F = ColumnUnit::of(Quantity::Force);
  const ColumnUnit rpm = ColumnUnit::fixed("rpm"), hz = ColumnUnit::fixed("Hz"), deg = ColumnUnit::fixed("deg");
  const bool sync = sec == "unbalance_response";
  ResponseSpecs s;
  s.orbits = declareTable(sec, "Response orbits at the action stations (deflection DOFs)",
                          {keyColumn("speed", rpm, 8), keyColumn("frequency", hz, 8), keyColumn("station"),
                           valueColumn("major", L, 6), valueColumn("minor", L, 6), valueColumn("inclination", deg, 5),
                           valueColumn("phase", deg, 5), valueColumn("ellipticity", ColumnUnit::fixed("-"), 4)},
                          TableOutput::Files);
  s.bearing_forces = declareTable(sec + "_bearing_forces", "Bearing transmitted forces",
                                  {keyColumn("speed", rpm, 8), keyColumn("frequency", hz, 8), keyColumn("bearing"),
                                   valueColumn("|Fx|", F, 6), valueColumn("|Fy|", F, 6), valueColumn("major", F, 6)},
                                  TableOutput::Files);
  s.peaks = declareTable(sec + "_peaks", "Response peaks, located exactly (refined between grid points)",
                         {keyColumn("station"), valueColumn("speed", rpm, 9, sync), valueColumn("frequency", hz, 9, !sync),
                          valueColumn("amplitude (major)", L, 7, true)},
                         TableOutput::Report, CompareRows::Roots);
  s.resonances = declareTable(sec + "_resonances", "Damped resonances near the peaks ({strategy}) and the response there",
                              {keyColumn("station"), valueColumn("speed", rpm, 9), valueColumn("frequency", hz, 9),
                               valueColumn("zeta", ColumnUnit::fixed("-"), 5), valueColumn("amplitude (major)", L, 7),
                               infoColumn("note")});
  s.along = declareTable(sec + "_along_rotor", "Response along the rotor at each peak and damped resonance",
                         {keyColumn("at"), keyColumn("speed", rpm, 8), keyColumn("frequency", hz, 8), keyColumn("station"),
                          valueColumn("z", L), valueColumn("major", L, 6), valueColumn("minor", L, 6), valueColumn("phase", deg, 5)},
                         TableOutput::Files);
  return s;
}

}  // namespace

const ResponseSpecs& unbalance() {
  static const ResponseSpecs s = makeSpecs("unbalance_response");
  return s;
}
const ResponseSpecs& asynchronous() {
  static const ResponseSpecs s = makeSpecs("asynchronous_response");
  return s;
}

}  // namespace tables::response

namespace rotor_analyses {

namespace {

/// The damped modes of a response peak at grid point k of `t`: every mode found in the window
/// [lo, hi] from three grid points below the peak to three above (not capped at one: the
/// strategy may find two there, and each is a row of the resonance table).
DampedModeRun peakModes(const DampedContext& ctx, const LevelTwo& l2, const ElementTransfer& element, bool synchronous,
                        const std::vector<double>& t, std::size_t k, double spin, double& lo, double& hi) {
  lo = t[k > 2 ? k - 3 : 0];
  hi = t[std::min(t.size() - 1, k + 3)];
  DampedModeRequest rq;
  rq.synchronous = synchronous;
  if (!synchronous) rq.speeds = {spin};
  rq.windows = {{lo, hi}};
  rq.points = 9;
  rq.backward = !synchronous;
  rq.cap_modes = false;
  return dampedModes(l2, element, ctx.strategy(), rq);
}

/// The response sweep tables, the peaks, the damped resonances and the response along the
/// rotor there.
void reportResponse(const std::string& sec, const tables::ResponseSpecs& specs, const DampedContext& ctx,
                    const LevelTwo& l2, const ElementTransfer& element, bool synchronous, const std::vector<double>& t,
                    const std::function<ResponsePoint(double)>& eval, const Units& out, Progress& progress, Results& rec) {
  std::vector<ResponsePoint> sweep;
  {
    ProgressTask task(progress, sec, t.size());
    for (double x : t) {
      sweep.push_back(eval(x));
      task.step();
    }
  }
  Table r = makeTable(specs.orbits, out), f = makeTable(specs.bearing_forces, out), pk = makeTable(specs.peaks, out);
  Table res = makeTable(specs.resonances, out, {{"strategy", ctx.strategyKey()}}), along = makeTable(specs.along, out);
  for (const auto& p : sweep) {
    for (std::size_t i = 0; i < p.orbits.size(); ++i) {
      if (p.dofs[i].slope) continue;
      const Orbit& o = p.orbits[i];
      r.rows.push_back({radPerSecToRpm(p.spin), radPerSecToHz(p.nu), long(p.dofs[i].station + 1),
                        out.fromSI(Quantity::Length, o.major), out.fromSI(Quantity::Length, o.minor), o.inclination * kDeg,
                        o.phase * kDeg, o.ellipticity});
    }
    for (const auto& bf : p.bearing_forces)
      f.rows.push_back({radPerSecToRpm(p.spin), radPerSecToHz(p.nu), bf.name, out.fromSI(Quantity::Force, std::abs(bf.fx)),
                        out.fromSI(Quantity::Force, std::abs(bf.fy)), out.fromSI(Quantity::Force, bf.orbit.major)});
  }
  auto alongRows = [&](const std::string& tag, const ResponsePoint& p) {
    for (const auto& st : responseAlongRotor(l2, p))
      along.rows.push_back({tag, radPerSecToRpm(p.spin), radPerSecToHz(p.nu), long(st.station + 1),
                            out.fromSI(Quantity::Length, st.z), out.fromSI(Quantity::Length, st.deflection.major),
                            out.fromSI(Quantity::Length, st.deflection.minor), st.deflection.phase * kDeg});
  };
  std::vector<std::string> warnings, quiet;
  std::vector<double> done;
  int lonely = 0, peaks = 0;
  for (const auto& p : responsePeaks(t, sweep, eval)) {
    if (p.response.dofs[std::size_t(p.dof)].slope) continue;
    const int stn = p.response.dofs[std::size_t(p.dof)].station + 1;
    ++peaks;
    pk.rows.push_back({long(stn), radPerSecToRpm(p.response.spin), radPerSecToHz(p.response.nu),
                       out.fromSI(Quantity::Length, p.amplitude)});
    alongRows("peak", p.response);
    double lo = 0.0, hi = 0.0;
    const auto run = peakModes(ctx, l2, element, synchronous, t, std::size_t(p.grid_index), sweep.front().spin, lo, hi);
    if (run.modes.empty()) {  // information for the table, not a warning: the messages go to results.json
      const std::string unit = synchronous ? " rpm" : " Hz";
      const double scale = synchronous ? radPerSecToRpm(1.0) : radPerSecToHz(1.0);
      res.rows.push_back({long(stn), radPerSecToRpm(p.response.spin), radPerSecToHz(p.response.nu), std::string("-"),
                          out.fromSI(Quantity::Length, p.amplitude),
                          "no damped mode found in " + significant(lo * scale) + " - " + significant(hi * scale) + unit +
                              " (the peak's 3 grid points either side)"});
      for (const auto& w : run.warnings) quiet.push_back("station " + std::to_string(stn) + " peak: " + w);
      ++lonely;
      continue;
    }
    for (const auto& w : run.warnings) warnings.push_back("station " + std::to_string(stn) + " peak: " + w);
    for (const auto& m : run.modes) {
      const double x = synchronous ? m.mode.spin : m.mode.nu;
      const ResponsePoint at = eval(x);
      res.rows.push_back({long(stn), radPerSecToRpm(at.spin), radPerSecToHz(at.nu), m.mode.zeta,
                          out.fromSI(Quantity::Length, at.orbits[std::size_t(p.dof)].major), std::string()});
      if (std::none_of(done.begin(), done.end(), [&](double d) { return std::fabs(d - x) <= 1e-9 * x; })) {
        alongRows("damped resonance", at);
        done.push_back(x);
      }
    }
  }
  rec.add(std::move(r));
  rec.add(std::move(f));
  rec.add(std::move(pk));
  rec.line("");
  rec.add(std::move(res));
  for (const auto& w : warnings) rec.warn(w);
  for (auto& w : quiet) rec.warnings.push_back(std::move(w));
  if (lonely > 0)
    rec.line("  note: " + std::to_string(lonely) + " of " + std::to_string(peaks) +
             " peaks have no damped mode near them (see 'note'); the damped search's messages are in results.json");
  rec.line("  (" + std::to_string(sweep.size()) + " grid points; the full response, the bearing forces and the response along " +
           "the rotor are in the CSV files)");
  rec.line("");
  rec.add(std::move(along));
}

class UnbalanceResponse final : public Analysis {
 public:
  explicit UnbalanceResponse(const ParamSet& p) : revisions_(revisions(p)) {
    speeds_ = readSweep(p, kSec, SweepAxis::Speed, kSweep).points();
    stations_ = p.reals("stations");
    amounts_ = p.reals("amounts");
    phases_ = p.has("phases_deg") ? p.reals("phases_deg") : std::vector<double>(stations_.size(), 0.0);
    stations_at_ = placeOf(p, kSec, "stations");
    if (stations_.empty()) throw InputError("study: unbalance_response.stations is missing (stations of the unbalances)");
    if (amounts_.size() != stations_.size() || phases_.size() != stations_.size())
      throw InputError(placeOf(p, kSec, amounts_.size() != stations_.size() ? "amounts" : "phases_deg") +
                       ": unbalance_response.amounts and .phases_deg need one value per entry of .stations (" +
                       std::to_string(stations_.size()) + ")");
    unit_ = p.text("unit") == "auto" ? "" : p.text("unit");
    for (double a : amounts_)
      if (!(a >= 0.0)) throw InputError(placeOf(p, kSec, "amounts") + ": unbalance_response.amounts must be >= 0");
  }

  void prepare(AnalysisSystem& system, const std::string& instance) override {
    auto& rotor = system.as<RotorSystem>(kSec);
    const RotorModel& model = rotor.model();
    const std::string unit = unit_.empty() ? (model.units.system() == UnitSystem::US ? "oz*in" : "g*mm") : unit_;
    double factor = 0.0;  // -> kg*m
    if (unit == "oz*in") factor = model.units.toSI(Quantity::Mass, 1.0) / 16.0 * 0.0254;  // ounce weight (model g)
    else if (unit == "g*mm") factor = 1e-6;
    else factor = 1.0;  // kg*m
    ub_.clear();
    for (std::size_t i = 0; i < stations_.size(); ++i)
      ub_.push_back({station(model, stations_[i], stations_at_), factor * amounts_[i], phases_[i] / kDeg});
    ctx_.prepare(rotor, revisions_, instance, kSec, false, speeds_.back());
    checkLoads(model, unbalanceLoads(ub_, 1.0), stations_at_);
  }

  Results run(const AnalysisSystem& system, Progress& progress) const override {
    const auto& rotor = system.as<RotorSystem>(kSec);
    const LevelTwo& l2 = ctx_.levelTwo(rotor);
    Results r;
    r.line("Unbalance response (synchronous, " + std::to_string(speeds_.size()) + " speeds)");
    const auto& ub = ub_;
    reportResponse(kSec, tables::response::unbalance(), ctx_, l2, rotor.element(), true, speeds_,
                   [&l2, &ub](double W) { return forcedResponse(l2, W, W, unbalanceLoads(ub, W)); }, rotor.outputUnits(),
                   progress, r);
    return r;
  }

  static constexpr const char* kSec = "unbalance_response";
  static constexpr SweepDefaults kSweep{200, "linear", -1.0, "points", "spacing"};

 private:
  std::map<std::string, RawParam> revisions_;
  std::vector<double> speeds_, stations_, amounts_, phases_;
  std::string stations_at_;  ///< where stations was given, for messages
  std::string unit_;
  std::vector<Unbalance> ub_;
  DampedContext ctx_;
};

class AsynchronousResponse final : public Analysis {
 public:
  explicit AsynchronousResponse(const ParamSet& p) : revisions_(revisions(p)) {
    if (!p.has("speed_rpm")) throw InputError("study: missing key 'asynchronous_response.speed_rpm'");
    spin_ = rpmToRadPerSec(p.real("speed_rpm"));
    freqs_ = readSweep(p, kSec, SweepAxis::Frequency, kSweep).points();
    kind_ = p.text("excitation");
    for (const bool moment : {false, true}) {
      const std::string what = moment ? "moment" : "force";
      const auto& st = p.reals(what + "_stations");
      const auto& v = p.reals(what + "s");
      if (v.size() != 4 * st.size())
        throw InputError(placeOf(p, kSec, what + "s") + ": asynchronous_response." + what +
                         "s needs 4 values (F1, G1, F2, G2) per entry of ." + what + "_stations (" +
                         std::to_string(st.size()) + "); got " + std::to_string(v.size()));
      (moment ? moment_stations_ : force_stations_) = st;
      stations_at_[moment ? 1 : 0] = placeOf(p, kSec, what + "_stations");
      (moment ? moments_ : forces_) = v;
    }
    if (force_stations_.empty() && moment_stations_.empty())
      throw InputError("study: asynchronous_response has no load (.force_stations / .moment_stations)");
  }

  void prepare(AnalysisSystem& system, const std::string& instance) override {
    auto& rotor = system.as<RotorSystem>(kSec);
    const RotorModel& model = rotor.model();
    loads_.clear();
    for (const bool moment : {false, true}) {
      const std::string what = moment ? "moment" : "force";
      const auto& st = moment ? moment_stations_ : force_stations_;
      const auto& v = moment ? moments_ : forces_;
      const Quantity q = moment ? Quantity::Moment : Quantity::Force;
      for (std::size_t i = 0; i < st.size(); ++i) {
        const Complex a1(model.units.toSI(q, v[4 * i]), model.units.toSI(q, v[4 * i + 1]));
        const Complex a2(model.units.toSI(q, v[4 * i + 2]), model.units.toSI(q, v[4 * i + 3]));
        const int stn = station(model, st[i], stations_at_[moment ? 1 : 0]);
        loads_.push_back(kind_ == "rotating" ? LateralLoad{stn, moment, a1, a2} : spaceFixedLoad(stn, moment, a1, a2));
      }
    }
    ctx_.prepare(rotor, revisions_, instance, kSec, false, freqs_.back());
    checkLoads(model, loads_, "study: asynchronous_response");
  }

  Results run(const AnalysisSystem& system, Progress& progress) const override {
    const auto& rotor = system.as<RotorSystem>(kSec);
    const LevelTwo& l2 = ctx_.levelTwo(rotor);
    Results r;
    r.line("Asynchronous response at " + significant(radPerSecToRpm(spin_)) + " rpm (" + kind_ + " excitation, " +
           std::to_string(freqs_.size()) + " frequencies)");
    const auto& loads = loads_;
    const double spin = spin_;
    reportResponse(kSec, tables::response::asynchronous(), ctx_, l2, rotor.element(), false, freqs_,
                   [&l2, &loads, spin](double nu) { return forcedResponse(l2, spin, nu, loads); }, rotor.outputUnits(),
                   progress, r);
    return r;
  }

  static constexpr const char* kSec = "asynchronous_response";
  static constexpr SweepDefaults kSweep{200, "linear", -1.0, "points", "spacing"};

 private:
  std::map<std::string, RawParam> revisions_;
  double spin_ = 0.0;
  std::vector<double> freqs_, force_stations_, forces_, moment_stations_, moments_;
  std::string stations_at_[2];  ///< where force_stations and moment_stations were given
  std::string kind_;
  std::vector<LateralLoad> loads_;
  DampedContext ctx_;
};

}  // namespace

AnalysisInfo unbalanceResponseInfo() {
  AnalysisInfo a;
  a.key = "unbalance_response";
  a.description = "synchronous unbalance response: orbits, bearing forces, peaks and the damped critical speeds near them";
  a.system = "rotor";
  declareSweep(a.schema, SweepAxis::Speed, UnbalanceResponse::kSweep);
  a.schema.reals("stations", std::vector<double>{}, Quantity::Dimensionless, "stations of the unbalances (required)");
  a.schema.reals("amounts", std::vector<double>{}, Quantity::Dimensionless, "unbalance amounts, one per station, in `unit`", 0.0);
  a.schema.reals("phases_deg", std::nullopt, Quantity::Dimensionless, "unbalance angles [deg] in the spin sense (default 0)");
  a.schema.text("unit", "auto", {"auto", "oz*in", "g*mm", "kg*m"}, "unit of the amounts (auto: oz*in for a us model, g*mm for si)");
  declareRevisions(a.schema);
  const auto& t = tables::response::unbalance();
  a.tables = {t.orbits, t.bearing_forces, t.peaks, t.resonances, t.along};
  a.figures = rotor_figures::unbalanceFigures;
  a.reads = {"damped_search", "level2"};
  return a;
}

AnalysisInfo asynchronousResponseInfo() {
  AnalysisInfo a;
  a.key = "asynchronous_response";
  a.description = "asynchronous forced response at a fixed speed to rotating or space-fixed loads: orbits, peaks, damped modes";
  a.system = "rotor";
  a.schema.real("speed_rpm", std::nullopt, Quantity::Speed, "spin speed (required)", 0.0, kMaxWindowRpm);
  declareSweep(a.schema, SweepAxis::Frequency, AsynchronousResponse::kSweep);
  a.schema.text("excitation", "space_fixed", {"space_fixed", "rotating"}, "load frame");
  a.schema.reals("force_stations", std::vector<double>{}, Quantity::Dimensionless, "stations of the forces");
  a.schema.reals("forces", std::vector<double>{}, Quantity::Dimensionless,
                 "4 values per force station, in the model's force unit: x (real, imaginary), y (real, imaginary) "
                 "for space_fixed; forward, backward whirl components for rotating");
  a.schema.reals("moment_stations", std::vector<double>{}, Quantity::Dimensionless, "stations of the moments");
  a.schema.reals("moments", std::vector<double>{}, Quantity::Dimensionless, "4 values per moment station, in the model's moment unit");
  declareRevisions(a.schema);
  const auto& t = tables::response::asynchronous();
  a.tables = {t.orbits, t.bearing_forces, t.peaks, t.resonances, t.along};
  a.figures = rotor_figures::asynchronousResponseFigures;
  a.reads = {"damped_search", "level2"};
  return a;
}

std::unique_ptr<Analysis> makeUnbalanceResponse(const ParamSet& p) { return std::make_unique<UnbalanceResponse>(p); }
std::unique_ptr<Analysis> makeAsynchronousResponse(const ParamSet& p) { return std::make_unique<AsynchronousResponse>(p); }

}  // namespace rotor_analyses

}  // namespace whirl
