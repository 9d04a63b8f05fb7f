// The analyses of the seed's impedance method: `resonances` (asynchronous undamped resonances
// of the rotor on its actual bearings, Level II, decoupled or coupled, IRUN 3) and
// `level1_listing` (the Level-I end-determinant listing with its sign changes). Both share the
// run's Level I (RotorSystem::levelOne).
#include <Eigen/LU>

#include "../figures/Figures.hpp"
#include "Analyses.hpp"
#include "Support.hpp"
#include "whirl/core/WideReal.hpp"
#include "whirl/rotor/Sweep.hpp"
#include "whirl/rotor/analyses/ImpedanceTables.hpp"

namespace whirl {

namespace tables {

const TableSpecPtr& resonances::spec() {
  static const TableSpecPtr t = declareTable(
      "resonances", "Asynchronous resonances (Level II, undamped; coupled when a bearing is anisotropic)",
      {keyColumn("speed", ColumnUnit::fixed("rpm"), 8), keyColumn("whirl"), modeColumn(),
       valueColumn("frequency", ColumnUnit::fixed("Hz"), 10, true), infoColumn("error estimate", ColumnUnit::fixed("Hz"), 2)},
      TableOutput::Report, CompareRows::Roots);
  return t;
}

const TableSpecPtr& resonance_orbits::spec() {
  static const TableSpecPtr t = declareTable(
      "resonance_orbits", "Resonance mode shapes at the action stations (orbits, largest deflection major radius = 1)",
      {keyColumn("speed", ColumnUnit::fixed("rpm"), 8), modeColumn(), valueColumn("frequency", ColumnUnit::fixed("Hz"), 8),
       keyColumn("station"), keyColumn("dof"), valueColumn("major", ColumnUnit::fixed("-")),
       valueColumn("minor", ColumnUnit::fixed("-")), valueColumn("inclination", ColumnUnit::fixed("deg"), 5),
       valueColumn("phase", ColumnUnit::fixed("deg"), 5), valueColumn("ellipticity", ColumnUnit::fixed("-"), 4)});
  return t;
}

const TableSpecPtr& level1_listing::spec() {
  static const TableSpecPtr t = declareTable(
      "level1_listing", "Level I end determinants (rotor on its nominal springs): sign and log10 |D|, {kind}",
      {keyColumn("speed", ColumnUnit::fixed("rpm"), 8), keyColumn("frequency", ColumnUnit::fixed("Hz"), 8),
       valueColumn("D+ sign", ColumnUnit::fixed("")), valueColumn("log10|D+|", ColumnUnit::fixed("-"), 6),
       valueColumn("D- sign", ColumnUnit::fixed("")), valueColumn("log10|D-|", ColumnUnit::fixed("-"), 6), infoColumn("note")});
  return t;
}

}  // namespace tables

namespace rotor_analyses {

namespace {

const SweepDefaults kResonanceWindow{40, "geometric", 1.0, "points", "spacing"};
const SweepDefaults kListingSpeeds{11, "geometric", -1.0, "points", "spacing"};
const SweepDefaults kListingFrequencies{11, "geometric", 1.0, "points", "spacing"};

std::string problemText(WhirlProblem p) {
  switch (p) {
    case WhirlProblem::Forward: return "forward";
    case WhirlProblem::Backward: return "backward";
    case WhirlProblem::Coupled: return "coupled";
  }
  return "?";
}

class Resonances final : public Analysis {
 public:
  explicit Resonances(const ParamSet& p) : revisions_(revisions(p)) {
    for (double rpm : p.reals("speeds_rpm")) rq_.speeds.push_back(rpmToRadPerSec(rpm));
    sweep_ = readSweep(p, "resonances", SweepAxis::Frequency, kResonanceWindow);
    rq_.spacing = sweep_.spacing;
    senses(p, rq_.forward, rq_.backward);
  }

  void prepare(AnalysisSystem& system, const std::string& instance) override {
    auto& rotor = system.as<RotorSystem>("resonances");
    rotor.requestLevelOne(sweep_.upper());
    bearings_ = rotor.bearingSet(revisions_, instance);
    placements_ = rotor.placements(bearings_->view);
    checkLevelTwoInputs(rotor.model(), placements_);
  }

  Results run(const AnalysisSystem& system, Progress&) const override {
    const auto& rotor = system.as<RotorSystem>("resonances");
    const LevelOne& level1 = rotor.levelOne();
    const LevelTwo level2(level1, placements_);
    Results r;
    std::vector<std::string> warnings;
    long evaluations = 0;
    auto modes = searchEachGroup(sweep_, [&](const SweepGroup& g) {
      const auto one = forGroup(rq_, &ResonanceRequest::nu_min, &ResonanceRequest::nu_max, g);
      return asynchronousResonances(level2, rotor.search(), one, &warnings, &evaluations);
    });
    if (sweep_.groups.size() > 1)
      mergeGroupRoots(modes, [](const LevelTwoMode& m) { return std::make_tuple(m.spin, int(m.problem)); },
                      [](const LevelTwoMode& m) { return m.frequency; });
    const Units& out = rotor.outputUnits();
    Table t = makeTable(tables::resonances::spec(), out);
    Table orbits = makeTable(tables::resonance_orbits::spec(), out);
    const auto& dofs = level1.dofs();
    long number = 0;
    double last_spin = -1.0;
    WhirlProblem last_problem = WhirlProblem::Forward;
    for (const auto& m : modes) {
      if (m.spin != last_spin || m.problem != last_problem) number = 0;
      last_spin = m.spin;
      last_problem = m.problem;
      ++number;
      t.rows.push_back({radPerSecToRpm(m.spin), problemText(m.problem), number, radPerSecToHz(m.frequency),
                        radPerSecToHz(m.error_estimate)});
      for (std::size_t i = 0; i < dofs.size(); ++i) {
        const Orbit& o = m.orbits[i];
        const double scale = dofs[i].slope ? out.fromSI(Quantity::Slope, 1.0) : 1.0;
        orbits.rows.push_back({radPerSecToRpm(m.spin), number, radPerSecToHz(m.frequency), long(dofs[i].station + 1),
                               std::string(dofs[i].slope ? "slope [" + out.label(Quantity::Slope) + "]" : "deflection"),
                               o.major * scale, o.minor * scale, o.inclination * kDeg, o.phase * kDeg, o.ellipticity});
      }
    }
    r.add(std::move(t));
    r.line("  (" + std::to_string(evaluations) + " characteristic-function evaluations)");
    for (const auto& w : warnings) r.warn(w);
    r.line(rotor.levelOneReport(r.info));
    r.line("");
    r.add(std::move(orbits));
    r.line("");
    return r;
  }

