#pragma once
/// @file Guard.hpp
/// Fault containment at the kernel's boundary with plugin code (issue 17, item 5). The
/// Registry wraps every object a plugin's factory makes in a guard of its interface (one per
/// interface, made in Registry::make): each call into the plugin is run inside a handler that
/// turns whatever the plugin throws — a whirl error, another std::exception, or anything else
/// (`throw 42`) — into one whirl error whose message names the plugin, its file and the place
/// ("plugin KEY (FILE) at bearing NAME, Ω = … rpm, ν = … Hz: …"). A whirl error keeps its
/// class (InputError stays InputError, NumericalError stays NumericalError); anything else
/// becomes a PluginError. The guards also check what the plugin returns where that is cheap
/// (finite bearing coefficients and transfer matrices, the declared angular capability, a
/// piece count >= 1, finite roots, modes and states) and refuse a factory that returns no
/// object. docs/writing-a-plugin.md, "What the kernel checks at the boundary".
#include <memory>
#include <string>
#include <utility>

#include "whirl/core/Export.hpp"

namespace whirl {

class BearingImpedance;
class ElementTransfer;
class EigenStrategy;
class DampedEigenStrategy;
class TimeIntegrator;
class Analysis;

/// Where the kernel made a plugin object: what the errors of its guarded calls name.
struct PluginSite {
  std::string kind;     ///< interface kind ("bearing", "element", ...)
  std::string key;      ///< registry key
  std::string source;   ///< shared object it came from
  std::string object;   ///< what the kernel calls the object ("bearing left"; "" = none)
  std::string context;  ///< the context of Registry::make (file:line of the model or study key)

  /// "plugin KEY (FILE)"
  WHIRL_API std::string plugin() const;
};

namespace guard {

/// Call inside a `catch (...)` handler of a call into a plugin: rethrows the exception in
/// flight as one whirl error "WHERE: what" (a whirl error keeps its class, anything else
/// becomes a PluginError). An error that only passes through the plugin — one a guard of
/// another plugin or a kernel callback raised — is rethrown unchanged (it names its place).
[[noreturn]] WHIRL_API void rethrowFromPlugin(const std::string& where);

/// Call inside a `catch (...)` handler of a kernel callback that a plugin calls (a
/// characteristic function, a damped system, an ODE right-hand side): marks the exception in
/// flight as the kernel's, so the guard of the plugin rethrows it unchanged, and rethrows it.
[[noreturn]] WHIRL_API void passThrough();

/// Runs `call()` (a call into a plugin); on any exception, rethrowFromPlugin(where()).
/// `where` is evaluated only when the call throws: the happy path costs nothing but the call.
template <class Call, class Where>
decltype(auto) call(Call&& c, Where&& where) {
  try {
    return c();
  } catch (...) {
    rethrowFromPlugin(where());
  }
}

}  // namespace guard

/// The guarded object of each interface (the Registry calls these; nullptr in, PluginError out).
WHIRL_API std::unique_ptr<BearingImpedance> guardPlugin(std::unique_ptr<BearingImpedance> made, PluginSite site);
WHIRL_API std::unique_ptr<ElementTransfer> guardPlugin(std::unique_ptr<ElementTransfer> made, PluginSite site);
WHIRL_API std::unique_ptr<EigenStrategy> guardPlugin(std::unique_ptr<EigenStrategy> made, PluginSite site);
WHIRL_API std::unique_ptr<DampedEigenStrategy> guardPlugin(std::unique_ptr<DampedEigenStrategy> made, PluginSite site);
WHIRL_API std::unique_ptr<TimeIntegrator> guardPlugin(std::unique_ptr<TimeIntegrator> made, PluginSite site);
WHIRL_API std::unique_ptr<Analysis> guardPlugin(std::unique_ptr<Analysis> made, PluginSite site);

}  // namespace whirl
