// The torsional analyses (spec Sec. 4): `torsional_frequencies` (natural frequencies and mode
// shapes), `holzer_listing` (the seed's Holzer end torque on a frequency grid, with its sign
// changes) and `torsional_response` (twist per unit torque at the torsional action stations
// and at every station).
#include <algorithm>

#include "../figures/Figures.hpp"
#include "Analyses.hpp"
#include "Support.hpp"
#include "whirl/rotor/Sweep.hpp"
#include "whirl/rotor/TorsionalModes.hpp"
#include "whirl/rotor/analyses/TorsionTables.hpp"

namespace whirl {

namespace tables {

namespace {
/// Twist per unit torque: rad/(lbf*in) | rad/(N*m), the inverse of a torque.
ColumnUnit mobilityUnit() { return ColumnUnit::of(Quantity::Moment, ")", "rad/("); }
}  // namespace

const TableSpecPtr& torsional_frequencies::spec() {
  static const TableSpecPtr t = declareTable(
      "torsional_frequencies", "Torsional natural frequencies",
      {modeColumn(), valueColumn("frequency", ColumnUnit::fixed("Hz"), 10, true),
       valueColumn("frequency", ColumnUnit::fixed("rpm"), 10), infoColumn("error estimate", ColumnUnit::fixed("Hz"), 2)},
      TableOutput::Report, CompareRows::Roots);
  return t;
}

const TableSpecPtr& torsional_mode_shapes::spec() {
  static const TableSpecPtr t = declareTable(
      "torsional_mode_shapes", "Torsional mode shapes at the stations (normalised: largest station twist = 1)",
      {modeColumn(), valueColumn("frequency", ColumnUnit::fixed("Hz"), 8), keyColumn("station"),
       valueColumn("z", ColumnUnit::of(Quantity::Length)), valueColumn("twist", ColumnUnit::fixed("-"))},
      TableOutput::Files);
  return t;
}

const TableSpecPtr& holzer_listing::spec() {
  static const TableSpecPtr t = declareTable(
      "holzer_listing",
      "Holzer end torque H_t per unit left-end twist (free left end; zeros = torsional natural frequencies)",
      {keyColumn("frequency", ColumnUnit::fixed("Hz"), 10), valueColumn("end torque", ColumnUnit::of(Quantity::AngularStiffness), 8),
       infoColumn("sign change")});
  return t;
}

const TableSpecPtr& torsional_mobility::spec() {
  static const TableSpecPtr t = declareTable(
      "torsional_mobility", "Torsional mobility A_t: twist at each torsional action station per unit torque",
      {keyColumn("frequency", ColumnUnit::fixed("Hz"), 10), keyColumn("load station"), keyColumn("station"),
       valueColumn("twist / torque", mobilityUnit(), 8)});
  return t;
}

const TableSpecPtr& torsional_response::spec() {
  static const TableSpecPtr t = declareTable(
      "torsional_response", "Torsional response along the rotor: twist at every station per unit torque",
      {keyColumn("frequency", ColumnUnit::fixed("Hz"), 10), keyColumn("load station"), keyColumn("station"),
       valueColumn("z", ColumnUnit::of(Quantity::Length)), valueColumn("twist / torque", mobilityUnit(), 8)},
      TableOutput::Files);
  return t;
}

}  // namespace tables

namespace rotor_analyses {

namespace {

/// The frequency grid keys of a torsional section: f_min_hz, f_max_hz, points, spacing.
void declareGrid(ParamSchema& s) {
  s.real("f_min_hz", 1.0, Quantity::Frequency, "lower bound of the frequency grid", 0.0, kMaxWindowHz);
  s.real("f_max_hz", std::nullopt, Quantity::Frequency, "upper bound of the frequency grid (required)", 0.0, kMaxWindowHz);
  s.integer("points", 40, "grid points", 2, 1000000);
  s.text("spacing", "geometric", {"geometric", "linear"}, "grid spacing");
}

struct Grid {
  double nu_min = 0.0, nu_max = 0.0;
  int points = 0;
  GridSpacing spacing = GridSpacing::Geometric;
  std::vector<double> values;
};

Grid readGrid(const ParamSet& p, const std::string& sec) {
  Grid g;
  if (!p.has("f_max_hz")) throw InputError("study: missing key '" + sec + ".f_max_hz'");
  g.nu_min = hzToRadPerSec(p.real("f_min_hz"));
  g.nu_max = hzToRadPerSec(p.real("f_max_hz"));
  g.points = int(p.integer("points"));
  try {
    g.spacing = parseGridSpacing(p.text("spacing"));
    g.values = makeGrid(g.nu_min, g.nu_max, g.points, g.spacing);
  } catch (const InputError& e) {
    throw InputError("study: [" + sec + "]: " + e.what());
  }
  return g;
}

/// Twist per unit torque: SI rad/(N*m) -> output units.
double mobility(const Units& u, double si) { return si * u.factor(Quantity::Moment); }

class TorsionalFrequencies final : public Analysis {
 public:
  explicit TorsionalFrequencies(const ParamSet& p) {
    const Grid g = readGrid(p, "torsional_frequencies");
    rq_.nu_min = g.nu_min;
    rq_.nu_max = g.nu_max;
    rq_.points = g.points;
    rq_.spacing = g.spacing;
    rq_.shapes = p.boolean("mode_shapes");
  }
  void prepare(AnalysisSystem& system, const std::string&) override { system.as<RotorSystem>("torsional_frequencies"); }

