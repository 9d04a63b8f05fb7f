#include "WhirlToDeckGroups.hpp"

#include <cctype>
#include <cmath>
#include <map>
#include <utility>

#include "whirl/io/deck/StudyGrids.hpp"
#include "whirl/core/Error.hpp"

namespace whirl::deck::detail {

namespace {

using std::to_string;
constexpr double kDeg = 57.295779513082320876798;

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

/// The speed groups of a part as its analyses add them, with the instance labels that name them.
struct PartGroups {
  std::vector<Group> groups;
  std::map<int, std::size_t> by_label;  // label group -> index in groups

  /// The asynchronous group of entry e at `speed`: the one its label names, else (merge_same_speed)
  /// the last group if it runs at that speed, else a new one.
  Group& groupFor(const StudyEntry& e, double speed, bool merge_same_speed) {
    const int lg = labelGroup(e.label());
    if (lg && by_label.count(lg)) return groups[by_label[lg]];
    if (!lg && merge_same_speed && !groups.empty() && groups.back().sg.lo == speed) return groups.back();
    groups.push_back({});
    groups.back().entry = e.name();
    groups.back().sg.lrun = 0;
    groups.back().sg.lo = groups.back().sg.hi = speed;
    if (lg) by_label[lg] = groups.size() - 1;
    return groups.back();
  }

