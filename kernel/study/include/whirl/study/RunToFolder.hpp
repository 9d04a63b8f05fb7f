#pragma once
/// @file RunToFolder.hpp
/// A study run the way `whirl run` runs it: its text report written to a stream as the run goes,
/// its results written (one CSV per table, results.json) into the output folder, and the
/// report closed with the list of files written (only once every file is written: a failing
/// write is an Error naming the file). With `notes`, every setting that overrides an earlier
/// one (Study::overrides()) is written there first as "whirl: note: ...".
#include <ostream>

#include "whirl/study/Study.hpp"

namespace whirl {

WHIRL_API Results runToFolder(const Registry& registry, const StudyOptions& options, std::ostream& report,
                              Progress& progress = silentProgress(), std::ostream* notes = nullptr);

}  // namespace whirl
