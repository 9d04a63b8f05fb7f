#include "ImpedanceStudy.hpp"

#include <cmath>
#include <iomanip>
#include <memory>
#include <sstream>

#include <Eigen/LU>

#include "Sweep.hpp"
#include "whirl/rotor/LevelTwo.hpp"
#include "whirl/core/Error.hpp"

namespace whirl::app {

namespace {

constexpr double kDeg = 57.295779513082320876798;

}  // namespace

std::vector<BearingPlacement> levelTwoPlacements(const RotorModel& model,
                                                 const std::vector<const BearingImpedance*>& bearings, Settings& s) {
  std::vector<BearingPlacement> out;
  for (std::size_t b = 0; b < bearings.size(); ++b)
    out.push_back(BearingPlacement{model.bearings[b].name, model.bearings[b].station, bearings[b]});
  auto find = [&](const std::string& name, const std::string& key) -> std::size_t {
    for (std::size_t i = 0; i < out.size(); ++i)
      if (out[i].name == name) return i;
    std::string valid;
    for (const auto& p : out) valid += (valid.empty() ? "" : ", ") + p.name;
    throw InputError("study: " + key + " names bearing '" + name + "'; valid: " + (valid.empty() ? "(none)" : valid));
  };
  for (const auto& m : s.words("level2.move", {})) {
    const auto at = m.find('@');
    if (at == std::string::npos) throw InputError("study: level2.move entry '" + m + "': expected NAME@STATION");
    const std::size_t i = find(m.substr(0, at), "level2.move");
    int station = 0;
    try {
      station = std::stoi(m.substr(at + 1));
    } catch (const std::exception&) {
      throw InputError("study: level2.move entry '" + m + "': the station is not a number");
    }
    if (station < 1 || station > model.stationCount())
      throw InputError("study: level2.move entry '" + m + "': station out of range; valid: 1.." +
                       std::to_string(model.stationCount()));
    out[i].station = station - 1;
  }
  for (const auto& r : s.words("level2.remove", {})) out.erase(out.begin() + long(find(r, "level2.remove")));
  return out;
}

struct ImpedanceContext {
  const RotorModel* model = nullptr;
  const ElementTransfer* element = nullptr;
  std::string element_id;
  std::vector<BearingPlacement> bearings;
  std::unique_ptr<LevelOne> level1;
  std::unique_ptr<LevelTwo> level2;
  std::string cache;
  bool loaded = false;
  double nu_max = 0.0;

