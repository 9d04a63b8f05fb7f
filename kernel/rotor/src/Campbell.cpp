#include "whirl/rotor/Campbell.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "whirl/core/Error.hpp"
#include "whirl/core/Units.hpp"

namespace whirl {

namespace {

/// The roots found at the last (up to) four speeds, in ascending order, for predicting where
/// each root lies at the next speed. The history restarts when the number of roots in the
/// window changes (a mode entered or left it, so positions no longer pair up).
class RootHistory {
 public:
  void add(double speed, const std::vector<double>& roots) {
    if (!roots_.empty() && roots.size() != roots_.back().size()) clear();
    if (speeds_.size() == 4) {
      speeds_.erase(speeds_.begin());
      roots_.erase(roots_.begin());
    }
    speeds_.push_back(speed);
    roots_.push_back(roots);
  }
  void clear() {
    speeds_.clear();
    roots_.clear();
  }
  bool empty() const { return roots_.empty(); }
  std::size_t size() const { return roots_.empty() ? 0 : roots_.back().size(); }

  /// Predicted root i at `speed` and a half-width for its bracket: Lagrange extrapolation of
  /// the highest order the history allows; the half-width is the change that order made over
  /// the order below (an error estimate of the lower order, so generous for the higher one),
  /// with floors for short histories.
  std::pair<double, double> predict(std::size_t i, double speed) const {
    const std::size_t n = speeds_.size();
    auto lagrange = [&](std::size_t m) {  // extrapolation through the last m points
      double sum = 0.0;
      for (std::size_t a = n - m; a < n; ++a) {
        double w = 1.0;
        for (std::size_t b = n - m; b < n; ++b)
          if (b != a) w *= (speed - speeds_[b]) / (speeds_[a] - speeds_[b]);
        sum += w * roots_[a][i];
      }
      return sum;
    };
    const double last = roots_.back()[i];
    if (n == 1) return {last, 0.02 * std::fabs(last)};
    const double high = lagrange(n), low = lagrange(n - 1);
    const double floor = (n == 2 ? 1e-4 : 1e-8) * std::fabs(high);
    return {high, std::max(std::fabs(high - low), floor)};
  }

 private:
  std::vector<double> speeds_;
  std::vector<std::vector<double>> roots_;
};

/// Search grid at a speed from the predicted roots: a tight bracket around each prediction
/// (no two brackets overlap) between the window's ends. The search counts roots over the
/// whole window, so a root that escaped its bracket is still found, in the gap it fell into.
void predictedGrid(const RootHistory& history, double speed, double nu_min, double nu_max,
                   std::vector<double>& g) {
  g.assign(1, nu_min);
  std::vector<std::pair<double, double>> p;
  for (std::size_t i = 0; i < history.size(); ++i) p.push_back(history.predict(i, speed));
  for (std::size_t i = 0; i < p.size(); ++i) {
    double half = p[i].second;
    if (i > 0) half = std::min(half, 0.25 * (p[i].first - p[i - 1].first));
    if (i + 1 < p.size()) half = std::min(half, 0.25 * (p[i + 1].first - p[i].first));
    for (double x : {p[i].first - half, p[i].first + half})
      if (x > g.back() * (1 + 1e-12) && x < nu_max * (1 - 1e-12)) g.push_back(x);
  }
  g.push_back(nu_max);
}

/// Forwards a lateral frequency function to the search and keeps, in every interval of the
/// search grid, the LU factors of the evaluation with the smallest |f| there: next to the
/// interval's root when it holds one, so that the root's mode signature costs two solves
/// instead of another assembly and factorisation.
class FactorKeeper final : public CharacteristicFunction {
 public:
  struct Slot {
    double x = 0.0;
    double log2 = INFINITY;
    BandMatrix<double> lu;
  };
  FactorKeeper(const LateralFrequencyFunction& f, const std::vector<double>& grid, std::vector<Slot>& slots)
      : f_(f), grid_(grid), slots_(slots) {
    slots_.resize(grid.size() - 1);
    for (auto& s : slots_) s.log2 = INFINITY;
  }
  WideReal value(double x) const override {
    const WideReal w = f_.value(x);
    const std::size_t j = interval(x);
    Slot& s = slots_[j];
    const double l = w.log2Abs();
    if (l < s.log2) {
      s.log2 = l;
      s.x = x;
      s.lu = f_.lastFactorisation();  // reuses the slot's storage
    }
    return w;
  }
  std::optional<RootCount> rootsBelow(double x) const override { return f_.rootsBelow(x); }
  /// The factors kept for the interval holding x if they were taken within `tolerance`
  /// (relative) of x, else nullptr.
  const BandMatrix<double>* near(double x, double tolerance) const {
    const Slot& s = slots_[interval(x)];
    return s.log2 < INFINITY && std::fabs(s.x - x) <= tolerance * std::fabs(x) ? &s.lu : nullptr;
  }

