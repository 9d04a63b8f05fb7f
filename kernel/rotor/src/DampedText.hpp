#pragma once
/// @file DampedText.hpp
/// Private to the damped analyses (DampedAnalysis.cpp, DampedScreen.cpp): one way to write a
/// circular frequency in their messages.
#include <string>

#include "whirl/core/NumberText.hpp"
#include "whirl/core/Units.hpp"

namespace whirl::damped_text {

/// "99.3 Hz": a circular frequency [rad/s] in Hz, 6 significant digits (as the messages were).
inline std::string hz(double nu) { return significant(radPerSecToHz(nu), 6) + " Hz"; }

}  // namespace whirl::damped_text
