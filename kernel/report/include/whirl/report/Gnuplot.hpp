#pragma once
/// @file Gnuplot.hpp
/// Renders Figures through gnuplot: writes NAME.dat (one data block per series, blank-line
/// separated, 17 digits) and NAME.gp, and runs gnuplot to make NAME.svg and NAME.png (and
/// NAME.pdf if asked). The .dat file is exactly what gnuplot plots, so it can be checked
/// against the CSV results.
#include <stdexcept>
#include <string>
#include <vector>

#include "whirl/analysis/Figure.hpp"
#include "whirl/core/Export.hpp"

namespace whirl::report {

struct GnuplotOptions {
  std::string executable = "gnuplot";  ///< a name searched on PATH, or a path
  bool png = true;
  bool pdf = false;
};

/// gnuplot could not be found or run; the message says what was looked for and how to fix it.
struct GnuplotMissing : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The full path of the gnuplot executable; throws GnuplotMissing.
WHIRL_API std::string findGnuplot(const GnuplotOptions& options);

/// Writes NAME.dat / NAME.gp into `dir` and runs gnuplot there. Returns the image files made.
/// Throws GnuplotMissing (no gnuplot) or NumericalError (gnuplot failed; its messages included).
WHIRL_API std::vector<std::string> renderFigure(const Figure& f, const std::string& dir, const GnuplotOptions& options);


/// The gnuplot script for `f` reading `data_file` (exposed for tests).
WHIRL_API std::string gnuplotScript(const Figure& f, const std::string& data_file, const GnuplotOptions& options);

}  // namespace whirl::report
