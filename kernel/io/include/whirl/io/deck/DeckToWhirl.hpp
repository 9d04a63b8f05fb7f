#pragma once
/// @file DeckToWhirl.hpp
/// A deck as Whirl input: the rotor model (TOML text, in the deck's US units) and the study
/// (INI text). A deck may give each speed group its own Level I springs (Card 12) and Level II
/// bearings (Cards 15/15A). Level II bearings become per-analysis revisions (study key
/// <analysis>.bearing.NAME); a Whirl model has one set of Level I springs, so consecutive speed
/// groups with the same Card 12 data form one part (model + study), and a deck whose groups all
/// share them is one part. Bearing data that change inside a speed group, revisions of
/// stations without a Card 7 bearing, excitation that changes inside a group: InputError.
#include <string>
#include <vector>

#include "whirl/io/deck/Deck.hpp"
#include "whirl/core/Export.hpp"

namespace whirl::deck {

struct WhirlPart {
  std::string model_toml;
  std::string study_ini;
  std::vector<int> groups;  ///< the deck's speed groups (1-based) in this part
};

WHIRL_API std::vector<WhirlPart> deckToWhirl(const Deck& d);

/// Shortest decimal text that reads back as exactly v (for TOML / INI values).
WHIRL_API std::string exactNumber(double v);

}  // namespace whirl::deck
