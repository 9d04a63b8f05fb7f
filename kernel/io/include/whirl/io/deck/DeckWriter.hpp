#pragma once
/// @file DeckWriter.hpp
/// Writes a Deck as card images in the report's fixed columns (Cards 1-17), the inverse of
/// DeckReader: readDeckText(writeDeck(d)) gives d back (values to the 10 columns' precision).
#include <string>

#include "whirl/io/deck/Deck.hpp"
#include "whirl/core/Export.hpp"

namespace whirl::deck {

/// InputError if a value does not fit its field.
WHIRL_API std::string writeDeck(const Deck& d);

}  // namespace whirl::deck
