#include "whirl/core/Params.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "whirl/core/Error.hpp"

namespace whirl {

const char* name(ParamType t) {
  switch (t) {
    case ParamType::Real: return "real";
    case ParamType::Integer: return "integer";
    case ParamType::Boolean: return "boolean";
    case ParamType::Text: return "text";
    case ParamType::Path: return "path";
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
double ParamSet::realOr(const std::string& name, double fallback) const {
  return has(name) ? real(name) : fallback;
}

ParamSchema& ParamSchema::add(ParamSpec spec) {
  for (const auto& s : specs_)
    if (s.name == spec.name) throw PluginError("parameter '" + spec.name + "' declared twice");
  specs_.push_back(std::move(spec));
  return *this;
}

namespace {
std::string fmt(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}
}  // namespace

ParamSchema& ParamSchema::real(const std::string& name, std::optional<double> def, Quantity q,
                               std::string description, double min, double max) {
  ParamSpec s;
  s.name = name;
  s.type = ParamType::Real;
  if (def) {
    std::ostringstream os;
    os.precision(17);
    os << *def;
    s.default_value = os.str();
  }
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

const ParamSpec* ParamSchema::find(const std::string& name) const {
  for (const auto& s : specs_)
    if (s.name == name) return &s;
  return nullptr;
}

namespace {

std::string validNames(const std::vector<ParamSpec>& specs) {
  std::string out;
  for (const auto& s : specs) out += (out.empty() ? "" : ", ") + s.name;
  return out.empty() ? "(none)" : out;
}

ParamSet::Value parseValue(const ParamSpec& spec, const std::string& text, const Units& units,
                           bool convert, const std::string& where, const std::string& base_dir = "") {
  const std::string bad = where + ": parameter '" + spec.name + "' = '" + text + "' ";
  switch (spec.type) {
    case ParamType::Real: {
      errno = 0;
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
        throw InputError(bad + "is not a finite real number");
      const double si = convert ? units.toSI(spec.quantity, v) : v;
      if (si < spec.min || si > spec.max) {
        throw InputError(bad + "is out of range; valid: [" + fmt(units.fromSI(spec.quantity, spec.min)) +
                         ", " + fmt(units.fromSI(spec.quantity, spec.max)) + "] " +
                         units.label(spec.quantity));
      }
      return si;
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
      if (!spec.choices.empty()) {
        bool ok = false;
        std::string valid;
        for (const auto& c : spec.choices) {
          ok = ok || c == text;
          valid += (valid.empty() ? "" : ", ") + c;
        }
        if (!ok) throw InputError(bad + "is not allowed; valid: " + valid);
      }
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
    out.set(key, parseValue(*spec, value.text, units, true, value.origin, value.base_dir));
  }
  for (const auto& spec : specs_) {
    if (out.has(spec.name) || !spec.default_value) continue;
    // defaults are written in SI: no unit conversion
    out.set(spec.name, parseValue(spec, *spec.default_value, units, false, context + " default"));
  }
  return out;
}

}  // namespace whirl
