#pragma once
/// @file DeckRun.hpp
/// Legacy card decks of the seed report run as studies: `whirl run DECK` converts the deck,
/// runs every part and prints in Whirl's or the report's layout; a Whirl model can be printed
/// in the report's layout too. Conversion itself is in whirl/io/deck/Convert.hpp.
#include <ostream>
#include <string>

#include "whirl/study/Study.hpp"

namespace whirl::deck {

/// `--layout` values: "whirl" (the usual report) or "report" (the seed report's numbered items).
WHIRL_API bool isReportLayout(const std::string& layout);

/// Runs a deck (`deck_input`), or a Whirl model in the report's layout. Parts of a deck with
/// several bearing sets run into DIR/part1, DIR/part2, ...; the converted files are kept there.
/// `notes` (optional) gets the overrides of each run's study, as runToFolder writes them.
WHIRL_API void runLegacy(const Registry& registry, const StudyOptions& options, bool deck_input,
                         const std::string& layout, std::ostream& out, Progress& progress = silentProgress(),
                         std::ostream* notes = nullptr);

}  // namespace whirl::deck
