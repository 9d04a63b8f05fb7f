// The guards of the plugin interfaces (whirl/plugin/Guard.hpp): every call into a plugin runs
// inside a handler that names the plugin, its file and the place; cheap checks of what it
// returns. Only the error path builds strings. (~490 lines: one small guard class per plugin
// interface, six in all, sharing one handler and one set of value checks; splitting them by
// interface would repeat those; split when an interface's guard grows past a screen.)
#include "whirl/plugin/Guard.hpp"

#include <cxxabi.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <limits>
#include <mutex>
#include <typeinfo>

#include "whirl/analysis/Analysis.hpp"
#include "whirl/bearing/BearingImpedance.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/core/NumberText.hpp"
#include "whirl/core/Units.hpp"
#include "whirl/element/ElementTransfer.hpp"
#include "whirl/search/DampedEigenStrategy.hpp"
#include "whirl/search/EigenStrategy.hpp"
#include "whirl/time/TimeIntegrator.hpp"

namespace whirl {

std::string PluginSite::plugin() const { return "plugin " + key + " (" + source + ")"; }

namespace guard {

namespace {

/// The errors that only pass through a plugin: those a guard raised (they name their place)
/// and those a kernel callback raised. A few recent ones, shared by every thread (a plugin
/// may hand an exception to another thread); touched only on the error path.
class PassingErrors {
 public:
  void mark(std::exception_ptr p) {
    std::lock_guard<std::mutex> lock(mutex_);
    slots_[next_] = std::move(p);
    next_ = (next_ + 1) % slots_.size();
  }
  bool marked(const std::exception_ptr& p) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& s : slots_)
      if (s && s == p) return true;
    return false;
  }

 private:
  std::mutex mutex_;
  std::array<std::exception_ptr, 16> slots_;
  std::size_t next_ = 0;
};

PassingErrors& passing() {
  static PassingErrors p;
  return p;
}

template <class E> [[noreturn]] void throwMarked(const std::string& what) {
  std::exception_ptr p = std::make_exception_ptr(E(what));
  passing().mark(p);
  std::rethrow_exception(p);
}

std::string demangled(const char* name) {
  int status = 0;
  char* d = abi::__cxa_demangle(name, nullptr, nullptr, &status);
  std::string out = status == 0 && d ? d : name;
  std::free(d);
  return out;
}

}  // namespace

void passThrough() {
  passing().mark(std::current_exception());
  throw;
}

void rethrowFromPlugin(const std::string& where) {
  if (passing().marked(std::current_exception())) throw;
  try {
    throw;
  } catch (const InputError& e) {
    throwMarked<InputError>(where + ": " + e.what());
  } catch (const NumericalError& e) {
    throwMarked<NumericalError>(where + ": " + e.what());
  } catch (const PluginError& e) {
    throwMarked<PluginError>(where + ": " + e.what());
  } catch (const Error& e) {
    throwMarked<Error>(where + ": " + e.what());
  } catch (const std::exception& e) {
    throwMarked<PluginError>(where + ": threw " + demangled(typeid(e).name()) + ": " + e.what());
  } catch (...) {
    const std::type_info* t = abi::__cxa_current_exception_type();
    throwMarked<PluginError>(where + ": threw a non-standard exception" +
                             (t ? " of type " + demangled(t->name()) : std::string()) +
                             " (not derived from std::exception)");
  }
}

}  // namespace guard