 private:
  std::size_t interval(double x) const {
    const auto hi = std::upper_bound(grid_.begin(), grid_.end(), x);
    const std::ptrdiff_t j = (hi - grid_.begin()) - 1;
    return std::size_t(std::clamp<std::ptrdiff_t>(j, 0, std::ptrdiff_t(slots_.size()) - 1));
  }
  const LateralFrequencyFunction& f_;
  const std::vector<double>& grid_;
  std::vector<Slot>& slots_;
};

double mac(const std::vector<double>& a, const std::vector<double>& b) {
  double ab = 0, aa = 0, bb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ab += a[i] * b[i];
    aa += a[i] * a[i];
    bb += b[i] * b[i];
  }
  return aa > 0 && bb > 0 ? ab * ab / (aa * bb) : 0.0;
}

/// InputError unless the request has at least 2 increasing speeds and at least one mode.
void checkRequest(const CampbellRequest& rq) {
  if (rq.speeds.size() < 2) throw InputError("Campbell diagram: at least 2 speeds are needed");
  for (std::size_t i = 1; i < rq.speeds.size(); ++i)
    if (!(rq.speeds[i] > rq.speeds[i - 1])) throw InputError("Campbell diagram: speeds must increase");
  if (rq.modes < 1) throw InputError("Campbell diagram: modes must be >= 1");
}

/// What both whirl senses of the speed sweep share: the first speed's grid, the rotor length,
/// the progress count and the scratch storage of the searches.
struct Sweep {
  std::vector<double> grid;
  double length = 0.0;
  std::size_t done = 0, total = 0;
  LateralWorkspace ws;
  std::vector<FactorKeeper::Slot> slots;
  std::vector<double> g;
};

/// The roots at one speed and, in `shapes`, their mode signatures (nodal deflections and
/// slopes x rotor length, for the assurance criterion) from the factors the search left
/// next to each root, or assembled afresh. After the first speed the grid brackets each root
/// tightly around its prediction from `history` (the search counts and splits if one escaped);
/// the roots are added to the history. Appends evaluations and warnings to `out`.
std::vector<double> rootsAt(const LateralSystem& system, const EigenStrategy& search, const CampbellRequest& rq,
                            Whirl sense, double spin, RootHistory& history, Sweep& sw,
                            std::vector<std::vector<double>>& shapes, CampbellResult& out) {
  const bool exact = spin == 0.0 || sense == Whirl::Backward || system.totalPolarInertia() == 0.0;
  LateralFrequencyFunction f(system, spin, sense, exact && system.bearingsConstant({spin, rq.nu_min, sense},
                                                                                    {spin, rq.nu_max, sense}));
  if (history.size() >= 1)
    predictedGrid(history, spin, rq.nu_min, rq.nu_max, sw.g);
  else
    sw.g = sw.grid;
  const FactorKeeper keeper(f, sw.g, sw.slots);
  const SearchResult r = search.findRoots(keeper, sw.g);
  out.evaluations += f.evaluations();
  if (rq.progress) rq.progress(++sw.done, sw.total);
  for (const auto& w : r.warnings) {
    std::ostringstream os;
    os << radPerSecToRpm(spin) << " rpm " << name(sense) << ": " << w;
    out.warnings.push_back(os.str());
  }
  std::vector<double> freq;
  for (const Root& root : r.roots) freq.push_back(root.x);
  history.add(spin, freq);
  shapes.resize(freq.size());
  for (std::size_t i = 0; i < freq.size(); ++i) {
    if (const BandMatrix<double>* lu = keeper.near(freq[i], 1e-9))
      nodalNullVector(*lu, freq[i], shapes[i], 2);
    else
      lateralNodalShape(system, {spin, freq[i], sense}, sw.ws, shapes[i]);
    for (std::size_t j = 1; j < shapes[i].size(); j += 2) shapes[i][j] *= sw.length;  // slopes x length
  }
  return freq;
}

/// The curves of one whirl sense and the latest signature of each.
struct Curves {
  std::vector<CampbellCurve> curves;
  std::vector<std::vector<double>> last_shape;
};

/// Starts one curve for each of the first `modes` roots at the first speed.
void startCurves(Whirl sense, const std::vector<double>& freq, const std::vector<std::vector<double>>& shapes,
                 const CampbellRequest& rq, Curves& c) {
  for (std::size_t i = 0; i < freq.size() && int(i) < rq.modes; ++i) {
    CampbellCurve curve;
    curve.sense = sense;
    curve.mode = int(i) + 1;
    curve.frequency.assign(rq.speeds.size(), std::numeric_limits<double>::quiet_NaN());
    curve.frequency[0] = freq[i];
    c.curves.push_back(curve);
    c.last_shape.push_back(shapes[i]);
  }
}

/// Assigns the roots at speed k to the curves by decreasing assurance criterion (greedy,
/// one-to-one, at least 0.5); warns of every curve left without a root.
void assignRoots(std::size_t k, double spin, const std::vector<double>& freq,
                 const std::vector<std::vector<double>>& shapes, Curves& c, std::vector<std::string>& warnings) {
  struct Pair {
    double score;
    std::size_t curve, root;
  };
  std::vector<Pair> pairs;
  for (std::size_t j = 0; j < c.curves.size(); ++j)
    for (std::size_t i = 0; i < freq.size(); ++i) pairs.push_back({mac(c.last_shape[j], shapes[i]), j, i});
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.score > b.score; });
  std::vector<bool> curve_done(c.curves.size(), false), root_done(freq.size(), false);
  for (const auto& p : pairs) {
    if (curve_done[p.curve] || root_done[p.root] || p.score < 0.5) continue;
    curve_done[p.curve] = root_done[p.root] = true;
    c.curves[p.curve].frequency[k] = freq[p.root];
    c.last_shape[p.curve] = shapes[p.root];
  }
  for (std::size_t j = 0; j < c.curves.size(); ++j) {
    if (curve_done[j]) continue;
    std::ostringstream os;
    os << name(c.curves[j].sense) << " mode " << c.curves[j].mode << " not found at " << radPerSecToRpm(spin)
       << " rpm (left the window or changed shape beyond recognition)";
    warnings.push_back(os.str());
  }
}

