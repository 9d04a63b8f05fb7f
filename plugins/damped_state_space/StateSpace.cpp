#include "StateSpace.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <sstream>

#include "FeRotor.hpp"
#include "QuadraticEigen.hpp"
#include "WindowCover.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/core/Orbit.hpp"

namespace whirl::plugins::state_space {

namespace {

const Complex kI(0.0, 1.0);
constexpr double kTwoPi = 6.283185307179586476925286766559;
constexpr double kVerified = 1e-10;  // relative backward error of a reported eigenpair

std::string hz(double nu) {
  std::ostringstream o;
  o.precision(7);
  o << nu / kTwoPi << " Hz";
  return o.str();
}

bool sameCoefficients(const std::vector<BearingCoefficients>& a, const std::vector<BearingCoefficients>& b) {
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].K != b[i].K || a[i].B != b[i].B || a[i].K_angular != b[i].K_angular || a[i].B_angular != b[i].B_angular)
      return false;
  return true;
}

/// A stretch of the window searched with the bearings (and spin) frozen at `at`.
struct Stretch {
  double lo, hi, at;
};

/// One window of one findModes call.
class Search {
 public:
  Search(const DampedSystem& sys, const DampedWindow& win, const FeRotor& fe, const Options& o)
      : sys_(sys), win_(win), fe_(fe), o_(o), lo_(win.grid.front()), hi_(win.grid.back()) {
    bool fwd = false, bwd = false;
    for (const auto& d : sys.dofs()) (d.sense == Whirl::Forward ? fwd : bwd) = true;
    whirl_form_ = fwd != bwd;
    forward_ = fwd;
    const double mid = std::sqrt(lo_ * hi_);
    constant_ = !sys.synchronous() &&
                sameCoefficients(supportCoefficients(sys, sys.spin(lo_), lo_), supportCoefficients(sys, sys.spin(mid), mid)) &&
                sameCoefficients(supportCoefficients(sys, sys.spin(mid), mid), supportCoefficients(sys, sys.spin(hi_), hi_));
  }

  DampedSearchResult run() {
    std::vector<Stretch> stretches;
    const auto& g = win_.grid;
    if (constant_) {
      stretches.push_back({lo_, hi_, std::sqrt(lo_ * hi_)});
    } else {
      for (std::size_t k = 0; k < g.size(); ++k)
        stretches.push_back({k > 0 ? g[k - 1] : lo_, k + 1 < g.size() ? g[k + 1] : hi_, g[k]});
    }
    for (const Stretch& st : stretches) discover(st);
    for (double re : overdamped_) {
      std::ostringstream o;
      o << "a real (overdamped, non-oscillating) eigenvalue s = " << re
        << " 1/s lies in the window; not reported as a mode";
      out_.warnings.push_back(o.str());
    }
    std::sort(found_.begin(), found_.end(), [](const Found& a, const Found& b) { return std::abs(a.s) < std::abs(b.s); });
    for (const Found& f : found_) out_.modes.push_back(mode(f));
    if (int(out_.modes.size()) < win_.modes)
      out_.warnings.push_back("found " + std::to_string(out_.modes.size()) + " of the " + std::to_string(win_.modes) +
                              " modes sought in [" + hz(lo_) + ", " + hz(hi_) + "] (searched completely for |zeta| <= " +
                              shortText(o_.zeta_cover) + ")");
    return std::move(out_);
  }

 private:
  struct Found {
    Complex s;         // the reported eigenvalue (Im s > 0)
    Eigenpair e;       // in the problem's own form
    double roundoff;   // bound on |ds| from round-off [rad/s]
  };

  static std::string shortText(double v) {
    std::ostringstream o;
    o << v;
    return o.str();
  }

  Quadratic form(double nu) const {
    return whirl_form_ ? fe_.whirl(sys_, sys_.spin(nu), nu) : fe_.cartesian(sys_, sys_.spin(nu), nu);
  }
  /// The model of a window whose coefficients do not change (built once).
  const Quadratic& constantForm() {
    if (!constant_form_) constant_form_ = std::make_unique<Quadratic>(form(std::sqrt(lo_ * hi_)));
    return *constant_form_;
  }

  void discover(const Stretch& st);
  void consider(const Eigenpair& cartesian);
  const Quadratic* refine(Eigenpair& e, Quadratic& scratch);
  void keep(const Eigenpair& e, const Quadratic& q);
  DampedMode mode(const Found& f) const;

  const DampedSystem& sys_;
  const DampedWindow& win_;
  const FeRotor& fe_;
  const Options& o_;
  double lo_, hi_;
  bool whirl_form_ = false, forward_ = true, constant_ = false;
  std::set<double> overdamped_;
  std::set<std::string> warned_;
  std::vector<Found> found_;
  std::unique_ptr<Quadratic> constant_form_;
  DampedSearchResult out_;
};

