#pragma once
/// @file CampbellStudy.hpp
/// The `campbell` study analysis: whirl frequencies versus speed with tracked mode identity,
/// and the order-line crossings (critical speeds).
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "ResultTable.hpp"
#include "Settings.hpp"
#include "whirl/rotor/RotorModel.hpp"
#include "whirl/plugin/Registry.hpp"

namespace whirl::app {

bool isCampbellAnalysis(const std::string& name);

void planCampbell(const RotorModel& model, const ElementTransfer& element, const EigenStrategy& search,
                  const std::vector<const BearingImpedance*>& bearings, Settings& s,
                  std::vector<std::function<void(RunRecord&, std::ostream&)>>& analyses);

}  // namespace whirl::app
