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
  for (const auto& opt : parsed.options) {
    if (opt.value.empty()) continue;
    set(opt.string_key, opt.value.front(), path + ": key '" + opt.string_key + "'",
        std::filesystem::path(path).parent_path().string());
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
