#pragma once
/// @file WhirlToDeckGroups.hpp
/// The speed groups of one part (model + study) of a deck, from its analyses
/// (WhirlToDeckGroups.cpp), as whirlToDeck (WhirlToDeck.cpp) assembles them. Internal to whirl::io.
#include <array>
#include <string>
#include <vector>

#include "whirl/io/deck/WhirlToDeck.hpp"

namespace whirl::deck::detail {

/// The units of a deck's cards (US, the report's gravity).
const Units& deckUnits();
/// An SI value in the deck's units.
double fromSI(Quantity q, double v);

/// One speed group of a part with its Level II content.
struct Group {
  SpeedGroup sg;
  std::vector<ExcitationCard> excitation;  ///< per iteration unit (group for IRUN 2, frequency group for IRUN 4)
  std::vector<StartCards> starts;          ///< per iteration set
  std::vector<std::array<double, 8>> lineal, angular;  ///< Level II coefficients per bearing
  int igen = 0, itype = -1;
  bool record = false, has_starts = false;
  std::string entry;  ///< the Level II analysis entry of the group (its bearings)
};

/// The speed groups of one part, from its Level II analysis (or its Level I listing); `irun`
/// the Level II analysis (Card 14 IRUN, 0 for none).
std::vector<Group> partGroups(const WhirlSource& src, int& irun);

}  // namespace whirl::deck::detail