/// Shift-and-invert solves of the Cartesian model over one stretch until it is covered.
void Search::discover(const Stretch& st) {
  const Quadratic q = constant_ && !whirl_form_ ? constantForm() : fe_.cartesian(sys_, sys_.spin(st.at), st.at);
  WindowCover cover(st.lo, st.hi, o_.zeta_cover);
  const int nev = 2 * std::max(6, win_.modes + 3);
  std::vector<Complex> used;
  while (const auto sigma = cover.nextShift()) {
    const bool repeated = std::any_of(used.begin(), used.end(), [&](Complex u) { return std::abs(u - *sigma) <= 1e-12 * std::abs(u); });
    if (repeated || int(used.size()) >= o_.max_shifts) {
      const auto [a, b] = cover.uncoveredRange();
      out_.warnings.push_back("the eigenvalues with |s| between " + hz(a) + " and " + hz(b) +
                              " were not searched completely (" + std::to_string(used.size()) +
                              " shift-and-invert solves did not converge or cover them): modes there may be missing");
      break;
    }
    used.push_back(*sigma);
    const NearestEigenvalues near = nearestEigenvalues(q, *sigma, nev);
    cover.cover(*sigma, near.theta_min);
    for (const Eigenpair& e : near.pairs) {
      const double a = std::abs(e.s);
      if (std::fabs(e.s.imag()) <= 1e-9 * a) {
        if (a >= lo_ && a <= hi_) overdamped_.insert(e.s.real());
      } else if (e.s.imag() > 0.0 && a >= st.lo * (1 - 1e-9) && a <= st.hi * (1 + 1e-9)) {
        consider(e);
      }
    }
  }
}

/// A Cartesian eigenpair found in the window: into the problem's own form, refined, kept.
void Search::consider(const Eigenpair& c) {
  Eigenpair e;
  if (!whirl_form_) {
    e = c;
  } else {
    // z = x + i y: the forward component (x + i y) is the whirl-form eigenvector at s, the
    // backward one (x - i y) the conjugate of the whirl-form eigenvector at conj(s)
    const int n = fe_.planeSize();
    Eigen::VectorXcd f(n), b(n);
    for (int p = 0; p < n; ++p) {
      f(p) = c.x(fe_.xIndex(p)) + kI * c.x(fe_.yIndex(p));
      b(p) = c.x(fe_.xIndex(p)) - kI * c.x(fe_.yIndex(p));
    }
    const double big = std::max(f.norm(), b.norm());
    if (forward_) {
      if (!(f.norm() > 1e-4 * big)) return;  // a backward mode
      e = {c.s, f};
    } else {
      if (!(b.norm() > 1e-4 * big)) return;
      e = {std::conj(c.s), b.conjugate()};
    }
  }
  for (const Found& f : found_)
    if (std::abs(f.s - (whirl_form_ && !forward_ ? std::conj(e.s) : e.s)) <= 1e-8 * std::abs(e.s)) return;
  Quadratic scratch;
  if (const Quadratic* q = refine(e, scratch)) keep(e, *q);
}

/// Newton at the frozen model (constant) or with the model at the mode's own |s| (secant).
/// Returns the model the refined pair satisfies, or null.
const Quadratic* Search::refine(Eigenpair& e, Quadratic& q) {
  if (constant_) {
    const Quadratic& c = constantForm();
    if (polishEigenpair(c, e)) return &c;
    const std::string w = "the eigenvalue near " + hz(std::abs(e.s)) +
                          ": Newton's refinement did not converge; not reported";
    if (warned_.insert(w).second) out_.warnings.push_back(w);
    return nullptr;
  }
  const double start = std::abs(e.s);
  double x0 = start, g0 = 0.0, xprev = 0.0;
  for (int it = 0; it < 40; ++it) {
    q = form(x0);
    if (!polishEigenpair(q, e)) break;
    const double g1 = std::abs(e.s) - x0;
    // settled: to round-off, or below 1e-9 once the steps stop shrinking (the eigenvalue of
    // the finite-element model carries ~1e-10 relative round-off from the band LU)
    if (std::fabs(g1) <= 1e-12 * x0 || (it > 0 && std::fabs(g1) <= 1e-9 * x0 && std::fabs(g1) >= 0.5 * std::fabs(g0)))
      return &q;
    const double x1 = (it == 0 || g1 == g0) ? x0 + g1 : x0 - g1 * (x0 - xprev) / (g1 - g0);
    xprev = x0;
    g0 = g1;
    x0 = x1;
    if (!(x0 > 0.0)) break;
  }
  const std::string w = "the mode near " + hz(start) +
                        ": frequency-dependent coefficients (or the synchronous spin) did not settle at the "
                        "mode's own frequency in 40 secant steps; not reported";
  if (warned_.insert(w).second) out_.warnings.push_back(w);
  return nullptr;
}

