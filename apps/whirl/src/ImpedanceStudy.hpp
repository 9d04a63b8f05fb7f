#pragma once
/// @file ImpedanceStudy.hpp
/// Study analyses of the seed's impedance method (Level I / Level II): `level1_listing`
/// (the Level-I end-determinant listing with its sign changes) and `resonances`
/// (asynchronous undamped resonances of the rotor on its actual bearings, decoupled or
/// coupled). Level-II bearings are the model's [[bearing]] entries, changed by the study keys
/// level2.remove = NAME, ... and level2.move = NAME@STATION, ...; level1.cache = FILE keeps
/// Level I between runs.
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "ResultTable.hpp"
#include "Settings.hpp"
#include "whirl/rotor/LevelTwo.hpp"
#include "whirl/rotor/RotorModel.hpp"
#include "whirl/plugin/Registry.hpp"

namespace whirl::app {

bool isImpedanceAnalysis(const std::string& name);

/// The Level-II bearings of a study: the model's [[bearing]] entries (with their
/// implementations, same order) changed by level2.move = NAME@STATION, ... and
/// level2.remove = NAME, ... (every Level-II analysis, conservative or damped, uses them).
std::vector<BearingPlacement> levelTwoPlacements(const RotorModel& model,
                                                 const std::vector<const BearingImpedance*>& bearings, Settings& s);

/// Level I and Level II shared by the impedance analyses of one run (created on first use,
/// for the highest frequency any of them needs).
struct ImpedanceContext;

/// Reads the analysis' settings now (so every key is validated before anything runs) and
/// appends the analysis to `analyses`. `context` is created on the first call of a run.
void planImpedanceAnalysis(const std::string& name, std::shared_ptr<ImpedanceContext>& context,
                           const RotorModel& model, const ElementTransfer& element,
                           const std::string& element_id, const EigenStrategy& search,
                           const std::vector<const BearingImpedance*>& bearings, const Units& out, Settings& s,
                           std::vector<std::function<void(RunRecord&, std::ostream&)>>& analyses);

}  // namespace whirl::app
