#pragma once
/// @file RunToFolder.hpp
/// A study run the way `whirl run` runs it: its text report written to a stream as the run goes,
/// its results written (one CSV per table, results.json) into the output folder, and the
/// report closed with the list of files written.
#include <ostream>

#include "whirl/study/Study.hpp"

namespace whirl {

WHIRL_API Results runToFolder(const Registry& registry, const StudyOptions& options, std::ostream& report,
                              Progress& progress = silentProgress());

}  // namespace whirl
