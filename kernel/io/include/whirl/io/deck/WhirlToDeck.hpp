#pragma once
/// @file WhirlToDeck.hpp
/// A Whirl rotor model and study as a deck of the report's format: the inverse of
/// DeckToWhirl. Several parts (model + study) become the speed groups of one deck; their
/// rotors (Cards 2-9) must agree. What a deck cannot say is an InputError naming the model
/// or study entry: constraints, torsional springs, pedestals, bearings other than `linear`,
/// more than the report's 75 segments, 4 bearings, 20 action stations or 40 DOF, grids that
/// are not geometric lower:upper:points groups, analyses the report's program does not run.
#include <functional>
#include <string>
#include <vector>

#include "whirl/io/StudySettings.hpp"
#include "whirl/io/deck/Deck.hpp"
#include "whirl/bearing/BearingImpedance.hpp"
#include "whirl/rotor/RotorModel.hpp"
#include "whirl/core/Export.hpp"

namespace whirl::deck {

struct WhirlSource {
  const RotorModel* model = nullptr;
  std::vector<BearingCoefficients> bearings;  ///< per model bearing (linear: constant)
  /// The Level II bearings of analysis entry "name@label" (its bearing.NAME revisions applied);
  /// unset: the model's.
  std::function<std::vector<BearingCoefficients>(const std::string& entry)> level2;
  StudySettings* study = nullptr;
  std::string study_name;                     ///< for messages
};

WHIRL_API Deck whirlToDeck(const std::vector<WhirlSource>& parts);

}  // namespace whirl::deck
