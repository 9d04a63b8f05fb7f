#include "whirl/io/deck/DeckReader.hpp"

#include <filesystem>
#include <fstream>
#include <tuple>

#include "DeckReaderImpl.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/core/Files.hpp"

namespace whirl::deck {

namespace detail {

Deck Reader::run() {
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

void Reader::card1() {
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

void Reader::card2() {
  in_.next("Card 2 (title)");
  const std::string id = in_.text(1, 16), title = in_.text(17, 64);
  // the report's cards are 80-column ASCII; the text becomes a TOML string and a comment
  for (const auto& [text, first, what] :
       {std::tuple<const std::string&, int, const char*>{id, 1, "identification"}, {title, 17, "title"}}) {
    for (std::size_t k = 0; k < text.size(); ++k) {
      const unsigned char c = static_cast<unsigned char>(text[k]);
      if ((c >= 0x20 && c < 0x7f) || c == '\t') continue;
      static const char* hex = "0123456789ABCDEF";
      throw InputError(in_.place().file + ":" + std::to_string(in_.place().line) + ": Card 2 (" + what + "), column " +
                       std::to_string(first + int(k)) + ": byte 0x" + std::string{hex[c >> 4], hex[c & 15]} +
                       "; valid: printable ASCII (the report's cards are 80-column ASCII text)");
    }
  }
  auto trim = [](std::string s) {
    const auto e = s.find_last_not_of(' ');
    return e == std::string::npos ? std::string() : s.substr(0, e + 1);
  };
  d_.ident = trim(id);
  d_.title = trim(title);
  const auto b = d_.title.find_first_not_of(' ');
  d_.title = b == std::string::npos ? "" : d_.title.substr(b);
}

void Reader::card3() {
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

void Reader::card4(int k) {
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

void Reader::card5(int k) {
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

void Reader::card6(int k) {
  const auto& f = L::card6();
  in_.next("Card 6 (lumped mass " + to_string(k) + " of LMAS = " + to_string(d_.lmas) + ")",
           "Card 3 columns 11-15 say LMAS = " + to_string(d_.lmas));
  MassCard m;
  m.index = integer(f, 0);
  index(f[0], m.index, k, "LMAS on Card 3, columns 11-15");
  in_.onlyFields(f);
  m.station = integer(f, 1);
  station(f[1], m.station);
  for (const auto& other : d_.masses)  // two bodies at one station would be summed silently
    if (other.station == m.station)
      in_.reject(f[1], "= " + to_string(m.station), "is already the station of lumped mass " + to_string(other.index),
                 "one lumped mass per station (give their sum on one card)");
  m.weight = real(f, 2);
  m.polar = real(f, 3);
  m.transverse = real(f, 4);
  m.offset = real(f, 5);
  nonNegative(f[2], m.weight);
  nonNegative(f[3], m.polar);
  nonNegative(f[4], m.transverse);
  d_.masses.push_back(m);
}

void Reader::card7(int k) {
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
std::vector<int> Reader::list(int n, const std::string& card, const char* name, const char* meaning,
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

void Reader::actionCards() {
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

/// Cards 10-13 of speed group g.
void Reader::speedGroup(int g) {
  SpeedGroup sg;
  const std::string why = "Card 1 columns 1-5 say NCASE = " + to_string(d_.ncase) + " speed groups";
  const std::string gs = "speed group " + to_string(g);
  speedRange(sg, gs, why);
  bool ended = d_.lbea == 0;
  for (int p = 1; p <= sg.points; ++p) {
    if (!ended) {
      sg.nominal.push_back(nominalSet(p, gs));
      ended = sg.nominal.back().back().more == 0;
    }
    if (sg.lrun == 0)
      for (int j = 1; j <= sg.frequency_groups; ++j) sg.frequencies.push_back(frequencyGroup(j, sg, gs));
  }
  d_.groups.push_back(sg);
}

/// Cards 10 and 11 of a speed group: its run mode and speed range.
void Reader::speedRange(SpeedGroup& sg, const std::string& gs, const std::string& why) {
  {
    const auto& f = L::card10();
    in_.next("Card 10 (run mode control, " + gs + ")", why);
    in_.onlyFields(f);
    sg.lrun = integer(f, 0);
    choice(f[0], sg.lrun, {0, 1}, "1 (synchronous) or 0 (asynchronous)");
  }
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

/// The Cards 12 of speed point p: one per bearing, its Level I springs.
std::vector<NominalCard> Reader::nominalSet(int p, const std::string& gs) {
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
  return set;
}

/// Card 13 of frequency group j of an asynchronous speed group.
FrequencyGroupCard Reader::frequencyGroup(int j, const SpeedGroup& sg, const std::string& gs) {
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
  return c;
}

}  // namespace detail

Deck readDeckText(const std::string& text, const std::string& file) { return detail::Reader(text, file).run(); }

Deck readDeckFile(const std::string& path) {
  return readDeckText(readInputFile(path, "deck file"), path);
}

bool looksLikeDeck(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".deck") return true;
  if (ext == ".toml") return false;
  if (!isRegularFile(path)) return false;  // a directory, /dev/zero, ...: the model reader says what it is
  std::ifstream in(path);
  std::string first;  // the first line, if it is short: Card 1 is at most 10 columns
  for (char c; first.size() <= 80 && in.get(c) && c != '\n';) first += c;
  if (first.empty()) return false;
  if (!first.empty() && first.back() == '\r') first.pop_back();
  if (first.size() > 10 || first.find_first_not_of(' ') == std::string::npos) return false;
  for (char c : first)
    if (c != ' ' && c != '-' && (c < '0' || c > '9')) return false;
  return true;
}

}  // namespace whirl::deck
