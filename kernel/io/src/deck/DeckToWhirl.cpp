#include "whirl/io/deck/DeckToWhirl.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

#include "whirl/core/Error.hpp"
#include "whirl/io/ModelReader.hpp"
#include "whirl/io/deck/DeckStudy.hpp"

namespace whirl::deck {

std::string exactNumber(double v) {
  char buf[64];
  for (int p = 1; p <= 17; ++p) {
    std::snprintf(buf, sizeof buf, "%.*g", p, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  std::string s = buf;
  if (s.find('e') != std::string::npos && std::fabs(v) >= 1e-4 && std::fabs(v) < 1e12)
    for (int k = 0; k <= 17; ++k) {  // "6000.0" reads better than "6e+03"
      std::snprintf(buf, sizeof buf, "%.*f", k, v);
      if (std::strtod(buf, nullptr) == v) {
        s = buf;
        break;
      }
    }
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // a TOML float
  return s;
}

namespace {

using std::to_string;

/// Level II coefficients of one bearing: lineal and angular 8-coefficient sets (Card 15A order).
struct BearingData {
  std::array<double, 8> lineal{}, angular{};
  double nominal_k = 0, nominal_k_theta = 0;
  bool operator==(const BearingData& o) const { return sameNominal(o) && sameLevelTwo(o); }
  bool sameNominal(const BearingData& o) const { return nominal_k == o.nominal_k && nominal_k_theta == o.nominal_k_theta; }
  bool sameLevelTwo(const BearingData& o) const { return lineal == o.lineal && angular == o.angular; }
};
using Config = std::vector<BearingData>;  // per Card 7 bearing

bool sameNominal(const Config& a, const Config& b) {
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!a[i].sameNominal(b[i])) return false;
  return a.size() == b.size();
}

std::array<double, 8> isotropic(double k) { return {k, 0, 0, 0, 0, 0, k, 0}; }

Config combinationConfig(const Deck& d, const std::vector<NominalCard>& nominal, const CombinationCards* cc, int g) {
  Config c(d.bearings.size());
  for (std::size_t b = 0; b < d.bearings.size(); ++b) {
    c[b].nominal_k = nominal[b].k;
    c[b].nominal_k_theta = nominal[b].k_theta;
    c[b].lineal = isotropic(nominal[b].k);
    c[b].angular = isotropic(nominal[b].k_theta);
  }
  if (!cc) return c;
  std::vector<int> seen;
  for (const auto& r : cc->revisions) {
    std::size_t b = 0;
    while (b < d.bearings.size() && d.bearings[b].station != r.station) ++b;
    if (b == d.bearings.size())
      throw InputError(d.file + ": speed group " + to_string(g) + ": Card 15 revises station " + to_string(r.station) +
                       ", which has no Card 7 bearing; Whirl converts revisions of the Card 7 bearings only (give the "
                       "bearing a Card 7 and a zero Card 12 stiffness)");
    const int key = r.station * 4 + r.type;
    for (int s : seen)
      if (s == key)
        throw InputError(d.file + ": speed group " + to_string(g) + ": two Card 15 revisions of the " +
                         (r.type == 1 ? "lineal" : "angular") + " bearing at station " + to_string(r.station));
    seen.push_back(key);
    (r.type == 1 ? c[b].lineal : c[b].angular) = r.c;
  }
  return c;
}

/// The bearing data of a speed group; InputError if they change inside the group.
Config groupConfig(const Deck& d, std::size_t g) {
  const SpeedGroup& sg = d.groups[g];
  if (d.bearings.empty()) return {};
  const int n = d.has_level2 ? combinationCount(sg) : sg.points;
  Config first;
  for (int k = 0; k < n; ++k) {
    const int point = sg.lrun == 1 ? k : 0;
    const auto& nominal = sg.nominal[std::min<std::size_t>(std::size_t(point), sg.nominal.size() - 1)];
    const CombinationCards* cc = d.has_level2 ? &d.level2[g].combinations[std::size_t(k)] : nullptr;
    Config c = combinationConfig(d, nominal, cc, int(g + 1));
    if (k == 0) first = c;
    else if (!(c == first))
      throw InputError(d.file + ": speed group " + to_string(g + 1) + ": the bearing data (Card 12 or 15A) change at " +
                       (sg.lrun == 1 ? "speed point " : "frequency point ") + to_string(k + 1) +
                       "; a Whirl model has constant bearings, so convert decks whose bearing data are constant within "
                       "each speed group (or use a bearing table, model = \"table\")");
  }
  return first;
}

/// The `linear` bearing parameters of one coefficient set (Card 15A order): k, b shorthands
/// when isotropic, else the 8 entries.
std::vector<std::pair<std::string, std::string>> linearParams(const std::array<double, 8>& c, bool angular) {
  std::vector<std::pair<std::string, std::string>> out;
  const bool iso = c[0] == c[6] && c[1] == c[7] && c[2] == 0 && c[3] == 0 && c[4] == 0 && c[5] == 0;
  const std::string k = angular ? "k_theta" : "k", b = angular ? "b_theta" : "b", sep = angular ? "_" : "";
  if (iso) {
    if (c[0] != 0 || !angular) out.push_back({k, exactNumber(c[0])});
    if (c[1] != 0) out.push_back({b, exactNumber(c[1])});
    return out;
  }
  const char* ij[4] = {"xx", "xy", "yx", "yy"};
  for (int e = 0; e < 4; ++e) out.push_back({k + sep + ij[e], exactNumber(c[std::size_t(2 * e)])});
  for (int e = 0; e < 4; ++e) out.push_back({b + sep + ij[e], exactNumber(c[std::size_t(2 * e + 1)])});
  return out;
}

void coefficients(std::ostringstream& os, const std::array<double, 8>& c, bool angular) {
  for (const auto& [k, v] : linearParams(c, angular)) os << k << " = " << v << "\n";
}

/// A study's Level II revision of a bearing: "model=linear k=154540.0 b=55.446".
std::string revisionText(const BearingData& b) {
  std::string s = "model=linear";
  for (bool angular : {false, true})
    for (const auto& [k, v] : linearParams(angular ? b.angular : b.lineal, angular)) s += " " + k + "=" + v;
  return s;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

/// Card 7 static stiffness (one per plane) -> Whirl's one static value; 0 (the program then uses
/// 0.1 lb/in, which only matters with more than two bearings) leaves it unset: the bearing's K at rest.
void staticValue(std::ostringstream& os, const Deck& d, const BearingCard& b, const std::array<double, 2>& v,
                 const char* key, const char* name) {
  if (v[0] != v[1])
    throw InputError(d.file + ": Card 7 of bearing " + to_string(b.index) + ": " + name + "(L,1) = " + exactNumber(v[0]) +
                     " and " + name + "(L,2) = " + exactNumber(v[1]) +
                     " differ; Whirl's static load distribution uses one value for both planes");
  if (v[0] == 0) os << "# " << key << ": Card 7 gives 0 (the report's program then uses 0.1); Whirl uses the bearing's K at rest\n";
  else os << key << " = " << exactNumber(v[0]) << "\n";
}

std::string modelText(const Deck& d, const Config& c, const std::vector<int>& groups) {
  std::ostringstream os;
  os << "# Converted by 'whirl convert' from the card deck " << d.file << " (AFAPL-TR-78-6 format)";
  if (groups.size() < d.groups.size()) {
    os << ",\n# speed groups";
    for (int g : groups) os << " " << g;
    os << " (the groups of this part share their bearing data)";
  }
  os << ".\n# Card 2 identification: " << quoted(d.ident) << "\n\n[model]\nname = " << quoted(d.title)
     << "\nunits = \"us\"\ngravity = 386.4   # in/s^2: the report's program divides weights by 386.4\n";
  for (const auto& m : d.materials)
    os << "\n[[material]]   # Card 5\nname = \"material " << m.index << "\"\ndensity = " << exactNumber(m.density)
       << "\nelastic_modulus = " << exactNumber(m.E) << "\nshear_modulus = " << exactNumber(m.G)
       << "\nfrom_segment = " << m.first << "\n";
  for (const auto& s : d.segments)
    os << "\n[[segment]]   # Card 4, segment " << s.index << "\nlength = " << exactNumber(s.length)
       << "\nouter_diameter = " << exactNumber(s.stiffness_od) << "\ninner_diameter = " << exactNumber(s.stiffness_id)
       << "\nmass_outer_diameter = " << exactNumber(s.mass_od) << "\nmass_inner_diameter = " << exactNumber(s.mass_id)
       << "\n";
  for (const auto& m : d.masses)
    os << "\n[[disk]]   # Card 6, lumped mass " << m.index << "\nstation = " << m.station
       << "\nweight = " << exactNumber(m.weight) << "\npolar_inertia = " << exactNumber(m.polar)
       << "\ntransverse_inertia = " << exactNumber(m.transverse) << "\ncg_offset = " << exactNumber(m.offset) << "\n";
  for (std::size_t b = 0; b < d.bearings.size(); ++b) {
    const auto& bc = d.bearings[b];
    os << "\n[[bearing]]   # Card 7 (static data), Level II coefficients (Card 12" << (d.control.ibrg ? "/15A" : "")
       << ")\nname = \"B" << bc.index << "\"\nstation = " << bc.station << "\nmodel = \"linear\"\n";
    coefficients(os, c[b].lineal, false);
    coefficients(os, c[b].angular, true);
    staticValue(os, d, bc, bc.static_k, "static_k", "S5");
    if (bc.static_angular[0] != 0 || bc.static_angular[1] != 0)
      staticValue(os, d, bc, bc.static_angular, "static_k_theta", "T5");
    if (bc.misalignment[0] != 0) os << "misalignment_x = " << exactNumber(bc.misalignment[0]) << "\n";
    if (bc.misalignment[1] != 0) os << "misalignment_y = " << exactNumber(bc.misalignment[1]) << "\n";
  }
  for (std::size_t b = 0; b < d.bearings.size(); ++b)
    os << "\n[[nominal_spring]]   # Card 12: Level I spring of bearing " << d.bearings[b].index
       << "\nstation = " << d.bearings[b].station << "\nk = " << exactNumber(c[b].nominal_k)
       << "\nk_theta = " << exactNumber(c[b].nominal_k_theta) << "\n";
  for (std::size_t i = 0; i < d.action_stations.size(); ++i)
    os << "\n[[action]]   # Cards 8/9\nstation = " << d.action_stations[i] << "\ncode = " << d.action_codes[i] << "\n";
  return os.str();
}

/// Reads the converted model back; a value the model reader refuses (a range of issue 17: the
/// deck reader checks the report's own limits, the model reader the physical ones) is an
/// InputError naming the deck and the card the value came from (the "# Card ..." comment of
/// the converted section).
void checkReadsBack(const Deck& d, const std::string& toml) {
  const std::string name = d.file + " (converted)";
  try {
    (void)readModelText(toml, name);
  } catch (const InputError& e) {
    std::string msg = e.what(), card = "a card";
    long line = 0;
    if (msg.compare(0, name.size() + 1, name + ":") == 0) {
      const std::size_t colon = msg.find(':', name.size() + 1);
      if (colon != std::string::npos) {
        try {
          line = std::stol(msg.substr(name.size() + 1, colon - name.size() - 1));
          msg = msg.substr(colon + 2);
        } catch (const std::exception&) {
          line = 0;
        }
      }
    }
    std::istringstream in(toml);
    std::string text;
    for (long k = 1; std::getline(in, text) && (line == 0 || k <= line); ++k) {
      const std::size_t at = text.find("# Card ");
      if (at != std::string::npos && !text.empty() && text[0] == '[') card = text.substr(at + 2);
    }
    throw InputError(d.file + ": " + card + ": " + msg + " (in the model the deck converts to)");
  }
}

}  // namespace

std::vector<WhirlPart> deckToWhirl(const Deck& d) {
  // parts: consecutive groups with the same Level I springs (Card 12); within a part, a group whose
  // Level II bearings (Card 15A) differ from the part's first revises them in its analyses
  std::vector<WhirlPart> parts;
  std::vector<Config> configs;
  for (std::size_t g = 0; g < d.groups.size(); ++g) configs.push_back(groupConfig(d, g));
  // critical_speeds (IRUN 1) takes the model's bearings only: there a Level II change starts a part too
  const bool revisable = d.has_level2 && d.control.irun != 1;
  for (std::size_t g = 0; g < d.groups.size(); ++g) {
    const Config& first = parts.empty() ? configs[g] : configs[std::size_t(parts.back().groups.front() - 1)];
    if (parts.empty() || !sameNominal(configs[g], first) || (!revisable && !(configs[g] == first))) parts.push_back({});
    parts.back().groups.push_back(int(g + 1));
  }
  for (auto& p : parts) {
    const Config& base = configs[std::size_t(p.groups.front() - 1)];
    std::map<int, StudyKeys> revisions;
    for (int g : p.groups)
      for (std::size_t b = 0; b < base.size(); ++b)
        if (!configs[std::size_t(g - 1)][b].sameLevelTwo(base[b]))
          revisions[g].push_back({"bearing.B" + to_string(d.bearings[b].index), revisionText(configs[std::size_t(g - 1)][b])});
    p.model_toml = modelText(d, base, p.groups);
    checkReadsBack(d, p.model_toml);
    p.study_ini = deckStudy(d, p.groups, revisions);
  }
  return parts;
}

}  // namespace whirl::deck
