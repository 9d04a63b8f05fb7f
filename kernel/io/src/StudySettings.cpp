#include "whirl/io/StudySettings.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#include <boost/program_options.hpp>

#include "whirl/core/Error.hpp"

namespace whirl {

namespace po = boost::program_options;

namespace {

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t\r") - first + 1);
}

/// The line (1-based) of the `nth` (1-based) line of an INI file that assigns `key`
/// ("section.name"); 0 if not found.
int iniLine(const std::string& path, const std::string& key, int nth) {
  std::ifstream in(path);
  std::string line, section;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string t = trimmed(line.substr(0, line.find('#')));
    if (!t.empty() && t.front() == '[') {
      section = trimmed(t.substr(1, t.find(']') - 1));
      continue;
    }
    const auto eq = t.find('=');
    if (eq == std::string::npos) continue;
    const std::string name = trimmed(t.substr(0, eq));
    if ((section.empty() ? name : section + "." + name) == key && --nth == 0) return number;
  }
  return 0;
}

/// "path:line" of the `nth` assignment of `key`, or "path" if the line cannot be found.
std::string iniWhere(const std::string& path, const std::string& key, int nth) {
  const int line = iniLine(path, key, nth);
  return line > 0 ? path + ":" + std::to_string(line) : path;
}

}  // namespace

void StudySettings::loadIni(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open study file");
  po::options_description none;
  po::parsed_options parsed(&none);
  try {
    parsed = po::parse_config_file(in, none, /*allow_unregistered=*/true);
  } catch (const po::error& e) {
    throw InputError(path + ": " + e.what());
  }
  std::map<std::string, std::string> given;  // key -> its value in this file
  for (const auto& opt : parsed.options) {
    const std::string value = opt.value.empty() ? "" : opt.value.front();
    const auto [first, fresh] = given.emplace(opt.string_key, value);
    if (!fresh)
      throw InputError(iniWhere(path, opt.string_key, 2) + ": key '" + opt.string_key + "' = '" + value +
                       "' is given twice in the file (first = '" + first->second + "' at " +
                       iniWhere(path, opt.string_key, 1) + "); give each key once (a --set overrides the file)");
    if (opt.value.empty()) continue;
    set(opt.string_key, value, path + ": key '" + opt.string_key + "'", std::filesystem::path(path).parent_path().string());
  }
}

void StudySettings::applyOverride(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) throw InputError("--set '" + assignment + "': expected section.key=value");
  const std::string key = assignment.substr(0, eq);
  set(key, assignment.substr(eq + 1), "--set " + key);
  values_[key].command_line = true;
}

void StudySettings::set(const std::string& key, const std::string& value, const std::string& origin,
                        const std::string& base_dir) {
  // values carry no blanks at their ends (an INI file's are trimmed; --set may have them)
  const auto first = value.find_first_not_of(" \t");
  const auto last = value.find_last_not_of(" \t");
  values_[key] = Entry{first == std::string::npos ? "" : value.substr(first, last - first + 1), origin, base_dir, false};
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
