#pragma once
/// @file DeckReader.hpp
/// Reads a deck in the seed report's card format (Cards 1-17) and checks it against every
/// rule the report states. Each error names the file, the line, the card, the columns and
/// the variable, the value and what would be valid.
#include <string>

#include "whirl/io/deck/Deck.hpp"
#include "whirl/core/Export.hpp"

namespace whirl::deck {

/// Parse deck text; `file` names it in messages. Throws InputError.
WHIRL_API Deck readDeckText(const std::string& text, const std::string& file);
WHIRL_API Deck readDeckFile(const std::string& path);

/// True if the file is a deck: the extension .deck, or (any other extension but .toml)
/// a first line that is a Card 1 (two right-justified integers in columns 1-10 and nothing else).
WHIRL_API bool looksLikeDeck(const std::string& path);

}  // namespace whirl::deck
