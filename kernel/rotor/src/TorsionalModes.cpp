#include "whirl/rotor/TorsionalModes.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "whirl/core/Error.hpp"
#include "whirl/core/NumberText.hpp"
#include "whirl/core/Units.hpp"
#include "whirl/rotor/Sweep.hpp"

namespace whirl {

TorsionalFrequencyFunction::TorsionalFrequencyFunction(const TorsionalSystem& system) : system_(system) {}

WideReal TorsionalFrequencyFunction::value(double nu) const {
  ++evaluations_;
  return system_.determinant(nu, ws_);
}

std::optional<RootCount> TorsionalFrequencyFunction::rootsBelow(double nu) const {
  // K(nu) decreases with nu and no span reaches its clamped frequency: the count is exact
  return RootCount{system_.negativeEigenvalues(nu, ws_), true};
}

namespace {

std::string where(const RotorModel& m) { return m.source.empty() ? std::string("model") : m.source; }

std::string hz(double nu) {
  std::ostringstream os;
  os.precision(10);
  os << radPerSecToHz(nu) << " Hz";
  return os.str();
}

/// Zero the entries of the constrained degrees of freedom of the model.
std::vector<int> fixedDofs(const TorsionalSystem& system) {
  std::vector<int> out;
  for (const auto& c : system.model().constraints)
    if (c.twist) out.push_back(system.pointNode(system.stationPoint(c.station)));
  return out;
}

}  // namespace

TorsionalModeShape torsionalModeShape(const TorsionalSystem& system, double nu) {
  TorsionalWorkspace ws;
  system.assemble(nu, ws);
  ws.K.factorLU();
  const int n = system.dofCount();
  const std::vector<int> fixed = fixedDofs(system);
  std::vector<double> x(static_cast<std::size_t>(n));
  // deterministic, non-symmetric start vector so that no mode is orthogonal to it
  for (int i = 0; i < n; ++i) x[std::size_t(i)] = 1.0 + 0.37 * std::sin(1.3 * i + 0.5);
  for (int it = 0; it < 3; ++it) {
    for (int d : fixed) x[std::size_t(d)] = 0.0;
    ws.K.solve(x, 1e-300);
    double big = 0.0;
    for (double v : x) big = std::max(big, std::fabs(v));
    if (!(big > 0.0) || !std::isfinite(big))
      throw NumericalError("torsional mode shape: inverse iteration failed at " + hz(nu));
    for (double& v : x) v /= big;
  }
  for (int d : fixed) x[std::size_t(d)] = 0.0;
  TorsionalModeShape s;
  s.z = system.pointPositions();
  s.twist = system.pointValues(nu, x, ws);
  const int stations = system.model().stationCount();
  s.station_point.resize(std::size_t(stations));
  double ref = 0.0;
  for (int st = 0; st < stations; ++st) {
    const int p = system.stationPoint(st);
    s.station_point[std::size_t(st)] = p;
    if (std::fabs(s.twist[std::size_t(p)]) > std::fabs(ref)) ref = s.twist[std::size_t(p)];
  }
  if (ref == 0.0) throw NumericalError("torsional mode shape: zero twist at every station at " + hz(nu));
  for (double& v : s.twist) v /= ref;
  return s;
}

std::vector<TorsionalMode> torsionalFrequencies(const RotorModel& model, const ElementTransfer& element,
                                                const EigenStrategy& search,
                                                const TorsionalFrequencyRequest& rq, ModalSearchStats* stats) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<double> grid = makeGrid(rq.nu_min, rq.nu_max, rq.points, rq.spacing);
  const TorsionalSystem system(model, element, rq.nu_max);
  TorsionalFrequencyFunction f(system);
  checkRootCount(f, grid,
                 "torsional frequencies: the window " + significant(radPerSecToHz(rq.nu_min)) + " .. " +
                     significant(radPerSecToHz(rq.nu_max)) + " Hz",
                 "lower the upper bound (f_max_hz)");
  const SearchResult r = search.findRoots(f, grid);
  std::vector<TorsionalMode> out;
  int number = 0;
  for (const Root& root : r.roots) {
    TorsionalMode m;
    m.frequency = root.x;
    m.error_estimate = root.error_estimate;
    m.number = ++number;
    if (rq.shapes) m.shape = torsionalModeShape(system, root.x);
    out.push_back(std::move(m));
  }
  if (stats) {
    for (const auto& w : r.warnings) stats->warnings.push_back("torsion: " + w);
    stats->evaluations += f.evaluations();
    stats->seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return out;
}

std::vector<HolzerPoint> holzerListing(const RotorModel& model, const ElementTransfer& element,
                                       const std::vector<double>& grid) {
  if (grid.empty()) throw InputError("Holzer listing: the frequency grid is empty");
  const double top = *std::max_element(grid.begin(), grid.end());
  const TorsionalSystem system(model, element, top);
  TorsionalWorkspace ws;
  std::vector<HolzerPoint> out;
  out.reserve(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) {
    HolzerPoint h;
    h.nu = grid[i];
    h.end_torque = system.endTorque(grid[i], ws);
    if (i > 0) {
      const double a = out.back().end_torque, b = h.end_torque;
      h.sign_change = (a < 0.0 && b > 0.0) || (a > 0.0 && b < 0.0) || (a != 0.0 && b == 0.0);
    }
    out.push_back(h);
  }
  return out;
}

std::vector<TorsionalResponse> torsionalResponse(const RotorModel& model, const ElementTransfer& element,
                                                 const std::vector<double>& grid,
                                                 const std::vector<int>& load_stations) {
  if (grid.empty()) throw InputError("torsional response: the frequency grid is empty");
  std::vector<int> actions;
  for (const auto& a : model.actions)
    if (a.torque) actions.push_back(a.station);
  std::string valid;
  for (int st : actions) valid += (valid.empty() ? "" : ", ") + std::to_string(st + 1);
  if (actions.empty())
    throw InputError(where(model) + ": torsional response: the model has no torsional action station "
                     "([[action]] with capability 'torque' or code 2, 5, 6, 8)");
  std::vector<int> loads = load_stations.empty() ? actions : load_stations;
  for (int st : loads) {
    if (std::find(actions.begin(), actions.end(), st) == actions.end())
      throw InputError(where(model) + ": torsional response: a unit torque at station " +
                       std::to_string(st + 1) + ", which has no torsional capability (no [[action]] "
                       "with 'torque' there); valid load stations: " + valid);
  }
  const double top = *std::max_element(grid.begin(), grid.end());
  const TorsionalSystem system(model, element, top);
  const std::vector<int> fixed = fixedDofs(system);
  const int stations = model.stationCount();
  const int n = system.dofCount();
  TorsionalWorkspace ws;
  std::vector<double> x(static_cast<std::size_t>(n));
  std::vector<TorsionalResponse> out;
  out.reserve(grid.size());
  for (double nu : grid) {
    if (nu == 0.0 && !system.grounded())
      throw InputError(where(model) + ": torsional response at 0 Hz: the rotor has no torsional spring "
                       "or twist constraint, so a static torque twists it without bound; start the "
                       "grid above 0");
    system.assemble(nu, ws);
    if (!ws.K.factorLU())
      throw NumericalError("torsional response: " + hz(nu) +
                           " is a torsional natural frequency (singular dynamic stiffness); the "
                           "mobility is unbounded there: move the grid point");
    TorsionalResponse r;
    r.nu = nu;
    r.action_stations = actions;
    r.load_stations = loads;
    r.mobility.resize(Eigen::Index(actions.size()), Eigen::Index(loads.size()));
    r.station_twist.resize(stations, Eigen::Index(loads.size()));
    for (std::size_t j = 0; j < loads.size(); ++j) {
      std::fill(x.begin(), x.end(), 0.0);
      const int node = system.pointNode(system.stationPoint(loads[j]));
      x[std::size_t(node)] = 1.0;
      for (int d : fixed) x[std::size_t(d)] = 0.0;  // a torque at a fixed station goes to ground
      ws.K.solve(x);
      for (int d : fixed) x[std::size_t(d)] = 0.0;
      for (double v : x)
        if (!std::isfinite(v))
          throw NumericalError("torsional response: no finite solution at " + hz(nu) +
                               " (at or next to a natural frequency)");
      const std::vector<double> twist = system.pointValues(nu, x, ws);
      for (int st = 0; st < stations; ++st)
        r.station_twist(st, Eigen::Index(j)) = twist[std::size_t(system.stationPoint(st))];
      for (std::size_t i = 0; i < actions.size(); ++i)
        r.mobility(Eigen::Index(i), Eigen::Index(j)) = r.station_twist(actions[i], Eigen::Index(j));
    }
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace whirl
