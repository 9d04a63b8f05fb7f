#include "whirl/rotor/DampedAnalysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <Eigen/Dense>

#include "whirl/core/Error.hpp"
#include "DampedText.hpp"
#include "whirl/core/Units.hpp"
#include "whirl/rotor/Pedestal.hpp"

namespace whirl {

namespace {

const Complex kI(0.0, 1.0);

int dofIndex(const std::vector<LateralActionDof>& dofs, int station, bool slope) {
  for (std::size_t i = 0; i < dofs.size(); ++i)
    if (dofs[i].station == station && dofs[i].slope == slope) return int(i);
  return -1;
}

using damped_text::hz;

}  // namespace

const char* problemName(WhirlProblem p) {
  switch (p) {
    case WhirlProblem::Forward: return "forward";
    case WhirlProblem::Backward: return "backward";
    case WhirlProblem::Coupled: return "coupled";
  }
  return "?";
}

// ----------------------------------------------------------------------------------------

LevelTwoDampedSystem::LevelTwoDampedSystem(const LevelTwo& l2, const ElementTransfer& element, double value,
                                           bool synchronous, WhirlProblem problem)
    : l2_(&l2), element_(&element), value_(value), synchronous_(synchronous), problem_(problem) {
  const auto& d = l2.levelOne().dofs();
  if (problem != WhirlProblem::Backward)
    for (const auto& a : d) dofs_.push_back({a.station, a.slope, Whirl::Forward});
  if (problem != WhirlProblem::Forward)
    for (const auto& a : d) dofs_.push_back({a.station, a.slope, Whirl::Backward});
  for (const auto& b : l2.bearings()) {
    DampedSupport s{b.station, b.bearing, b.name, nullptr, {}};
    if (const auto* p = dynamic_cast<const PedestalBearing*>(b.bearing)) {
      s.on_pedestal = &p->bearing();
      s.pedestal = p->pedestal();
    }
    supports_.push_back(s);
  }
}

LevelTwoDampedSystem LevelTwoDampedSystem::atSpeed(const LevelTwo& l2, const ElementTransfer& element, double spin,
                                                   WhirlProblem problem) {
  return LevelTwoDampedSystem(l2, element, spin, false, problem);
}

LevelTwoDampedSystem LevelTwoDampedSystem::onOrderLine(const LevelTwo& l2, const ElementTransfer& element,
                                                       double order, WhirlProblem problem) {
  if (!(order > 0.0)) throw InputError("damped system: the order of a synchronous line must be positive");
  return LevelTwoDampedSystem(l2, element, order, true, problem);
}

DampedImpedance LevelTwoDampedSystem::impedance(double nu) const {
  ++evaluations_;
  const LevelOnePoint p = l2_->levelOne().evaluate(spin(nu), nu);
  const Eigen::MatrixXcd Zw = l2_->whirlImpedance(p, false);
  const Eigen::Index n = Zw.rows() / 2;
  DampedImpedance out;
  auto times = [&out](const WideReal& w) {
    out.pole_factor *= w.mantissa;
    out.pole_factor.exponent += w.exponent;
  };
  if (problem_ == WhirlProblem::Forward) {
    out.Z = Zw.topLeftCorner(n, n);
    times(p.det_clamped[0]);
  } else if (problem_ == WhirlProblem::Backward) {
    out.Z = Zw.bottomRightCorner(n, n);
    times(p.det_clamped[1]);
  } else {
    out.Z = Zw;
    times(p.det_clamped[0]);
    times(p.det_clamped[1]);
  }
  return out;
}

std::vector<WhirlProblem> dampedProblems(const LevelTwo& l2, const std::vector<double>& grid,
                                         const std::function<double(double)>& spin_of_nu, bool forward,
                                         bool backward) {
  bool iso = true;
  for (double nu : grid) iso = iso && l2.isotropic(spin_of_nu(nu), nu);
  if (!iso) return {WhirlProblem::Coupled};
  std::vector<WhirlProblem> out;
  if (forward) out.push_back(WhirlProblem::Forward);
  if (backward) out.push_back(WhirlProblem::Backward);
  return out;
}

void shapeComponents(const LevelTwo& l2, const DampedSystem& system, const Eigen::VectorXcd& shape,
                     std::vector<Complex>& forward, std::vector<Complex>& backward) {
  const auto& d = l2.levelOne().dofs();
  forward.assign(d.size(), 0.0);
  backward.assign(d.size(), 0.0);
  const auto& rows = system.dofs();
  for (std::size_t r = 0; r < rows.size() && Eigen::Index(r) < shape.size(); ++r) {
    const int i = dofIndex(d, rows[r].station, rows[r].slope);
    if (i < 0) continue;
    (rows[r].sense == Whirl::Forward ? forward : backward)[std::size_t(i)] = shape(Eigen::Index(r));
  }
}

DampedModeRun dampedModes(const LevelTwo& l2, const ElementTransfer& element, const DampedEigenStrategy& strategy,
                          const DampedModeRequest& rq) {
  if (rq.windows.empty()) throw InputError("damped modes: no frequency window given");
  if (rq.points < 3) throw InputError("damped modes: at least 3 grid points per window are needed");
  if (!rq.window_points.empty() && rq.window_points.size() != rq.windows.size())
    throw InputError("damped modes: " + std::to_string(rq.window_points.size()) + " point counts for " +
                     std::to_string(rq.windows.size()) + " windows");
  for (int n : rq.window_points)
    if (n < 3) throw InputError("damped modes: at least 3 grid points per window are needed, got " + std::to_string(n));
  if (rq.modes < 1) throw InputError("damped modes: the number of modes sought per window must be >= 1");
  if (!rq.synchronous && rq.speeds.empty()) throw InputError("damped modes: no speed given");
  DampedModeRun run;
  const std::vector<double> speeds = rq.synchronous ? std::vector<double>{0.0} : rq.speeds;
  std::size_t done = 0;
  for (double spin : speeds) {
    for (std::size_t w = 0; w < rq.windows.size(); ++w) {
      const auto [lo, hi] = rq.windows[w];
      const int n = rq.window_points.empty() ? rq.points : rq.window_points[w];
      std::vector<double> grid = makeGrid(lo, hi, n, rq.spacing);
      if (rq.synchronous)
        for (double& g : grid) g *= rq.order;  // speed window -> frequency grid
      std::function<double(double)> spin_of = [&](double nu) { return rq.synchronous ? nu / rq.order : spin; };
      for (WhirlProblem pr : dampedProblems(l2, grid, spin_of, rq.forward, rq.backward)) {
        const LevelTwoDampedSystem sys = rq.synchronous
                                             ? LevelTwoDampedSystem::onOrderLine(l2, element, rq.order, pr)
                                             : LevelTwoDampedSystem::atSpeed(l2, element, spin, pr);
        DampedWindow win;
        win.grid = grid;
        win.modes = rq.modes;
        win.starts = rq.starts;
        win.record = rq.record;
        DampedSearchResult r = strategy.findModes(sys, win);
        screenDampedModes(r, rq.cap_modes ? rq.modes : std::numeric_limits<int>::max());
        run.evaluations += sys.evaluations();
        std::ostringstream prefix;
        if (!rq.synchronous) prefix << radPerSecToRpm(spin) << " rpm, ";
        prefix << "window " << w + 1 << " (" << hz(grid.front()) << " - " << hz(grid.back()) << "), "
               << problemName(pr) << ": ";
        for (const auto& msg : r.warnings) run.warnings.push_back(prefix.str() + msg);
        for (const auto& step : r.record) run.record.push_back({rq.synchronous ? 0.0 : spin, int(w), pr, step});
        for (auto& m : r.modes) {
          DampedModeResult res;
          res.mode = m;
          res.mode.spin = sys.spin(m.nu);
          res.problem = pr;
          res.window = int(w);
          res.dofs = l2.levelOne().dofs();
          shapeComponents(l2, sys, m.shape, res.forward, res.backward);
          for (std::size_t i = 0; i < res.forward.size(); ++i)
            res.orbits.push_back(orbitFromWhirl(res.forward[i], res.backward[i]));
          run.modes.push_back(std::move(res));
        }
      }
      if (rq.progress) rq.progress(++done, speeds.size() * rq.windows.size());
    }
  }
  return run;
}

// ----------------------------------------------------------------------------------------

void checkLoads(const LevelOne& l1, const std::vector<LateralLoad>& loads, const std::string& context) {
  checkLoads(l1.model(), loads, context);
}

void checkLoads(const RotorModel& model, const std::vector<LateralLoad>& loads, const std::string& context) {
  const auto d = lateralActionDofs(model);
  for (const auto& l : loads) {
    if (dofIndex(d, l.station, l.moment) >= 0) continue;
    std::string valid;
    for (const auto& a : d)
      if (a.slope == l.moment) valid += (valid.empty() ? "" : ", ") + std::to_string(a.station + 1);
    throw InputError(context + ": a lateral " + (l.moment ? "moment" : "force") + " at station " +
                     std::to_string(l.station + 1) + ", which has no lateral " + (l.moment ? "moment" : "force") +
                     " capability (no [[action]] with '" + (l.moment ? "moment" : "force") +
                     "' there); valid stations: " + (valid.empty() ? "(none)" : valid));
  }
}

std::vector<LateralLoad> unbalanceLoads(const std::vector<Unbalance>& u, double spin) {
  std::vector<LateralLoad> out;
  for (const auto& b : u) out.push_back({b.station, false, b.amount * spin * spin * std::polar(1.0, b.phase), 0.0});
  return out;
}

LateralLoad spaceFixedLoad(int station, bool moment, Complex x, Complex y) {
  LateralLoad l;
  l.station = station;
  l.moment = moment;
  whirlFromCartesian(x, y, l.forward, l.backward);
  return l;
}

ResponsePoint forcedResponse(const LevelTwo& l2, double spin, double nu, const std::vector<LateralLoad>& loads) {
  const LevelOne& l1 = l2.levelOne();
  const auto& d = l1.dofs();
  const Eigen::Index n = Eigen::Index(d.size());
  Eigen::VectorXcd F = Eigen::VectorXcd::Zero(2 * n);
  for (const auto& l : loads) {
    const int i = dofIndex(d, l.station, l.moment);
    if (i < 0) checkLoads(l1, {l}, "forced response");
    F(i) += l.forward;
    F(n + i) += l.backward;
  }
  const LevelOnePoint p = l1.evaluate(spin, nu);
  const Eigen::MatrixXcd Z = l2.whirlImpedance(p, false);
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(Z);
  const double rc = lu.rcond();
  if (!(rc > 1e-14)) {
    std::ostringstream o;
    o << "forced response at " << radPerSecToRpm(spin) << " rpm, " << hz(nu)
      << ": the damped impedance is singular (reciprocal condition " << rc
      << "): an undamped resonance lies exactly at this point; move the grid or add damping";
    throw NumericalError(o.str());
  }
  const Eigen::VectorXcd x = lu.solve(F);
  ResponsePoint r;
  r.spin = spin;
  r.nu = nu;
  r.dofs = d;
  for (Eigen::Index i = 0; i < n; ++i) {
    r.forward.push_back(x(i));
    r.backward.push_back(x(n + i));
    r.orbits.push_back(orbitFromWhirl(x(i), x(n + i)));
  }
  for (const auto& b : l2.bearings()) {
    const int i = dofIndex(d, b.station, false);
    if (i < 0) continue;
    const Complex a = x(i), bb = x(n + i);
    const Complex cx = a + bb, cy = -kI * a + kI * bb;
    const BearingCoefficients c = b.bearing->coefficients(spin, nu);
    const Matrix2cd Zb = c.K.cast<Complex>() + kI * nu * c.B.cast<Complex>();
    BearingForce f;
    f.name = b.name;
    f.station = b.station;
    f.fx = Zb(0, 0) * cx + Zb(0, 1) * cy;
    f.fy = Zb(1, 0) * cx + Zb(1, 1) * cy;
    Complex fa, fb;
    whirlFromCartesian(f.fx, f.fy, fa, fb);
    f.orbit = orbitFromWhirl(fa, fb);
    r.bearing_forces.push_back(f);
  }
  return r;
}

std::vector<StationResponse> responseAlongRotor(const LevelTwo& l2, const ResponsePoint& r) {
  const LevelOne& l1 = l2.levelOne();
  const Eigen::Index n = Eigen::Index(r.forward.size());
  auto along = [&](Whirl s, const std::vector<Complex>& comp) {
    Eigen::VectorXd re(n), im(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      re(i) = comp[std::size_t(i)].real();
      im(i) = comp[std::size_t(i)].imag();
    }
    const std::vector<double> a = l1.pointResponse(r.spin, r.nu, s, re);
    const std::vector<double> b = l1.pointResponse(r.spin, r.nu, s, im);
    std::vector<Complex> out(a.size());
    for (std::size_t k = 0; k < a.size(); ++k) out[k] = Complex(a[k], b[k]);
    return out;
  };
  const auto fw = along(Whirl::Forward, r.forward);
  const auto bw = along(Whirl::Backward, r.backward);
  const auto z = l1.model().stationPositions();
  std::vector<StationResponse> out;
  for (int st = 0; st < l1.model().stationCount(); ++st) {
    const std::size_t p = std::size_t(l1.system().stationPoint(st));
    StationResponse s;
    s.station = st;
    s.z = z[std::size_t(st)];
    s.w_forward = fw[2 * p];
    s.slope_forward = fw[2 * p + 1];
    s.w_backward = bw[2 * p];
    s.slope_backward = bw[2 * p + 1];
    s.deflection = orbitFromWhirl(s.w_forward, s.w_backward);
    s.slope = orbitFromWhirl(s.slope_forward, s.slope_backward);
    out.push_back(s);
  }
  return out;
}

namespace {

/// Brent's minimiser (golden section with parabolic steps) of f on [a, b].
template <class F>
double brentMinimum(F&& f, double a, double b, double rtol, int max_iter = 100) {
  const double g = 0.3819660112501051;
  double x = a + g * (b - a), w = x, v = x;
  double fx = f(x), fw = fx, fv = fx;
  double d = 0.0, e = 0.0;
  for (int it = 0; it < max_iter; ++it) {
    const double m = 0.5 * (a + b);
    const double tol = rtol * std::fabs(x) + 1e-300, t2 = 2.0 * tol;
    if (std::fabs(x - m) <= t2 - 0.5 * (b - a)) break;
    bool golden = true;
    if (std::fabs(e) > tol) {
      const double r = (x - w) * (fx - fv);
      double q = (x - v) * (fx - fw);
      double p = (x - v) * q - (x - w) * r;
      q = 2.0 * (q - r);
      if (q > 0.0) p = -p;
      q = std::fabs(q);
      if (std::fabs(p) < std::fabs(0.5 * q * e) && p > q * (a - x) && p < q * (b - x)) {
        e = d;
        d = p / q;
        const double u = x + d;
        if (u - a < t2 || b - u < t2) d = x < m ? tol : -tol;
        golden = false;
      }
    }
    if (golden) {
      e = (x < m ? b : a) - x;
      d = g * e;
    }
    const double u = std::fabs(d) >= tol ? x + d : x + (d > 0 ? tol : -tol);
    const double fu = f(u);
    if (fu <= fx) {
      (u < x ? b : a) = x;
      v = w, fv = fw, w = x, fw = fx, x = u, fx = fu;
    } else {
      (u < x ? a : b) = u;
      if (fu <= fw || w == x) {
        v = w, fv = fw, w = u, fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u, fv = fu;
      }
    }
  }
  return x;
}

}  // namespace

std::vector<ResponsePeak> responsePeaks(const std::vector<double>& t, const std::vector<ResponsePoint>& sweep,
                                        const std::function<ResponsePoint(double)>& evaluate, double tolerance) {
  std::vector<ResponsePeak> out;
  if (sweep.size() < 3) return out;
  const std::size_t ndof = sweep.front().orbits.size();
  for (std::size_t d = 0; d < ndof; ++d) {
    for (std::size_t k = 1; k + 1 < sweep.size(); ++k) {
      const double a0 = sweep[k - 1].orbits[d].major, a1 = sweep[k].orbits[d].major, a2 = sweep[k + 1].orbits[d].major;
      if (!(a1 > a0 && a1 >= a2) || a1 == 0.0) continue;
      auto neg = [&](double x) { return -evaluate(x).orbits[d].major; };
      const double at = brentMinimum(neg, t[k - 1], t[k + 1], tolerance);
      ResponsePeak p;
      p.dof = int(d);
      p.at = at;
      p.grid_index = int(k);
      p.response = evaluate(at);
      p.amplitude = p.response.orbits[d].major;
      if (p.amplitude < a1) {  // the refinement must not lose the grid maximum
        p.at = t[k];
        p.response = sweep[k];
        p.amplitude = a1;
      }
      out.push_back(std::move(p));
    }
  }
  return out;
}

}  // namespace whirl
