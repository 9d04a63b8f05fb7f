#include "whirl/io/deck/DeckReader.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "whirl/io/deck/CardLayout.hpp"
#include "whirl/io/deck/CardStream.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/core/NumberText.hpp"

namespace whirl::deck {

namespace {

namespace L = layout;
using std::to_string;

std::string num(double v) { return significant(v, 10); }

/// Reads the cards in the order the report's program reads them.
class Reader {
 public:
  Reader(const std::string& text, const std::string& file) : in_(text, file) { d_.file = file; }

  Deck run() {
    card1();
    card2();
    card3();
    for (int k = 1; k <= d_.lseg; ++k) card4(k);
    for (int k = 1; k <= d_.lmat; ++k) card5(k);
    for (int k = 1; k <= d_.lmas; ++k) card6(k);
    for (int k = 1; k <= d_.lbea; ++k) card7(k);
    actionCards();
    for (int g = 1; g <= d_.ncase; ++g) speedGroup(g);
    d_.has_level2 = d_.krun == 1;
    if (d_.has_level2) {
      card14();
      for (int g = 1; g <= d_.ncase; ++g) levelTwo(g);
    }
    in_.expectEnd(d_.has_level2 ? "the Level II cards of speed group " + to_string(d_.ncase)
                                : "KRUN = 0 on Card 1: Level I only, the deck ends with the Cards 10-13 of speed group " +
                                      to_string(d_.ncase));
    return d_;
  }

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

  void card1() {
    const auto& f = L::card1();
    in_.next("Card 1 (number of speed groups and execution level)");
    in_.onlyFields(f);
    d_.ncase = integer(f, 0);
    d_.krun = integer(f, 1);
    if (d_.ncase == 0)
      in_.reject(f[0], "= 0", "asks for the Level I data stored on Tape 10 by an earlier run, which Whirl does not keep",
                 "NCASE >= 1 with Cards 2-13 in the deck (run the Level I deck and the Level II cards together)");
    range(f[0], d_.ncase, 1, 999, "");
    choice(f[1], d_.krun, {0, 1}, "0 (Level I only) or 1 (Level I and II)");
  }

  void card2() {
    in_.next("Card 2 (title)");
    const std::string id = in_.text(1, 16), title = in_.text(17, 64);
    auto trim = [](std::string s) {
      const auto e = s.find_last_not_of(' ');
      return e == std::string::npos ? std::string() : s.substr(0, e + 1);
    };
    d_.ident = trim(id);
    d_.title = trim(title);
    const auto b = d_.title.find_first_not_of(' ');
    d_.title = b == std::string::npos ? "" : d_.title.substr(b);
  }

  void card3() {
    const auto& f = L::card3();
    in_.next("Card 3 (rotor model parameters)");
    in_.onlyFields(f);
    d_.lseg = integer(f, 0);
    d_.lmat = integer(f, 1);
    d_.lmas = integer(f, 2);
    d_.lbea = integer(f, 3);
    d_.ltyp = integer(f, 4);
    d_.lexi = integer(f, 5);
    d_.lpri = integer(f, 6);
    range(f[0], d_.lseg, 1, kMaxSegments, " (the report's maximum is 75 segments)");
    range(f[1], d_.lmat, 1, d_.lseg, " (at least one material, at most one per segment)");
    range(f[2], d_.lmas, 0, d_.lseg + 1, " (lumped masses, at most one per station)");
    range(f[3], d_.lbea, 0, kMaxBearings, " (the report's maximum is 4 bearings)");
    choice(f[4], d_.ltyp, {1, 2, 3}, "1 torsion, 2 bending, 3 both");
    range(f[5], d_.lexi, 1, kMaxActionStations, " (the report's maximum is 20 action stations)");
    choice(f[6], d_.lpri, {0, -1}, "0 (print Level I bearing data) or -1 (suppress)");
  }

