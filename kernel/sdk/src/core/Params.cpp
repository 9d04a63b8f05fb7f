#include "whirl/core/Params.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "whirl/core/Error.hpp"
#include "whirl/core/NumberText.hpp"

namespace whirl {

const char* name(ParamType t) {
  switch (t) {
    case ParamType::Real: return "real";
    case ParamType::Integer: return "integer";
    case ParamType::Boolean: return "boolean";
    case ParamType::Text: return "text";
    case ParamType::Path: return "path";
    case ParamType::RealList: return "reals";
    case ParamType::TextList: return "words";
  }
  return "?";
}

const ParamSet::Value& ParamSet::at(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw InputError("parameter '" + name + "' is not set");
  return it->second;
}
double ParamSet::real(const std::string& name) const {
  const Value& v = at(name);
  if (auto d = std::get_if<double>(&v)) return *d;
  if (auto i = std::get_if<long>(&v)) return double(*i);
  throw InputError("parameter '" + name + "' is not a real number");
}
long ParamSet::integer(const std::string& name) const {
  const Value& v = at(name);
  if (auto i = std::get_if<long>(&v)) return *i;
  throw InputError("parameter '" + name + "' is not an integer");
}
bool ParamSet::boolean(const std::string& name) const {
  const Value& v = at(name);
  if (auto b = std::get_if<bool>(&v)) return *b;
  throw InputError("parameter '" + name + "' is not a boolean");
}
const std::string& ParamSet::text(const std::string& name) const {
  const Value& v = at(name);
  if (auto s = std::get_if<std::string>(&v)) return *s;
  throw InputError("parameter '" + name + "' is not text");
}
const std::vector<double>& ParamSet::reals(const std::string& name) const {
  const Value& v = at(name);
  if (auto d = std::get_if<std::vector<double>>(&v)) return *d;
  throw InputError("parameter '" + name + "' is not a list of reals");
}
const std::vector<std::string>& ParamSet::words(const std::string& name) const {
  const Value& v = at(name);
  if (auto d = std::get_if<std::vector<std::string>>(&v)) return *d;
  throw InputError("parameter '" + name + "' is not a list of words");
}
double ParamSet::realOr(const std::string& name, double fallback) const {
  return has(name) ? real(name) : fallback;
}
std::string ParamSet::origin(const std::string& name) const {
  const auto it = given_.find(name);
  return it == given_.end() ? "" : it->second.origin;
}
const RawParam* ParamSet::raw(const std::string& name) const {
  const auto it = given_.find(name);
  return it == given_.end() ? nullptr : &it->second;
}
void ParamSet::setGiven(const std::string& name, Value v, RawParam raw) {
  values_[name] = std::move(v);
  given_[name] = std::move(raw);
}
std::vector<std::string> ParamSet::family(const std::string& pattern) const {
  const std::string prefix = pattern.substr(0, pattern.size() - 1);  // "bearing."
  std::vector<std::string> out;
  for (const auto& [k, v] : values_)
    if (k.size() > prefix.size() && k.compare(0, prefix.size(), prefix) == 0) out.push_back(k);
  return out;
}

bool ParamSpec::matches(const std::string& key) const {
  if (!isPattern()) return key == name;
  const std::size_t n = name.size() - 1;  // keep the dot
  return key.size() > n && key.compare(0, n, name, 0, n) == 0;
}

ParamSchema& ParamSchema::add(ParamSpec spec) {
  for (const auto& s : specs_)
    if (s.name == spec.name) throw PluginError("parameter '" + spec.name + "' declared twice");
  specs_.push_back(std::move(spec));
  return *this;
}

namespace {
std::string fmt(double v) { return significant(v, 10); }

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : text + ",") {
    if (c == ',' || c == ' ' || c == '\t') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  return out;
}
}  // namespace

ParamSchema& ParamSchema::real(const std::string& name, std::optional<double> def, Quantity q,
                               std::string description, double min, double max) {
  ParamSpec s;
  s.name = name;
  s.type = ParamType::Real;
  if (def) s.default_value = exact(*def);
  s.quantity = q;
  s.min = min;
  s.max = max;
  s.description = std::move(description);
  return add(std::move(s));
}

ParamSchema& ParamSchema::integer(const std::string& name, long def, std::string description,
                                  long min, long max) {
  ParamSpec s;
  s.name = name;
  s.type = ParamType::Integer;
  s.default_value = std::to_string(def);
  s.min = double(min);
  s.max = double(max);
  s.description = std::move(description);
  return add(std::move(s));
}

ParamSchema& ParamSchema::boolean(const std::string& name, bool def, std::string description) {
  ParamSpec s;
  s.name = name;
  s.type = ParamType::Boolean;
  s.default_value = def ? "true" : "false";
  s.description = std::move(description);
  return add(std::move(s));
}

ParamSchema& ParamSchema::text(const std::string& name, std::string def,
                               std::vector<std::string> choices, std::string description) {
  ParamSpec s;
  s.name = name;
  s.type = ParamType::Text;
  s.default_value = std::move(def);
  s.choices = std::move(choices);
  s.description = std::move(description);
  return add(std::move(s));
}

ParamSchema& ParamSchema::path(const std::string& name, std::string description) {
  ParamSpec s;
  s.name = name;
  s.type = ParamType::Path;
  s.description = std::move(description);
  return add(std::move(s));
}

