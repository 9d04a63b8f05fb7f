#include "whirl/io/StudySettings.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "whirl/core/Error.hpp"
#include "whirl/core/Files.hpp"

namespace whirl {

namespace {

/// Blanks (and a CR of a CRLF line) trimmed from both ends, as Boost.Program_options trims
/// the names and values of a config file (the syntax study files had before).
std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
}

/// One `key = value` line of an INI file.
struct IniLine {
  std::string key, value;  ///< key with its "section." prefix
  int line = 0;
};

/// The assignments of INI text in order: `[section]` prefixes the keys after it with
/// "section.", `#` starts a comment anywhere in a line, blank lines are skipped; any other
/// line is an error at its line.
std::vector<IniLine> parseIni(const std::string& text, const std::string& path) {
  std::vector<IniLine> out;
  std::string prefix;
  std::size_t at = 0;
  for (int number = 1; at <= text.size(); ++number) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    const std::string line = text.substr(at, end - at);
    at = end + 1;
    const std::string t = trimmed(line.substr(0, line.find('#')));
    if (t.empty()) continue;
    if (t.front() == '[' && t.back() == ']') {
      prefix = t.substr(1, t.size() - 2);
      if (prefix.empty() || prefix.back() != '.') prefix += '.';
    } else if (const auto eq = t.find('='); eq != std::string::npos) {
      out.push_back({prefix + trimmed(t.substr(0, eq)), trimmed(t.substr(eq + 1)), number});
    } else {
      throw InputError(path + ":" + std::to_string(number) + ": '" + t +
                       "' is neither a [section] line nor a key = value line");
    }
  }
  return out;
}

}  // namespace

void StudySettings::loadIni(const std::string& path) {
  const std::vector<IniLine> lines = parseIni(readInputFile(path, "study file"), path);
  std::map<std::string, const IniLine*> given;  // key -> where it is in this file
  for (const auto& l : lines) {
    const std::string where = path + ":" + std::to_string(l.line);
    const auto [first, fresh] = given.emplace(l.key, &l);
    if (!fresh)
      throw InputError(where + ": key '" + l.key + "' = '" + l.value + "' is given twice in the file (first = '" +
                       first->second->value + "' at " + path + ":" + std::to_string(first->second->line) +
                       "); give each key once (a --set overrides the file)");
    set(l.key, l.value, where + ": key '" + l.key + "'", std::filesystem::path(path).parent_path().string(), where);
  }
}

void StudySettings::applyOverride(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) throw InputError("--set '" + assignment + "': expected section.key=value");
  const std::string key = assignment.substr(0, eq);
  const std::string shown = "--set " + assignment;
  set(key, assignment.substr(eq + 1), shown, "", shown);
  values_[key].command_line = true;
}

void StudySettings::set(const std::string& key, const std::string& value, const std::string& origin,
                        const std::string& base_dir, const std::string& where) {
  // values carry no blanks at their ends (an INI file's are trimmed; --set may have them)
  const auto first = value.find_first_not_of(" \t");
  const auto last = value.find_last_not_of(" \t");
  // the place alone: "file:line" of an origin "file:line: key 'k'", or the whole origin
  const std::string place = !where.empty() ? where : origin.substr(0, origin.find(": key '"));
  const auto before = values_.find(key);
  if (before != values_.end())
    overridden_.push_back(place + " overrides " + key + " = '" + before->second.value + "' of " + before->second.where);
  values_[key] = Entry{first == std::string::npos ? "" : value.substr(first, last - first + 1), origin, base_dir, place, false};
}

std::optional<RawParam> StudySettings::raw(const std::string& key) const {
  const auto it = values_.find(key);
  if (it == values_.end()) return std::nullopt;
  return RawParam{it->second.value, it->second.origin, it->second.base_dir};
}

std::string StudySettings::text(const std::string& key, const std::string& fallback) const {
  const auto it = values_.find(key);
  return it == values_.end() ? fallback : it->second.value;
}

double StudySettings::real(const std::string& key, double fallback) const {
  const auto it = values_.find(key);
  if (it == values_.end()) return fallback;
  const std::string& text = it->second.value;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw InputError(it->second.origin + " = '" + text + "' is not a finite real number");
  return v;
}

std::vector<std::string> StudySettings::words(const std::string& key, const std::vector<std::string>& fallback) const {
  const auto it = values_.find(key);
  if (it == values_.end()) return fallback;
  std::vector<std::string> out;
  std::string cur;
  for (char c : it->second.value + ",") {
    if (c == ',' || c == ' ' || c == '\t') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  return out;
}

bool StudySettings::fromCommandLine(const std::string& key) const {
  const auto it = values_.find(key);
  return it != values_.end() && it->second.command_line;
}

RawParams StudySettings::section(const std::string& section, const std::vector<std::string>& except) const {
  RawParams out;
  const std::string prefix = section + ".";
  for (const auto& [key, entry] : values_) {
    if (key.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string name = key.substr(prefix.size());
    if (std::find(except.begin(), except.end(), name) != except.end()) continue;
    out[name] = RawParam{entry.value, entry.origin, entry.base_dir};
  }
  return out;
}

std::vector<std::string> StudySettings::sections() const {
  std::set<std::string> out;
  for (const auto& [key, entry] : values_) out.insert(key.substr(0, key.find('.')));
  return {out.begin(), out.end()};
}

std::map<std::string, std::string> StudySettings::values() const {
  std::map<std::string, std::string> out;
  for (const auto& [k, e] : values_) out[k] = e.value;
  return out;
}

std::pair<std::string, std::string> splitInstance(const std::string& entry) {
  const auto at = entry.find('@');
  if (at == std::string::npos) return {entry, ""};
  return {entry.substr(0, at), entry.substr(at + 1)};
}

}  // namespace whirl
