#include "CvodeIntegrator.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <type_traits>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "whirl/core/Error.hpp"

namespace whirl::plugins::cvode {

namespace {

// ---- RAII handles (declared in this order, destroyed in reverse: mem, LS, A, y, ctx) ----
struct ContextFree {
  void operator()(SUNContext c) const { SUNContext_Free(&c); }
};
struct VectorFree {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct MatrixFree {
  void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
struct SolverFree {
  void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
};
struct MemoryFree {
  void operator()(void* m) const { CVodeFree(&m); }
};
using Context = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextFree>;
using Vector = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorFree>;
using Matrix = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixFree>;
using Solver = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, SolverFree>;
using Memory = std::unique_ptr<void, MemoryFree>;

/// What the C callbacks see through user_data.
struct Callback {
  const OdeSystem* system = nullptr;
  int n = 0;
  std::string failure;  ///< exception text from rhs/jacobian, or CVODE's last error message
};

int rhsTrampoline(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
  auto* cb = static_cast<Callback*>(user_data);
  try {
    const Eigen::Map<const Eigen::VectorXd> yv(N_VGetArrayPointer(y), cb->n);
    Eigen::Map<Eigen::VectorXd> dv(N_VGetArrayPointer(ydot), cb->n);
    cb->system->rhs(t, yv, dv);
    return dv.allFinite() ? 0 : 1;  // > 0: recoverable, CVODE retries with a smaller step
  } catch (const std::exception& e) {
    cb->failure = std::string("right-hand side threw: ") + e.what();
  } catch (...) {
    cb->failure = "right-hand side threw an unknown exception";
  }
  return -1;
}

int jacobianTrampoline(sunrealtype t, N_Vector y, N_Vector, SUNMatrix J, void* user_data, N_Vector, N_Vector,
                       N_Vector) {
  auto* cb = static_cast<Callback*>(user_data);
  try {
    const Eigen::Map<const Eigen::VectorXd> yv(N_VGetArrayPointer(y), cb->n);
    Eigen::Map<Eigen::MatrixXd> Jm(SUNDenseMatrix_Data(J), cb->n, cb->n);  // column-major
    if (!cb->system->jacobian(t, yv, Jm)) {
      cb->failure = "the system stopped providing its Jacobian";
      return -1;
    }
    return 0;
  } catch (const std::exception& e) {
    cb->failure = std::string("Jacobian threw: ") + e.what();
  } catch (...) {
    cb->failure = "Jacobian threw an unknown exception";
  }
  return -1;
}

void errorHandler(int, const char* module, const char* function, char* msg, void* user_data) {
  auto* cb = static_cast<Callback*>(user_data);
  if (cb->failure.empty()) cb->failure = std::string(module) + "/" + function + ": " + msg;
}

void check(int flag, const char* call) {
  if (flag < 0) throw NumericalError(std::string("cvode: ") + call + " failed (flag " + std::to_string(flag) + ")");
}
template <class P> P checked(P p, const char* call) {
  if (!p) throw NumericalError(std::string("cvode: ") + call + " returned no object (out of memory?)");
  return p;
}

struct Stats {
  long steps = 0, rhs = 0, jac = 0, etf = 0;
};

void addStats(void* mem, Stats& s) {
  long v = 0;
  CVodeGetNumSteps(mem, &v);
  s.steps += v;
  CVodeGetNumRhsEvals(mem, &v);
  s.rhs += v;
  CVodeGetNumLinRhsEvals(mem, &v);
  s.rhs += v;
  CVodeGetNumJacEvals(mem, &v);
  s.jac += v;
  CVodeGetNumErrTestFails(mem, &v);
  s.etf += v;
}

/// InputError unless the state has the system's n entries and is finite, and the output times
/// are finite and increase from t0.
void checkInputs(int n, double t0, const std::vector<double>& times, const Eigen::Ref<Eigen::VectorXd>& y) {
  if (n <= 0 || y.size() != n)
    throw InputError("cvode: the state has " + std::to_string(y.size()) + " entries, the system " + std::to_string(n));
  if (!y.allFinite()) throw InputError("cvode: the initial state is not finite");
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double prev = i == 0 ? t0 : times[i - 1];
    if (!std::isfinite(times[i]) || !(times[i] > prev)) {
      std::ostringstream os;
      os.precision(15);
      os << "cvode: output time " << i + 1 << " (" << times[i] << " s) must be finite and after " << prev << " s";
      throw InputError(os.str());
    }
  }
}

/// The system's breakpoints strictly between t0 and t_last, sorted, without repeats.
std::vector<double> interiorBreakpoints(const OdeSystem& system, double t0, double t_last) {
  std::vector<double> bps;
  for (double b : system.breakpoints())
    if (b > t0 && b < t_last) bps.push_back(b);
  std::sort(bps.begin(), bps.end());
  bps.erase(std::unique(bps.begin(), bps.end()), bps.end());
  return bps;
}

/// One CVODE instance and the SUNDIALS objects it uses (destroyed in reverse: mem, LS, A, y, ctx).
struct Session {
  Context ctx;
  Vector y;
  Matrix A;
  Solver LS;
  Memory mem;
};

/// A CVODE instance for `system` from (t0, y): the options' method, tolerances and step
/// limits, the dense linear solver, and the system's Jacobian if it offers one and the options
/// want it. The callbacks see `cb`.
Session openSession(const OdeSystem& system, double t0, const Eigen::Ref<Eigen::VectorXd>& y, const CvodeOptions& opt,
                    Callback& cb) {
  const int n = cb.n;
  Session s;
  SUNContext raw_ctx = nullptr;
  check(SUNContext_Create(nullptr, &raw_ctx), "SUNContext_Create");
  s.ctx.reset(raw_ctx);
  s.y.reset(checked(N_VNew_Serial(n, s.ctx.get()), "N_VNew_Serial"));
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(s.y.get()), n) = y;
  s.A.reset(checked(SUNDenseMatrix(n, n, s.ctx.get()), "SUNDenseMatrix"));
  s.LS.reset(checked(SUNLinSol_Dense(s.y.get(), s.A.get(), s.ctx.get()), "SUNLinSol_Dense"));
  s.mem.reset(
      checked(CVodeCreate(opt.method == CvodeOptions::Method::Bdf ? CV_BDF : CV_ADAMS, s.ctx.get()), "CVodeCreate"));
  void* m = s.mem.get();
  check(CVodeSetErrHandlerFn(m, errorHandler, &cb), "CVodeSetErrHandlerFn");
  check(CVodeInit(m, rhsTrampoline, t0, s.y.get()), "CVodeInit");
  check(CVodeSetUserData(m, &cb), "CVodeSetUserData");
  check(CVodeSStolerances(m, opt.rtol, opt.atol), "CVodeSStolerances");
  check(CVodeSetLinearSolver(m, s.LS.get(), s.A.get()), "CVodeSetLinearSolver");
  {
    // probe whether the system offers its Jacobian
    Eigen::MatrixXd J(n, n);
    if (opt.exact_jacobian && system.jacobian(t0, y, J)) check(CVodeSetJacFn(m, jacobianTrampoline), "CVodeSetJacFn");
  }
  check(CVodeSetMaxNumSteps(m, opt.max_steps), "CVodeSetMaxNumSteps");
  if (opt.max_order > 0) check(CVodeSetMaxOrd(m, opt.max_order), "CVodeSetMaxOrd");
  if (opt.max_step > 0.0) check(CVodeSetMaxStep(m, opt.max_step), "CVodeSetMaxStep");
  if (opt.initial_step > 0.0) check(CVodeSetInitStep(m, opt.initial_step), "CVodeSetInitStep");
  return s;
}

/// Marches a CVODE instance through the output times. It never steps across a breakpoint:
/// the stop time is the next one, where CVODE is re-initialised (a discontinuity demands it).
class March {
 public:
  March(void* mem, N_Vector y, const Callback& cb, std::vector<double> breakpoints, double t0, double t_last)
      : m_(mem), y_(y), cb_(cb), bps_(std::move(breakpoints)), t_last_(t_last), t_now_(t0) {
    check(CVodeSetStopTime(m_, pieceEnd()), "CVodeSetStopTime");
  }