  /// A new synchronous group per speed group of e's speed_groups_rpm; their indices in groups.
  std::vector<std::size_t> syncGroups(const StudyEntry& e) {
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
  }
};

/// The frequency groups `fs` appended to the asynchronous group g (its Cards 13).
void addFrequencies(Group& g, const std::vector<GridGroup>& fs) {
  for (const auto& f : fs)
    g.sg.frequencies.push_back({int(g.sg.frequencies.size() + 1), f.points, f.lo, f.points == 1 ? f.lo : f.hi});
  g.sg.frequency_groups = int(g.sg.frequencies.size());
}

/// The Level II analysis of the entries (Card 14 IRUN; 0 for none); InputError for two of them.
int levelTwoRun(const std::vector<StudyEntry>& entries, const std::string& study_name) {
  static const std::map<std::string, int> kRun = {{"critical_speeds", 1}, {"unbalance_response", 2}, {"resonances", 3},
                                                  {"asynchronous_response", 4}};
  int found = 0;
  for (const auto& e : entries)
    if (kRun.count(e.base())) {
      if (found && found != kRun.at(e.base()))
        throw InputError(study_name + ": analysis.run has '" + e.name() + "' besides another Level II analysis; a deck "
                         "runs one (Card 14 IRUN)");
      found = kRun.at(e.base());
    }
  if (!found)
    for (const auto& e : entries)
      if (e.base() == "damped_modes") found = 5;
  return found;
}

/// The groups of the speed and frequency analyses of the entries; returns the damped analyses,
/// which attach to those groups afterwards.
std::vector<const StudyEntry*> analysisGroups(PartGroups& p, const std::vector<StudyEntry>& entries, const WhirlSource& src) {
  const RotorModel& m = *src.model;
  std::vector<const StudyEntry*> damped;
  for (const auto& e : entries) {
    const std::string& b = e.base();
    if (b == "critical_speeds" || b == "unbalance_response") {
      const auto idx = p.syncGroups(e);
      if (b == "unbalance_response") {
        const ExcitationCard x = unbalanceCard(e, m);
        for (auto i : idx) p.groups[i].excitation.push_back(x);
      }
    } else if (b == "resonances") {
      for (double sp : e.reals("speeds_rpm")) addFrequencies(p.groupFor(e, sp, false), e.groups("frequency_groups_hz"));
    } else if (b == "asynchronous_response") {
      Group& g = p.groupFor(e, std::atof(e.required("speed_rpm").c_str()), true);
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
  return damped;
}

/// A damped_critical_speeds entry's modes attached to the synchronous groups of its windows.
void dampedCriticalSpeeds(PartGroups& p, const StudyEntry& e, const Damped& dm) {
  for (const auto& w : dm.windows) {
    bool matched = false;
    for (auto& g : p.groups)
      if (g.sg.lrun == 1 && g.sg.lo == w.lo && g.sg.hi == w.hi) {
        attachStarts(g, dm, e);
        matched = true;
      }
    if (!matched) e.fail("windows_rpm", "window " + std::to_string(w.lo) + ".." + std::to_string(w.hi) +
                                            " rpm is not a speed group of unbalance_response");
  }
}

/// A damped_modes entry: its own group for stability (IRUN 5), else its modes attached to the
/// asynchronous groups of its speed and windows.
void dampedModes(PartGroups& p, const StudyEntry& e, const Damped& dm, int irun) {
  const auto speeds = e.reals("speeds_rpm");
  if (speeds.size() != 1) e.fail("speeds_rpm", "must be one speed for a deck (one speed per speed group)");
  if (irun == 5) {
    Group& g = p.groupFor(e, speeds[0], true);
    std::vector<GridGroup> fs;
    for (const auto& w : dm.windows) fs.push_back(w);
    addFrequencies(g, fs);
    for (std::size_t k = 0; k < dm.windows.size(); ++k) attachStarts(g, dm, e);
    return;
  }
  for (const auto& w : dm.windows) {
    bool matched = false;
    for (auto& g : p.groups)
      for (const auto& f : g.sg.frequencies)
        if (g.sg.lo == speeds[0] && f.lo == w.lo && f.hi == w.hi) {
          attachStarts(g, dm, e);
          matched = true;
        }
    if (!matched) e.fail("windows_hz", "window " + std::to_string(w.lo) + ".." + std::to_string(w.hi) +
                                           " Hz is not a frequency group of asynchronous_response");
  }
}

/// Level I only: the groups of the level1_listing entries, else of the holzer_listing entries.
void levelOneGroups(PartGroups& p, const std::vector<StudyEntry>& entries) {
  for (const auto& e : entries)
    if (e.base() == "level1_listing") {
      const auto sync = e.get("synchronous");
      if (sync && *sync == "true") p.syncGroups(e);
      else for (double sp : e.reals("speeds_rpm")) addFrequencies(p.groupFor(e, sp, false), e.groups("frequency_groups_hz"));
    }
  if (p.groups.empty())
    for (const auto& e : entries)
      if (e.base() == "holzer_listing") {
        std::vector<GridGroup> fs;
        if (e.get("frequency_groups_hz")) fs = e.groups("frequency_groups_hz");
        else fs.push_back({std::atof(e.required("f_min_hz").c_str()), std::atof(e.required("f_max_hz").c_str()),
                           std::atoi(e.required("points").c_str())});
        addFrequencies(p.groupFor(e, 0.0, true), fs);
      }
}

/// One speed point per asynchronous group; InputError if there is no group or one has more
/// frequency groups than the report allows.
void finishGroups(std::vector<Group>& groups, const std::string& study_name) {
  if (groups.empty())
    throw InputError(study_name + ": no analysis with speed or frequency groups a deck can carry (analysis.run)");
  for (auto& g : groups) {
    if (g.sg.lrun == 0) g.sg.points = 1;
    if (g.sg.lrun == 0 && g.sg.frequencies.size() > std::size_t(kMaxFrequencyGroups))
      throw InputError(study_name + ": " + to_string(g.sg.frequencies.size()) + " frequency groups at " +
                       std::to_string(g.sg.lo) + " rpm; the report allows at most 5 per speed group");
  }
}

}  // namespace

/// The speed groups of one part, from its Level II analysis (or its Level I listing).
std::vector<Group> partGroups(const WhirlSource& src, int& irun) {
  StudySettings& s = *src.study;
  std::vector<StudyEntry> entries;
  for (const auto& w : s.words("analysis.run", {})) entries.emplace_back(s, w, src.study_name);
  PartGroups p;
  irun = levelTwoRun(entries, src.study_name);
  for (const StudyEntry* e : analysisGroups(p, entries, src)) {
    const Damped dm = readDamped(*e, *src.model);
    if (e->base() == "damped_critical_speeds") dampedCriticalSpeeds(p, *e, dm);
    else dampedModes(p, *e, dm, irun);
  }
  if (irun == 0) levelOneGroups(p, entries);  // Level I only: the listing's groups
  finishGroups(p.groups, src.study_name);
  return std::move(p.groups);
}

}  // namespace whirl::deck::detail