  Results run(const AnalysisSystem& system, Progress&) const override {
    const auto& rotor = system.as<RotorSystem>("torsional_frequencies");
    const Units& out = rotor.outputUnits();
    ModalSearchStats stats;
    const auto modes = torsionalFrequencies(rotor.model(), rotor.element(), rotor.search(), rq_, &stats);
    Table t = makeTable(tables::torsional_frequencies::spec(), out);
    Table shapes = makeTable(tables::torsional_mode_shapes::spec(), out);
    for (const auto& m : modes) {
      t.rows.push_back({long(m.number), radPerSecToHz(m.frequency), radPerSecToRpm(m.frequency),
                        radPerSecToHz(m.error_estimate)});
      if (!rq_.shapes) continue;
      for (std::size_t st = 0; st < m.shape.station_point.size(); ++st) {
        const std::size_t pt = std::size_t(m.shape.station_point[st]);
        shapes.rows.push_back({long(m.number), radPerSecToHz(m.frequency), long(st + 1),
                               out.fromSI(Quantity::Length, m.shape.z[pt]), m.shape.twist[pt]});
      }
    }
    Results r;
    const std::string name = t.name;
    r.add(std::move(t));
    reportSearch(r, stats, name);
    if (rq_.shapes) r.add(std::move(shapes));
    return r;
  }

 private:
  TorsionalFrequencyRequest rq_;
};

class HolzerListing final : public Analysis {
 public:
  explicit HolzerListing(const ParamSet& p) : grid_(readGrid(p, "holzer_listing").values) {}
  void prepare(AnalysisSystem& system, const std::string&) override { system.as<RotorSystem>("holzer_listing"); }

  Results run(const AnalysisSystem& system, Progress&) const override {
    const auto& rotor = system.as<RotorSystem>("holzer_listing");
    const Units& out = rotor.outputUnits();
    const auto listing = holzerListing(rotor.model(), rotor.element(), grid_);
    Table t = makeTable(tables::holzer_listing::spec(), out);
    std::vector<std::pair<double, double>> brackets;
    for (std::size_t i = 0; i < listing.size(); ++i) {
      const auto& h = listing[i];
      t.rows.push_back({radPerSecToHz(h.nu), out.fromSI(Quantity::AngularStiffness, h.end_torque),
                        std::string(h.sign_change ? "*" : "")});
      if (h.sign_change) brackets.emplace_back(radPerSecToHz(listing[i - 1].nu), radPerSecToHz(h.nu));
    }
    Results r;
    r.add(std::move(t));
    std::string line = "  " + std::to_string(brackets.size()) + " sign change(s)";
    for (std::size_t i = 0; i < brackets.size(); ++i)
      line += (i ? ", " : ": between ") + significant(brackets[i].first, 8) + " and " + significant(brackets[i].second, 8) + " Hz";
    r.line(line);
    r.line("");
    return r;
  }

 private:
  std::vector<double> grid_;
};

class TorsionalResponse final : public Analysis {
 public:
  explicit TorsionalResponse(const ParamSet& p)
      : grid_(readGrid(p, "torsional_response").values),
        given_(p.reals("load_stations")),
        given_at_(placeOf(p, "torsional_response", "load_stations")) {}

