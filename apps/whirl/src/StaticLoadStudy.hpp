#pragma once
/// @file StaticLoadStudy.hpp
/// The `static_loads` study analysis: bearing loads, rotor weight and CG under gravity.
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "ResultTable.hpp"
#include "whirl/rotor/RotorModel.hpp"
#include "whirl/plugin/Registry.hpp"

namespace whirl::app {

void planStaticLoads(const RotorModel& model, const std::vector<const BearingImpedance*>& bearings, const Units& out,
                     std::vector<std::function<void(RunRecord&, std::ostream&)>>& analyses);

}  // namespace whirl::app
