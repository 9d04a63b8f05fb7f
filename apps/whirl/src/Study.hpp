#pragma once
/// @file Study.hpp
/// `whirl run`: a study of the library (whirl/study/Study.hpp) run with its report printed as
/// it goes and its results written (CSV + JSON) into the output folder.
#include <ostream>
#include <string>
#include <vector>

#include "ResultTable.hpp"
#include "whirl/plugin/Registry.hpp"
#include "whirl/study/Study.hpp"

namespace whirl::app {

struct RunOptions : whirl::StudyOptions {
  bool validate_only = false;  ///< read and check everything, run nothing, write nothing
};

/// Runs every requested analysis. Throws InputError / NumericalError.
RunRecord runStudy(const Registry& registry, const RunOptions& options, std::ostream& report);

}  // namespace whirl::app