namespace {

std::string rpm(double spin) { return significant(radPerSecToRpm(spin)) + " rpm"; }
std::string hz(double nu) { return significant(radPerSecToHz(nu)) + " Hz"; }

/// "plugin KEY (FILE) at bearing NAME" / "plugin KEY (FILE) (CONTEXT)"
std::string placeOf(const PluginSite& s) {
  if (!s.object.empty()) return s.plugin() + " at " + s.object;
  return s.plugin() + (s.context.empty() ? "" : " (" + s.context + ")");
}

// The value checks of the hot calls (a bearing's 16 coefficients, a 4x4 transfer matrix) on
// pairs of doubles (GCC/Clang vector extension: SSE2 on x86-64): x - x is 0 for a finite x and
// nan for inf or nan, and a sum keeps a nan, so one subtraction and one addition per pair and a
// single branch at the end (some 25 instructions for 16 values, against some 65 for the scalar
// loop of comparisons).
using Pair = double __attribute__((vector_size(16)));
using PairMask = long long __attribute__((vector_size(16)));

/// The sum over the N (a power of two >= 2) values at v of x - x, pairwise (a tree: no long
/// chain of dependent additions): +-0 if every value is finite, nan otherwise.
template <int N> Pair finiteSum(const double* v) {
  static_assert(N >= 2 && (N & (N - 1)) == 0, "values are checked in pairs, a power of two");
  Pair d[N / 2];
  for (int i = 0; i < N / 2; ++i) {
    Pair x;
    std::memcpy(&x, v + 2 * i, sizeof x);
    d[i] = x - x;
  }
  for (int w = N / 2; w > 1; w /= 2)
    for (int i = 0; i < w / 2; ++i) d[i] = d[2 * i] + d[2 * i + 1];
  return d[0];
}

/// Sets lanes of `bad` for the non-zero values among the N (even) values at v.
template <int N> void markNonZero(const double* v, PairMask& bad) {
  static_assert(N % 2 == 0, "values are checked in pairs");
  const Pair zero = {0.0, 0.0};
  for (int i = 0; i < N; i += 2) {
    Pair x;
    std::memcpy(&x, v + i, sizeof x);
    bad |= x != zero;
  }
}

inline bool clear(const PairMask& bad) { return (bad[0] | bad[1]) == 0; }
inline bool finite(const Pair& sum) { return sum[0] + sum[1] == 0.0; }

/// True if every one of the N values at v is finite.
template <int N> bool allFinite(const double* v) { return finite(finiteSum<N>(v)); }

/// Name of entry (row r, column c) of a 2x2 block: "xy" = row x, column y.
std::string entryName(int r, int c) { return std::string(1, "xy"[r]) + "xy"[c]; }

// ---------------------------------------------------------------------------------------------
class GuardedBearing final : public BearingImpedance {
 public:
  GuardedBearing(std::unique_ptr<BearingImpedance> impl, PluginSite site) : impl_(std::move(impl)), site_(std::move(site)) {
    angular_ = guard::call([&] { return impl_->hasAngularCoefficients(); },
                           [&] { return placeOf(site_) + ", in hasAngularCoefficients()"; });
  }

  BearingCoefficients coefficients(double spin, double nu) const override {
    BearingCoefficients c = guard::call([&] { return impl_->coefficients(spin, nu); }, [&] { return at(spin, nu); });
    // one check of the whole struct (4 fixed 2x2 blocks), the angular ones also zero unless declared
    // the angular blocks of a bearing without them must be zero, which implies finite
    Pair sum = finiteSum<4>(c.K.data()) + finiteSum<4>(c.B.data());
    bool ok;
    if (angular_) {
      sum += finiteSum<4>(c.K_angular.data()) + finiteSum<4>(c.B_angular.data());
      ok = finite(sum);
    } else {
      PairMask nonzero = {0, 0};
      markNonZero<4>(c.K_angular.data(), nonzero);
      markNonZero<4>(c.B_angular.data(), nonzero);
      ok = finite(sum) & clear(nonzero);
    }
    if (!ok) reject(c, spin, nu);
    return c;
  }

  bool hasAngularCoefficients() const override { return angular_; }

 private:
  std::string at(double spin, double nu) const { return placeOf(site_) + ", Ω = " + rpm(spin) + ", ν = " + hz(nu); }

  [[noreturn]] void reject(const BearingCoefficients& c, double spin, double nu) const {
    const std::pair<const char*, const Matrix2d*> blocks[4] = {
        {"K", &c.K}, {"B", &c.B}, {"K_angular_", &c.K_angular}, {"B_angular_", &c.B_angular}};
    for (const auto& [name, m] : blocks)
      for (int r = 0; r < 2; ++r)
        for (int col = 0; col < 2; ++col)
          if (!std::isfinite((*m)(r, col)))
            throw PluginError(at(spin, nu) + ": returned non-finite " + name + entryName(r, col) + " = " +
                              significant((*m)(r, col)) + " (a bearing returns finite coefficients or throws)");
    for (int b = 2; b < 4; ++b)
      for (int r = 0; r < 2; ++r)
        for (int col = 0; col < 2; ++col)
          if ((*blocks[b].second)(r, col) != 0.0)
            throw PluginError(at(spin, nu) + ": returned " + blocks[b].first + entryName(r, col) + " = " +
                              significant((*blocks[b].second)(r, col)) +
                              " although it declares no angular coefficients (hasAngularCoefficients() is false)");
    throw PluginError(at(spin, nu) + ": returned coefficients the kernel cannot use");
  }

