#include "whirl/io/deck/WhirlToDeck.hpp"

#include <cmath>

#include "WhirlToDeckGroups.hpp"
#include "whirl/core/Error.hpp"

namespace whirl::deck {

namespace detail {

const Units& deckUnits() {
  static const Units u(UnitSystem::US, kDeckGravity * 0.0254);
  return u;
}
double fromSI(Quantity q, double v) { return deckUnits().fromSI(q, v); }

}  // namespace detail

namespace {

using detail::fromSI;
using detail::Group;
using std::to_string;
using Revisions = std::vector<std::pair<std::size_t, int>>;  ///< (bearing, type) per Card 15

std::array<double, 8> cardOrder(const Matrix2d& K, const Matrix2d& B, Quantity qk, Quantity qb) {
  return {fromSI(qk, K(0, 0)), fromSI(qb, B(0, 0)), fromSI(qk, K(0, 1)), fromSI(qb, B(0, 1)),
          fromSI(qk, K(1, 0)), fromSI(qb, B(1, 0)), fromSI(qk, K(1, 1)), fromSI(qb, B(1, 1))};
}

int code(const ActionStation& a) {
  static const int table[8] = {0, 2, 3, 5, 4, 6, 7, 8};  // index: torque + 2 force + 4 moment
  return table[(a.torque ? 1 : 0) + (a.force ? 2 : 0) + (a.moment ? 4 : 0)];
}
/// Cards 2-9 of a model.
Deck rotorCards(const RotorModel& m, const std::string& name) {
  const std::string where = m.source.empty() ? name : m.source;
  auto refuse = [&](const std::string& what) { throw InputError(where + ": " + what + " cannot be written as a deck"); };
  if (!m.constraints.empty()) refuse("[[constraint]] (a deck has no ideal constraints)");
  if (!m.torsional_springs.empty()) refuse("[[torsional_spring]] (a deck has no torsional springs to ground)");
  for (const auto& b : m.bearings)
    if (b.pedestal) refuse("a bearing pedestal (pedestal_* keys)");
  Deck d;
  d.title = m.name;
  if (d.title.size() > 64) refuse("[model] name longer than the 64 columns of the Card 2 title ('" + m.name + "')");
  const int segs = int(m.segments.size());
  if (segs > kMaxSegments) refuse(to_string(segs) + " segments (the report's maximum is 75)");
  if (m.bearings.size() > std::size_t(kMaxBearings)) refuse(to_string(m.bearings.size()) + " bearings (the report's maximum is 4)");
  if (m.actions.size() > std::size_t(kMaxActionStations) || m.actions.empty())
    refuse(to_string(m.actions.size()) + " action stations (the report needs 1..20)");
  for (int k = 0; k < segs; ++k) {
    const Segment& s = m.segments[std::size_t(k)];
    d.segments.push_back({k + 1, fromSI(Quantity::Length, s.length), fromSI(Quantity::Length, s.inner_diameter),
                          fromSI(Quantity::Length, s.outer_diameter), fromSI(Quantity::Length, s.mass_inner_diameter),
                          fromSI(Quantity::Length, s.mass_outer_diameter)});
    if (s.mass_inner_diameter == s.mass_outer_diameter)
      refuse("segment " + to_string(k + 1) + " with equal mass diameters (the report forbids D3 = D4)");
  }
  for (std::size_t i = 0; i < m.materials.size(); ++i) {
    const Material& x = m.materials[i];
    d.materials.push_back({int(i + 1), x.first_segment + 1, fromSI(Quantity::Density, x.density),
                           fromSI(Quantity::Modulus, x.E), fromSI(Quantity::Modulus, x.G)});
  }
  for (std::size_t i = 0; i < m.bodies.size(); ++i) {
    const RigidBody& b = m.bodies[i];
    d.masses.push_back({int(i + 1), b.station + 1, fromSI(Quantity::Mass, b.mass), fromSI(Quantity::Inertia, b.polar),
                        fromSI(Quantity::Inertia, b.transverse), fromSI(Quantity::Length, b.cg_offset)});
  }
  for (std::size_t i = 0; i < m.bearings.size(); ++i) {
    BearingCard c;
    c.index = int(i + 1);
    c.station = m.bearings[i].station + 1;
    {
      const BearingStatic& st = m.bearings[i].statics;
      c.misalignment = {fromSI(Quantity::Length, st.misalignment_x), fromSI(Quantity::Length, st.misalignment_y)};
      const double k = st.k ? fromSI(Quantity::Stiffness, *st.k) : 0.0, t = st.k_theta ? fromSI(Quantity::AngularStiffness, *st.k_theta) : 0.0;
      c.static_k = {k, k};  // unset: 0 on the card
      c.static_angular = {t, t};
    }
    d.bearings.push_back(c);
  }
  int dof = 0;
  for (const auto& a : m.actions) {
    d.action_stations.push_back(a.station + 1);
    d.action_codes.push_back(code(a));
    dof += dofCount(code(a));
  }
  if (dof > kMaxDof) refuse(to_string(dof) + " action degrees of freedom (the report's maximum is 40)");
  d.lseg = segs;
  d.lmat = int(d.materials.size());
  d.lmas = int(d.masses.size());
  d.lbea = int(d.bearings.size());
  d.lexi = int(d.action_stations.size());
  return d;
}

bool sameRotor(const Deck& a, const Deck& b) {
  auto seg = [](const SegmentCard& x) { return std::array<double, 5>{x.length, x.stiffness_id, x.stiffness_od, x.mass_id, x.mass_od}; };
  if (a.segments.size() != b.segments.size() || a.masses.size() != b.masses.size() || a.bearings.size() != b.bearings.size() ||
      a.materials.size() != b.materials.size() || a.action_stations != b.action_stations || a.action_codes != b.action_codes)
    return false;
  for (std::size_t i = 0; i < a.segments.size(); ++i)
    if (seg(a.segments[i]) != seg(b.segments[i])) return false;
  for (std::size_t i = 0; i < a.bearings.size(); ++i)
    if (a.bearings[i].station != b.bearings[i].station) return false;
  return true;
}

/// The Level II bearing coefficients (Card 15A order) and Level I springs (Card 12) of group g
/// of part src; InputError for a bearing that is not linear or a spring away from the bearings.
void addBearings(Group& g, const WhirlSource& src, int irun) {
  const RotorModel& m = *src.model;
  const std::vector<BearingCoefficients> level2 =
      src.level2 && !g.entry.empty() && irun > 0 ? src.level2(g.entry) : src.bearings;
  for (std::size_t b = 0; b < m.bearings.size(); ++b) {
    if (m.bearings[b].model != "linear")
      throw InputError(m.bearings[b].origin + ": bearing '" + m.bearings[b].name + "' has model = '" + m.bearings[b].model +
                       "'; a deck carries constant coefficients only: valid: linear");
    const BearingCoefficients& c = level2[b];
    g.lineal.push_back(cardOrder(c.K, c.B, Quantity::Stiffness, Quantity::Damping));
    g.angular.push_back(cardOrder(c.K_angular, c.B_angular, Quantity::AngularStiffness, Quantity::AngularDamping));
    NominalCard n{int(b + 1), b + 1 == m.bearings.size() ? 0 : 1, 0.0, 0.0};
    for (const auto& k : m.nominal_springs)
      if (k.station == m.bearings[b].station) {
        n.k = fromSI(Quantity::Stiffness, k.k);
        n.k_theta = fromSI(Quantity::AngularStiffness, k.k_theta);
      }
    if (g.sg.nominal.empty()) g.sg.nominal.push_back({});
    g.sg.nominal[0].push_back(n);
  }
  for (const auto& k : m.nominal_springs) {
    bool at_bearing = false;
    for (const auto& b : m.bearings) at_bearing = at_bearing || b.station == k.station;
    if (!at_bearing)
      throw InputError(m.source + ": the [[nominal_spring]] at station " + to_string(k.station + 1) +
                       " has no bearing there; a deck gives Level I springs per Card 7 bearing (Card 12)");
  }
}

/// The speed groups of all parts in order, `part_of` the part of each; `irun` the Level II
/// analysis they must share. InputError if a part's rotor differs from the deck's (`d`).
std::vector<Group> allGroups(const std::vector<WhirlSource>& parts, const Deck& d, std::vector<std::size_t>& part_of,
                             int& irun) {
  std::vector<Group> all;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const WhirlSource& src = parts[p];
    if (p > 0 && !sameRotor(d, rotorCards(*src.model, src.study_name)))
      throw InputError(src.model->source + ": the rotor (segments, bearings' stations, action stations) differs from " +
                       parts.front().model->source + "'s; the parts of one deck share Cards 2-9");
    int r = 0;
    auto gs = detail::partGroups(src, r);
    if (irun >= 0 && r != irun)
      throw InputError(src.study_name + ": its Level II analysis differs from the first part's (a deck has one Card 14)");
    irun = r;
    for (auto& g : gs) {
      addBearings(g, src, irun);
      all.push_back(g);
      part_of.push_back(p);
    }
  }
  return all;
}

/// Card 14: one set of revisions for every group (the union of what any group needs): each
/// bearing and type whose Level II coefficients differ from its Level I spring in some group.
Revisions revisions(const Deck& d, const std::vector<Group>& all) {
  Revisions revs;
  for (std::size_t b = 0; b < d.bearings.size(); ++b)
    for (int type : {1, 2}) {
      bool need = false;
      for (const auto& g : all) {
        const auto& n = g.sg.nominal[0][b];
        const std::array<double, 8> iso = type == 1 ? std::array<double, 8>{n.k, 0, 0, 0, 0, 0, n.k, 0}
                                                    : std::array<double, 8>{n.k_theta, 0, 0, 0, 0, 0, n.k_theta, 0};
        const auto& c = type == 1 ? g.lineal[b] : g.angular[b];
        for (std::size_t i = 0; i < 8; ++i) need = need || std::fabs(c[i] - iso[i]) > 1e-12 * (std::fabs(iso[i]) + std::fabs(c[i]));
      }
      if (need) revs.push_back({b, type});
    }
  return revs;
}

/// Card 1's level and count and Card 14's run mode, revisions and damped modes from the groups;
/// InputError if the groups seek different damped modes (a deck has one IGEN).
void controlCards(Deck& d, const std::vector<Group>& all, const std::vector<std::size_t>& part_of,
                  const std::vector<WhirlSource>& parts, int irun, const Revisions& revs) {
  d.krun = irun > 0 ? 1 : 0;
  d.has_level2 = irun > 0;
  d.ncase = int(all.size());
  d.control.irun = irun > 0 ? irun : 1;
  d.control.ibrg = int(revs.size());
  for (std::size_t gi = 0; gi < all.size(); ++gi) {
    const Group& g = all[gi];
    const int igen = g.record ? -g.igen : g.igen;
    if (gi > 0 && igen != d.control.igen && (irun == 2 || irun >= 4))
      throw InputError(parts[part_of[gi]].study_name + ": speed group " + to_string(gi + 1) + " seeks " + to_string(g.igen) +
                       " damped modes" + (g.record ? " with" : " without") + " the iteration record, the first group " +
                       to_string(std::abs(d.control.igen)) + "; a deck has one IGEN (Card 14) for all groups");
    d.control.igen = igen;
    if (g.has_starts) d.control.ibeg = -1;
    if (g.itype >= 0) d.control.itype = g.itype;
  }
}

/// The identification and printout controls of the first study's [deck] section.
void deckSection(Deck& d, const WhirlSource& first, int irun) {
  StudySettings& s0 = *first.study;
  d.ident = s0.text("deck.ident", "WHIRL");
  if (d.ident.size() > 15)
    throw InputError(first.study_name + ": deck.ident = '" + d.ident +
                     "' is longer than the 15 columns of the Card 2 identification");
  d.ltyp = int(s0.real("deck.ltyp", 2));
  d.lpri = int(s0.real("deck.lpri", 0));
  d.control.ipri = int(s0.real("deck.ipri", 0));
  d.control.idiag = int(s0.real("deck.idiag", 0));
  d.control.islo = int(s0.real("deck.islo", 0));
  if (irun != 4) d.control.itype = int(s0.real("deck.itype", 0));
}

/// The first combination of every excitation unit of a group (IRUN 2: the group, IRUN 4: each
/// frequency group; none otherwise).
std::vector<int> unitStarts(const SpeedGroup& sg, int irun) {
  std::vector<int> unit_start;
  if (irun == 2) unit_start = {0};
  if (irun == 4) {
    int c = 0;
    for (const auto& f : sg.frequencies) {
      unit_start.push_back(c);
      c += f.points;
    }
  }
  return unit_start;
}

/// The Level II cards of group g (number gi, 0-based, of study `study`): Cards 15-16C of every
/// combination, the Cards 17 of its iteration sets.
LevelTwoGroup levelTwoCards(const Deck& d, const Group& g, std::size_t gi, const std::string& study, const Revisions& revs) {
  LevelTwoGroup l2;
  const int n = combinationCount(g.sg);
  const std::vector<int> ends = iterationSetEnds(g.sg, d.control);
  if (d.control.ibeg == -1 && int(g.starts.size()) != int(ends.size()))
    throw InputError(study + ": speed group " + to_string(gi + 1) +
                     " has no 'starts' for every damped-mode window while another has (IBEG = -1 on Card 14 needs Card 17 "
                     "in every iteration set)");
  const std::vector<int> unit_start = unitStarts(g.sg, d.control.irun);  // first combination of every excitation unit
  std::size_t unit = 0;
  for (int k = 0; k < n; ++k) {
    CombinationCards cc;
    for (std::size_t r = 0; r < revs.size(); ++r) {
      RevisionCard rc;
      rc.index = int(r + 1);
      rc.station = d.bearings[revs[r].first].station;
      rc.type = revs[r].second;
      rc.irev = k == 0 ? 1 : 0;
      rc.c = rc.type == 1 ? g.lineal[revs[r].first] : g.angular[revs[r].first];
      cc.revisions.push_back(rc);
    }
    if (d.control.irun == 2 || d.control.irun == 4) {
      if (unit + 1 < unit_start.size() && unit_start[unit + 1] == k) ++unit;
      cc.has_excitation = true;
      cc.excitation = g.excitation.at(unit);
      cc.excitation.ifdata = (unit < unit_start.size() && unit_start[unit] == k) ? 1 : 0;
    }
    l2.combinations.push_back(cc);
  }
  if (d.control.ibeg == -1) l2.starts = g.starts;
  return l2;
}

}  // namespace

Deck whirlToDeck(const std::vector<WhirlSource>& parts) {
  if (parts.empty()) throw InputError("whirl convert: no model given");
  Deck d = rotorCards(*parts.front().model, parts.front().study_name);
  std::vector<std::size_t> part_of;
  int irun = -1;
  std::vector<Group> all = allGroups(parts, d, part_of, irun);
  const Revisions revs = revisions(d, all);
  controlCards(d, all, part_of, parts, irun, revs);
  deckSection(d, parts.front(), irun);
  for (std::size_t gi = 0; gi < all.size(); ++gi) {
    Group& g = all[gi];
    if (g.sg.lrun == 1) g.sg.frequency_groups = 1;
    d.groups.push_back(g.sg);
    if (d.has_level2) d.level2.push_back(levelTwoCards(d, g, gi, parts[part_of[gi]].study_name, revs));
  }
  return d;
}

}  // namespace whirl::deck
