// Regression tests of the decks fuzz_deck found (tests/fuzz/fuzz_deck.cpp, docs/validation.md,
// "Fuzzing"): a deck the reader and converter accept must give a model that reads back; else
// the deck must be refused with an InputError naming its card. Fixed in the deck reader and converter.
#include <gtest/gtest.h>

#include <string>

#include "DeckTestSupport.hpp"
#include "whirl/io/ModelReader.hpp"
#include "whirl/io/deck/DeckReader.hpp"
#include "whirl/io/deck/DeckToWhirl.hpp"

using namespace whirl;
using namespace whirl::deck;
using whirl::decktest::edit;
using whirl::decktest::shipped;

namespace {

/// Reads and converts `text`; expects an InputError whose message holds `card`, or parts whose
/// models all read back.
void refusedOrReadsBack(const std::string& text, const std::string& card) {
  std::vector<WhirlPart> parts;
  try {
    parts = deckToWhirl(readDeckText(text, "fuzz.deck"));
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(card), std::string::npos) << e.what();
    return;
  }
  for (const auto& part : parts) EXPECT_NO_THROW(readModelText(part.model_toml, "converted.toml"));
}

}  // namespace

// fuzz_deck, first run (2026-12-20): Card 2 (identification, columns 1-16; title, 17-80) is
// copied unchecked into the converted model, the identification into a comment and the title
// into the name string. A control character (other than a tab) or a byte that is not UTF-8
// (also a UTF-8 character cut at column 16 or 80) makes the model fail to read back
// ("malformed UTF-8", "unescaped control characters ... prohibited"). Fix: the deck reader
// refuses such Card 2 text naming the card and column, or the converter escapes it
// (kernel/io/src/deck/DeckReader.cpp or DeckToWhirl.cpp).
TEST(DeckFuzzRegression, Card2TextThatIsNotPrintableAsciiConvertsOrIsRefused) {
  const std::string deck = shipped("critical_speeds.deck");
  for (const auto& [text, first] : std::vector<std::pair<std::string, int>>{
           {"\x01", 20}, {"\x7f", 20}, {"\r", 20}, {std::string(1, '\0'), 20},  // title
           {"\xb1", 5},                                                          // identification
           {"\xc3\xa9", 16}}) {                                                  // cut at column 16
    SCOPED_TRACE(first);
    refusedOrReadsBack(edit(deck, 2, first, text), "Card 2");
  }
}

// fuzz_deck, first run (2026-12-20): the deck reader accepts card values outside the ranges the
// model reader declares (issue 17 item 1), so the converted model is refused on reading back,
// e.g. Card 4 D2 = 3.1E-96 -> "key 'segment[1].outer_diameter' = 3.1e-96 is too small; valid:
// [3.937007874e-05, 3937.007874] in". Seen in the 10^6 run for segment length, outer_diameter,
// mass_outer_diameter, material density and disk weight (docs/validation.md). Fix: the deck
// reader checks each card value against the range of the model key it becomes, naming the card
// and columns (kernel/io/src/deck/DeckReader.cpp).
TEST(DeckFuzzRegression, CardValuesOutsideTheModelRangesAreRefusedWithTheirCard) {
  const std::string deck = shipped("critical_speeds.deck");
  refusedOrReadsBack(edit(deck, 4, 31, "   3.1E-96"), "Card 4");    // D2, stiffness outer diameter
  refusedOrReadsBack(edit(deck, 4, 11, "  1665848."), "Card 4");    // X, segment length
}