 private:
  std::map<std::string, RawParam> revisions_;
  ResonanceRequest rq_;
  Sweep sweep_;
  std::shared_ptr<const BearingSet> bearings_;
  std::vector<BearingPlacement> placements_;
};

class LevelOneListing final : public Analysis {
 public:
  explicit LevelOneListing(const ParamSet& p) : sync_(p.boolean("synchronous")) {
    const char* speed_keys[] = {"speed_groups_rpm", "rpm_min", "rpm_max"};
    const char* frequency_keys[] = {"frequency_groups_hz", "f_min_hz", "f_max_hz", "speeds_rpm"};
    for (const char* k : sync_ ? std::vector<const char*>(std::begin(frequency_keys), std::end(frequency_keys))
                               : std::vector<const char*>(std::begin(speed_keys), std::end(speed_keys)))
      if (p.given(k))
        throw InputError(p.origin(k) + ": level1_listing." + k + " applies only to the " +
                         (sync_ ? "asynchronous listing (synchronous = false)" : "synchronous listing (synchronous = true)"));
    sweep_ = sync_ ? readSweep(p, "level1_listing", SweepAxis::Speed, kListingSpeeds)
                   : readSweep(p, "level1_listing", SweepAxis::Frequency, kListingFrequencies);
    if (!sync_)
      for (double rpm : p.reals("speeds_rpm")) speeds_.push_back(rpmToRadPerSec(rpm));
  }

  void prepare(AnalysisSystem& system, const std::string&) override {
    auto& rotor = system.as<RotorSystem>("level1_listing");
    rotor.requestLevelOne(sweep_.upper());
    checkLevelTwoInputs(rotor.model(), {});
  }

  Results run(const AnalysisSystem& system, Progress&) const override {
    const auto& rotor = system.as<RotorSystem>("level1_listing");
    const LevelOne& level1 = rotor.levelOne();
    Table t = makeTable(tables::level1_listing::spec(), rotor.outputUnits(), {{"kind", sync_ ? "synchronous" : "asynchronous"}});
    auto one = [&](double spin, double nu, int prev[2]) {
      const LevelOnePoint p = level1.evaluate(spin, nu);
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
    for (std::size_t g = 0; g < sweep_.groups.size(); ++g) {
      const std::vector<double> grid = sweep_.grid(g);
      if (sync_) {
        int prev[2] = {0, 0};
        for (double w : grid) one(w, w, prev);
      } else {
        for (double spin : speeds_) {
          int prev[2] = {0, 0};
          for (double nu : grid) one(spin, nu, prev);
        }
      }
    }
    Results r;
    r.add(std::move(t));
    r.line(rotor.levelOneReport(r.info));
    r.line("");
    return r;
  }

 private:
  bool sync_;
  Sweep sweep_;
  std::vector<double> speeds_;
};

}  // namespace

AnalysisInfo resonancesInfo() {
  AnalysisInfo a;
  a.key = "resonances";
  a.description = "asynchronous undamped resonances of the Level-II rotor on its actual bearings (IRUN 3), with orbits";
  a.system = "rotor";
  a.schema.reals("speeds_rpm", std::vector<double>{0.0}, Quantity::Speed, "spin speeds", 0.0, kMaxWindowRpm);
  declareSweep(a.schema, SweepAxis::Frequency, kResonanceWindow);
  declareWhirl(a.schema, "both", "whirl senses searched when the bearings are isotropic");
  declareRevisions(a.schema);
  a.tables = {tables::resonances::spec(), tables::resonance_orbits::spec()};
  a.reads = {"level1", "level2"};
  return a;
}

AnalysisInfo levelOneListingInfo() {
  AnalysisInfo a;
  a.key = "level1_listing";
  a.description = "the Level-I end determinants of the rotor on its nominal springs, with their sign changes";
  a.system = "rotor";
  a.schema.boolean("synchronous", false, "on the synchronous line (speed groups) instead of at fixed speeds");
  a.schema.reals("speeds_rpm", std::vector<double>{0.0}, Quantity::Speed, "spin speeds of the asynchronous listing", 0.0,
                 kMaxWindowRpm);
  declareSweep(a.schema, SweepAxis::Speed, kListingSpeeds);
  declareSweep(a.schema, SweepAxis::Frequency, kListingFrequencies);
  a.tables = {tables::level1_listing::spec()};
  a.figures = rotor_figures::levelOneFigures;
  a.reads = {"level1"};
  return a;
}

std::unique_ptr<Analysis> makeResonances(const ParamSet& p) { return std::make_unique<Resonances>(p); }
std::unique_ptr<Analysis> makeLevelOneListing(const ParamSet& p) { return std::make_unique<LevelOneListing>(p); }

}  // namespace rotor_analyses

}  // namespace whirl
