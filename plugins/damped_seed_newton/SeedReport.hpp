#pragma once
/// @file SeedReport.hpp
/// From verified roots to reported modes: the completeness scan's roots added to the seed's,
/// the modes (SDOF parameters, mode shape) and the window's one summary warning.
#include <string>
#include <vector>

#include "RootCheck.hpp"
#include "RootScan.hpp"
#include "SeedWindow.hpp"

namespace whirl::plugins::seed_newton {

/// A verified root in the window's scaled units, with the exact sample at it.
struct Root {
  double nu = 0.0, c = 0.0;
  double error = 0.0;  ///< estimated absolute error of nu [rad/s]
  int iterations = 0;  ///< the seed's spline iterations (0: found by the completeness scan)
  Complex h = 0.0;     ///< (dW/dnu) / (dW/dc) there (RootCheck::h)
  Sample at;
};

/// "F Hz (zeta z)" of a candidate.
std::string describe(double nu, const RootCheck& chk);

/// Runs the completeness scan, polishes each of its roots that is not one of `roots` on the exact
/// W, verifies it and adds it to `roots` (or its description and reason to `dropped`).
void scanRoots(const Window& w, double lo, double hi, std::vector<Root>& roots, std::vector<std::string>& dropped,
               ScanResult& scan);

/// The mode of a verified root (a warning for a non-positive modal mass goes to `warnings`).
DampedMode makeMode(const DampedSystem& sys, const Window& w, const Root& r, std::vector<std::string>& warnings);

/// The window's summary warning (empty: nothing to say): modes short of `sought` and where a
/// missed root may lie, the dropped candidates, the user starts that failed.
std::string summaryWarning(const std::string& window, int found, int sought, const std::vector<std::string>& dropped,
                           const std::vector<std::string>& notes, const ScanResult& scan);

}  // namespace whirl::plugins::seed_newton
