#pragma once
// The names the study tests use for the library's study API: a run into an output folder with
// its report on a stream (whirl/study/RunToFolder.hpp), its options and results.
#include <ostream>

#include "whirl/io/StudySettings.hpp"
#include "whirl/study/RunToFolder.hpp"

namespace whirl::test {

using RunOptions = whirl::StudyOptions;
using RunRecord = whirl::Results;
using ResultTable = whirl::Table;
using Settings = whirl::StudySettings;
using whirl::Cell;

inline RunRecord runStudy(const Registry& registry, const RunOptions& options, std::ostream& report) {
  return whirl::runToFolder(registry, options, report);
}

}  // namespace whirl::test
