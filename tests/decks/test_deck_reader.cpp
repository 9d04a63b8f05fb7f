// The card reader on the shipped Tonnesen & Lund decks, and one deck per error kind: every
// message must name the card, the line and the columns, the value and what is valid.
#include <gtest/gtest.h>

#include "DeckTestSupport.hpp"
#include "whirl/io/deck/DeckReader.hpp"

using namespace whirl;
using namespace whirl::deck;
using namespace whirl::decktest;

namespace {

// line numbers in critical_speeds.deck: 1 Card 1, 2 Card 2, 3 Card 3, 4-35 Card 4, 36 Card 5,
// 37-54 Card 6, 55-56 Card 7, 57 Card 8, 58 Card 9, 59 Card 10, 60 Card 11, 61-62 Card 12, 63 Card 14
const std::string kDeck = shipped("critical_speeds.deck");

void expectError(const std::string& deck, const std::vector<std::string>& parts) {
  const std::string e = errorOf([&] { readDeckText(deck, "t.deck"); });
  for (const auto& p : parts) EXPECT_NE(e.find(p), std::string::npos) << "missing '" << p << "' in: " << e;
}

}  // namespace

TEST(DeckReader, ShippedCriticalSpeedDeck) {
  const Deck d = readDeckText(kDeck, "critical_speeds.deck");
  EXPECT_EQ(d.ncase, 1);
  EXPECT_EQ(d.krun, 1);
  EXPECT_EQ(d.ident, "TONNESEN-LUND");
  ASSERT_EQ(d.segments.size(), 32u);
  EXPECT_EQ(d.segments[2].stiffness_od, 4.04657454);  // calibrated 4.046574539197375, 9 digits
  EXPECT_EQ(d.segments[1].length, 0.496);
  ASSERT_EQ(d.masses.size(), 18u);
  EXPECT_EQ(d.masses[7].station, 14);
  EXPECT_EQ(d.masses[7].weight, 31.724211);
  EXPECT_EQ(d.materials.at(0).E, 3e7);
  EXPECT_EQ(d.action_stations, (std::vector<int>{2, 11, 18, 29}));
  EXPECT_EQ(d.action_codes, (std::vector<int>{3, 3, 5, 3}));
  ASSERT_EQ(d.groups.size(), 1u);
  EXPECT_EQ(d.groups[0].points, 11);
  EXPECT_EQ(d.groups[0].nominal.size(), 1u);  // I6 = 0: one Card 12 set serves every speed point
  EXPECT_EQ(d.groups[0].nominal[0][1].k, 800000.0);
  EXPECT_EQ(d.control.irun, 1);
}

TEST(DeckReader, ShippedUnbalanceDeckLevelTwoCards) {
  const Deck d = readDeckText(shipped("unbalance.deck"), "unbalance.deck");
  ASSERT_EQ(d.level2.size(), 2u);
  ASSERT_EQ(d.level2[0].combinations.size(), 9u);
  const auto& last = d.level2[1].combinations.back();  // IREV = 0 / IFDATA = 0: previous data carried on
  EXPECT_EQ(last.revisions[1].irev, 0);
  EXPECT_EQ(last.revisions[1].c[0], 154540.0);
  EXPECT_EQ(last.revisions[1].c[1], 55.446);
  EXPECT_EQ(last.excitation.stations, std::vector<int>{29});
  EXPECT_EQ(d.level2[0].combinations[3].excitation.stations, std::vector<int>{18});
}

TEST(DeckReader, BadColumnContent) {
  expectError(edit(kDeck, 5, 7, "x"), {"t.deck:5:", "Card 4 (shaft segment 2 of LSEG = 32)", "columns 7-7", "'x'",
                                       "outside the card's fields"});
  expectError(edit(kDeck, 6, 21, " 0. 0     "), {"t.deck:6:", "Card 4 (shaft segment 3", "columns 21-30 (D1",
                                                  "blanks inside"});
  expectError(edit(kDeck, 3, 1, "32   "), {"t.deck:3:", "Card 3", "columns 1-5 (LSEG", "not right-justified"});
}

