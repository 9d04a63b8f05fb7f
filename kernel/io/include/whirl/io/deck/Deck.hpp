#pragma once
/// @file Deck.hpp
/// The content of one input set-up of the seed report's program (AFAPL-TR-78-6 Part I,
/// Sec. 3.1, Cards 1-17), card by card, in the deck's own units (in, lb, psi, rpm, Hz;
/// weights and inertias weight based, divided by g = 386.4 in/s^2 by the program).
/// DeckReader fills it from card images, DeckWriter writes it back; the conversions to and
/// from a Whirl model and study are in DeckToWhirl / WhirlToDeck.
#include <array>
#include <string>
#include <vector>
#include "whirl/core/Export.hpp"

namespace whirl::deck {

/// The report program's gravity constant [in/s^2].
inline constexpr double kDeckGravity = 386.4;

/// Limits the report states for its listing.
inline constexpr int kMaxSegments = 75, kMaxBearings = 4, kMaxActionStations = 20, kMaxDof = 40,
                     kMaxPoints = 11, kMaxFrequencyGroups = 5;

struct SegmentCard {  ///< Card 4
  int index = 0;
  double length = 0, stiffness_id = 0, stiffness_od = 0, mass_id = 0, mass_od = 0;
};
struct MaterialCard {  ///< Card 5
  int index = 0, first = 1;  ///< first: station (= segment) number where the material starts
  double density = 0, E = 0, G = 0;  ///< weight density lb/in^3, psi, psi
};
struct MassCard {  ///< Card 6
  int index = 0, station = 0;
  double weight = 0, polar = 0, transverse = 0, offset = 0;
};
struct BearingCard {  ///< Card 7 (static data, used for the load distribution only)
  int index = 0, station = 0;
  std::array<double, 2> misalignment{{0, 0}}, static_k{{0, 0}}, static_angular{{0, 0}};
};
struct NominalCard {  ///< Card 12
  int bearing = 0, more = 1;  ///< I6: 1 continue, 0 last card of the speed group
  double k = 0, k_theta = 0;
};
struct FrequencyGroupCard {  ///< Card 13
  int index = 0, points = 1;
  double lo = 0, hi = 0;
};
struct SpeedGroup {  ///< Cards 10-13
  int lrun = 1;                 ///< Card 10: 1 synchronous, 0 asynchronous
  int points = 1, frequency_groups = 1;  ///< Card 11: I7, IFRE
  double lo = 0, hi = 0;        ///< Card 11: SPE1, SPE2 [rpm]
  /// Card 12 sets, one per speed point until a set ends with I6 = 0 (later points reuse it).
  std::vector<std::vector<NominalCard>> nominal;
  std::vector<FrequencyGroupCard> frequencies;  ///< Card 13 (LRUN = 0)
};
struct ControlCard {  ///< Card 14
  int irun = 1, itype = 0, ibrg = 0, ipri = 0, idiag = 0, igen = 0, islo = 0, ibeg = 0;
};
struct RevisionCard {  ///< Card 15 and 15A
  int index = 0, station = 0, type = 1, irev = 0;  ///< type: 1 lineal, 2 angular
  std::array<double, 8> c{};  ///< KXX BXX KXY BXY KYX BYX KYY BYY (Card 15A, when irev = 1)
};
struct ExcitationCard {  ///< Card 16 and 16A-16C
  int count = 0, ifdata = 0;
  std::vector<int> stations, types;          ///< 16A, 16B (1 force, 2 moment)
  std::vector<std::array<double, 4>> values; ///< 16C: F1 G1 F2 G2 per station
};
/// The Level II cards of one speed-frequency combination (Cards 15-16).
struct CombinationCards {
  std::vector<RevisionCard> revisions;  ///< IBRG cards
  bool has_excitation = false;          ///< Card 16 present (IRUN 2, 4)
  ExcitationCard excitation;
};
/// Starting values of one iteration set (Card 17): |IGEN| pairs (frequency Hz, damping lb-s/in).
struct StartCards {
  std::vector<std::array<double, 2>> pairs;
};
struct LevelTwoGroup {  ///< Cards 15-17 of one speed group
  std::vector<CombinationCards> combinations;  ///< every speed-frequency combination, in loop order
  std::vector<StartCards> starts;              ///< per iteration set (IBEG = -1, IGEN != 0)
};

struct Deck {
  std::string file;           ///< for messages
  int ncase = 1, krun = 1;    ///< Card 1
  std::string ident, title;   ///< Card 2
  int lseg = 0, lmat = 0, lmas = 0, lbea = 0, ltyp = 2, lexi = 0, lpri = 0;  ///< Card 3
  std::vector<SegmentCard> segments;
  std::vector<MaterialCard> materials;
  std::vector<MassCard> masses;
  std::vector<BearingCard> bearings;
  std::vector<int> action_stations, action_codes;  ///< Cards 8, 9
  std::vector<SpeedGroup> groups;
  bool has_level2 = false;  ///< KRUN = 1: Card 14 and the Level II cards follow
  ControlCard control;
  std::vector<LevelTwoGroup> level2;  ///< per speed group
};

/// Speed-frequency combinations of a speed group, in the program's loop order.
WHIRL_API int combinationCount(const SpeedGroup& g);
/// Iteration sets of a speed group (Card 17 sets): 1 for IRUN 2, one per frequency group for
/// IRUN 4 and 5, 0 otherwise or when IGEN = 0 or IBEG = 0.
WHIRL_API int iterationSets(const SpeedGroup& g, const ControlCard& c);
/// Combinations that close each iteration set (Card 17 follows them), 0-based.
WHIRL_API std::vector<int> iterationSetEnds(const SpeedGroup& g, const ControlCard& c);
/// Number of degrees of freedom of an action capability code (report Card 9 table).
WHIRL_API int dofCount(int code);

}  // namespace whirl::deck