  /// Integrates to the output time tout, through (and restarting at) the breakpoints before
  /// it; NumericalError if CVODE fails or returns elsewhere.
  void to(double tout) {
    while (next_bp_ < bps_.size() && tout > bps_[next_bp_]) restartAtNextBreakpoint();
    // an output time within rounding of a breakpoint just reached is that point
    const double eps = 1e-13 * std::max(1.0, std::fabs(tout));
    if (tout - t_now_ > eps) advance(tout);
    if (std::fabs(t_now_ - tout) > std::max(eps, 1e-12 * std::max(1.0, std::fabs(tout)))) {
      std::ostringstream os;
      os.precision(15);
      os << "cvode: returned at t = " << t_now_ << " s instead of the output time " << tout << " s";
      throw NumericalError(os.str());
    }
  }

  /// The counters so far (with the pieces closed at breakpoints) and the restarts.
  Stats& stats() { return stats_; }
  long restarts() const { return restarts_; }

 private:
  double pieceEnd() const { return next_bp_ < bps_.size() ? bps_[next_bp_] : t_last_; }

  /// One CVODE call toward target (it stops at the stop time at the latest).
  void advance(double target) {
    double tret = t_now_;
    const int flag = CVode(m_, target, y_, &tret, CV_NORMAL);
    if (flag < 0) {
      std::ostringstream os;
      os.precision(12);
      os << "cvode: integration failed at t = " << tret << " s while advancing to " << target << " s (flag " << flag
         << "): " << (cb_.failure.empty() ? std::string("no message") : cb_.failure);
      throw NumericalError(os.str());
    }
    t_now_ = tret;
  }

