#pragma once
/// @file BearingLoadMargin.hpp
/// Example third-party analysis `bearing_load_margin` (system "rotor"): the static load of
/// every bearing (the rotor's own weight, gravity along +x, from the static load distribution
/// of whirl/rotor/StaticLoads.hpp) against a static capacity given in the study:
///     utilisation = |W| / capacity,  margin = 1 - utilisation,
/// |W| the magnitude of the bearing's static load (both planes). Study key `capacity`: one
/// value for every bearing, or one per bearing in the model's order, in the model's force unit.
#include "whirl/analysis/Analysis.hpp"
#include "whirl/plugin/Registry.hpp"

namespace sdk_example {

/// The table it makes: one row per bearing.
namespace bearing_load_margin {
enum Column { Bearing, Station, Load, Capacity, Utilisation, Margin };
const whirl::TableSpecPtr& spec();
}  // namespace bearing_load_margin

void register_into(whirl::Registry& registry);

}  // namespace sdk_example
