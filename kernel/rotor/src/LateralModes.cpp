#include "whirl/rotor/LateralModes.hpp"

#include <chrono>
#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "whirl/core/Error.hpp"
#include "whirl/core/NumberText.hpp"
#include "whirl/core/Units.hpp"
#include "whirl/rotor/Sweep.hpp"

namespace whirl {

LateralFrequencyFunction::LateralFrequencyFunction(const LateralSystem& system, double spin,
                                                   Whirl sense, bool count_exact)
    : spin_(spin), sense_(sense), exact_(count_exact), eval_(system) {}

WideReal LateralFrequencyFunction::value(double nu) const {
  ++evaluations_;
  return eval_.determinant(WhirlPoint{spin_, nu, sense_});
}

std::optional<RootCount> LateralFrequencyFunction::rootsBelow(double nu) const {
  return RootCount{eval_.negativeEigenvalues(WhirlPoint{spin_, nu, sense_}), exact_};
}

OrderLineFunction::OrderLineFunction(const LateralSystem& system, double order, Whirl sense,
                                     bool count_exact)
    : order_(order), sense_(sense), exact_(count_exact), eval_(system) {}

WideReal OrderLineFunction::value(double spin) const {
  ++evaluations_;
  return eval_.determinant(WhirlPoint{spin, order_ * spin, sense_});
}

std::optional<RootCount> OrderLineFunction::rootsBelow(double spin) const {
  return RootCount{eval_.negativeEigenvalues(WhirlPoint{spin, order_ * spin, sense_}), exact_};
}

CoupledFrequencyFunction::CoupledFrequencyFunction(const LateralSystem& system, double spin, bool count_exact)
    : system_(system), spin_(spin), exact_(count_exact) {}

WideReal CoupledFrequencyFunction::value(double nu) const {
  ++evaluations_;
  return system_.coupledDeterminant(spin_, nu, ws_);
}

std::optional<RootCount> CoupledFrequencyFunction::rootsBelow(double nu) const {
  return RootCount{system_.coupledNegativeEigenvalues(spin_, nu, ws_), exact_};
}

CoupledOrderLineFunction::CoupledOrderLineFunction(const LateralSystem& system, double order, bool count_exact)
    : system_(system), order_(order), exact_(count_exact) {}

WideReal CoupledOrderLineFunction::value(double spin) const {
  ++evaluations_;
  return system_.coupledDeterminant(spin, order_ * spin, ws_);
}

std::optional<RootCount> CoupledOrderLineFunction::rootsBelow(double spin) const {
  return RootCount{system_.coupledNegativeEigenvalues(spin, order_ * spin, ws_), exact_};
}

bool isotropicOver(const LateralSystem& system, const std::vector<std::pair<double, double>>& points) {
  for (const auto& [spin, nu] : points)
    if (!system.isotropicSupports(spin, nu)) return false;
  return true;
}

CoupledShape coupledModeShape(const LateralSystem& system, double spin, double nu) {
  CoupledWorkspace ws;
  system.assembleCoupled(spin, nu, ws);
  ws.H.factorLU();
  const int n = ws.H.size();
  // inverse iteration from a deterministic irregular start (as nodalNullVector)
  std::vector<Complex> x(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double t = double(i) * 0.6180339887498949, u = double(i) * 0.4142135623730950;
    x[std::size_t(i)] = Complex(0.63 + 0.74 * (t - std::floor(t)), 0.21 + 0.5 * (u - std::floor(u)));
  }
  for (int it = 0; it < 3; ++it) {
    ws.H.solve(x, 1e-300);
    double big = 0.0;
    for (const Complex& v : x) big = std::max(big, std::abs(v));
    if (!(big > 0.0) || !std::isfinite(big))
      throw NumericalError("coupled mode shape: inverse iteration failed at " + std::to_string(radPerSecToHz(nu)) +
                           " Hz");
    for (Complex& v : x) v /= big;
  }
  std::vector<Complex> F, B;
  system.coupledPointValues(spin, nu, x, ws, F, B);
  const int stations = system.model().stationCount();
  // normalise: the station deflection with the largest major radius -> major 1, and the time
  // origin where that station is at the end of its major axis (a time shift multiplies F and B
  // alike by e^{i phi}; phi = -(arg F + arg B) / 2 gives F and conj(B) the same argument)
  int ref = 0;
  double best = -1.0;
  for (int st = 0; st < stations; ++st) {
    const std::size_t p = std::size_t(system.stationPoint(st));
    const double major = std::abs(F[2 * p]) + std::abs(B[2 * p]);
    if (major > best) {
      best = major;
      ref = st;
    }
  }
  const std::size_t rp = std::size_t(system.stationPoint(ref));
  const Complex unit = std::polar(1.0, -0.5 * (std::arg(F[2 * rp]) + std::arg(B[2 * rp])));
  const double scale = best > 0.0 ? best : 1.0;
  CoupledShape out;
  for (int st = 0; st < stations; ++st) {
    const std::size_t p = std::size_t(system.stationPoint(st));
    out.z.push_back(system.pointPositions()[p]);
    for (std::size_t c : {std::size_t(0), std::size_t(1)}) {
      const Orbit o = orbitFromWhirl(F[2 * p + c] * unit / scale, B[2 * p + c] * unit / scale);
      (c == 0 ? out.deflection : out.slope).push_back(o);
    }
  }
  return out;
}

void lateralNodalShape(const LateralSystem& system, const WhirlPoint& at, LateralWorkspace& ws,
                       std::vector<double>& x) {
  system.assemble(at, ws);
  ws.K.factorLU();
  nodalNullVector(ws.K, at.nu, x);
}

void nodalNullVector(const BandMatrix<double>& factored, double nu, std::vector<double>& x, int iterations) {
  const int n = factored.size();
  x.resize(static_cast<std::size_t>(n));
  // deterministic, irregular start vector (Weyl sequence i * golden ratio mod 1) so that no
  // mode is orthogonal to it
  for (int i = 0; i < n; ++i) {
    const double t = double(i) * 0.6180339887498949;
    x[std::size_t(i)] = 0.63 + 0.74 * (t - std::floor(t));
  }
  for (int it = 0; it < iterations; ++it) {
    factored.solve(x, 1e-300);
    double big = 0.0;
    for (double v : x) big = std::max(big, std::fabs(v));
    if (!(big > 0.0) || !std::isfinite(big))
      throw NumericalError("mode shape: inverse iteration failed at " +
                           std::to_string(radPerSecToHz(nu)) + " Hz");
    for (double& v : x) v /= big;
  }
}

ModeShape lateralModeShape(const LateralSystem& system, const WhirlPoint& at) {
  LateralWorkspace ws;
  std::vector<double> x;
  lateralNodalShape(system, at, ws, x);
  const std::vector<double> values = system.pointValues(at, x, ws);
  ModeShape s;
  s.z = system.pointPositions();
  const int points = system.pointCount();
  s.deflection.resize(std::size_t(points));
  s.slope.resize(std::size_t(points));
  for (int k = 0; k < points; ++k) {
    s.deflection[std::size_t(k)] = values[std::size_t(2 * k)];
    s.slope[std::size_t(k)] = values[std::size_t(2 * k + 1)];
  }
  const int stations = system.model().stationCount();
  s.station_node.resize(std::size_t(stations));
  double ref = 0.0, ref_slope = 0.0;
  for (int st = 0; st < stations; ++st) {
    const int p = system.stationPoint(st);
    s.station_node[std::size_t(st)] = p;
    if (std::fabs(s.deflection[std::size_t(p)]) > std::fabs(ref)) ref = s.deflection[std::size_t(p)];
    if (std::fabs(s.slope[std::size_t(p)]) > std::fabs(ref_slope)) ref_slope = s.slope[std::size_t(p)];
  }
  // a deflection below 1e-9 of the slope scale (times length) counts as none
  const double length = s.z.back() - s.z.front();
  const double scale = std::fabs(ref) > 1e-9 * std::fabs(ref_slope) * length ? ref : ref_slope;
  for (auto& v : s.deflection) v /= scale;
  for (auto& v : s.slope) v /= scale;
  return s;
}

namespace {

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Mode numbers within the window from the independent root count where it is exact, so that
/// a root the search missed (or invented) does not renumber the others; by position otherwise.
/// The roots in one grid interval take the numbers of the roots counted there, in order, when
/// there are as many; otherwise each takes the count just below it.
std::vector<int> modeNumbers(const CharacteristicFunction& f, const std::vector<double>& grid,
                             const std::vector<Root>& roots) {
  std::vector<int> out;
  for (std::size_t i = 0; i < roots.size(); ++i) out.push_back(int(i + 1));
  const auto base = f.rootsBelow(grid.front());
  if (!base || !base->exact) return out;
  auto counted = [&](double x) -> std::optional<long> {
    const auto c = f.rootsBelow(x);
    if (!c || !c->exact) return std::nullopt;
    return c->below - base->below;
  };
  std::size_t k = 0;
  while (k < roots.size()) {
    const auto hi = std::upper_bound(grid.begin(), grid.end(), roots[k].x);
    const std::size_t i = hi == grid.end() ? grid.size() - 2 : std::size_t(std::max<std::ptrdiff_t>(0, hi - grid.begin() - 1));
    std::size_t end = k;
    while (end < roots.size() && (i + 2 == grid.size() || roots[end].x < grid[i + 1])) ++end;
    const auto a = counted(grid[i]), b = counted(grid[i + 1]);
    if (!a || !b) return out;
    if (long(end - k) == *b - *a) {
      for (std::size_t r = k; r < end; ++r) out[r] = int(*a + long(r - k) + 1);
    } else {
      double previous = grid[i];
      for (std::size_t r = k; r < end; ++r) {
        const double x = roots[r].x;
        const auto c = counted(std::max(grid[i], x - std::min(1e-7 * std::fabs(x), 0.5 * (x - previous))));
        if (!c) return out;
        out[r] = int(std::max(1L, *c + 1));
        previous = x;
      }
    }
    k = std::max(end, k + 1);
  }
  return out;
}

/// A coupled mode at a root: its orbits at the stations and the direction they whirl.
LateralMode coupledMode(const LateralSystem& system, double spin, double nu) {
  LateralMode m;
  m.spin = spin;
  m.frequency = nu;
  m.coupled = true;
  m.orbits = coupledModeShape(system, spin, nu);
  m.direction = orbitDirection(m.orbits.deflection);
  m.sense = m.direction == "backward" ? Whirl::Backward : Whirl::Forward;
  return m;
}

void collect(ModalSearchStats* stats, const SearchResult& r, const std::string& prefix) {
  if (!stats) return;
  for (const auto& w : r.warnings) stats->warnings.push_back(prefix + w);
}

}  // namespace

std::vector<LateralMode> naturalFrequencies(const RotorModel& model, const ElementTransfer& element,
                                            const std::vector<const BearingImpedance*>& bearings,
                                            const EigenStrategy& search,
                                            const NaturalFrequencyRequest& rq, ModalSearchStats* stats) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<double> grid = makeGrid(rq.nu_min, rq.nu_max, rq.points, rq.spacing);
  const LateralSystem system(model, element, modelSupports(model, bearings), rq.nu_max);
  std::vector<LateralMode> out;
  for (double spin : rq.speeds) {
    std::vector<std::pair<double, double>> points;
    for (double nu : grid) points.emplace_back(spin, nu);
    if (!isotropicOver(system, points)) {
      // anisotropic supports couple the senses: one search of the coupled system, every mode
      // labelled by the direction its stations whirl
      const bool exact = (spin == 0.0 || system.totalPolarInertia() == 0.0) &&
                         system.bearingsConstant({spin, rq.nu_min, Whirl::Forward}, {spin, rq.nu_max, Whirl::Forward});
      CoupledFrequencyFunction f(system, spin, exact);
      checkRootCount(f, grid,
                     "natural frequencies at " + significant(radPerSecToRpm(spin)) + " rpm, coupled whirl: the window " +
                         significant(radPerSecToHz(rq.nu_min)) + " .. " + significant(radPerSecToHz(rq.nu_max)) + " Hz",
                     "lower the upper bound (f_max_hz) or split the window into frequency_groups_hz");
      const SearchResult r = search.findRoots(f, grid);
      std::ostringstream prefix;
      prefix << radPerSecToRpm(spin) << " rpm coupled: ";
      collect(stats, r, prefix.str());
      if (stats) stats->evaluations += f.evaluations();
      const std::vector<int> numbers = modeNumbers(f, grid, r.roots);
      for (std::size_t k = 0; k < r.roots.size(); ++k) {
        LateralMode m = coupledMode(system, spin, r.roots[k].x);
        m.error_estimate = r.roots[k].error_estimate;
        m.number = numbers[k];
        out.push_back(std::move(m));
      }
      continue;
    }
    for (Whirl sense : {Whirl::Forward, Whirl::Backward}) {
      if ((sense == Whirl::Forward && !rq.forward) || (sense == Whirl::Backward && !rq.backward)) continue;
      // Wittrick-Williams count is exact when the gyroscopic term cannot stiffen the rotor
      // with frequency and the supports do not change across the window.
      const bool no_gyro_stiffening =
          spin == 0.0 || sense == Whirl::Backward || system.totalPolarInertia() == 0.0;
      const bool exact = no_gyro_stiffening &&
                         system.bearingsConstant({spin, rq.nu_min, sense}, {spin, rq.nu_max, sense});
      LateralFrequencyFunction f(system, spin, sense, exact);
      checkRootCount(f, grid,
                     "natural frequencies at " + significant(radPerSecToRpm(spin)) + " rpm, " + name(sense) +
                         " whirl: the window " + significant(radPerSecToHz(rq.nu_min)) + " .. " +
                         significant(radPerSecToHz(rq.nu_max)) + " Hz",
                     "lower the upper bound (f_max_hz) or split the window into frequency_groups_hz");
      const SearchResult r = search.findRoots(f, grid);
      std::ostringstream prefix;
      prefix << radPerSecToRpm(spin) << " rpm " << name(sense) << ": ";
      collect(stats, r, prefix.str());
      if (stats) stats->evaluations += f.evaluations();
      const std::vector<int> numbers = modeNumbers(f, grid, r.roots);
      for (std::size_t k = 0; k < r.roots.size(); ++k) {
        const Root& root = r.roots[k];
        LateralMode m;
        m.spin = spin;
        m.sense = sense;
        m.frequency = root.x;
        m.error_estimate = root.error_estimate;
        m.number = numbers[k];
        if (rq.shapes) m.shape = lateralModeShape(system, WhirlPoint{spin, root.x, sense});
        out.push_back(std::move(m));
      }
    }
  }
  if (stats) stats->seconds += seconds(t0);
  return out;
}