  /// Integrates to the next breakpoint and re-initialises there, with the following stop time.
  void restartAtNextBreakpoint() {
    const double bp = bps_[next_bp_];
    if (t_now_ < bp) advance(bp);
    addStats(m_, stats_);
    check(CVodeReInit(m_, bp, y_), "CVodeReInit");
    ++restarts_;
    ++next_bp_;
    check(CVodeSetStopTime(m_, pieceEnd()), "CVodeSetStopTime");
  }

  void* m_;
  N_Vector y_;
  const Callback& cb_;
  std::vector<double> bps_;
  double t_last_, t_now_;
  std::size_t next_bp_ = 0;
  Stats stats_;
  long restarts_ = 0;
};

}  // namespace

IntegrationReport CvodeIntegrator::integrate(const OdeSystem& system, double t0, const std::vector<double>& times,
                                             Eigen::Ref<Eigen::VectorXd> y,
                                             const std::function<void(double, const Eigen::VectorXd&)>& observe) const {
  const int n = system.size();
  checkInputs(n, t0, times, y);
  if (times.empty()) return {};
  std::vector<double> bps = interiorBreakpoints(system, t0, times.back());

  Callback cb;
  cb.system = &system;
  cb.n = n;
  const Session s = openSession(system, t0, y, opt_, cb);
  IntegrationReport report;
  Eigen::VectorXd out(n);
  March march(s.mem.get(), s.y.get(), cb, std::move(bps), t0, times.back());
  for (double tout : times) {
    march.to(tout);
    out = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(s.y.get()), n);
    observe(tout, out);
  }
  Stats& stats = march.stats();
  addStats(s.mem.get(), stats);
  y = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(s.y.get()), n);
  report.restarts = march.restarts();
  report.steps = stats.steps;
  report.rhs_evaluations = stats.rhs;
  report.jacobian_evaluations = stats.jac;
  report.error_test_failures = stats.etf;
  return report;
}

void register_into(Registry& registry) {
  ParamSchema s;
  s.text("lmm", "bdf", {"bdf", "adams"},
         "linear multistep method: bdf (orders 1-5, stiff) or adams (Adams-Moulton, orders 1-12, non-stiff)");
  s.real("rtol", 1e-8, Quantity::Dimensionless, "relative tolerance of the local error test", 1e-14, 1e-2);
  s.real("atol", 1e-12, Quantity::Dimensionless,
         "absolute tolerance of every state component, in the state's SI units (m, m/s, rad, rad/s)", 1e-30, 1.0);
  s.integer("max_steps", 1000000, "internal steps allowed between two output times", 1, 1000000000);
  s.integer("max_order", 0, "largest method order (0: 5 for bdf, 12 for adams)", 0, 12);
  s.real("max_step", 0.0, Quantity::Time, "largest internal step [s] (0: unlimited)", 0.0);
  s.real("initial_step", 0.0, Quantity::Time, "first internal step [s] (0: CVODE's estimate)", 0.0);
  s.text("jacobian", "exact", {"exact", "difference"},
         "exact: the system's Jacobian when it offers one; difference: CVODE's difference quotients");
  registry.add<TimeIntegrator>(
      "cvode", "SUNDIALS CVODE: variable-order BDF or Adams, dense Newton, stops and restarts at breakpoints",
      std::move(s), [](const ParamSet& p) {
        CvodeOptions o;
        o.method = p.text("lmm") == "adams" ? CvodeOptions::Method::Adams : CvodeOptions::Method::Bdf;
        o.rtol = p.real("rtol");
        o.atol = p.real("atol");
        o.max_steps = p.integer("max_steps");
        o.max_order = int(p.integer("max_order"));
        if (o.method == CvodeOptions::Method::Bdf && o.max_order > 5)
          throw InputError("cvode: max_order = " + std::to_string(o.max_order) + " is invalid for bdf; valid: 0..5");
        o.max_step = p.real("max_step");
        o.initial_step = p.real("initial_step");
        o.exact_jacobian = p.text("jacobian") == "exact";
        return std::make_unique<CvodeIntegrator>(o);
      });
}

}  // namespace whirl::plugins::cvode
