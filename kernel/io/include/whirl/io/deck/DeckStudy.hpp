#pragma once
/// @file DeckStudy.hpp
/// The study (INI text) of some speed groups of a deck: the Level I listings the program
/// prints for every speed group (Cards 10-13), the Level II analysis of Card 14 (IRUN) with
/// its excitation (Card 16) and damped-mode search (IGEN, Card 17), and a [deck] section
/// with the card values that only steer the printout (kept for the round trip and the
/// report layout). Groups become `speed_groups_rpm` / `frequency_groups_hz` entries;
/// groups whose other settings differ become analysis instances (`name@g2`, `name@g1f2`); a
/// group's own Level II bearings (Card 15A) are `bearing.NAME` keys of its Level II analyses.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "whirl/io/deck/Deck.hpp"
#include "whirl/core/Export.hpp"

namespace whirl::deck {

using StudyKeys = std::vector<std::pair<std::string, std::string>>;

/// `level2_bearings`: per speed group, keys (bearing.NAME = model=linear ...) its Level II
/// analyses add to revise the model's bearings.
WHIRL_API std::string deckStudy(const Deck& d, const std::vector<int>& groups, const std::map<int, StudyKeys>& level2_bearings);

}  // namespace whirl::deck