  void card4(int k) {
    const auto& f = L::card4();
    in_.next("Card 4 (shaft segment " + to_string(k) + " of LSEG = " + to_string(d_.lseg) + ")",
             "Card 3 columns 1-5 say LSEG = " + to_string(d_.lseg));
    SegmentCard s;
    s.index = integer(f, 0);
    index(f[0], s.index, k, "LSEG on Card 3, columns 1-5");
    in_.onlyFields(f);
    s.length = real(f, 1);
    s.stiffness_id = real(f, 2);
    s.stiffness_od = real(f, 3);
    s.mass_id = real(f, 4);
    s.mass_od = real(f, 5);
    positive(f[1], s.length);
    nonNegative(f[2], s.stiffness_id);
    if (!(s.stiffness_od > s.stiffness_id))
      in_.reject(f[3], "= " + num(s.stiffness_od), "is not larger than D1 = " + num(s.stiffness_id), "D2 > D1 >= 0");
    nonNegative(f[4], s.mass_id);
    if (s.mass_od == s.mass_id)
      in_.reject(f[5], "= " + num(s.mass_od),
                 "equals D3: the report forbids equal mass diameters (the program's scaling divides by the mass area)",
                 "D4 > D3 >= 0");
    if (!(s.mass_od > s.mass_id))
      in_.reject(f[5], "= " + num(s.mass_od), "is smaller than D3 = " + num(s.mass_id), "D4 > D3 >= 0");
    d_.segments.push_back(s);
  }

  void card5(int k) {
    const auto& f = L::card5();
    in_.next("Card 5 (material " + to_string(k) + " of LMAT = " + to_string(d_.lmat) + ")",
             "Card 3 columns 6-10 say LMAT = " + to_string(d_.lmat));
    MaterialCard m;
    m.index = integer(f, 0);
    index(f[0], m.index, k, "LMAT on Card 3, columns 6-10");
    in_.onlyFields(f);
    m.first = integer(f, 1);
    if (k == 1 && m.first != 1) in_.reject(f[1], "= " + to_string(m.first), "on the first Card 5 must be 1", "1");
    if (k > 1) range(f[1], m.first, d_.materials.back().first + 1, d_.lseg, " (after the previous material's start)");
    m.density = real(f, 2);
    m.E = real(f, 3);
    m.G = real(f, 4);
    positive(f[2], m.density);
    positive(f[3], m.E);
    positive(f[4], m.G);
    d_.materials.push_back(m);
  }

  void card6(int k) {
    const auto& f = L::card6();
    in_.next("Card 6 (lumped mass " + to_string(k) + " of LMAS = " + to_string(d_.lmas) + ")",
             "Card 3 columns 11-15 say LMAS = " + to_string(d_.lmas));
    MassCard m;
    m.index = integer(f, 0);
    index(f[0], m.index, k, "LMAS on Card 3, columns 11-15");
    in_.onlyFields(f);
    m.station = integer(f, 1);
    station(f[1], m.station);
    m.weight = real(f, 2);
    m.polar = real(f, 3);
    m.transverse = real(f, 4);
    m.offset = real(f, 5);
    nonNegative(f[2], m.weight);
    nonNegative(f[3], m.polar);
    nonNegative(f[4], m.transverse);
    d_.masses.push_back(m);
  }

  void card7(int k) {
    const auto& f = L::card7();
    in_.next("Card 7 (bearing " + to_string(k) + " of LBEA = " + to_string(d_.lbea) + ")",
             "Card 3 columns 16-20 say LBEA = " + to_string(d_.lbea));
    BearingCard b;
    b.index = integer(f, 0);
    index(f[0], b.index, k, "LBEA on Card 3, columns 16-20");
    in_.onlyFields(f);
    b.station = integer(f, 1);
    station(f[1], b.station);
    for (int i = 0; i < 2; ++i) {
      b.misalignment[std::size_t(i)] = real(f, std::size_t(2 + i));
      b.static_k[std::size_t(i)] = real(f, std::size_t(4 + i));
      b.static_angular[std::size_t(i)] = real(f, std::size_t(6 + i));
      nonNegative(f[std::size_t(4 + i)], b.static_k[std::size_t(i)]);
      nonNegative(f[std::size_t(6 + i)], b.static_angular[std::size_t(i)]);
    }
    d_.bearings.push_back(b);
  }

