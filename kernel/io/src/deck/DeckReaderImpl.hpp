#pragma once
/// @file DeckReaderImpl.hpp
/// The reader behind readDeckText, internal to whirl::io: the Level I cards (1-13) are read in
/// DeckReader.cpp, the Level II cards (14-17) in DeckLevelTwo.cpp.
#include <initializer_list>
#include <string>
#include <vector>

#include "whirl/io/deck/CardLayout.hpp"
#include "whirl/io/deck/CardStream.hpp"
#include "whirl/io/deck/Deck.hpp"
#include "whirl/core/NumberText.hpp"

namespace whirl::deck::detail {

namespace L = layout;
using std::to_string;

inline std::string num(double v) { return significant(v, 10); }

/// Reads the cards in the order the report's program reads them.
class Reader {
 public:
  Reader(const std::string& text, const std::string& file) : in_(text, file) { d_.file = file; }

  Deck run();

 private:
  CardStream in_;
  Deck d_;
  int stations() const { return d_.lseg + 1; }

  int integer(const L::Fields& f, std::size_t i) { return int(in_.integer(f[i])); }
  double real(const L::Fields& f, std::size_t i) { return in_.real(f[i]); }
  void choice(const FieldSpec& f, long v, std::initializer_list<long> ok, const std::string& valid) {
    for (long o : ok)
      if (v == o) return;
    in_.reject(f, "= " + to_string(v), "is not allowed", valid);
  }
  void range(const FieldSpec& f, long v, long lo, long hi, const std::string& what) {
    if (v < lo || v > hi) in_.reject(f, "= " + to_string(v), "is out of range", to_string(lo) + ".." + to_string(hi) + what);
  }
  void index(const FieldSpec& f, long v, long expected, const std::string& count_card) {
    if (v != expected)
      in_.reject(f, "= " + to_string(v), "is not the expected index " + to_string(expected),
                 to_string(expected) + " (cards in order; if the cards are right, the count " + count_card +
                     " disagrees with the cards that follow)");
  }
  void station(const FieldSpec& f, long v) {
    range(f, v, 1, stations(), " (stations of LSEG = " + to_string(d_.lseg) + " segments)");
  }
  void positive(const FieldSpec& f, double v) {
    if (!(v > 0)) in_.reject(f, "= " + num(v), "must be positive", "a value > 0");
  }
  void nonNegative(const FieldSpec& f, double v) {
    if (!(v >= 0)) in_.reject(f, "= " + num(v), "must not be negative", "a value >= 0");
  }

  // Level I: Cards 1-13 (DeckReader.cpp)
  void card1();
  void card2();
  void card3();
  void card4(int k);
  void card5(int k);
  void card6(int k);
  void card7(int k);
  std::vector<int> list(int n, const std::string& card, const char* name, const char* meaning, const std::string& why);
  void actionCards();
  void speedGroup(int g);
  void speedRange(SpeedGroup& sg, const std::string& gs, const std::string& why);
  std::vector<NominalCard> nominalSet(int p, const std::string& gs);
  FrequencyGroupCard frequencyGroup(int j, const SpeedGroup& sg, const std::string& gs);

  // Level II: Cards 14-17 (DeckLevelTwo.cpp)
  void card14();
  int capability(int station, bool moment) const;
  void levelTwo(int g);
  RevisionCard revision(int r, const std::string& at, const CombinationCards* prev);
  void excitationCards(ExcitationCard& e, const std::string& at, const CombinationCards* prev);
  void excitationValues(ExcitationCard& e, const std::string& at);
  StartCards startValues(std::size_t set, const std::string& gs);
};

}  // namespace whirl::deck::detail
