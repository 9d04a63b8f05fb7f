#pragma once
/// @file RotorAnalyses.hpp
/// Registers every built-in rotor analysis (natural_frequencies, critical_speeds, campbell,
/// static_loads, the torsional, impedance-method and damped analyses) in a Registry.
#include "whirl/core/Export.hpp"
#include "whirl/plugin/Registry.hpp"

namespace whirl {

WHIRL_API void registerRotorAnalyses(Registry& registry);

}  // namespace whirl