/// Verified, in the window, in the half plane the problem reports, not found before: kept.
void Search::keep(const Eigenpair& e, const Quadratic& q) {
  const Complex s = whirl_form_ && !forward_ ? std::conj(e.s) : e.s;
  const double a = std::abs(s);
  if (!(s.imag() > 1e-9 * a) || !(a >= lo_ * (1 - 1e-12) && a <= hi_ * (1 + 1e-12))) return;
  for (const Found& f : found_)
    if (std::abs(f.s - s) <= 1e-9 * a) return;
  const double eta = backwardError(q, e);
  if (!(eta <= kVerified)) {
    std::ostringstream w;
    w.precision(3);
    w << "an eigenvalue near " << hz(a) << " failed verification (relative backward error " << eta << " > "
      << kVerified << "); not reported";
    out_.warnings.push_back(w.str());
    return;
  }
  found_.push_back({s, e, roundoffBound(q, e)});
}

DampedMode Search::mode(const Found& f) const {
  DampedMode m;
  m.nu = std::abs(f.s);
  m.spin = sys_.spin(m.nu);
  m.zeta = -f.s.real() / m.nu;
  m.eigenvalue = f.s;
  m.log_decrement = logDecrement(m.zeta);
  m.error_estimate = f.roundoff;  // of |s| (|d|s|| <= |ds|); the FE discretisation error is not in it
  const auto& rows = sys_.dofs();
  Eigen::VectorXcd shape(Eigen::Index(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const StationDofs& d = fe_.station(rows[i].station);
    const int p = rows[i].slope ? d.theta : d.w;
    Complex a, b;
    if (p < 0) {
      a = b = 0.0;
    } else if (whirl_form_) {
      a = f.e.x(p);
      b = std::conj(a);
    } else {
      whirlFromCartesian(f.e.x(fe_.xIndex(p)), f.e.x(fe_.yIndex(p)), a, b);
    }
    shape(Eigen::Index(i)) = rows[i].sense == Whirl::Forward ? a : b;
  }
  const Eigen::Index ref = referenceRow(rows, shape);
  if (std::abs(shape(ref)) > 0.0) shape /= shape(ref);
  m.shape = shape;
  return m;
}

}  // namespace

StateSpace::StateSpace(Options o) : o_(o) {}
StateSpace::~StateSpace() = default;

const FeRotor& StateSpace::model(const DampedSystem& sys) const {
  const AssembledRotor& m = sys.rotor();
  std::ostringstream key;
  key.precision(17);
  key << &sys.element() << '|' << o_.elements_per_segment << '|';
  for (const SegmentSection& s : m.segments) key << s.length << ',' << s.EI << ',' << s.mu << ',' << s.rhoI << ',' << s.rhoJ << ';';
  for (const auto& b : m.bodies) key << b.station << ',' << b.mass << ',' << b.polar << ',' << b.transverse << ',' << b.cg_offset << ';';
  for (const auto& c : m.constraints) key << c.station << c.deflection << c.slope << ';';
  for (const auto& s : sys.supports()) {
    key << 'b' << s.station << ';';
    if (s.on_pedestal)
      key << 'p' << s.pedestal.mass << ',' << s.pedestal.k << ',' << s.pedestal.b << ',' << s.pedestal.inertia << ','
          << s.pedestal.k_theta << ',' << s.pedestal.b_theta << ';';
  }
  auto it = cache_.find(key.str());
  if (it == cache_.end()) it = cache_.emplace(key.str(), std::make_shared<FeRotor>(sys, o_.elements_per_segment)).first;
  return *it->second;
}

DampedSearchResult StateSpace::findModes(const DampedSystem& sys, const DampedWindow& win) const {
  const auto& g = win.grid;
  if (g.size() < 2 || !(g.front() > 0.0) || !(g.back() > g.front()))
    throw InputError("state_space: the window grid must be positive and increasing");
  Search search(sys, win, model(sys), o_);
  return search.run();
}

void register_into(Registry& registry) {
  ParamSchema s;
  s.integer("elements_per_segment", 2, "consistent-mass Euler-Bernoulli elements per segment", 1, 200);
  s.integer("max_shifts", 60, "shift-and-invert solves per window (or per grid stretch) before the search gives up", 1,
            10000);
  s.real("zeta_cover", 0.7, Quantity::Dimensionless, "the window is searched completely for eigenvalues with |zeta| up to this", 0.0, 0.99);
  registry.add<DampedEigenStrategy>(
      "state_space",
      "complex eigenvalues of a finite-element model of the same rotor and bearings (exact, banded shift-and-invert)",
      std::move(s), [](const ParamSet& p) {
        Options o;
        o.elements_per_segment = int(p.integer("elements_per_segment"));
        o.max_shifts = int(p.integer("max_shifts"));
        o.zeta_cover = p.real("zeta_cover");
        return std::make_unique<StateSpace>(o);
      });
}

}  // namespace whirl::plugins::state_space
