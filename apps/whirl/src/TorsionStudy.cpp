#include "TorsionStudy.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "whirl/rotor/TorsionalModes.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/core/Units.hpp"

namespace whirl::app {

namespace {

/// The frequency grid of section `sec` (f_min_hz, f_max_hz, points, spacing), validated.
std::vector<double> readGrid(Settings& s, const std::string& sec, double& nu_min, double& nu_max,
                             int& points, GridSpacing& spacing) {
  nu_min = hzToRadPerSec(s.real(sec + ".f_min_hz", 1.0));
  nu_max = hzToRadPerSec(s.requiredReal(sec + ".f_max_hz"));
  const long n = s.integer(sec + ".points", 40);
  if (n < 2 || n > 1000000)
    throw InputError("study: " + sec + ".points = " + std::to_string(n) + " is out of range; valid: 2..1000000");
  points = int(n);
  const std::string sp = s.text(sec + ".spacing", "geometric");
  try {
    spacing = parseGridSpacing(sp);
    return makeGrid(nu_min, nu_max, points, spacing);
  } catch (const InputError& e) {
    throw InputError("study: [" + sec + "]: " + e.what());
  }
}

/// Twist per unit torque: SI rad/(N*m) -> output units.
double mobility(const Units& u, double si) { return si * u.factor(Quantity::Moment); }
std::string mobilityLabel(const Units& u) { return "rad/(" + u.label(Quantity::Moment) + ")"; }

void printStats(std::ostream& os, const ModalSearchStats& stats, RunRecord& rec) {
  os << "  (" << stats.evaluations << " characteristic-function evaluations, " << std::fixed
     << std::setprecision(2) << stats.seconds * 1e3 << " ms)\n"
     << std::defaultfloat;
  for (const auto& w : stats.warnings) {
    os << "  warning: " << w << "\n";
    rec.warnings.push_back(w);
  }
  os << "\n";
}

void planFrequencies(const RotorModel& model, const ElementTransfer& element, const EigenStrategy& search,
                     const Units& out, Settings& s, std::vector<AnalysisStep>& steps) {
  TorsionalFrequencyRequest rq;
  readGrid(s, "torsional_frequencies", rq.nu_min, rq.nu_max, rq.points, rq.spacing);
  rq.shapes = s.boolean("torsional_frequencies.mode_shapes", true);
  steps.push_back([&model, &element, &search, out, rq](RunRecord& rec, std::ostream& os) {
    ModalSearchStats stats;
    const auto modes = torsionalFrequencies(model, element, search, rq, &stats);
    ResultTable t{"torsional_frequencies", "Torsional natural frequencies",
                  {{"mode", ""}, {"frequency", "Hz", 10}, {"frequency", "rpm", 10}, {"error estimate", "Hz", 2}},
                  {}};
    ResultTable shapes{"torsional_mode_shapes",
                       "Torsional mode shapes at the stations (normalised: largest station twist = 1)",
                       {{"mode", ""}, {"frequency", "Hz", 8}, {"station", ""},
                        {"z", out.label(Quantity::Length)}, {"twist", "-"}},
                       {}};
    for (const auto& m : modes) {
      t.rows.push_back({long(m.number), radPerSecToHz(m.frequency), radPerSecToRpm(m.frequency),
                        radPerSecToHz(m.error_estimate)});
      if (!rq.shapes) continue;
      for (std::size_t st = 0; st < m.shape.station_point.size(); ++st) {
        const std::size_t p = std::size_t(m.shape.station_point[st]);
        shapes.rows.push_back({long(m.number), radPerSecToHz(m.frequency), long(st + 1),
                               out.fromSI(Quantity::Length, m.shape.z[p]), m.shape.twist[p]});
      }
    }
    printTable(t, os);
    printStats(os, stats, rec);
    rec.evaluations[t.name] += stats.evaluations;
    rec.tables.push_back(std::move(t));
    if (rq.shapes) rec.tables.push_back(std::move(shapes));
  });
}

void planHolzer(const RotorModel& model, const ElementTransfer& element, const Units& out, Settings& s,
                std::vector<AnalysisStep>& steps) {
  double lo = 0, hi = 0;
  int n = 0;
  GridSpacing sp = GridSpacing::Geometric;
  const std::vector<double> grid = readGrid(s, "holzer_listing", lo, hi, n, sp);
  steps.push_back([&model, &element, out, grid](RunRecord& rec, std::ostream& os) {
    const auto listing = holzerListing(model, element, grid);
    ResultTable t{"holzer_listing",
                  "Holzer end torque H_t per unit left-end twist (free left end; zeros = torsional "
                  "natural frequencies)",
                  {{"frequency", "Hz", 10}, {"end torque", out.label(Quantity::AngularStiffness), 8},
                   {"sign change", ""}},
                  {}};
    std::vector<std::pair<double, double>> brackets;
    for (std::size_t i = 0; i < listing.size(); ++i) {
      const auto& h = listing[i];
      t.rows.push_back({radPerSecToHz(h.nu), out.fromSI(Quantity::AngularStiffness, h.end_torque),
                        std::string(h.sign_change ? "*" : "")});
      if (h.sign_change) brackets.emplace_back(radPerSecToHz(listing[i - 1].nu), radPerSecToHz(h.nu));
    }
    printTable(t, os);
    os << "  " << brackets.size() << " sign change(s)";
    for (std::size_t i = 0; i < brackets.size(); ++i)
      os << (i ? ", " : ": between ") << std::setprecision(8) << brackets[i].first << " and "
         << brackets[i].second << " Hz";
    os << std::defaultfloat << "\n\n";
    rec.tables.push_back(std::move(t));
  });
}

void planResponse(const RotorModel& model, const ElementTransfer& element, const Units& out, Settings& s,
                  std::vector<AnalysisStep>& steps) {
  double lo = 0, hi = 0;
  int n = 0;
  GridSpacing sp = GridSpacing::Geometric;
  const std::vector<double> grid = readGrid(s, "torsional_response", lo, hi, n, sp);
  std::vector<int> torque_stations;
  for (const auto& a : model.actions)
    if (a.torque) torque_stations.push_back(a.station);
  std::string valid;
  for (int st : torque_stations) valid += (valid.empty() ? "" : ", ") + std::to_string(st + 1);
  if (torque_stations.empty())
    throw InputError("study: torsional_response needs a torsional action station, but model '" + model.name +
                     "' has no [[action]] with capability 'torque' (or code 2, 5, 6, 8)");
  std::vector<int> loads;
  for (double v : s.reals("torsional_response.load_stations", {})) {
    if (v != std::floor(v) || v < 1 || v > model.stationCount())
      throw InputError("study: torsional_response.load_stations entry " + std::to_string(v) +
                       " is not a station number; valid: 1.." + std::to_string(model.stationCount()));
    const int st = int(v) - 1;
    if (std::find(torque_stations.begin(), torque_stations.end(), st) == torque_stations.end())
      throw InputError("study: torsional_response.load_stations: a unit torque at station " +
                       std::to_string(st + 1) + ", which has no torsional capability (no [[action]] with "
                       "'torque' there); valid: " + valid);
    loads.push_back(st);
  }
  steps.push_back([&model, &element, out, grid, loads](RunRecord& rec, std::ostream& os) {
    const auto response = torsionalResponse(model, element, grid, loads);
    const std::string unit = mobilityLabel(out);
    ResultTable mob{"torsional_mobility",
                    "Torsional mobility A_t: twist at each torsional action station per unit torque",
                    {{"frequency", "Hz", 10}, {"load station", ""}, {"station", ""}, {"twist / torque", unit, 8}},
                    {}};
    ResultTable along{"torsional_response",
                      "Torsional response along the rotor: twist at every station per unit torque",
                      {{"frequency", "Hz", 10}, {"load station", ""}, {"station", ""},
                       {"z", out.label(Quantity::Length)}, {"twist / torque", unit, 8}},
                      {}};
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
          along.rows.push_back({f, long(r.load_stations[j] + 1), long(st + 1),
                                out.fromSI(Quantity::Length, z[std::size_t(st)]),
                                mobility(out, r.station_twist(st, jj))});
      }
      if (r.mobility.rows() == r.mobility.cols()) {
        const double scale = r.mobility.cwiseAbs().maxCoeff();
        if (scale > 0.0)
          asymmetry = std::max(asymmetry, (r.mobility - r.mobility.transpose()).cwiseAbs().maxCoeff() / scale);
      }
    }
    printTable(mob, os);
    os << "  largest relative asymmetry of A_t (reciprocity check): " << std::setprecision(3) << asymmetry
       << std::defaultfloat << "\n\n";
    rec.tables.push_back(std::move(mob));
    rec.tables.push_back(std::move(along));
  });
}

}  // namespace

const std::vector<std::string>& torsionAnalysisNames() {
  static const std::vector<std::string> names = {"torsional_frequencies", "holzer_listing", "torsional_response"};
  return names;
}

bool isTorsionAnalysis(const std::string& name) {
  const auto& n = torsionAnalysisNames();
  return std::find(n.begin(), n.end(), name) != n.end();
}

void planTorsionAnalysis(const std::string& name, const RotorModel& model, const ElementTransfer& element,
                         const EigenStrategy& search, const Units& out, Settings& settings,
                         std::vector<AnalysisStep>& steps) {
  if (name == "torsional_frequencies") planFrequencies(model, element, search, out, settings, steps);
  else if (name == "holzer_listing") planHolzer(model, element, out, settings, steps);
  else if (name == "torsional_response") planResponse(model, element, out, settings, steps);
  else throw InputError("study: '" + name + "' is not a torsional analysis");
}

}  // namespace whirl::app