  std::unique_ptr<BearingImpedance> impl_;
  PluginSite site_;
  bool angular_ = false;
};

// ---------------------------------------------------------------------------------------------
class GuardedElement final : public ElementTransfer {
 public:
  GuardedElement(std::unique_ptr<ElementTransfer> impl, PluginSite site) : impl_(std::move(impl)), site_(std::move(site)) {}

  int pieces(const SegmentSection& s, double nu_max) const override {
    const int n = guard::call([&] { return impl_->pieces(s, nu_max); }, [&] { return in("pieces", s) + " up to " + hz(nu_max); });
    if (n < 1)
      throw PluginError(in("pieces", s) + " up to " + hz(nu_max) + ": returned " + std::to_string(n) +
                        " pieces (valid: 1.." + std::to_string(kMaxPiecesPerSegment + 1) + ")");
    return n;
  }

  Matrix4d lateralTransfer(const SegmentSection& s, double piece_length, const WhirlPoint& at) const override {
    Matrix4d F = guard::call([&] { return impl_->lateralTransfer(s, piece_length, at); },
                             [&] { return lateral(s, piece_length, at); });
    if (!allFinite<16>(F.data())) nonFinite(lateral(s, piece_length, at), "transfer matrix", F.data(), 16);
    return F;
  }

  Matrix2d torsionalTransfer(const SegmentSection& s, double piece_length, double nu) const override {
    Matrix2d F = guard::call([&] { return impl_->torsionalTransfer(s, piece_length, nu); },
                             [&] { return torsional(s, piece_length, nu); });
    if (!allFinite<4>(F.data())) nonFinite(torsional(s, piece_length, nu), "transfer matrix", F.data(), 4);
    return F;
  }

  EndInertia endInertia(const SegmentSection& s) const override {
    const EndInertia e = guard::call([&] { return impl_->endInertia(s); }, [&] { return in("endInertia", s); });
    const double v[3] = {e.mass, e.transverse, e.polar};
    if (!(std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2])))
      nonFinite(in("endInertia", s), "end inertia (mass, transverse, polar)", v, 3);
    return e;
  }

 private:
  std::string in(const char* call, const SegmentSection& s) const {
    return placeOf(site_) + " in " + call + " of a segment " + significant(s.length) + " m long";
  }
  std::string lateral(const SegmentSection& s, double L, const WhirlPoint& at) const {
    return in("lateralTransfer", s) + " (piece " + significant(L) + " m), Ω = " + rpm(at.spin) + ", ν = " + hz(at.nu) +
           ", " + name(at.sense) + " whirl";
  }
  std::string torsional(const SegmentSection& s, double L, double nu) const {
    return in("torsionalTransfer", s) + " (piece " + significant(L) + " m), ν = " + hz(nu);
  }
  [[noreturn]] static void nonFinite(const std::string& where, const char* what, const double* v, int n) {
    int i = 0;
    while (i < n && std::isfinite(v[i])) ++i;
    throw PluginError(where + ": returned a non-finite " + what + " (entry " + std::to_string(i + 1) + " = " +
                      significant(i < n ? v[i] : 0.0) + ")");
  }

  std::unique_ptr<ElementTransfer> impl_;
  PluginSite site_;
};

// ---------------------------------------------------------------------------------------------
/// The kernel's characteristic function as a search plugin sees it: what it throws passes
/// through the plugin's guard unchanged.
class PassingFunction final : public CharacteristicFunction {
 public:
  explicit PassingFunction(const CharacteristicFunction& f) : f_(f) {}
  WideReal value(double x) const override {
    try {
      return f_.value(x);
    } catch (...) {
      guard::passThrough();
    }
  }
  std::optional<RootCount> rootsBelow(double x) const override {
    try {
      return f_.rootsBelow(x);
    } catch (...) {
      guard::passThrough();
    }
  }

