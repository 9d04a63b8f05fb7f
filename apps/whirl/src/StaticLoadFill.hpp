#pragma once
/// @file StaticLoadFill.hpp
/// Static loads of load-dependent bearings from the rotor's static load distribution
/// (whirl/bearing/StaticLoadParameter.hpp): computed once at set-up, before the bearings
/// are constructed, and passed to each bearing as its `static_load` parameter.
#include <string>
#include <vector>

#include "whirl/rotor/RotorModel.hpp"
#include "whirl/plugin/Registry.hpp"

namespace whirl::app {

struct FilledStaticLoad {
  std::string bearing;  ///< bearing name
  double load = 0.0;    ///< W along +x [N]
};

/// Stiffness [N/m] standing in for a rigid support in the static solve: 1e6 times the
/// mid-span stiffness 48 EI/L^3 of the whole shaft (largest EI, total length L), so the support
/// yields ~1e-6 of the rotor's own deflection while the static system stays well conditioned
/// (it stays below the segments' own 12 EI/l^3 once a shaft has more than ~160 segments).
double rigidSupportStiffness(const RotorModel& model);

/// For every bearing whose plugin takes a static load: sets its static stiffness (unless the
/// model gives static_k / static_k_theta) to a rigid lineal support (in series with its
/// pedestal, if any) and no angular stiffness, so that no such bearing is evaluated at
/// standstill; then, if any of them omits `static_load` or writes "auto", solves the static
/// load distribution (gravity along +x; indeterminate rotors included) and writes each such
/// bearing's load along +x into its parameters (model units). A load that is not positive is
/// an InputError naming the bearing. Returns the filled loads, in bearing order.
std::vector<FilledStaticLoad> fillStaticLoads(const Registry& registry, RotorModel& model);

/// Level-II revisions: `bearings` is the model's bearing list with the revised ones replaced
/// (`revised[i]` true). A revised bearing whose plugin takes a static load and that omits it (or
/// writes "auto") gets it from the static load distribution of the model with all revisions
/// in place (the revised bearings' own static data reset to the defaults, misalignment kept).
void fillRevisedStaticLoads(const Registry& registry, const RotorModel& model, std::vector<BearingSpec>& bearings,
                            const std::vector<bool>& revised);

}  // namespace whirl::app