  void prepare(AnalysisSystem& system, const std::string&) override {
    const RotorModel& model = system.as<RotorSystem>("torsional_response").model();
    std::vector<int> torque_stations;
    for (const auto& a : model.actions)
      if (a.torque) torque_stations.push_back(a.station);
    std::string valid;
    for (int st : torque_stations) valid += (valid.empty() ? "" : ", ") + std::to_string(st + 1);
    if (torque_stations.empty())
      throw InputError("study: torsional_response needs a torsional action station, but model '" + model.name +
                       "' has no [[action]] with capability 'torque' (or code 2, 5, 6, 8)");
    loads_.clear();
    for (double v : given_) {
      const int st = station(model, v, given_at_);
      if (std::find(torque_stations.begin(), torque_stations.end(), st) == torque_stations.end())
        throw InputError(given_at_ + ": a unit torque at station " + std::to_string(st + 1) +
                         ", which has no torsional capability (no [[action]] with 'torque' there); valid: " + valid);
      loads_.push_back(st);
    }
  }

  Results run(const AnalysisSystem& system, Progress&) const override {
    const auto& rotor = system.as<RotorSystem>("torsional_response");
    const RotorModel& model = rotor.model();
    const Units& out = rotor.outputUnits();
    const auto response = torsionalResponse(model, rotor.element(), grid_, loads_);
    Table mob = makeTable(tables::torsional_mobility::spec(), out);
    Table along = makeTable(tables::torsional_response::spec(), out);
    const auto z = model.stationPositions();
    double asymmetry = 0.0;
    for (const auto& r : response) {
      const double f = radPerSecToHz(r.nu);
      for (std::size_t j = 0; j < r.load_stations.size(); ++j) {
        const Eigen::Index jj = Eigen::Index(j);
        for (std::size_t i = 0; i < r.action_stations.size(); ++i)
          mob.rows.push_back({f, long(r.load_stations[j] + 1), long(r.action_stations[i] + 1),
                              mobility(out, r.mobility(Eigen::Index(i), jj))});
        for (int st = 0; st < model.stationCount(); ++st)
          along.rows.push_back({f, long(r.load_stations[j] + 1), long(st + 1), out.fromSI(Quantity::Length, z[std::size_t(st)]),
                                mobility(out, r.station_twist(st, jj))});
      }
      if (r.mobility.rows() == r.mobility.cols()) {
        const double scale = r.mobility.cwiseAbs().maxCoeff();
        if (scale > 0.0) asymmetry = std::max(asymmetry, (r.mobility - r.mobility.transpose()).cwiseAbs().maxCoeff() / scale);
      }
    }
    Results res;
    res.add(std::move(mob));
    res.line("  largest relative asymmetry of A_t (reciprocity check): " + significant(asymmetry, 3));
    res.line("");
    res.add(std::move(along));
    return res;
  }

 private:
  std::vector<double> grid_;
  std::vector<double> given_;
  std::string given_at_;  ///< where load_stations was given
  std::vector<int> loads_;
};

}  // namespace

AnalysisInfo torsionalFrequenciesInfo() {
  AnalysisInfo a;
  a.key = "torsional_frequencies";
  a.description = "torsional natural frequencies and mode shapes";
  a.system = "rotor";
  declareGrid(a.schema);
  a.schema.boolean("mode_shapes", true, "write the torsional mode shapes (torsional_mode_shapes.csv)");
  a.tables = {tables::torsional_frequencies::spec(), tables::torsional_mode_shapes::spec()};
  a.figures = rotor_figures::torsionalFrequencyFigures;
  return a;
}

AnalysisInfo holzerListingInfo() {
  AnalysisInfo a;
  a.key = "holzer_listing";
  a.description = "the seed's Holzer listing: end torque per unit twist on a frequency grid, with its sign changes";
  a.system = "rotor";
  declareGrid(a.schema);
  a.tables = {tables::holzer_listing::spec()};
  a.figures = rotor_figures::holzerFigures;
  return a;
}

AnalysisInfo torsionalResponseInfo() {
  AnalysisInfo a;
  a.key = "torsional_response";
  a.description = "torsional response: twist per unit torque at the torsional action stations and along the rotor";
  a.system = "rotor";
  declareGrid(a.schema);
  a.schema.reals("load_stations", std::vector<double>{}, Quantity::Dimensionless,
                 "stations of the unit torques (torsional action stations; empty: every one)");
  a.tables = {tables::torsional_mobility::spec(), tables::torsional_response::spec()};
  a.figures = rotor_figures::torsionalResponseFigures;
  return a;
}

std::unique_ptr<Analysis> makeTorsionalFrequencies(const ParamSet& p) { return std::make_unique<TorsionalFrequencies>(p); }
std::unique_ptr<Analysis> makeHolzerListing(const ParamSet& p) { return std::make_unique<HolzerListing>(p); }
std::unique_ptr<Analysis> makeTorsionalResponse(const ParamSet& p) { return std::make_unique<TorsionalResponse>(p); }

}  // namespace rotor_analyses

}  // namespace whirl
