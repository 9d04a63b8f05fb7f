#pragma once
/// @file IsolatorAnalyses.hpp
/// Registers every built-in isolated-mass analysis (modes, transmissibility, sine, random,
/// half_sine, arbitrary, static) in a Registry.
#include "whirl/core/Export.hpp"
#include "whirl/plugin/Registry.hpp"

namespace whirl::isolator {

WHIRL_API void registerIsolatorAnalyses(Registry& registry);

}  // namespace whirl::isolator
