#include "whirl/io/deck/StudyGrids.hpp"

#include <cstdlib>
#include <sstream>

#include "whirl/core/Error.hpp"

namespace whirl::deck {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(s);
  while (std::getline(in, item, sep)) out.push_back(trim(item));
  return out;
}

double number(const std::string& t, const std::string& origin, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (t.empty() || *end != '\0') throw InputError(origin + " = '" + text + "': '" + t + "' is not a number");
  return v;
}

}  // namespace

std::vector<GridGroup> parseGridGroups(const std::string& text, const std::string& origin) {
  std::vector<GridGroup> out;
  for (const auto& g : split(text, ',')) {
    const auto p = split(g, ':');
    if (p.size() != 3)
      throw InputError(origin + " = '" + text + "': group '" + g + "' is not lower:upper:points");
    GridGroup gg{number(p[0], origin, text), number(p[1], origin, text), 0};
    const double n = number(p[2], origin, text);
    if (n < 1 || n != double(long(n)))
      throw InputError(origin + " = '" + text + "': group '" + g + "' has points = " + p[2] + "; valid: an integer >= 1");
    gg.points = int(n);
    out.push_back(gg);
  }
  return out;
}

StudyEntry::StudyEntry(StudySettings& s, const std::string& entry, std::string study) : s_(s), study_(std::move(study)) {
  const auto at = entry.find('@');
  base_ = entry.substr(0, at);
  if (at != std::string::npos) label_ = entry.substr(at + 1);
}

std::optional<std::string> StudyEntry::get(const std::string& key) const {
  if (!label_.empty() && s_.has(name() + "." + key)) return s_.text(name() + "." + key, "");
  if (s_.has(base_ + "." + key)) return s_.text(base_ + "." + key, "");
  return std::nullopt;
}

std::string StudyEntry::required(const std::string& key) const {
  auto v = get(key);
  if (!v) throw InputError(study_ + ": [" + name() + "] has no key '" + key + "' (needed to write the deck)");
  return *v;
}

std::vector<double> StudyEntry::reals(const std::string& key) const {
  std::vector<double> out;
  auto v = get(key);
  if (!v) return out;
  for (const auto& w : split(*v, ','))
    if (!w.empty()) out.push_back(number(w, study_ + ": " + name() + "." + key, *v));
  return out;
}

std::vector<GridGroup> StudyEntry::groups(const std::string& key) const {
  std::vector<GridGroup> out;
  const bool speed = key == "speed_groups_rpm";
  if (get(key)) {
    out = parseGridGroups(*get(key), study_ + ": " + name() + "." + key);
  } else {  // the single-window form
    const std::string lo = speed ? "rpm_min" : "f_min_hz", hi = speed ? "rpm_max" : "f_max_hz";
    if (!get(hi)) required(key);
    const auto n = get("points");
    if (!n) fail("points", "is not given: a deck needs the number of points of every group (at most 11)");
    out.push_back({std::atof(required(lo).c_str()), std::atof(required(hi).c_str()), std::atoi(n->c_str())});
  }
  // the deck's grids are geometric (Cards 11, 13); response sweeps default to linear spacing
  const bool linear_default = base_ == "unbalance_response" || base_ == "asynchronous_response" || base_ == "campbell";
  const std::string spacing = get("spacing").value_or(linear_default ? "linear" : "geometric");
  if (spacing != "geometric")
    fail("spacing", "= " + spacing + ": a deck's speed and frequency grids are geometric progressions; valid: geometric");
  for (const auto& g : out)
    if (g.points > 11)
      fail(get(key) ? key : "points", "asks for " + std::to_string(g.points) +
                                          " points in a group; the report's program takes at most 11: split the range "
                                          "into groups (" + key + " = lower:upper:points, ...)");
  return out;
}

void StudyEntry::fail(const std::string& key, const std::string& msg) const {
  throw InputError(study_ + ": " + name() + "." + key + " " + msg);
}

}  // namespace whirl::deck