std::vector<LateralMode> criticalSpeeds(const RotorModel& model, const ElementTransfer& element,
                                        const std::vector<const BearingImpedance*>& bearings,
                                        const EigenStrategy& search, const CriticalSpeedRequest& rq,
                                        ModalSearchStats* stats) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!(rq.order > 0.0)) throw InputError("critical speeds: the order must be positive");
  const std::vector<double> grid = makeGrid(rq.spin_min, rq.spin_max, rq.points, rq.spacing);
  const LateralSystem system(model, element, modelSupports(model, bearings), rq.order * rq.spin_max);
  std::vector<std::pair<double, double>> points;
  for (double spin : grid) points.emplace_back(spin, rq.order * spin);
  if (!isotropicOver(system, points)) {
    // anisotropic supports couple the senses: the order line crosses forward and backward
    // modes alike (an unbalance excites both), each labelled by the direction its stations whirl
    const bool exact = system.totalPolarInertia() == 0.0 &&
                       system.bearingsConstant({rq.spin_min, rq.order * rq.spin_min, Whirl::Forward},
                                               {rq.spin_max, rq.order * rq.spin_max, Whirl::Forward});
    CoupledOrderLineFunction f(system, rq.order, exact);
    checkRootCount(f, grid,
                   "critical speeds (coupled whirl): the window " + significant(radPerSecToRpm(rq.spin_min)) + " .. " +
                       significant(radPerSecToRpm(rq.spin_max)) + " rpm",
                   "lower the upper bound (rpm_max) or split the window into speed_groups_rpm");
    const SearchResult r = search.findRoots(f, grid);
    collect(stats, r, "critical speeds (coupled): ");
    if (stats) stats->evaluations += f.evaluations();
    std::vector<LateralMode> out;
    const std::vector<int> numbers = modeNumbers(f, grid, r.roots);
    for (std::size_t k = 0; k < r.roots.size(); ++k) {
      LateralMode m = coupledMode(system, r.roots[k].x, rq.order * r.roots[k].x);
      m.error_estimate = r.roots[k].error_estimate;
      m.number = numbers[k];
      out.push_back(std::move(m));
    }
    if (stats) stats->seconds += seconds(t0);
    return out;
  }
  const bool exact = (system.totalPolarInertia() == 0.0 || rq.sense == Whirl::Backward) &&
                     system.bearingsConstant({rq.spin_min, rq.order * rq.spin_min, rq.sense},
                                             {rq.spin_max, rq.order * rq.spin_max, rq.sense});
  OrderLineFunction f(system, rq.order, rq.sense, exact);
  checkRootCount(f, grid,
                 "critical speeds (order " + significant(rq.order) + ", " + name(rq.sense) + " whirl): the window " +
                     significant(radPerSecToRpm(rq.spin_min)) + " .. " + significant(radPerSecToRpm(rq.spin_max)) + " rpm",
                 "lower the upper bound (rpm_max) or split the window into speed_groups_rpm");
  const SearchResult r = search.findRoots(f, grid);
  collect(stats, r, "critical speeds: ");
  if (stats) stats->evaluations += f.evaluations();
  std::vector<LateralMode> out;
  const std::vector<int> numbers = modeNumbers(f, grid, r.roots);
  for (std::size_t k = 0; k < r.roots.size(); ++k) {
    const Root& root = r.roots[k];
    LateralMode m;
    m.spin = root.x;
    m.sense = rq.sense;
    m.frequency = rq.order * root.x;
    m.error_estimate = root.error_estimate;
    m.number = numbers[k];
    if (rq.shapes) m.shape = lateralModeShape(system, WhirlPoint{root.x, m.frequency, rq.sense});
    out.push_back(std::move(m));
  }
  if (stats) stats->seconds += seconds(t0);
  return out;
}

}  // namespace whirl