 private:
  const CharacteristicFunction& f_;
};

class GuardedSearch final : public EigenStrategy {
 public:
  GuardedSearch(std::unique_ptr<EigenStrategy> impl, PluginSite site) : impl_(std::move(impl)), site_(std::move(site)) {}

  SearchResult findRoots(const CharacteristicFunction& f, const std::vector<double>& grid) const override {
    const PassingFunction passing(f);
    SearchResult r = guard::call([&] { return impl_->findRoots(passing, grid); }, [&] { return where(grid); });
    for (const Root& root : r.roots)
      if (!std::isfinite(root.x) || std::isnan(root.error_estimate))
        throw PluginError(where(grid) + ": returned a root x = " + significant(root.x) + " with error estimate " +
                          significant(root.error_estimate) + " (roots must be finite)");
    return r;
  }

 private:
  std::string where(const std::vector<double>& grid) const {
    std::string w = placeOf(site_) + " in findRoots";
    if (!grid.empty())
      w += " on [" + significant(grid.front()) + ", " + significant(grid.back()) + "] rad/s (" + std::to_string(grid.size()) +
           " grid points)";
    return w;
  }

  std::unique_ptr<EigenStrategy> impl_;
  PluginSite site_;
};

// ---------------------------------------------------------------------------------------------
/// The kernel's damped system as a damped strategy sees it (errors pass through unchanged).
class PassingDampedSystem final : public DampedSystem {
 public:
  explicit PassingDampedSystem(const DampedSystem& s) : s_(s) {}
  const std::vector<DampedDof>& dofs() const override { return s_.dofs(); }
  DampedImpedance impedance(double nu) const override {
    try {
      return s_.impedance(nu);
    } catch (...) {
      guard::passThrough();
    }
  }
  double spin(double nu) const override {
    try {
      return s_.spin(nu);
    } catch (...) {
      guard::passThrough();
    }
  }
  bool synchronous() const override { return s_.synchronous(); }
  const AssembledRotor& rotor() const override { return s_.rotor(); }
  const ElementTransfer& element() const override { return s_.element(); }
  const std::vector<DampedSupport>& supports() const override { return s_.supports(); }

 private:
  const DampedSystem& s_;
};

class GuardedDamped final : public DampedEigenStrategy {
 public:
  GuardedDamped(std::unique_ptr<DampedEigenStrategy> impl, PluginSite site) : impl_(std::move(impl)), site_(std::move(site)) {}

  DampedSearchResult findModes(const DampedSystem& system, const DampedWindow& window) const override {
    const PassingDampedSystem passing(system);
    DampedSearchResult r =
        guard::call([&] { return impl_->findModes(passing, window); }, [&] { return where(window); });
    for (const DampedMode& m : r.modes)
      if (!std::isfinite(m.nu) || !std::isfinite(m.zeta))
        throw PluginError(where(window) + ": returned a mode with ν = " + hz(m.nu) + ", ζ = " + significant(m.zeta) +
                          " (modes must be finite)");
    return r;
  }

 private:
  std::string where(const DampedWindow& w) const {
    std::string s = placeOf(site_) + " in findModes";
    if (!w.grid.empty()) s += ", ν = " + hz(w.grid.front()) + " .. " + hz(w.grid.back());
    return s;
  }

  std::unique_ptr<DampedEigenStrategy> impl_;
  PluginSite site_;
};

// ---------------------------------------------------------------------------------------------
/// The kernel's ODE system as an integrator sees it (errors pass through unchanged).
class PassingOde final : public OdeSystem {
 public:
  explicit PassingOde(const OdeSystem& s) : s_(s) {}
  int size() const override { return s_.size(); }
  void rhs(double t, const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> dydt) const override {
    try {
      s_.rhs(t, y, dydt);
    } catch (...) {
      guard::passThrough();
    }
  }
  std::vector<double> breakpoints() const override { return s_.breakpoints(); }
  bool jacobian(double t, const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::MatrixXd> J) const override {
    try {
      return s_.jacobian(t, y, J);
    } catch (...) {
      guard::passThrough();
    }
  }

