#include "whirl/study/RunToFolder.hpp"

#include "whirl/io/ResultWriter.hpp"

namespace whirl {

Results runToFolder(const Registry& registry, const StudyOptions& options, std::ostream& report, Progress& progress,
                    std::ostream* notes) {
  Study study(registry, options);
  if (notes)
    for (const auto& o : study.overrides()) *notes << "whirl: note: " << o << "\n";
  printReport(study.header(), report);
  Results all = study.run(progress, [&report](const Results& part) { printReport(part, report); });
  const auto files = writeResults(all, options.output_dir);
  report << "Results written to " << options.output_dir << "/ (";
  for (std::size_t i = 0; i < files.size(); ++i) report << (i ? ", " : "") << files[i];
  report << ")\n";
  return all;
}

}  // namespace whirl
