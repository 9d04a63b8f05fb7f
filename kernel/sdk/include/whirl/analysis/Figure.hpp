#pragma once
/// @file Figure.hpp
/// A static x-y figure as data: titled series with a gnuplot style, axis labels with units,
/// log scales, and a few annotations (gnuplot commands). Analyses make these from their
/// result tables (AnalysisInfo::figures); the report library renders them (SVG, PNG, PDF).
#include <string>
#include <vector>

#include "whirl/core/Export.hpp"

namespace whirl {

struct Series {
  std::string title;        ///< legend entry ("" : none)
  std::vector<double> x, y;
  std::string style = "lines lw 2";  ///< gnuplot `with` clause, e.g. "points pt 7 ps 1.2"
  std::vector<double> z;  ///< optional third column (colour, with a `palette` style)
};

struct Figure {
  std::string name;   ///< file stem, e.g. "campbell" -> campbell.svg
  std::string title;
  std::string xlabel, ylabel;  ///< with units, e.g. "speed [rpm]"
  bool logx = false, logy = false;
  bool equal_axes = false;     ///< orbits and polar plots
  std::vector<Series> series;
  std::vector<std::string> commands;  ///< extra gnuplot commands (arrows, labels, key position)
  std::string caption;                ///< a sentence for the report
};

/// `text` as a gnuplot string literal shown verbatim (quoted, enhanced-text markup escaped).
WHIRL_API std::string gnuplotText(const std::string& text);

/// A horizontal marker row: labelled vertical lines at the given x (e.g. bearings).
WHIRL_API void addVerticalMarkers(Figure& f, const std::vector<double>& x, const std::vector<std::string>& labels,
                                  const std::string& color);

}  // namespace whirl
