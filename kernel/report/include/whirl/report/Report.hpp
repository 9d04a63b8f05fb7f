#pragma once
/// @file Report.hpp
/// The figures and the HTML report of a run: `whirl run --figures/--report` (from the run's
/// in-memory results) and `whirl report RESULTS_DIR` (from the files a run wrote).
#include <ostream>
#include <string>

#include "whirl/analysis/Results.hpp"
#include "whirl/plugin/Registry.hpp"
#include "whirl/report/Gnuplot.hpp"
#include "whirl/core/Export.hpp"

namespace whirl::report {

struct ReportRequest {
  std::string results_dir;  ///< figures go to RESULTS_DIR/figures/
  std::string html_path;    ///< "" : figures only
  GnuplotOptions gnuplot;
};

/// Draws the figures of `results` (and writes the report). Returns 0, or 1 if gnuplot is missing
/// (the message goes to `err`; the report, if asked for, is still written, without figures).
WHIRL_API int drawResults(const Registry& registry, const Results& results, const ReportRequest& request, std::ostream& out,
                std::ostream& err);

/// The same from the results folder of an earlier run (results.json or compare.json).
WHIRL_API int drawResultsFolder(const Registry& registry, const ReportRequest& request, std::ostream& out, std::ostream& err);

}  // namespace whirl::report