  /// A list of n integers on 16I5 cards; values past n must be blank.
  std::vector<int> list(int n, const std::string& card, const char* name, const char* meaning,
                        const std::string& why) {
    std::vector<int> out;
    const int cards = (n + L::kListPerCard - 1) / L::kListPerCard;
    for (int c = 0; c < cards; ++c) {
      in_.next(card + (cards > 1 ? " (card " + to_string(c + 1) + " of " + to_string(cards) + ")" : ""), why);
      std::vector<FieldSpec> fields;
      for (int i = c * L::kListPerCard; i < std::min(n, (c + 1) * L::kListPerCard); ++i)
        fields.push_back(L::listField(i, name, meaning));
      try {
        in_.onlyFields(fields);
      } catch (const InputError& e) {
        throw InputError(std::string(e.what()) + " (" + why + ")");
      }
      for (const auto& f : fields) out.push_back(int(in_.integer(f)));
    }
    return out;
  }

  void actionCards() {
    const std::string why = "Card 3 columns 26-30 say LEXI = " + to_string(d_.lexi);
    d_.action_stations = list(d_.lexi, "Card 8 (action stations)", "N8", "action station", why);
    int i = 0;
    for (int s : d_.action_stations) {  // re-check against the card (place is the last card 8)
      if (s < 1 || s > stations())
        in_.reject(L::listField(i, "N8", "action station"), "= " + to_string(s), "is out of range",
                   "1.." + to_string(stations()) + " (an action station; a blank field reads as 0: " + why + ")");
      ++i;
    }
    d_.action_codes = list(d_.lexi, "Card 9 (action station capability)", "K8", "capability code", why);
    int dof = 0;
    i = 0;
    for (int c : d_.action_codes) {
      const FieldSpec f = L::listField(i++, "K8", "capability code");
      if (c == 1) in_.reject(f, "= 1", "gives the station no degree of freedom", "2..8 (2 torque, 3 force, 4 moment, 5 torque+force, 6 torque+moment, 7 force+moment, 8 all)");
      range(f, c, 2, 8, " (2 torque, 3 force, 4 moment, 5 torque+force, 6 torque+moment, 7 force+moment, 8 all)");
      dof += dofCount(c);
    }
    if (dof > kMaxDof)
      in_.reject(L::listField(0, "K8", "capability codes"), "total " + to_string(dof) + " degrees of freedom",
                 "exceeds the report's maximum", "at most 40 (torque 1, lateral force 2, lateral moment 2 each)");
  }

