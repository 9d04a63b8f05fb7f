#include "Study.hpp"

#include "Progress.hpp"

namespace whirl::app {

RunRecord runStudy(const Registry& registry, const RunOptions& opt, std::ostream& os) {
  whirl::Study study(registry, opt);
  if (opt.validate_only) return study.header();
  printReport(study.header(), os);
  TerminalProgress progress;
  Results all = study.run(progress, [&os](const Results& part) { printReport(part, os); });
  const auto files = writeResults(all, opt.output_dir);
  os << "Results written to " << opt.output_dir << "/ (";
  for (std::size_t i = 0; i < files.size(); ++i) os << (i ? ", " : "") << files[i];
  os << ")\n";
  return all;
}

}  // namespace whirl::app
