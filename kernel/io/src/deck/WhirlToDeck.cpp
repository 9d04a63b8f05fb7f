#include "whirl/io/deck/WhirlToDeck.hpp"

#include <cctype>
#include <cmath>
#include <map>

#include "whirl/io/deck/StudyGrids.hpp"
#include "whirl/core/Error.hpp"

namespace whirl::deck {

namespace {

using std::to_string;
constexpr double kDeg = 57.295779513082320876798;

const Units& deckUnits() {
  static const Units u(UnitSystem::US, kDeckGravity * 0.0254);
  return u;
}
double fromSI(Quantity q, double v) { return deckUnits().fromSI(q, v); }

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

/// One speed group of a part with its Level II content.
struct Group {
  SpeedGroup sg;
  std::vector<ExcitationCard> excitation;  ///< per iteration unit (group for IRUN 2, frequency group for IRUN 4)
  std::vector<StartCards> starts;          ///< per iteration set
  std::vector<std::array<double, 8>> lineal, angular;  ///< Level II coefficients per bearing
  int igen = 0, itype = -1;
  bool record = false, has_starts = false;
  std::string entry;  ///< the Level II analysis entry of the group (its bearings)
};

struct Damped {
  int modes = 0;
  bool record = false;
  std::vector<std::array<double, 2>> starts;
  std::vector<GridGroup> windows;
  int points = 9;
};

Damped readDamped(const StudyEntry& e, const RotorModel& m) {
  Damped d;
  d.modes = int(e.reals("modes").empty() ? 1 : e.reals("modes")[0]);
  const auto rec = e.get("iteration_record");
  d.record = rec && *rec == "true";
  const auto st = e.reals("starts");
  for (std::size_t i = 0; i + 1 < st.size(); i += 2)
    d.starts.push_back({st[i], fromSI(Quantity::Damping, m.units.toSI(Quantity::Damping, st[i + 1]))});
  const bool sync = e.base() == "damped_critical_speeds";
  if (auto p = e.get("points")) d.points = std::atoi(p->c_str());
  if (e.get(sync ? "speed_groups_rpm" : "frequency_groups_hz")) {
    for (const auto& g : e.groups(sync ? "speed_groups_rpm" : "frequency_groups_hz")) {
      d.windows.push_back(g);
    }
  } else {
    const auto w = e.reals(sync ? "windows_rpm" : "windows_hz");
    for (std::size_t i = 0; i + 1 < w.size(); i += 2) d.windows.push_back({w[i], w[i + 1], d.points});
  }
  return d;
}

ExcitationCard unbalanceCard(const StudyEntry& e, const RotorModel& m) {
  ExcitationCard x;
  const auto st = e.reals("stations"), am = e.reals("amounts");
  auto ph = e.reals("phases_deg");
  if (ph.empty()) ph.assign(st.size(), 0.0);
  const std::string unit = e.get("unit").value_or(m.units.system() == UnitSystem::US ? "oz*in" : "g*mm");
  double to_kgm = unit == "g*mm" ? 1e-6 : unit == "kg*m" ? 1.0 : m.units.toSI(Quantity::Mass, 1.0) / 16.0 * 0.0254;
  const double oz_in = deckUnits().toSI(Quantity::Mass, 1.0) / 16.0 * 0.0254;
  if (st.size() != am.size() || st.size() != ph.size()) e.fail("amounts", "needs one value per station");
  x.count = int(st.size());
  x.ifdata = 1;
  for (std::size_t i = 0; i < st.size(); ++i) {
    const double u = am[i] * to_kgm / oz_in;
    x.stations.push_back(int(st[i]));
    x.types.push_back(1);
    x.values.push_back({u * std::cos(ph[i] / kDeg), u * std::sin(ph[i] / kDeg), 0.0, 0.0});
  }
  return x;
}

ExcitationCard forceCard(const StudyEntry& e, const RotorModel& m) {
  ExcitationCard x;
  x.ifdata = 1;
  for (const bool moment : {false, true}) {
    const auto st = e.reals(moment ? "moment_stations" : "force_stations");
    const auto v = e.reals(moment ? "moments" : "forces");
    if (v.size() != 4 * st.size()) e.fail(moment ? "moments" : "forces", "needs 4 values per station");
    const Quantity q = moment ? Quantity::Moment : Quantity::Force;
    for (std::size_t i = 0; i < st.size(); ++i) {
      x.stations.push_back(int(st[i]));
      x.types.push_back(moment ? 2 : 1);
      std::array<double, 4> a{};
      for (std::size_t k = 0; k < 4; ++k) a[k] = fromSI(q, m.units.toSI(q, v[4 * i + k]));
      x.values.push_back(a);
    }
  }
  x.count = int(x.stations.size());
  return x;
}

/// The group number of an instance label "g3" / "g3f2" (0 if the label has another form).
int labelGroup(const std::string& label) {
  // (parsed by hand: GCC 12 warns falsely inside std::regex under the sanitizers)
  auto digits = [&](std::size_t from) {
    std::size_t i = from;
    while (i < label.size() && std::isdigit(static_cast<unsigned char>(label[i]))) ++i;
    return i;
  };
  if (label.size() < 2 || label[0] != 'g') return 0;
  const std::size_t end = digits(1);
  if (end == 1 || end - 1 > 6) return 0;
  const bool frequency_part = end < label.size() && label[end] == 'f' && digits(end + 1) == label.size() &&
                              digits(end + 1) > end + 1;
  if (end != label.size() && !frequency_part) return 0;
  return std::stoi(label.substr(1, end - 1));
}

void attachStarts(Group& g, const Damped& dm, const StudyEntry& e) {
  g.igen = dm.modes;
  g.record = dm.record;
  if (!dm.starts.empty()) {
    if (int(dm.starts.size()) != dm.modes) e.fail("starts", "needs one (frequency, damping) pair per mode (modes = " + to_string(dm.modes) + ")");
    g.has_starts = true;
    g.starts.push_back({dm.starts});
  }
}

/// The speed groups of one part, from its Level II analysis (or its Level I listing).
std::vector<Group> partGroups(const WhirlSource& src, int& irun) {
  StudySettings& s = *src.study;
  const RotorModel& m = *src.model;
  std::vector<StudyEntry> entries;
  for (const auto& w : s.words("analysis.run", {})) entries.emplace_back(s, w, src.study_name);
  std::vector<Group> groups;
  std::map<int, std::size_t> by_label;  // label group -> index in groups
  auto groupFor = [&](const StudyEntry& e, double speed, bool merge_same_speed) -> Group& {
    const int lg = labelGroup(e.label());
    if (lg && by_label.count(lg)) return groups[by_label[lg]];
    if (!lg && merge_same_speed && !groups.empty() && groups.back().sg.lo == speed) return groups.back();
    groups.push_back({});
    groups.back().entry = e.name();
    groups.back().sg.lrun = 0;
    groups.back().sg.lo = groups.back().sg.hi = speed;
    if (lg) by_label[lg] = groups.size() - 1;
    return groups.back();
  };
  auto syncGroups = [&](const StudyEntry& e) {
    std::vector<std::size_t> out;
    for (const auto& g : e.groups("speed_groups_rpm")) {
      Group x;
      x.entry = e.name();
      x.sg.lrun = 1;
      x.sg.points = g.points;
      x.sg.lo = g.lo;
      x.sg.hi = g.points == 1 ? g.lo : g.hi;
      groups.push_back(x);
      out.push_back(groups.size() - 1);
    }
    return out;
  };
  auto addFrequencies = [&](Group& g, const std::vector<GridGroup>& fs) {
    for (const auto& f : fs)
      g.sg.frequencies.push_back({int(g.sg.frequencies.size() + 1), f.points, f.lo, f.points == 1 ? f.lo : f.hi});
    g.sg.frequency_groups = int(g.sg.frequencies.size());
  };
  static const std::map<std::string, int> kRun = {{"critical_speeds", 1}, {"unbalance_response", 2}, {"resonances", 3},
                                                  {"asynchronous_response", 4}};
  int found = 0;
  for (const auto& e : entries)
    if (kRun.count(e.base())) {
      if (found && found != kRun.at(e.base()))
        throw InputError(src.study_name + ": analysis.run has '" + e.name() + "' besides another Level II analysis; a deck "
                         "runs one (Card 14 IRUN)");
      found = kRun.at(e.base());
    }
  if (!found)
    for (const auto& e : entries)
      if (e.base() == "damped_modes") found = 5;
  irun = found;
  std::vector<const StudyEntry*> damped;
  for (const auto& e : entries) {
    const std::string& b = e.base();
    if (b == "critical_speeds" || b == "unbalance_response") {
      const auto idx = syncGroups(e);
      if (b == "unbalance_response") {
        const ExcitationCard x = unbalanceCard(e, m);
        for (auto i : idx) groups[i].excitation.push_back(x);
      }
    } else if (b == "resonances") {
      for (double sp : e.reals("speeds_rpm")) addFrequencies(groupFor(e, sp, false), e.groups("frequency_groups_hz"));
    } else if (b == "asynchronous_response") {
      Group& g = groupFor(e, std::atof(e.required("speed_rpm").c_str()), true);
      const auto fs = e.groups("frequency_groups_hz");
      addFrequencies(g, fs);
      const ExcitationCard x = forceCard(e, m);
      for (std::size_t k = 0; k < fs.size(); ++k) g.excitation.push_back(x);
      g.itype = e.get("excitation").value_or("space_fixed") == "space_fixed" ? 1 : 0;
    } else if (b == "damped_modes" || b == "damped_critical_speeds") {
      damped.push_back(&e);
    } else if (b == "level1_listing" || b == "holzer_listing" || b == "static_loads") {
      continue;
    } else {
      throw InputError(src.study_name + ": analysis.run entry '" + e.name() +
                       "' has no counterpart in the report's program; valid for a deck: level1_listing, holzer_listing, "
                       "static_loads, critical_speeds, unbalance_response, damped_critical_speeds, resonances, "
                       "asynchronous_response, damped_modes");
    }
  }
  for (const StudyEntry* e : damped) {
    const Damped dm = readDamped(*e, m);
    if (e->base() == "damped_critical_speeds") {
      for (const auto& w : dm.windows) {
        bool matched = false;
        for (auto& g : groups)
          if (g.sg.lrun == 1 && g.sg.lo == w.lo && g.sg.hi == w.hi) {
            attachStarts(g, dm, *e);
            matched = true;
          }
        if (!matched) e->fail("windows_rpm", "window " + std::to_string(w.lo) + ".." + std::to_string(w.hi) +
                                                 " rpm is not a speed group of unbalance_response");
      }
      continue;
    }
    const auto speeds = e->reals("speeds_rpm");
    if (speeds.size() != 1) e->fail("speeds_rpm", "must be one speed for a deck (one speed per speed group)");
    if (irun == 5) {
      Group& g = groupFor(*e, speeds[0], true);
      std::vector<GridGroup> fs;
      for (const auto& w : dm.windows) fs.push_back(w);
      addFrequencies(g, fs);
      for (std::size_t k = 0; k < dm.windows.size(); ++k) attachStarts(g, dm, *e);
      continue;
    }
    for (const auto& w : dm.windows) {
      bool matched = false;
      for (auto& g : groups)
        for (const auto& f : g.sg.frequencies)
          if (g.sg.lo == speeds[0] && f.lo == w.lo && f.hi == w.hi) {
            attachStarts(g, dm, *e);
            matched = true;
          }
      if (!matched) e->fail("windows_hz", "window " + std::to_string(w.lo) + ".." + std::to_string(w.hi) +
                                              " Hz is not a frequency group of asynchronous_response");
    }
  }
  if (irun == 0) {  // Level I only: the listing's groups
    for (const auto& e : entries)
      if (e.base() == "level1_listing") {
        const auto sync = e.get("synchronous");
        if (sync && *sync == "true") syncGroups(e);
        else for (double sp : e.reals("speeds_rpm")) addFrequencies(groupFor(e, sp, false), e.groups("frequency_groups_hz"));
      }
    if (groups.empty())
      for (const auto& e : entries)
        if (e.base() == "holzer_listing") {
          std::vector<GridGroup> fs;
          if (e.get("frequency_groups_hz")) fs = e.groups("frequency_groups_hz");
          else fs.push_back({std::atof(e.required("f_min_hz").c_str()), std::atof(e.required("f_max_hz").c_str()),
                             std::atoi(e.required("points").c_str())});
          addFrequencies(groupFor(e, 0.0, true), fs);
        }
  }
  if (groups.empty())
    throw InputError(src.study_name + ": no analysis with speed or frequency groups a deck can carry (analysis.run)");
  for (auto& g : groups) {
    if (g.sg.lrun == 0) g.sg.points = 1;
    if (g.sg.lrun == 0 && g.sg.frequencies.size() > std::size_t(kMaxFrequencyGroups))
      throw InputError(src.study_name + ": " + to_string(g.sg.frequencies.size()) + " frequency groups at " +
                       std::to_string(g.sg.lo) + " rpm; the report allows at most 5 per speed group");
  }
  return groups;
}

}  // namespace

Deck whirlToDeck(const std::vector<WhirlSource>& parts) {
  if (parts.empty()) throw InputError("whirl convert: no model given");
  Deck d = rotorCards(*parts.front().model, parts.front().study_name);
  std::vector<Group> all;
  std::vector<std::size_t> part_of;
  int irun = -1;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const WhirlSource& src = parts[p];
    if (p > 0 && !sameRotor(d, rotorCards(*src.model, src.study_name)))
      throw InputError(src.model->source + ": the rotor (segments, bearings' stations, action stations) differs from " +
                       parts.front().model->source + "'s; the parts of one deck share Cards 2-9");
    int r = 0;
    auto gs = partGroups(src, r);
    if (irun >= 0 && r != irun)
      throw InputError(src.study_name + ": its Level II analysis differs from the first part's (a deck has one Card 14)");
    irun = r;
    const RotorModel& m = *src.model;
    for (auto& g : gs) {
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
      all.push_back(g);
      part_of.push_back(p);
    }
  }
  // Card 14: one set of revisions for every group (the union of what any group needs)
  std::vector<std::pair<std::size_t, int>> revs;  // (bearing, type)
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
  // printout controls of the first study's [deck] section
  StudySettings& s0 = *parts.front().study;
  d.ident = s0.text("deck.ident", "WHIRL");
  if (d.ident.size() > 15)
    throw InputError(parts.front().study_name + ": deck.ident = '" + d.ident +
                     "' is longer than the 15 columns of the Card 2 identification");
  d.ltyp = int(s0.real("deck.ltyp", 2));
  d.lpri = int(s0.real("deck.lpri", 0));
  d.control.ipri = int(s0.real("deck.ipri", 0));
  d.control.idiag = int(s0.real("deck.idiag", 0));
  d.control.islo = int(s0.real("deck.islo", 0));
  if (irun != 4) d.control.itype = int(s0.real("deck.itype", 0));
  for (std::size_t gi = 0; gi < all.size(); ++gi) {
    Group& g = all[gi];
    if (g.sg.lrun == 1) g.sg.frequency_groups = 1;
    d.groups.push_back(g.sg);
    if (!d.has_level2) continue;
    LevelTwoGroup l2;
    const int n = combinationCount(g.sg);
    const std::vector<int> ends = iterationSetEnds(g.sg, d.control);
    if (d.control.ibeg == -1 && int(g.starts.size()) != int(ends.size()))
      throw InputError(parts[part_of[gi]].study_name + ": speed group " + to_string(gi + 1) +
                       " has no 'starts' for every damped-mode window while another has (IBEG = -1 on Card 14 needs Card 17 "
                       "in every iteration set)");
    std::vector<int> unit_start;  // first combination of every excitation unit
    if (d.control.irun == 2) unit_start = {0};
    if (d.control.irun == 4) {
      int c = 0;
      for (const auto& f : g.sg.frequencies) {
        unit_start.push_back(c);
        c += f.points;
      }
    }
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
    d.level2.push_back(l2);
  }
  return d;
}

}  // namespace whirl::deck