  void speedGroup(int g) {
    SpeedGroup sg;
    const std::string why = "Card 1 columns 1-5 say NCASE = " + to_string(d_.ncase) + " speed groups";
    const std::string gs = "speed group " + to_string(g);
    {
      const auto& f = L::card10();
      in_.next("Card 10 (run mode control, " + gs + ")", why);
      in_.onlyFields(f);
      sg.lrun = integer(f, 0);
      choice(f[0], sg.lrun, {0, 1}, "1 (synchronous) or 0 (asynchronous)");
    }
    {
      const auto& f = L::card11();
      in_.next("Card 11 (speed loop range, " + gs + ")", why);
      in_.onlyFields(f);
      sg.points = integer(f, 0);
      sg.frequency_groups = integer(f, 1);
      sg.lo = real(f, 2);
      sg.hi = real(f, 3);
      range(f[0], sg.points, 1, kMaxPoints, " (the report's maximum is 11 speed points)");
      if (sg.lrun == 0 && sg.points != 1)
        in_.reject(f[0], "= " + to_string(sg.points), "with LRUN = 0 (asynchronous)", "1 (one speed per speed group)");
      if (sg.lrun == 1) range(f[1], sg.frequency_groups, 0, 1, " (synchronous: one frequency per speed, IFRE defaults to 1)");
      else range(f[1], sg.frequency_groups, 1, kMaxFrequencyGroups, " (the report's maximum is 5 frequency groups)");
      if (sg.lrun == 1) sg.frequency_groups = 1;
      nonNegative(f[2], sg.lo);
      if (sg.points > 1 && !(sg.lo > 0))
        in_.reject(f[2], "= " + num(sg.lo), "cannot start a geometric progression", "SPE1 > 0");
      if (sg.points > 1 && !(sg.hi > sg.lo))
        in_.reject(f[3], "= " + num(sg.hi), "is not above SPE1 = " + num(sg.lo), "SPE2 > SPE1 when I7 > 1");
    }
    bool ended = d_.lbea == 0;
    for (int p = 1; p <= sg.points; ++p) {
      if (!ended) {
        std::vector<NominalCard> set;
        for (int b = 1; b <= d_.lbea; ++b) {
          const auto& f = L::card12();
          in_.next("Card 12 (Level I bearing " + to_string(b) + ", speed point " + to_string(p) + " of " + gs + ")",
                   "LBEA = " + to_string(d_.lbea) + " cards per speed point until I6 = 0");
          NominalCard n;
          n.bearing = integer(f, 0);
          index(f[0], n.bearing, b, "LBEA on Card 3, columns 16-20");
          in_.onlyFields(f);
          n.more = integer(f, 1);
          choice(f[1], n.more, {0, 1}, "1 (continue) or 0 (last Card 12 of the speed group)");
          if (n.more == 0 && b != d_.lbea)
            in_.reject(f[1], "= 0", "on bearing " + to_string(b) + " of " + to_string(d_.lbea),
                       "I6 = 0 only on the card of the last bearing (the set of a speed point is complete)");
          n.k = real(f, 2);
          n.k_theta = real(f, 3);
          nonNegative(f[2], n.k);
          nonNegative(f[3], n.k_theta);
          set.push_back(n);
        }
        ended = set.back().more == 0;
        sg.nominal.push_back(set);
      }
      if (sg.lrun == 0)
        for (int j = 1; j <= sg.frequency_groups; ++j) {
          const auto& f = L::card13();
          in_.next("Card 13 (frequency group " + to_string(j) + " of " + gs + ")",
                   "Card 11 columns 6-10 say IFRE = " + to_string(sg.frequency_groups));
          FrequencyGroupCard c;
          c.index = integer(f, 0);
          index(f[0], c.index, j, "IFRE on Card 11, columns 6-10");
          in_.onlyFields(f);
          c.points = integer(f, 1);
          range(f[1], c.points, 1, kMaxPoints, " (the report's maximum is 11 frequency points)");
          c.lo = real(f, 2);
          c.hi = real(f, 3);
          positive(f[2], c.lo);
          if (c.points > 1 && !(c.hi > c.lo))
            in_.reject(f[3], "= " + num(c.hi), "is not above FR1 = " + num(c.lo), "FR2 > FR1 when I8 > 1");
          sg.frequencies.push_back(c);
        }
    }
    d_.groups.push_back(sg);
  }

  void card14() {
    const auto& f = L::card14();
    in_.next("Card 14 (Level II run mode control)", "KRUN = 1 on Card 1");
    in_.onlyFields(f);
    ControlCard& c = d_.control;
    c.irun = integer(f, 0);
    c.itype = integer(f, 1);
    c.ibrg = integer(f, 2);
    c.ipri = integer(f, 3);
    c.idiag = integer(f, 4);
    c.igen = integer(f, 5);
    c.islo = integer(f, 6);
    c.ibeg = integer(f, 7);
    range(f[0], c.irun, 1, 5, " (1 critical speeds, 2 unbalance response, 3 asynchronous resonance, 4 asynchronous response, 5 stability)");
    const int need = c.irun <= 2 ? 1 : 0;
    for (std::size_t g = 0; g < d_.groups.size(); ++g)
      if (d_.groups[g].lrun != need)
        in_.reject(f[0], "= " + to_string(c.irun),
                   "does not match LRUN = " + to_string(d_.groups[g].lrun) + " on Card 10 of speed group " + to_string(g + 1),
                   "IRUN 1 or 2 with LRUN = 1, IRUN 3, 4 or 5 with LRUN = 0");
    choice(f[1], c.itype, {0, 1}, "0 (whirling) or 1 (space fixed)");
    range(f[2], c.ibrg, 0, 2 * kMaxActionStations, " (bearing revisions, lineal and angular)");
    choice(f[3], c.ipri, {0, -1}, "0 (print) or -1 (suppress)");
    range(f[4], c.idiag, 0, 2, " (0 no diagnostics, 2 complete)");
    range(f[5], c.igen, -50, 50, " (damped modes per group; < 0 with the iteration record)");
    range(f[6], c.islo, -3, 3, " (|ISLO| should not exceed 3)");
    choice(f[7], c.ibeg, {0, -1}, "0 (internal starting values) or -1 (Card 17)");
  }

