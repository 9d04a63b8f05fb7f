// screenDampedModes (whirl/rotor/DampedAnalysis.hpp): what a window of any damped strategy
// may report (issue 16 item 6).
#include <cmath>
#include <sstream>
#include <string>

#include "DampedText.hpp"
#include "whirl/core/Units.hpp"
#include "whirl/rotor/DampedAnalysis.hpp"

namespace whirl {

using damped_text::hz;

void screenDampedModes(DampedSearchResult& r, int modes) {
  std::vector<DampedMode> kept;
  std::ostringstream overdamped, beyond;
  int n_over = 0, n_beyond = 0;
  overdamped.precision(6);
  beyond.precision(6);
  for (auto& m : r.modes) {
    const double s = std::abs(m.eigenvalue);
    const bool real = !(m.zeta < 1.0) || (s > 0.0 && !(std::fabs(m.eigenvalue.imag()) > 1e-9 * s));
    if (!std::isfinite(m.nu) || !std::isfinite(m.zeta)) {
      r.warnings.push_back("a root with a non-finite frequency or damping ratio is not reported (numerical trouble)");
    } else if (real) {
      overdamped << (n_over++ ? ", " : "") << "s = " << (s > 0.0 ? m.eigenvalue.real() : -m.zeta * m.nu)
                 << " 1/s (zeta " << m.zeta << ")";
    } else if (int(kept.size()) >= modes) {
      beyond << (n_beyond++ ? ", " : "") << hz(m.nu) << " (zeta " << m.zeta << ")";
    } else {
      kept.push_back(std::move(m));
    }
  }
  if (n_over)
    r.warnings.push_back(std::string(n_over == 1 ? "an overdamped (real, non-oscillating) root" : "overdamped (real, non-oscillating) roots") +
                         " not reported as a mode: " + overdamped.str());
  if (n_beyond)
    r.warnings.push_back("more modes than the " + std::to_string(modes) + " sought (modes = " + std::to_string(modes) +
                         "): the lowest are reported, not " + beyond.str());
  r.modes = std::move(kept);
}

}  // namespace whirl
