#pragma once
// The cross-check of a damped analysis (not installed): each mode of one strategy next to its
// partner of the other, paired by mode shape (MAC) and eigenvalue (DampedCrossCheck.cpp).
#include <string>
#include <vector>

#include "whirl/analysis/Results.hpp"
#include "whirl/rotor/DampedAnalysis.hpp"

namespace whirl::rotor_analyses {

/// The `damped_modes_cross_check` / `damped_critical_speeds_cross_check` table of the modes of
/// `a` (strategy `a_key`) against those of `b` (`b_key`), in `out` units; one warning in
/// `disagree` for each pair that disagrees and each mode without a partner.
Table dampedCrossCheck(const DampedModeRun& a, const DampedModeRun& b, const Units& out, bool synchronous,
                       const std::string& a_key, const std::string& b_key, std::vector<std::string>& disagree);

}  // namespace whirl::rotor_analyses