ParamSchema& ParamSchema::reals(const std::string& name, std::optional<std::vector<double>> def, Quantity q,
                                std::string description, double min, double max) {
  ParamSpec s;
  s.name = name;
  s.type = ParamType::RealList;
  if (def) {
    std::string text;
    for (double v : *def) text += (text.empty() ? "" : ", ") + exact(v);
    s.default_value = text;
  }
  s.quantity = q;
  s.min = min;
  s.max = max;
  s.description = std::move(description);
  return add(std::move(s));
}

ParamSchema& ParamSchema::words(const std::string& name, std::optional<std::vector<std::string>> def,
                                std::vector<std::string> choices, std::string description) {
  ParamSpec s;
  s.name = name;
  s.type = ParamType::TextList;
  if (def) {
    std::string text;
    for (const auto& v : *def) text += (text.empty() ? "" : ", ") + v;
    s.default_value = text;
  }
  s.choices = std::move(choices);
  s.description = std::move(description);
  return add(std::move(s));
}

const ParamSpec* ParamSchema::find(const std::string& name) const {
  for (const auto& s : specs_)
    if (s.name == name) return &s;
  for (const auto& s : specs_)
    if (s.isPattern() && s.matches(name)) return &s;
  return nullptr;
}

std::string validRange(const ParamSpec& spec, const Units& units) {
  return "[" + fmt(units.fromSI(spec.quantity, spec.min)) + ", " + fmt(units.fromSI(spec.quantity, spec.max)) + "] " +
         units.label(spec.quantity);
}

namespace {

std::string validNames(const std::vector<ParamSpec>& specs) {
  std::string out;
  for (const auto& s : specs) out += (out.empty() ? "" : ", ") + s.name;
  return out.empty() ? "(none)" : out;
}

double parseReal(const ParamSpec& spec, const std::string& text, const Units& units, bool convert,
                 const std::string& bad) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) throw InputError(bad + "is not a finite real number");
  const double si = convert ? units.toSI(spec.quantity, v) : v;
  // a finite value can still overflow in the conversion to SI
  if (!std::isfinite(si) || si < spec.min || si > spec.max)
    throw InputError(bad + "is out of range; valid: " + validRange(spec, units));
  return si;
}

void checkChoice(const ParamSpec& spec, const std::string& text, const std::string& bad) {
  if (spec.choices.empty()) return;
  std::string valid;
  for (const auto& c : spec.choices) {
    if (c == text) return;
    valid += (valid.empty() ? "" : ", ") + c;
  }
  throw InputError(bad + "is not allowed; valid: " + valid);
}

ParamSet::Value parseValue(const ParamSpec& spec, const std::string& text, const Units& units,
                           bool convert, const std::string& where, const std::string& base_dir = "") {
  const std::string bad = where + ": parameter '" + spec.name + "' = '" + text + "' ";
  switch (spec.type) {
    case ParamType::Real: return parseReal(spec, text, units, convert, bad);
    case ParamType::RealList: {
      std::vector<double> out;
      for (const auto& w : splitList(text)) {
        try {
          out.push_back(parseReal(spec, w, units, convert, bad));
        } catch (const InputError& e) {
          if (w == text) throw;
          throw InputError(bad + "has an entry '" + w + "' that " + std::string(e.what()).substr(bad.size()));
        }
      }
      if (out.empty() && convert) throw InputError(bad + "is empty; expected a comma-separated list of numbers");
      return out;
    }
    case ParamType::TextList: {
      std::vector<std::string> out = splitList(text);
      for (const auto& w : out) checkChoice(spec, w, bad);
      return out;
    }
    case ParamType::Integer: {
      errno = 0;
      char* end = nullptr;
      const long v = std::strtol(text.c_str(), &end, 10);
      if (text.empty() || *end != '\0' || errno == ERANGE)
        throw InputError(bad + "is not an integer");
      if (double(v) < spec.min || double(v) > spec.max)
        throw InputError(bad + "is out of range; valid: [" + fmt(spec.min) + ", " + fmt(spec.max) + "]");
      return v;
    }
    case ParamType::Boolean:
      if (text == "true" || text == "on" || text == "yes" || text == "1") return true;
      if (text == "false" || text == "off" || text == "no" || text == "0") return false;
      throw InputError(bad + "is not a boolean; valid: true, false");
    case ParamType::Text:
      checkChoice(spec, text, bad);
      return text;
    case ParamType::Path: {
      if (text.empty()) throw InputError(bad + "is an empty path");
      std::filesystem::path p(text);
      if (p.is_relative() && !base_dir.empty()) p = std::filesystem::path(base_dir) / p;
      return p.lexically_normal().string();
    }
  }
  return text;
}

}  // namespace

ParamSet ParamSchema::validate(const RawParams& raw, const Units& units,
                               const std::string& context) const {
  ParamSet out;
  for (const auto& [key, value] : raw) {
    const ParamSpec* spec = find(key);
    if (!spec) {
      throw InputError(value.origin + ": unknown parameter '" + key + "' for " + context +
                       "; valid: " + validNames(specs_));
    }
    out.setGiven(key, parseValue(*spec, value.text, units, true, value.origin, value.base_dir), value);
  }
  for (const auto& spec : specs_) {
    if (out.has(spec.name) || !spec.default_value || spec.isPattern()) continue;
    // defaults are written in SI: no unit conversion
    out.set(spec.name, parseValue(spec, *spec.default_value, units, false, context + " default"));
  }
  return out;
}

}  // namespace whirl
