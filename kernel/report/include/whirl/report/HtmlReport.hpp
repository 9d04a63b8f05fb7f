#pragma once
/// @file HtmlReport.hpp
/// One self-contained HTML file for a run: model summary with a drawing of the rotor (or
/// the isolator layout), versions, plugin keys, settings, warnings, every figure (SVG
/// embedded as data URIs) and every table with its units. No scripts, no external links:
/// it opens offline.
#include <string>

#include "whirl/report/Figures.hpp"
#include "whirl/core/Export.hpp"

namespace whirl::report {

/// Section ids, in order (the tests check that each is present).
WHIRL_API const std::vector<std::string>& reportSections();

WHIRL_API void writeHtmlReport(const Results& r, const FigureRun& figures, const std::string& path);

}  // namespace whirl::report