TEST(DeckReader, MissingCard) {
  auto ls = lines(kDeck);
  ls.resize(61);  // drop the second Card 12 and Card 14
  expectError(joined(ls), {"t.deck:", "Card 12 (Level I bearing 2, speed point 1 of speed group 1) is missing",
                           "ends after line 61"});
  ls.resize(35);
  expectError(joined(ls), {"Card 5 (material 1 of LMAT = 1) is missing", "Card 3 columns 6-10 say LMAT = 1"});
}

TEST(DeckReader, CountDisagreesWithTheCardsThatFollow) {
  // LSEG = 33: the 33rd Card 4 is really Card 5
  expectError(edit(kDeck, 3, 1, "   33"), {"t.deck:36:", "Card 4 (shaft segment 33 of LSEG = 33), columns 1-5 (L",
                                          "= 1 is not the expected index 33", "LSEG on Card 3"});
  // LMAS = 17: one Card 6 too many
  expectError(edit(kDeck, 3, 11, "   17"), {"t.deck:54:", "Card 7 (bearing 1 of LBEA = 2), columns 1-5", "= 18",
                                          "LBEA on Card 3"});
  // LEXI = 3, but Card 8 lists four stations
  expectError(edit(kDeck, 3, 26, "    3"), {"t.deck:57:", "Card 8 (action stations), columns 19-20", "'29'",
                                          "outside the card's fields", "LEXI = 3"});
  // a Card 14 too many at the end
  expectError(kDeck + "    1\n", {"t.deck:64:", "unexpected card", "after the last card"});
}

TEST(DeckReader, ValuesTheReportForbids) {
  // equal mass diameters D3 = D4 (segment 2: D4 = 2.4724 -> D3 = 2.4724)
  expectError(edit(kDeck, 5, 41, "    2.4724"), {"t.deck:5:", "Card 4 (shaft segment 2", "columns 51-60 (D4",
                                                  "equal mass diameters", "valid: D4 > D3 >= 0"});
  // two lumped masses at one station (issue 17: they were summed silently)
  expectError(edit(kDeck, 38, 6, "    1"), {"t.deck:38:", "Card 6 (lumped mass 2", "columns 6-10", "= 1",
                                           "is already the station of lumped mass 1", "one lumped mass per station"});
  expectError(edit(kDeck, 3, 1, "   76"), {"t.deck:3:", "columns 1-5 (LSEG", "= 76 is out of range", "1..75",
                                          "maximum is 75 segments"});
  expectError(edit(kDeck, 3, 26, "   21"), {"t.deck:3:", "columns 26-30 (LEXI", "= 21", "1..20"});
  expectError(edit(kDeck, 3, 16, "    5"), {"columns 16-20 (LBEA", "= 5", "0..4"});
  expectError(edit(kDeck, 58, 1, "    1"), {"t.deck:58:", "Card 9", "columns 1-5 (K8", "no degree of freedom"});
  // 9 action stations with code 8 = 45 degrees of freedom > 40
  auto d = edit(kDeck, 3, 26, "    9");
  d = edit(d, 57, 1, "    2    3    4    5    6    7    8    9   10");
  d = edit(d, 58, 1, "    8    8    8    8    8    8    8    8    8");
  expectError(d, {"t.deck:58:", "Card 9", "total 45 degrees of freedom", "at most 40"});
  expectError(edit(kDeck, 60, 1, "   12"), {"t.deck:60:", "Card 11 (speed loop range, speed group 1), columns 1-5 (I7",
                                          "= 12", "1..11"});
  expectError(edit(kDeck, 63, 1, "    3"), {"t.deck:63:", "Card 14", "columns 1-5 (IRUN", "LRUN = 1 on Card 10"});
  expectError(edit(kDeck, 1, 1, "    0"), {"t.deck:1:", "Card 1", "columns 1-5 (NCASE", "Tape 10"});
  expectError(edit(kDeck, 36, 6, "    2"), {"t.deck:36:", "Card 5 (material 1", "columns 6-10 (N", "must be 1"});
}

TEST(DeckReader, RecognisesDecks) {
  EXPECT_TRUE(looksLikeDeck(std::string(WHIRL_SOURCE_DIR) + "/models/tonnesen_lund/critical_speeds.deck"));
  EXPECT_FALSE(looksLikeDeck(std::string(WHIRL_SOURCE_DIR) + "/models/tonnesen_lund/model.toml"));
  EXPECT_FALSE(looksLikeDeck(std::string(WHIRL_SOURCE_DIR) + "/models/tonnesen_lund/study.ini"));
}
