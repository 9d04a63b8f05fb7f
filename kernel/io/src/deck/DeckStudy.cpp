#include "whirl/io/deck/DeckStudy.hpp"

#include <cmath>
#include <map>
#include <sstream>

#include "whirl/io/deck/DeckToWhirl.hpp"
#include "whirl/core/Error.hpp"

namespace whirl::deck {

namespace {

using std::to_string;
using Keys = StudyKeys;

/// One analysis of one speed group (or frequency group): its keys and its grid entries.
struct Unit {
  std::string base, label;
  Keys keys;
  std::string range_key;
  std::vector<std::string> ranges;
  int group = 0;      ///< the speed group (1-based)
  bool sync = false;  ///< a synchronous group: its grid entry keeps it apart when units merge
};

std::string range(double lo, double hi, int n) {
  return exactNumber(lo) + ":" + exactNumber(n == 1 ? lo : hi) + ":" + to_string(n);
}
std::string rangeList(const std::vector<FrequencyGroupCard>& f) {
  std::string s;
  for (const auto& g : f) s += (s.empty() ? "" : ", ") + range(g.lo, g.hi, g.points);
  return s;
}
std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

/// The excitation of a run of combinations; InputError if it changes inside.
const ExcitationCard& constantExcitation(const Deck& d, int g, int first, int last, const std::string& what) {
  const auto& cs = d.level2[std::size_t(g - 1)].combinations;
  const ExcitationCard& e = cs[std::size_t(first)].excitation;
  for (int k = first + 1; k <= last; ++k) {
    const auto& o = cs[std::size_t(k)].excitation;
    if (o.stations != e.stations || o.types != e.types || o.values != e.values)
      throw InputError(d.file + ": speed group " + to_string(g) + ": the excitation (Cards 16A-16C) changes at combination " +
                       to_string(k + 1) + " inside " + what +
                       "; Whirl converts decks whose excitation is constant within each speed group (IRUN 2) or "
                       "frequency group (IRUN 4)");
  }
  return e;
}

Keys unbalanceKeys(const Deck& d, const ExcitationCard& e, int g) {
  std::vector<std::string> st, am, ph;
  for (std::size_t i = 0; i < e.stations.size(); ++i) {
    const auto& v = e.values[i];
    if (v[2] != 0 || v[3] != 0)
      throw InputError(d.file + ": speed group " + to_string(g) + ": Card 16C of station " + to_string(e.stations[i]) +
                       " has a backward component (F2, G2) = (" + exactNumber(v[2]) + ", " + exactNumber(v[3]) +
                       "); an unbalance (IRUN = 2) is forward only: valid F2 = G2 = 0");
    st.push_back(to_string(e.stations[i]));
    am.push_back(exactNumber(std::hypot(v[0], v[1])));
    ph.push_back(exactNumber(std::atan2(v[1], v[0]) * 57.295779513082320876798));
  }
  return {{"stations", join(st)}, {"amounts", join(am)}, {"phases_deg", join(ph)}, {"unit", "oz*in"}};
}

Keys forceKeys(const Deck& d, const ExcitationCard& e) {
  std::vector<std::string> fs, fv, ms, mv;
  for (std::size_t i = 0; i < e.stations.size(); ++i) {
    auto& s = e.types[i] == 2 ? ms : fs;
    auto& v = e.types[i] == 2 ? mv : fv;
    s.push_back(to_string(e.stations[i]));
    for (double x : e.values[i]) v.push_back(exactNumber(x));
  }
  Keys k{{"excitation", d.control.itype == 1 ? "space_fixed" : "rotating"}};
  if (!fs.empty()) k.insert(k.end(), {{"force_stations", join(fs)}, {"forces", join(fv)}});
  if (!ms.empty()) k.insert(k.end(), {{"moment_stations", join(ms)}, {"moments", join(mv)}});
  return k;
}

Keys dampedKeys(const Deck& d, int g, std::size_t set, int points) {
  const auto& c = d.control;
  (void)points;
  Keys k{{"modes", to_string(std::abs(c.igen))}, {"iteration_record", c.igen < 0 ? "true" : "false"}};
  if (c.ibeg == -1) {
    std::vector<std::string> s;
    for (const auto& p : d.level2[std::size_t(g - 1)].starts[set].pairs) {
      s.push_back(exactNumber(p[0]));
      s.push_back(exactNumber(p[1]));
    }
    k.push_back({"starts", join(s)});
  }
  return k;
}

std::vector<Unit> groupUnits(const Deck& d, int g, const Keys& bearings) {
  const SpeedGroup& sg = d.groups[std::size_t(g - 1)];
  const std::string label = "g" + to_string(g);
  const bool sync = sg.lrun == 1;
  std::vector<Unit> u;
  if (d.ltyp != 1) {
    if (sync) u.push_back({"level1_listing", label, {{"synchronous", "true"}}, "speed_groups_rpm", {range(sg.lo, sg.hi, sg.points)}});
    else u.push_back({"level1_listing", label, {{"synchronous", "false"}, {"speeds_rpm", exactNumber(sg.lo)}},
                      "frequency_groups_hz", {rangeList(sg.frequencies)}});
  }
  if (d.ltyp != 2) {
    if (sync && d.ltyp == 1)
      throw InputError(d.file + ": speed group " + to_string(g) + ": LTYP = 1 (torsion only) with LRUN = 1: the torsional "
                       "response at the running speed is not converted; valid: LTYP = 1 or 3 with LRUN = 0 (Holzer listing)");
    if (!sync)  // holzer_listing takes one window (f_min_hz, f_max_hz, points): an instance per frequency group
      for (std::size_t j = 0; j < sg.frequencies.size(); ++j) {
        const auto& f = sg.frequencies[j];
        u.push_back({"holzer_listing", label + "f" + to_string(j + 1),
                     {{"f_min_hz", exactNumber(f.lo)}, {"f_max_hz", exactNumber(f.hi)}, {"points", to_string(f.points)}},
                     "", {}});
      }
  }
  if (!d.has_level2) return u;
  const std::size_t level1 = u.size();  // the units after the Level I listings are Level II analyses
  const auto& c = d.control;
  const std::string speed = exactNumber(sg.lo);
  switch (c.irun) {
    case 1: u.push_back({"critical_speeds", label, {}, "speed_groups_rpm", {range(sg.lo, sg.hi, sg.points)}}); break;
    case 2: {
      const auto& e = constantExcitation(d, g, 0, combinationCount(sg) - 1, "the speed group");
      u.push_back({"unbalance_response", label, unbalanceKeys(d, e, g), "speed_groups_rpm", {range(sg.lo, sg.hi, sg.points)}});
      if (c.igen != 0)
        u.push_back({"damped_critical_speeds", label, dampedKeys(d, g, 0, sg.points), "speed_groups_rpm",
                     {range(sg.lo, sg.hi, std::max(sg.points, 3))}});
      break;
    }
    case 3:
      u.push_back({"resonances", label, {{"speeds_rpm", speed}, {"whirl", "both"}}, "frequency_groups_hz", {rangeList(sg.frequencies)}});
      break;
    default: {  // 4, 5: per frequency group
      int first = 0;
      for (std::size_t j = 0; j < sg.frequencies.size(); ++j) {
        const auto& f = sg.frequencies[j];
        const std::string fl = label + "f" + to_string(j + 1);
        const int last = first + f.points - 1;
        if (c.irun == 4) {
          const auto& e = constantExcitation(d, g, first, last, "frequency group " + to_string(j + 1));
          Keys k{{"speed_rpm", speed}};
          const Keys fk = forceKeys(d, e);
          k.insert(k.end(), fk.begin(), fk.end());
          u.push_back({"asynchronous_response", fl, k, "frequency_groups_hz", {range(f.lo, f.hi, f.points)}});
        }
        if (c.igen != 0) {
          Keys k{{"speeds_rpm", speed}, {"whirl", "both"}};
          const Keys dk = dampedKeys(d, g, j, f.points);
          k.insert(k.end(), dk.begin(), dk.end());
          u.push_back({"damped_modes", fl, k, "frequency_groups_hz", {range(f.lo, f.hi, std::max(f.points, 3))}});
        }
        first = last + 1;
      }
    }
  }
  for (std::size_t i = level1; i < u.size(); ++i) u[i].keys.insert(u[i].keys.end(), bearings.begin(), bearings.end());
  for (auto& x : u) {
    x.group = g;
    x.sync = sync;
  }
  return u;
}

}  // namespace

std::string deckStudy(const Deck& d, const std::vector<int>& groups, const std::map<int, StudyKeys>& level2_bearings) {
  // per analysis: units of consecutive groups with equal keys merge (their grids concatenate)
  std::vector<Unit> merged;
  for (int g : groups)
    for (auto& u : groupUnits(d, g, level2_bearings.count(g) ? level2_bearings.at(g) : Keys{})) {
      Unit* same = nullptr;
      for (auto it = merged.rbegin(); it != merged.rend(); ++it)
        if (it->base == u.base) {
          same = &*it;
          break;
        }
      // asynchronous speed groups stay apart (a merged frequency list would lose where one ends)
      if (same && same->keys == u.keys && same->range_key == u.range_key && (u.sync || same->group == u.group))
        same->ranges.insert(same->ranges.end(), u.ranges.begin(), u.ranges.end());
      else merged.push_back(u);
    }
  std::map<std::string, int> count;
  for (const auto& u : merged) ++count[u.base];
  std::ostringstream os;
  os << "# Study converted by 'whirl convert' from the card deck " << d.file << " (speed groups";
  for (int g : groups) os << " " << g;
  os << ").\n# Grids lower:upper:points are geometric as in the report (Cards 11, 13).\n\n[analysis]\nrun = ";
  std::vector<std::string> run;
  if (!d.bearings.empty()) run.push_back("static_loads");
  for (const auto& u : merged) run.push_back(count[u.base] > 1 ? u.base + "@" + u.label : u.base);
  os << join(run) << "\n\n[deck]   # card values that steer the report's printout only\nident = " << d.ident
     << "\nltyp = " << d.ltyp << "\nlpri = " << d.lpri << "\n";
  if (d.has_level2)
    os << "ipri = " << d.control.ipri << "\nidiag = " << d.control.idiag
       << "\nislo = " << d.control.islo << "\n";
  if (d.has_level2 && d.control.irun != 4) os << "itype = " << d.control.itype << "   # used by IRUN 4 only\n";
  for (const auto& u : merged) {
    os << "\n[" << (count[u.base] > 1 ? u.base + "@" + u.label : u.base) << "]\n";
    for (const auto& [k, v] : u.keys) os << k << " = " << v << "\n";
    if (!u.range_key.empty()) os << u.range_key << " = " << join(u.ranges) << "\n";
    os << "spacing = geometric\n";
  }
  return os.str();
}

}  // namespace whirl::deck