 private:
  const OdeSystem& s_;
};

class GuardedIntegrator final : public TimeIntegrator {
 public:
  GuardedIntegrator(std::unique_ptr<TimeIntegrator> impl, PluginSite site) : impl_(std::move(impl)), site_(std::move(site)) {}

  IntegrationReport integrate(const OdeSystem& system, double t0, const std::vector<double>& output_times,
                              Eigen::Ref<Eigen::VectorXd> y,
                              const std::function<void(double, const Eigen::VectorXd&)>& observe) const override {
    const PassingOde passing(system);
    auto where = [&] {
      return placeOf(site_) + " in integrate from t = " + significant(t0) + " s" +
             (output_times.empty() ? std::string() : " to " + significant(output_times.back()) + " s");
    };
    const std::function<void(double, const Eigen::VectorXd&)> checked = [&](double t, const Eigen::VectorXd& state) {
      try {
        for (Eigen::Index i = 0; i < state.size(); ++i)
          if (!std::isfinite(state(i)))
            throw PluginError(where() + ": reached a non-finite state at t = " + significant(t) + " s (component " +
                              std::to_string(i + 1) + " = " + significant(state(i)) + ")");
        observe(t, state);
      } catch (...) {
        guard::passThrough();
      }
    };
    return guard::call([&] { return impl_->integrate(passing, t0, output_times, y, checked); }, where);
  }

 private:
  std::unique_ptr<TimeIntegrator> impl_;
  PluginSite site_;
};

// ---------------------------------------------------------------------------------------------
class GuardedAnalysis final : public Analysis {
 public:
  GuardedAnalysis(std::unique_ptr<Analysis> impl, PluginSite site) : impl_(std::move(impl)), site_(std::move(site)) {}

  void prepare(AnalysisSystem& system, const std::string& instance) override {
    guard::call([&] { impl_->prepare(system, instance); }, [&] { return where(instance, "prepare"); });
    instance_ = instance;
  }
  Results run(const AnalysisSystem& system, Progress& progress) const override {
    return guard::call([&] { return impl_->run(system, progress); }, [&] { return where(instance_, "run"); });
  }

 private:
  std::string where(const std::string& instance, const char* call) const {
    return site_.plugin() + " in analysis " + (instance.empty() ? site_.key : instance) + " (" + call + ")";
  }

  std::unique_ptr<Analysis> impl_;
  PluginSite site_;
  std::string instance_;
};

template <class Guarded, class I> std::unique_ptr<I> wrap(std::unique_ptr<I> made, PluginSite site) {
  if (!made)
    throw PluginError((site.context.empty() ? "" : site.context + ": ") + site.plugin() + ": its factory returned no " +
                      site.kind + " object (nullptr)");
  return std::make_unique<Guarded>(std::move(made), std::move(site));
}

}  // namespace

std::unique_ptr<BearingImpedance> guardPlugin(std::unique_ptr<BearingImpedance> made, PluginSite site) {
  return wrap<GuardedBearing>(std::move(made), std::move(site));
}
std::unique_ptr<ElementTransfer> guardPlugin(std::unique_ptr<ElementTransfer> made, PluginSite site) {
  return wrap<GuardedElement>(std::move(made), std::move(site));
}
std::unique_ptr<EigenStrategy> guardPlugin(std::unique_ptr<EigenStrategy> made, PluginSite site) {
  return wrap<GuardedSearch>(std::move(made), std::move(site));
}
std::unique_ptr<DampedEigenStrategy> guardPlugin(std::unique_ptr<DampedEigenStrategy> made, PluginSite site) {
  return wrap<GuardedDamped>(std::move(made), std::move(site));
}
std::unique_ptr<TimeIntegrator> guardPlugin(std::unique_ptr<TimeIntegrator> made, PluginSite site) {
  return wrap<GuardedIntegrator>(std::move(made), std::move(site));
}
std::unique_ptr<Analysis> guardPlugin(std::unique_ptr<Analysis> made, PluginSite site) {
  return wrap<GuardedAnalysis>(std::move(made), std::move(site));
}

}  // namespace whirl