  int capability(int station, bool moment) const {
    for (std::size_t i = 0; i < d_.action_stations.size(); ++i) {
      const int c = d_.action_codes[i];
      const bool force_ok = c == 3 || c == 5 || c == 7 || c == 8, moment_ok = c == 4 || c == 6 || c == 7 || c == 8;
      if (d_.action_stations[i] == station && (moment ? moment_ok : force_ok)) return int(i);
    }
    return -1;
  }

  void levelTwo(int g) {
    const SpeedGroup& sg = d_.groups[std::size_t(g - 1)];
    LevelTwoGroup l2;
    const int n = combinationCount(sg);
    const auto ends = iterationSetEnds(sg, d_.control);
    const bool excitation = d_.control.irun == 2 || d_.control.irun == 4;
    const std::string gs = "speed group " + to_string(g);
    for (int k = 0; k < n; ++k) {
      const std::string at = "combination " + to_string(k + 1) + " of " + to_string(n) + ", " + gs;
      CombinationCards cc;
      const CombinationCards* prev = !l2.combinations.empty() ? &l2.combinations.back()
                                     : (!d_.level2.empty() ? &d_.level2.back().combinations.back() : nullptr);
      for (int r = 1; r <= d_.control.ibrg; ++r) {
        const auto& f = L::card15();
        in_.next("Card 15 (bearing revision " + to_string(r) + ", " + at + ")",
                 "Card 14 columns 11-15 say IBRG = " + to_string(d_.control.ibrg));
        RevisionCard rc;
        rc.index = integer(f, 0);
        index(f[0], rc.index, r, "IBRG on Card 14, columns 11-15");
        in_.onlyFields(f);
        rc.station = integer(f, 1);
        station(f[1], rc.station);
        rc.type = integer(f, 2);
        choice(f[2], rc.type, {1, 2}, "1 (lineal) or 2 (angular)");
        if (capability(rc.station, rc.type == 2) < 0)
          in_.reject(f[1], "= " + to_string(rc.station),
                     std::string("is not an action station with ") + (rc.type == 2 ? "moment" : "force") + " capability",
                     std::string("a station of Card 8 whose Card 9 code includes a lateral ") + (rc.type == 2 ? "moment (4, 6, 7, 8)" : "force (3, 5, 7, 8)"));
        rc.irev = integer(f, 3);
        choice(f[3], rc.irev, {0, 1}, "0 (previous data) or 1 (read Card 15A)");
        if (rc.irev == 0) {
          if (!prev) in_.reject(f[3], "= 0", "at the first combination: there is no previous data", "1 (read Card 15A)");
          const RevisionCard& p = prev->revisions[std::size_t(r - 1)];
          if (p.station != rc.station || p.type != rc.type)
            in_.reject(f[1], "= " + to_string(rc.station) + " (KBRG " + to_string(rc.type) + ")",
                       "reuses the data of a different bearing (previous: station " + to_string(p.station) + ", KBRG " + to_string(p.type) + ")",
                       "IREV = 1 with Card 15A when the revised bearing changes");
          rc.c = p.c;
        } else {
          const auto& a = L::card15a();
          in_.next("Card 15A (coefficients of bearing revision " + to_string(r) + ", " + at + ")", "IREV = 1 on Card 15");
          in_.onlyFields(a);
          for (std::size_t i = 0; i < 8; ++i) rc.c[i] = real(a, i);
        }
        cc.revisions.push_back(rc);
      }
      if (excitation) {
        cc.has_excitation = true;
        ExcitationCard& e = cc.excitation;
        const auto& f = L::card16();
        in_.next("Card 16 (excitation control, " + at + ")", "IRUN = " + to_string(d_.control.irun) + " on Card 14");
        in_.onlyFields(f);
        e.count = integer(f, 0);
        e.ifdata = integer(f, 1);
        range(f[0], e.count, 1, kMaxActionStations, " (excited stations)");
        choice(f[1], e.ifdata, {0, 1}, "0 (previous data) or 1 (read Cards 16A-16C)");
        if (e.ifdata == 0) {
          if (!prev || !prev->has_excitation)
            in_.reject(f[1], "= 0", "at the first combination: there is no previous data", "1 (read Cards 16A-16C)");
          if (prev->excitation.count != e.count)
            in_.reject(f[0], "= " + to_string(e.count), "differs from the previous IFORCE = " + to_string(prev->excitation.count),
                       "the previous count with IFDATA = 0, or IFDATA = 1 with new Cards 16A-16C");
          e.stations = prev->excitation.stations;
          e.types = prev->excitation.types;
          e.values = prev->excitation.values;
        } else {
          const std::string why = "IFORCE = " + to_string(e.count) + " on Card 16";
          e.stations = list(e.count, "Card 16A (excited stations, " + at + ")", "NFORCE", "excited station", why);
          e.types = list(e.count, "Card 16B (excitation types, " + at + ")", "KFORCE", "excitation type", why);
          for (std::size_t i = 0; i < e.types.size(); ++i) {
            const FieldSpec t = L::listField(int(i), "KFORCE", "excitation type");
            if (d_.control.irun == 2) choice(t, e.types[i], {1}, "1 (lateral force: unbalance) for IRUN = 2");
            else choice(t, e.types[i], {1, 2}, "1 (lateral force) or 2 (lateral moment)");
            if (capability(e.stations[i], e.types[i] == 2) < 0)
              in_.reject(L::listField(int(i), "NFORCE", "excited station"), "= " + to_string(e.stations[i]) + " (Card 16A)",
                         "is not an action station with the capability of its excitation type",
                         "a station of Card 8 whose Card 9 code includes a lateral force (3, 5, 7, 8) or moment (4, 6, 7, 8)");
          }
          for (int i = 0; i < e.count; ++i) {
            const auto& c = L::card16c();
            in_.next("Card 16C (excitation of station " + to_string(e.stations[std::size_t(i)]) + ", " + at + ")", why);
            in_.onlyFields(c);
            e.values.push_back({real(c, 0), real(c, 1), real(c, 2), real(c, 3)});
          }
        }
      }
      l2.combinations.push_back(cc);
      for (std::size_t s = 0; s < ends.size(); ++s)
        if (ends[s] == k) {
          StartCards st;
          const int m = d_.control.igen < 0 ? -d_.control.igen : d_.control.igen;
          for (int i = 1; i <= m; ++i) {
            const auto& c = L::card17();
            in_.next("Card 17 (starting value " + to_string(i) + " of iteration set " + to_string(s + 1) + ", " + gs + ")",
                     "IBEG = -1 and |IGEN| = " + to_string(m) + " on Card 14");
            in_.onlyFields(c);
            const double fr = real(c, 0), cb = real(c, 1);
            positive(c[0], fr);
            st.pairs.push_back({fr, cb});
          }
          l2.starts.push_back(st);
        }
    }
    d_.level2.push_back(l2);
  }
};

}  // namespace

Deck readDeckText(const std::string& text, const std::string& file) { return Reader(text, file).run(); }

Deck readDeckFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open deck file");
  std::stringstream ss;
  ss << in.rdbuf();
  return readDeckText(ss.str(), path);
}

bool looksLikeDeck(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".deck") return true;
  if (ext == ".toml") return false;
  std::ifstream in(path);
  std::string first;
  if (!in || !std::getline(in, first)) return false;
  if (!first.empty() && first.back() == '\r') first.pop_back();
  if (first.size() > 10 || first.find_first_not_of(' ') == std::string::npos) return false;
  for (char c : first)
    if (c != ' ' && c != '-' && (c < '0' || c > '9')) return false;
  return true;
}

}  // namespace whirl::deck
