#include "DeckReaderImpl.hpp"

namespace whirl::deck::detail {

void Reader::card14() {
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

/// The index of the action station `station` with force (or moment) capability; -1 if none.
int Reader::capability(int station, bool moment) const {
  for (std::size_t i = 0; i < d_.action_stations.size(); ++i) {
    const int c = d_.action_codes[i];
    const bool force_ok = c == 3 || c == 5 || c == 7 || c == 8, moment_ok = c == 4 || c == 6 || c == 7 || c == 8;
    if (d_.action_stations[i] == station && (moment ? moment_ok : force_ok)) return int(i);
  }
  return -1;
}

/// The Level II cards of speed group g: Cards 15-16C per combination, Cards 17 per iteration set.
void Reader::levelTwo(int g) {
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
    for (int r = 1; r <= d_.control.ibrg; ++r) cc.revisions.push_back(revision(r, at, prev));
    if (excitation) {
      cc.has_excitation = true;
      excitationCards(cc.excitation, at, prev);
    }
    l2.combinations.push_back(cc);
    for (std::size_t s = 0; s < ends.size(); ++s)
      if (ends[s] == k) l2.starts.push_back(startValues(s, gs));
  }
  d_.level2.push_back(l2);
}

/// Card 15 of bearing revision r with its Card 15A (or the data of `prev`, IREV = 0).
RevisionCard Reader::revision(int r, const std::string& at, const CombinationCards* prev) {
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
  return rc;
}

/// Card 16 of a combination with its Cards 16A-16C (or the data of `prev`, IFDATA = 0).
void Reader::excitationCards(ExcitationCard& e, const std::string& at, const CombinationCards* prev) {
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
    excitationValues(e, at);
  }
}

/// Cards 16A-16C: the excited stations, their excitation types and their values.
void Reader::excitationValues(ExcitationCard& e, const std::string& at) {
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

/// The Cards 17 of iteration set `set` (0-based): |IGEN| starting values.
StartCards Reader::startValues(std::size_t set, const std::string& gs) {
  StartCards st;
  const int m = d_.control.igen < 0 ? -d_.control.igen : d_.control.igen;
  for (int i = 1; i <= m; ++i) {
    const auto& c = L::card17();
    in_.next("Card 17 (starting value " + to_string(i) + " of iteration set " + to_string(set + 1) + ", " + gs + ")",
             "IBEG = -1 and |IGEN| = " + to_string(m) + " on Card 14");
    in_.onlyFields(c);
    const double fr = real(c, 0), cb = real(c, 1);
    positive(c[0], fr);
    st.pairs.push_back({fr, cb});
  }
  return st;
}

}  // namespace whirl::deck::detail
