#pragma once
/// @file Settings.hpp
/// Study settings of the command line: the library's StudySettings (whirl/io/StudySettings.hpp).
#include "whirl/io/StudySettings.hpp"

namespace whirl::app {
using Settings = whirl::StudySettings;
}  // namespace whirl::app
