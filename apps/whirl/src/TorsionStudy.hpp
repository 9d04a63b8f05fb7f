#pragma once
/// @file TorsionStudy.hpp
/// The torsional analyses of `whirl run` (spec Sec. 4): `torsional_frequencies` (natural
/// frequencies and mode shapes), `holzer_listing` (the seed's Holzer end torque on a
/// frequency grid, with its sign changes) and `torsional_response` (twist per unit torque
/// at the torsional action stations and at every station). Planning reads and validates
/// every setting before any analysis runs, like the lateral analyses in Study.cpp.
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "ResultTable.hpp"
#include "Settings.hpp"
#include "whirl/element/ElementTransfer.hpp"
#include "whirl/rotor/RotorModel.hpp"
#include "whirl/search/EigenStrategy.hpp"

namespace whirl::app {

using AnalysisStep = std::function<void(RunRecord&, std::ostream&)>;

/// The analysis names this file handles.
const std::vector<std::string>& torsionAnalysisNames();
bool isTorsionAnalysis(const std::string& name);

/// Reads the settings of analysis `name` (section [name]) and appends its step. The
/// referenced objects must outlive the steps. InputError on a bad setting.
void planTorsionAnalysis(const std::string& name, const RotorModel& model, const ElementTransfer& element,
                         const EigenStrategy& search, const Units& out, Settings& settings,
                         std::vector<AnalysisStep>& steps);

}  // namespace whirl::app
