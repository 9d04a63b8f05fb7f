#pragma once
/// @file DampedStudy.hpp
/// The damped analyses of `whirl run` (issue 4; spec Sec. 7.4-8.3): `unbalance_response`
/// (synchronous, with its peaks and damped critical speeds located exactly and the response
/// there recovered along the rotor), `asynchronous_response` (fixed speed, rotating or
/// space-fixed excitation, peaks and damped modes), `damped_modes` (damped natural modes and
/// stability in frequency windows at fixed speeds) and `damped_critical_speeds` (on the
/// synchronous line). Level II uses the model's [[bearing]] entries as the actual bearings;
/// the damped eigen strategy is chosen in [damped_search] (method = seed_newton | state_space,
/// plus its parameters); `cross_check = true` repeats every eigen search with the other one.
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "ResultTable.hpp"
#include "Settings.hpp"
#include "whirl/rotor/RotorModel.hpp"
#include "whirl/plugin/Registry.hpp"

namespace whirl::app {

bool isDampedAnalysis(const std::string& name);

/// Reads and validates the analysis' settings now and appends its step. The referenced
/// objects must outlive the steps.
void planDampedAnalysis(const std::string& name, const Registry& registry, const RotorModel& model,
                        const ElementTransfer& element, const std::vector<const BearingImpedance*>& bearings,
                        const Units& out, Settings& s, std::vector<std::function<void(RunRecord&, std::ostream&)>>& steps);

}  // namespace whirl::app