  /// Level I/II for the highest frequency planned; loads the cache file once.
  void ready() {
    if (level1) return;
    level1 = std::make_unique<LevelOne>(*model, *element, nu_max, element_id);
    level2 = std::make_unique<LevelTwo>(*level1, bearings);
    if (!cache.empty()) loaded = level1->loadCache(cache);
  }
};

namespace {

using Impedance = ImpedanceContext;

Impedance& prepare(std::shared_ptr<Impedance>& sh, const RotorModel& model, const ElementTransfer& element,
                   const std::string& element_id, const std::vector<const BearingImpedance*>& bearings, Settings& s,
                   double nu_max) {
  if (!sh) {
    sh = std::make_shared<Impedance>();
    sh->model = &model;
    sh->element = &element;
    sh->element_id = element_id;
    sh->cache = s.text("level1.cache", "");
    sh->bearings = levelTwoPlacements(model, bearings, s);
  }
  sh->nu_max = std::max(sh->nu_max, nu_max);
  return *sh;
}

std::string problemName(WhirlProblem p) {
  switch (p) {
    case WhirlProblem::Forward: return "forward";
    case WhirlProblem::Backward: return "backward";
    case WhirlProblem::Coupled: return "coupled";
  }
  return "?";
}

void reportLevelOne(Impedance& imp, RunRecord& rec, std::ostream& os) {
  const auto st = imp.level1->cacheStats();
  os << std::fixed << std::setprecision(2) << "  Level I: " << st.computed << " points computed ("
     << st.seconds_computing * 1e3 << " ms), " << st.reused << " reused";
  if (imp.loaded) os << " (cache file " << imp.cache << ": saved " << st.seconds_saved * 1e3 << " ms)";
  os << "\n" << std::defaultfloat;
  rec.info["level1_points_computed"] = std::to_string(st.computed);
  rec.info["level1_points_reused"] = std::to_string(st.reused);
  rec.info["level1_seconds_saved"] = std::to_string(st.seconds_saved);
  if (!imp.cache.empty()) imp.level1->saveCache(imp.cache);
}

void planResonances(std::shared_ptr<Impedance>& ctx, const RotorModel& model, const ElementTransfer& element, const std::string& element_id,
                    const EigenStrategy& search, const std::vector<const BearingImpedance*>& bearings,
                    const Units& out, Settings& s, std::vector<std::function<void(RunRecord&, std::ostream&)>>& analyses) {
  ResonanceRequest rq;
  for (double rpm : s.reals("resonances.speeds_rpm", {0.0})) rq.speeds.push_back(rpmToRadPerSec(rpm));
  const Sweep sweep = readSweep(s, "resonances", SweepAxis::Frequency, {40, "geometric", 1.0, "points", "spacing"});
  rq.spacing = sweep.spacing;
  const std::string whirl = s.text("resonances.whirl", "both");
  rq.forward = whirl == "both" || whirl == "forward";
  rq.backward = whirl == "both" || whirl == "backward";
  if (!rq.forward && !rq.backward)
    throw InputError("study: resonances.whirl = '" + whirl + "'; valid: both, forward, backward");
  Impedance& imp = prepare(ctx, model, element, element_id, bearings, s, sweep.upper());
  const std::vector<BearingPlacement> own = levelTwoPlacements(model, bearings, s);  // this analysis' bearings
  analyses.push_back([&imp, &search, rq, sweep, out, own](RunRecord& rec, std::ostream& os) {
    imp.ready();
    const LevelTwo level2(*imp.level1, own);
    std::vector<std::string> warnings;
    long evaluations = 0;
    auto modes = searchEachGroup(sweep, [&](const SweepGroup& g) {
      const auto one = forGroup(rq, &ResonanceRequest::nu_min, &ResonanceRequest::nu_max, g);
      return asynchronousResonances(level2, search, one, &warnings, &evaluations);
    });
    if (sweep.groups.size() > 1)
      mergeGroupRoots(modes, [](const LevelTwoMode& m) { return std::make_tuple(m.spin, int(m.problem)); },
                      [](const LevelTwoMode& m) { return m.frequency; });
    ResultTable t{"resonances", "Asynchronous resonances (Level II, undamped; coupled when a bearing is anisotropic)",
                  {{"speed", "rpm", 8}, {"whirl", ""}, {"mode", ""}, {"frequency", "Hz", 10}, {"error estimate", "Hz", 2}},
                  {}};
    ResultTable orbits{"resonance_orbits", "Resonance mode shapes at the action stations (orbits, largest deflection major radius = 1)",
                       {{"speed", "rpm", 8}, {"mode", ""}, {"frequency", "Hz", 8}, {"station", ""}, {"dof", ""},
                        {"major", "-"}, {"minor", "-"}, {"inclination", "deg", 5}, {"phase", "deg", 5}, {"ellipticity", "-", 4}},
                       {}};
    const auto& dofs = imp.level1->dofs();
    long number = 0;
    double last_spin = -1.0;
    WhirlProblem last_problem = WhirlProblem::Forward;
    for (const auto& m : modes) {
      if (m.spin != last_spin || m.problem != last_problem) number = 0;
      last_spin = m.spin;
      last_problem = m.problem;
      ++number;
      t.rows.push_back({radPerSecToRpm(m.spin), problemName(m.problem), number, radPerSecToHz(m.frequency),
                        radPerSecToHz(m.error_estimate)});
      for (std::size_t i = 0; i < dofs.size(); ++i) {
        const Orbit& o = m.orbits[i];
        const double scale = dofs[i].slope ? out.fromSI(Quantity::Slope, 1.0) : 1.0;
        orbits.rows.push_back({radPerSecToRpm(m.spin), number, radPerSecToHz(m.frequency), long(dofs[i].station + 1),
                               std::string(dofs[i].slope ? "slope [" + out.label(Quantity::Slope) + "]" : "deflection"),
                               o.major * scale, o.minor * scale, o.inclination * kDeg, o.phase * kDeg, o.ellipticity});
      }
    }
    printTable(t, os);
    os << "  (" << evaluations << " characteristic-function evaluations)\n";
    for (const auto& w : warnings) {
      os << "  warning: " << w << "\n";
      rec.warnings.push_back(w);
    }
    reportLevelOne(imp, rec, os);
    os << "\n";
    printTable(orbits, os);
    os << "\n";
    rec.tables.push_back(std::move(t));
    rec.tables.push_back(std::move(orbits));
  });
}

void planListing(std::shared_ptr<Impedance>& ctx, const RotorModel& model, const ElementTransfer& element, const std::string& element_id,
                 const std::vector<const BearingImpedance*>& bearings, Settings& s,
                 std::vector<std::function<void(RunRecord&, std::ostream&)>>& analyses) {
  // synchronous (nu = Omega over a speed group) or asynchronous (fixed speeds, frequency group)
  const bool sync = s.boolean("level1_listing.synchronous", false);
  std::vector<double> speeds;
  const Sweep sweep = sync ? readSweep(s, "level1_listing", SweepAxis::Speed, {11, "geometric", -1.0, "points", "spacing"})
                           : readSweep(s, "level1_listing", SweepAxis::Frequency, {11, "geometric", 1.0, "points", "spacing"});
  if (!sync)
    for (double rpm : s.reals("level1_listing.speeds_rpm", {0.0})) speeds.push_back(rpmToRadPerSec(rpm));
  Impedance& imp = prepare(ctx, model, element, element_id, bearings, s, sweep.upper());
  analyses.push_back([&imp, sync, sweep, speeds](RunRecord& rec, std::ostream& os) {
    imp.ready();
    ResultTable t{"level1_listing",
                  std::string("Level I end determinants (rotor on its nominal springs): sign and log10 |D|") +
                      (sync ? ", synchronous" : ", asynchronous"),
                  {{"speed", "rpm", 8}, {"frequency", "Hz", 8}, {"D+ sign", ""}, {"log10|D+|", "-", 6},
                   {"D- sign", ""}, {"log10|D-|", "-", 6}, {"note", ""}},
                  {}};
    auto one = [&](double spin, double nu, int prev[2]) {
      const LevelOnePoint p = imp.level1->evaluate(spin, nu);
      int sg[2];
      double lg[2];
      for (int k = 0; k < 2; ++k) {
        WideReal d(p.Z[k].determinant());
        d *= p.det_clamped[k].mantissa;
        d.exponent += p.det_clamped[k].exponent;
        sg[k] = d.sign();
        lg[k] = d.log2Abs() * 0.30102999566398119521;
      }
      std::string note;
      if (prev[0] != 0 && sg[0] != prev[0]) note += "D+ sign change (forward root below) ";
      if (prev[1] != 0 && sg[1] != prev[1]) note += "D- sign change (backward root below)";
      prev[0] = sg[0];
      prev[1] = sg[1];
      t.rows.push_back({radPerSecToRpm(spin), radPerSecToHz(nu), long(sg[0]), lg[0], long(sg[1]), lg[1], note});
    };
    // sign changes are reported within a group: between groups the listing has a gap
    for (std::size_t g = 0; g < sweep.groups.size(); ++g) {
      const std::vector<double> grid = sweep.grid(g);
      if (sync) {
        int prev[2] = {0, 0};
        for (double w : grid) one(w, w, prev);
      } else {
        for (double spin : speeds) {
          int prev[2] = {0, 0};
          for (double nu : grid) one(spin, nu, prev);
        }
      }
    }
    printTable(t, os);
    reportLevelOne(imp, rec, os);
    os << "\n";
    rec.tables.push_back(std::move(t));
  });
}

}  // namespace

bool isImpedanceAnalysis(const std::string& name) { return name == "resonances" || name == "level1_listing"; }

void planImpedanceAnalysis(const std::string& name, std::shared_ptr<ImpedanceContext>& context,
                           const RotorModel& model, const ElementTransfer& element,
                           const std::string& element_id, const EigenStrategy& search,
                           const std::vector<const BearingImpedance*>& bearings, const Units& out, Settings& s,
                           std::vector<std::function<void(RunRecord&, std::ostream&)>>& analyses) {
  if (name == "resonances") planResonances(context, model, element, element_id, search, bearings, out, s, analyses);
  else planListing(context, model, element, element_id, bearings, s, analyses);
}

}  // namespace whirl::app