/// Follows the curves of one whirl sense across the speeds and appends them to `out`.
void followCurves(const LateralSystem& system, const EigenStrategy& search, const CampbellRequest& rq, Whirl sense,
                  Sweep& sw, CampbellResult& out) {
  Curves c;
  std::vector<std::vector<double>> shapes;  // per root at this speed
  RootHistory history;
  for (std::size_t k = 0; k < rq.speeds.size(); ++k) {
    const double spin = rq.speeds[k];
    const std::vector<double> freq = rootsAt(system, search, rq, sense, spin, history, sw, shapes, out);
    if (k == 0)
      startCurves(sense, freq, shapes, rq, c);
    else
      assignRoots(k, spin, freq, shapes, c, out.warnings);
  }
  for (auto& curve : c.curves) out.curves.push_back(std::move(curve));
}

/// The crossings of every order line with the whirl frequencies, found exactly as critical
/// speeds on the line, both whirl senses.
void orderCrossings(const RotorModel& model, const ElementTransfer& element,
                    const std::vector<const BearingImpedance*>& bearings, const EigenStrategy& search,
                    const CampbellRequest& rq, Sweep& sw, CampbellResult& out) {
  for (double order : rq.orders) {
    CriticalSpeedRequest cq;
    cq.spin_min = std::max(rq.speeds.front(), 1e-6 * rq.speeds.back());
    cq.spin_max = rq.speeds.back();
    cq.points = 20;  // newton splits by count; spline users refine via campbell.points
    cq.order = order;
    cq.shapes = false;
    for (Whirl sense : {Whirl::Forward, Whirl::Backward}) {
      cq.sense = sense;
      ModalSearchStats stats;
      for (const auto& m : criticalSpeeds(model, element, bearings, search, cq, &stats))
        out.crossings.push_back({order, sense, m.spin, m.frequency});
      out.evaluations += stats.evaluations;
      for (const auto& w : stats.warnings) out.warnings.push_back(w);
      if (rq.progress) rq.progress(++sw.done, sw.total);
    }
  }
}

}  // namespace

CampbellResult campbellDiagram(const RotorModel& model, const ElementTransfer& element,
                               const std::vector<const BearingImpedance*>& bearings, const EigenStrategy& search,
                               const CampbellRequest& rq) {
  checkRequest(rq);
  Sweep sw;
  sw.grid = makeGrid(rq.nu_min, rq.nu_max, rq.points, rq.spacing);
  const LateralSystem system(model, element, modelSupports(model, bearings), rq.nu_max);
  const auto z = model.stationPositions();
  sw.length = z.back() - z.front();
  sw.total = 2 * (rq.speeds.size() + rq.orders.size());  // speeds and order lines, both senses
  CampbellResult out;
  out.speeds = rq.speeds;
  for (Whirl sense : {Whirl::Forward, Whirl::Backward}) followCurves(system, search, rq, sense, sw, out);
  orderCrossings(model, element, bearings, search, rq, sw, out);
  return out;
}

}  // namespace whirl
