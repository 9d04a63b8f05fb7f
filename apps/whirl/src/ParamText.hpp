#pragma once
/// @file ParamText.hpp
/// Parameter text of the command line: the library's (whirl/core/ParamText.hpp, NumberText.hpp).
#include "whirl/core/NumberText.hpp"
#include "whirl/core/ParamText.hpp"
#include "whirl/rotor/Pedestal.hpp"

namespace whirl::app {
using whirl::describeParams;
using whirl::describePedestal;
inline std::string shortestText(double v) { return whirl::shortest(v); }
}  // namespace whirl::app
